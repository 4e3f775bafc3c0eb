#pragma once
// walls.txt, format 1: the contract with the solver is docs/wall-file-format.md.
#include <string>
#include <string_view>
#include <vector>

#include "geom_types.hpp"

namespace bsph::geom {

// The whole file as text. Numbers are written in the shortest form that reads back to the
// same double (fmt's default), so nothing is lost between this tool and the solver.
std::string format_walls_file(const std::vector<Obstacle>& obstacles, const WallParticles& particles,
                              const LatticeMask& mask, const Lattice& lat, std::string_view source);

}  // namespace bsph::geom
