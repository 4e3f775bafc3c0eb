#pragma once
// The obstacles as the surfaces need them: each polygon and, in a domain periodic in y, its
// copies a period up and down, as edges with bounding boxes, and the nearest boundary point
// of a shape to a point. The mirror images (boundaries/obstacle_mirrors.hpp) reflect in it;
// the put-back (boundaries/obstacle_put_back.hpp) moves particles found inside out through it.
#include <array>
#include <vector>

#include "boundaries/wall_geometry.hpp"

namespace bsph {

class ObstacleShapes {
 public:
  explicit ObstacleShapes(const WallGeometry& geometry);
  // The shapes point into obstacles_: a copy would point into the original's.
  ObstacleShapes(const ObstacleShapes&) = delete;
  ObstacleShapes& operator=(const ObstacleShapes&) = delete;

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
};

}  // namespace bsph
