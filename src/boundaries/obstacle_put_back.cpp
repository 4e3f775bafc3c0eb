#include "boundaries/obstacle_put_back.hpp"

#include <algorithm>
#include <cmath>

namespace bsph {

ObstaclePutBack::ObstaclePutBack(const WallGeometry& g) : obstacles_(g.obstacles) {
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

ObstaclePutBack::Nearest ObstaclePutBack::nearest(const Shape& s, double x, double y) const {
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

std::size_t ObstaclePutBack::confine(Particles<2>& P, double time) {
  std::size_t found = 0;
  double deepest = deepest_;
#pragma omp parallel for schedule(static) reduction(+ : found) reduction(max : deepest)
  for (std::size_t i = 0; i < P.n_real; ++i) {
    double& x = P.x[0][i];
    double& y = P.x[1][i];
    for (const Shape& s : shapes_) {
      if (x < s.lo[0] || x > s.hi[0] || y < s.lo[1] || y > s.hi[1] || !s.contains(x, y)) continue;
      const Nearest q = nearest(s, x, y);
      const double d = std::sqrt(q.d2);
      deepest = std::max(deepest, d);
      double nx, ny;  // outward at q
      if (d > 1e-12 * (s.hi[0] - s.lo[0] + s.hi[1] - s.lo[1])) {
        nx = (q.q[0] - x) / d;
        ny = (q.q[1] - y) / d;
      } else {  // on the surface (the even-odd test may call that inside): the edge's normal
        const double ex = q.edge->b[0] - q.edge->a[0], ey = q.edge->b[1] - q.edge->a[1], len = std::hypot(ex, ey);
        nx = ey / len;
        ny = -ex / len;
        const double probe = 1e-9 * len;
        if (s.contains(q.q[0] + probe * nx, q.q[1] + probe * ny)) {
          nx = -nx;
          ny = -ny;
        }
      }
#pragma omp critical(obstacle_bounce)
      if (first_.id < 0) first_ = {P.id[i], time, {x, y}, s.obstacle->id};
      // Reflected out; if that lands in the obstacle again (a thin tip), just past the surface.
      x = 2.0 * q.q[0] - x;
      y = 2.0 * q.q[1] - y;
      if (s.contains(x, y)) {
        x = q.q[0] + 0.1 * P.h[i] * nx;
        y = q.q[1] + 0.1 * P.h[i] * ny;
      }
      const double vn = P.v[0][i] * nx + P.v[1][i] * ny;
      if (vn < 0.0) {
        P.v[0][i] -= 2.0 * vn * nx;
        P.v[1][i] -= 2.0 * vn * ny;
      }
      ++found;
      break;
    }
  }
  bounced_ += found;
  deepest_ = deepest;
  return found;
}

}  // namespace bsph
