#pragma once
// From input polygons to the merged obstacles of the wall file: each polygon is checked
// (simple, >= 3 distinct vertices, non-zero area, inside the domain in x), oriented
// counter-clockwise, and overlapping or touching polygons -- with each other and, when
// periodic_y, with each other's copies at +-H -- are joined into one obstacle.
#include <optional>
#include <string>
#include <vector>

#include "geom_types.hpp"

namespace bsph::geom {

struct ObstacleSet {
  std::vector<Obstacle> obstacles;  // id = index
  std::vector<std::string> notes;   // reorientations and merges, for --verbose
};

// What is wrong with one polygon as a polygon (not yet its place in the domain); nullopt
// when it is fine. `clockwise` is set when it is fine but clockwise.
std::optional<std::string> polygon_problem(const InputPolygon& p, bool* clockwise = nullptr);

// Throws bsph::SceneError listing every bad polygon (file:line:col of its table).
ObstacleSet build_obstacles(const std::vector<InputPolygon>& polys, const Lattice& lat);

}  // namespace bsph::geom
