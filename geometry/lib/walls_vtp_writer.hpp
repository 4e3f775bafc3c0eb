#pragma once
// VTK XML PolyData for ParaView: the particles (walls.vtp) and the merged outlines
// (obstacles.vtp). Written only to be looked at; the solver reads walls.txt.
#include <filesystem>
#include <vector>

#include "geom_types.hpp"

namespace bsph::geom {

// Points with one vertex cell each (so they render without a filter) and point data
// `normal` (3 components, z = 0, ready for the Glyph filter), `layer`, `obstacle`, `corner`.
void write_walls_vtp(const std::filesystem::path& file, const WallParticles& p);

// One closed polyline per ring, cell data `obstacle` and `hole` (0 outer, 1 hole).
void write_obstacles_vtp(const std::filesystem::path& file, const std::vector<Obstacle>& obstacles);

}  // namespace bsph::geom
