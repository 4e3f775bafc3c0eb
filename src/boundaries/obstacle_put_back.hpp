#pragma once
// Rigid obstacles' last line of defence: a real particle found inside an obstacle is put
// back outside, reflected in the nearest boundary point with its normal velocity reversed,
// and counted. Both obstacle treatments use it: the mirror images (boundaries/
// obstacle_mirrors.hpp, which also take their nearest points from here) and the skew-gradient
// wall particles (boundaries/skew_gradient_walls.hpp), whose fluid would otherwise drift into
// the wedges' tips while at rest (docs/validation.md, "Obstacles"). A working surface keeps
// the count at zero or small; summary.json reports it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "boundaries/wall_geometry.hpp"
#include "sph/particles.hpp"

namespace bsph {

class ObstaclePutBack {
 public:
  explicit ObstaclePutBack(const WallGeometry& geometry);

  struct Bounce {
    std::int64_t id = -1;
    double time = 0.0;
    std::array<double, 2> x{};  // where it was found inside
    int obstacle = -1;
  };

  // Puts back every real particle found inside an obstacle; returns how many.
  std::size_t confine(Particles<2>& P, double time);

  std::uint64_t bounced() const { return bounced_; }
  double deepest() const { return deepest_; }  // the largest depth inside at which one was found (m)
  const Bounce& first_bounce() const { return first_; }

  struct Edge {
    std::array<double, 2> a, b;
  };
  // One obstacle, or a periodic copy of one shifted by a period in y.
  struct Shape {
    const Obstacle* obstacle;  // in obstacles_
    double shift;  // y of the copy minus y of the stored polygon
    std::array<double, 2> lo, hi;
    std::vector<Edge> edges;
    bool contains(double x, double y) const { return obstacle->contains(x, y - shift); }
  };
  struct Nearest {
    std::array<double, 2> q;
    double d2;
    const Edge* edge;
  };
  const std::vector<Shape>& shapes() const { return shapes_; }
  Nearest nearest(const Shape& s, double x, double y) const;

 private:
  std::vector<Obstacle> obstacles_;  // a copy: the shapes do not depend on the geometry's lifetime
  std::vector<Shape> shapes_;
  std::uint64_t bounced_ = 0;
  double deepest_ = 0.0;
  Bounce first_;
};

}  // namespace bsph
