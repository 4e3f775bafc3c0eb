#pragma once
// The fluid lattice cells an obstacle covers, so the solver can leave them empty.
#include "geom_types.hpp"

namespace bsph::geom {

// Cells whose centre is inside an obstacle (or, when periodic_y, a copy at y +- k H), or on
// an edge the centre's row crosses: a particle on the surface would sit half inside. A centre
// on a horizontal edge is decided by the half-open crossing rule.
LatticeMask build_lattice_mask(const std::vector<Obstacle>& obstacles, const Lattice& lat);

// Even-odd point-in-obstacle test over the outer ring and its holes, with the same
// crossing rule as the mask (no periodic copies).
bool inside(const Obstacle& o, Vec2 p);

}  // namespace bsph::geom
