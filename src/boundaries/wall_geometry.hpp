#pragma once
// Rigid obstacles as the geometry tool describes them (docs/wall-file-format.md): the merged
// obstacle polygons, the wall and virtual particles placed inside them, and the cells of the
// fluid lattice they cover. Plain data: io/wall_file_reader fills it, the initial conditions
// drop the covered cells, boundaries/skew_gradient_walls evolves the particles' state.
// Two-dimensional: obstacles in a planar domain (Sec. IV A).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace bsph {

struct Ring {
  std::vector<std::array<double, 2>> vertices;

  // Even-odd crossing test (a horizontal ray to +x); points on an edge may go either way,
  // which for particles at a spacing's distance from every edge never matters.
  bool contains(double x, double y) const {
    bool in = false;
    const std::size_t n = vertices.size();
    for (std::size_t a = 0, b = n - 1; a < n; b = a++) {
      const auto& p = vertices[a];
      const auto& q = vertices[b];
      if ((p[1] > y) != (q[1] > y) && x < (q[0] - p[0]) * (y - p[1]) / (q[1] - p[1]) + p[0]) in = !in;
    }
    return in;
  }
};

struct Obstacle {
  int id = 0;
  std::string name;
  Ring outer;
  std::vector<Ring> holes;
  std::array<double, 2> lo{}, hi{};  // bounding box of the outer ring

  bool contains(double x, double y) const {
    if (x < lo[0] || x > hi[0] || y < lo[1] || y > hi[1] || !outer.contains(x, y)) return false;
    for (const Ring& h : holes)
      if (h.contains(x, y)) return false;
    return true;
  }
};

struct WallGeometry {
  std::string source;  // the file it was read from
  double spacing = 0.0;
  std::array<double, 2> domain_lo{}, domain_hi{};
  bool periodic_y = false;
  int layers = 0;
  std::vector<Obstacle> obstacles;

  // The particles, one entry per particle (structure of arrays).
  std::array<std::vector<double>, 2> x, normal;
  std::vector<std::int32_t> layer, obstacle;
  std::vector<std::uint8_t> corner;

  // The shared fluid lattice: cells[0] x cells[1]; covered[j] holds [begin, end) runs of i.
  std::array<long, 2> cells{};
  std::vector<std::vector<std::array<long, 2>>> covered;

  std::size_t size() const { return layer.size(); }

  // Whether a point lies inside an obstacle (or a periodic copy of one).
  bool inside(double px, double py) const {
    const double period = domain_hi[1] - domain_lo[1];
    for (const Obstacle& o : obstacles) {
      if (o.contains(px, py)) return true;
      if (periodic_y && (o.contains(px, py + period) || o.contains(px, py - period))) return true;
    }
    return false;
  }

  // Distance from a point to the nearest obstacle boundary (periodic copies included).
  double surface_distance(double px, double py) const {
    const double period = domain_hi[1] - domain_lo[1];
    double d2 = INFINITY;
    auto ring = [&](const Ring& r, double shift) {
      const std::size_t n = r.vertices.size();
      for (std::size_t a = 0, b = n - 1; a < n; b = a++) {
        const double ax = r.vertices[b][0], ay = r.vertices[b][1] + shift;
        const double ex = r.vertices[a][0] - ax, ey = r.vertices[a][1] + shift - ay, len2 = ex * ex + ey * ey;
        const double t = len2 > 0.0 ? std::clamp(((px - ax) * ex + (py - ay) * ey) / len2, 0.0, 1.0) : 0.0;
        const double dx = px - ax - t * ex, dy = py - ay - t * ey;
        d2 = std::min(d2, dx * dx + dy * dy);
      }
    };
    for (const Obstacle& o : obstacles)
      for (double shift : {0.0, -period, period}) {
        if (shift != 0.0 && !periodic_y) continue;
        ring(o.outer, shift);
        for (const Ring& h : o.holes) ring(h, shift);
      }
    return std::sqrt(d2);
  }

  bool covers_cell(long i, long j) const {
    if (j < 0 || j >= static_cast<long>(covered.size())) return false;
    for (const auto& run : covered[j])
      if (i >= run[0] && i < run[1]) return true;
    return false;
  }
};

}  // namespace bsph
