#pragma once
// Arrays of isosceles wedges, the obstacles of the shock-attenuation experiments the tool
// was written for: Skews et al. (tips upstream, points = "-x") and Chaudhuri et al.'s
// reversed first array (bases upstream, points = "+x").
#include <vector>

#include "geom_types.hpp"
#include "geometry_input.hpp"

namespace bsph::geom {

// One triangle per (column, row), counter-clockwise, named after the array. Throws
// bsph::SceneError when the period cannot be known (non-periodic lattice, rows > 1, no
// `period`) or contradicts the periodic lattice.
std::vector<InputPolygon> generate_wedges(const WedgeArraySpec& w, const Lattice& lat);

}  // namespace bsph::geom
