#include "boundaries/obstacle_shapes.hpp"

#include <algorithm>
#include <cmath>

namespace bsph {

ObstacleShapes::ObstacleShapes(const WallGeometry& g) : obstacles_(g.obstacles) {
  const double period = g.domain_hi[1] - g.domain_lo[1];
  std::vector<double> shifts{0.0};
  if (g.periodic_y) shifts = {0.0, -period, period};
  for (const Obstacle& o : obstacles_)
    for (double shift : shifts) {
      Shape s{&o, shift, {o.lo[0], o.lo[1] + shift}, {o.hi[0], o.hi[1] + shift}, {}};
      auto add_ring = [&](const Ring& r) {
        const std::size_t n = r.vertices.size();
        for (std::size_t a = 0, b = n - 1; a < n; b = a++)
          s.edges.push_back({{r.vertices[b][0], r.vertices[b][1] + shift}, {r.vertices[a][0], r.vertices[a][1] + shift}});
      };
      add_ring(o.outer);
      for (const Ring& h : o.holes) add_ring(h);
      shapes_.push_back(std::move(s));
    }
}

ObstacleShapes::Nearest ObstacleShapes::nearest(const Shape& s, double x, double y) const {
  Nearest best{{x, y}, INFINITY, nullptr};
  for (const Edge& e : s.edges) {
    const double ex = e.b[0] - e.a[0], ey = e.b[1] - e.a[1];
    const double len2 = ex * ex + ey * ey;
    const double t = len2 > 0.0 ? std::clamp(((x - e.a[0]) * ex + (y - e.a[1]) * ey) / len2, 0.0, 1.0) : 0.0;
    const double qx = e.a[0] + t * ex, qy = e.a[1] + t * ey;
    const double d2 = (x - qx) * (x - qx) + (y - qy) * (y - qy);
    if (d2 < best.d2) best = {{qx, qy}, d2, &e};
  }
  return best;
}

}  // namespace bsph
