#include "build_walls.hpp"

#include <fmt/format.h>

#include "io/scene_error.hpp"
#include "lattice_mask.hpp"
#include "obstacle_set.hpp"
#include "wall_placement.hpp"
#include "wedge_array.hpp"

namespace bsph::geom {

std::vector<InputPolygon> input_polygons(const GeometryInput& in, const Lattice& lat) {
  std::vector<InputPolygon> polys;
  for (const PolygonSpec& p : in.polygons) polys.push_back({p.name, fmt::format("polygon '{}'", p.name), p.vertices, p.src});
  std::vector<SceneIssue> issues;
  for (const WedgeArraySpec& w : in.wedge_arrays) {
    try {
      for (InputPolygon& p : generate_wedges(w, lat)) polys.push_back(std::move(p));
    } catch (const SceneError& e) {
      issues.insert(issues.end(), e.issues().begin(), e.issues().end());
    }
  }
  if (!issues.empty()) throw SceneError(issues);
  return polys;
}

WallSet build_walls(const GeometryInput& in, const Lattice& lat) {
  WallSet w;
  const std::vector<InputPolygon> polys = input_polygons(in, lat);
  w.input_polygons = polys.size();
  ObstacleSet set = build_obstacles(polys, lat);
  w.obstacles = std::move(set.obstacles);
  w.notes = std::move(set.notes);
  w.particles = place_wall_particles(w.obstacles, lat);
  w.mask = build_lattice_mask(w.obstacles, lat);
  return w;
}

}  // namespace bsph::geom
