#pragma once
// The whole computation, input to outputs in memory: the app writes what this returns, and
// the tests check it without touching the disk.
#include <string>
#include <vector>

#include "geom_types.hpp"
#include "geometry_input.hpp"

namespace bsph::geom {

struct WallSet {
  std::vector<Obstacle> obstacles;
  WallParticles particles;
  LatticeMask mask;
  std::vector<std::string> notes;  // for --verbose
  std::size_t input_polygons = 0;  // explicit + generated, before merging
};

// Explicit polygons first (in file order), then each wedge array's wedges (column-major):
// a merged obstacle takes the name of its first member in that order.
std::vector<InputPolygon> input_polygons(const GeometryInput& in, const Lattice& lat);

// Throws bsph::SceneError for bad input geometry, std::runtime_error where CGAL fails.
WallSet build_walls(const GeometryInput& in, const Lattice& lat);

}  // namespace bsph::geom
