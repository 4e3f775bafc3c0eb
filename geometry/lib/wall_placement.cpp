#include "wall_placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/create_offset_polygons_2.h>
#include <CGAL/create_straight_skeleton_2.h>
#include <fmt/format.h>

namespace bsph::geom {
namespace {

// The straight skeleton's predicates must be exact, its constructions need not be: the CGAL
// manual ("2D Straight Skeleton and Polygon Offsetting", Sec. 3.4) recommends this kernel, and
// the offset points it yields sit at the requested depth to ~1e-16 relative.
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using CPolygon = CGAL::Polygon_2<K>;

Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double norm(Vec2 a) { return std::hypot(a.x, a.y); }
Vec2 unit(Vec2 a) {
  const double l = norm(a);
  return {a.x / l, a.y / l};
}
// Outer rings run counter-clockwise and holes clockwise, so the obstacle is always on the
// left of an edge and the fluid on its right.
Vec2 edge_normal(Vec2 a, Vec2 b) { return unit({b.y - a.y, a.x - b.x}); }

CPolygon to_cgal(const Ring& r) {
  CPolygon p;
  for (const Vec2& v : r) p.push_back(K::Point_2(v.x, v.y));
  return p;
}

// Exterior turning angle at vertex i of a ring (0 for straight, +-pi for a spike).
double turn(const Ring& r, std::size_t i) {
  const std::size_t n = r.size();
  const Vec2 u = sub(r[i], r[(i + n - 1) % n]), v = sub(r[(i + 1) % n], r[i]);
  return std::atan2(u.x * v.y - u.y * v.x, dot(u, v));
}

// Arc-length stations of a closed curve: round(perimeter/spacing) equal steps, at least one.
// The walk starts at the sharpest convex corner (the tip of a wedge) so that the feature the
// shock meets first always carries a particle; ties go to the lowest x, then y.
std::vector<Vec2> stations(const Ring& c, double spacing) {
  const std::size_t n = c.size();
  std::size_t start = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double ti = turn(c, i), ts = turn(c, start);
    const bool sharper = ti > ts + 1e-12;
    const bool tie = std::abs(ti - ts) <= 1e-12;
    if (sharper || (tie && (c[i].x < c[start].x || (c[i].x == c[start].x && c[i].y < c[start].y)))) start = i;
  }
  double perimeter = 0;
  for (std::size_t i = 0; i < n; ++i) perimeter += norm(sub(c[(i + 1) % n], c[i]));
  const long m = std::max(1L, std::lround(perimeter / spacing));
  const double step = perimeter / static_cast<double>(m);
  std::vector<Vec2> out;
  std::size_t e = 0;    // edge from c[start+e] to c[start+e+1]
  double e_begin = 0;   // arc length at the start of edge e
  for (long k = 0; k < m; ++k) {
    const double s = k * step;
    Vec2 a = c[(start + e) % n], b = c[(start + e + 1) % n];
    double len = norm(sub(b, a));
    while (s > e_begin + len && e + 1 < n) {
      e_begin += len, ++e;
      a = c[(start + e) % n], b = c[(start + e + 1) % n];
      len = norm(sub(b, a));
    }
    const double t = len > 0 ? std::clamp((s - e_begin) / len, 0.0, 1.0) : 0.0;
    out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
  return out;
}

}  // namespace

SurfaceNormal nearest_surface_normal(const Obstacle& o, Vec2 p, double tol) {
  struct Hit {
    const Ring* ring;
    std::size_t i;  // edge from vertex i to i+1
    double d, t;
  };
  std::vector<Hit> hits;
  double best = INFINITY;
  auto scan = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 a = r[i], b = r[(i + 1) % r.size()], ab = sub(b, a);
      const double t = std::clamp(dot(sub(p, a), ab) / dot(ab, ab), 0.0, 1.0);
      const double d = norm(sub(p, {a.x + t * ab.x, a.y + t * ab.y}));
      hits.push_back({&r, i, d, t});
      best = std::min(best, d);
    }
  };
  scan(o.outer);
  for (const Ring& h : o.holes) scan(h);
  std::vector<Hit> near;
  for (const Hit& h : hits)
    if (h.d <= best + tol) near.push_back(h);

  // The nearest point is a vertex when every nearest edge ends there: one edge whose foot is
  // clamped to an end (a reflex vertex), or two neighbouring edges at the same distance (a
  // point on the bisector of a convex vertex, where the two feet are equally near).
  auto vertex_of = [&](const Hit& h) -> long {
    if (h.t <= 0) return static_cast<long>(h.i);
    if (h.t >= 1) return static_cast<long>((h.i + 1) % h.ring->size());
    return -1;
  };
  long v = -1;
  const Ring* vr = nullptr;
  if (near.size() == 1) {
    v = vertex_of(near[0]), vr = near[0].ring;
  } else if (near.size() == 2 && near[0].ring == near[1].ring) {
    const std::size_t n = near[0].ring->size();
    const std::size_t i = near[0].i, j = near[1].i;
    if ((i + 1) % n == j) v = static_cast<long>(j), vr = near[0].ring;
    else if ((j + 1) % n == i) v = static_cast<long>(i), vr = near[0].ring;
  }
  if (v < 0) {
    // A point on an edge, or a tie between faces that share no vertex (the middle of a thin
    // part): the first nearest face decides.
    const Hit& h = near[0];
    return {edge_normal((*h.ring)[h.i], (*h.ring)[(h.i + 1) % h.ring->size()]), false};
  }
  const Ring& r = *vr;
  const std::size_t n = r.size(), iv = static_cast<std::size_t>(v);
  const Vec2 n1 = edge_normal(r[(iv + n - 1) % n], r[iv]), n2 = edge_normal(r[iv], r[(iv + 1) % n]);
  const Vec2 bis = unit({n1.x + n2.x, n1.y + n2.y});
  return {bis, std::abs(turn(r, iv)) > std::numbers::pi / 180.0};
}

WallParticles place_wall_particles(const std::vector<Obstacle>& obstacles, const Lattice& lat) {
  WallParticles out;
  const double H = lat.height(), s = lat.spacing;
  const double tol = 1e-9 * s;
  for (const Obstacle& o : obstacles) {
    const CPolygon outer = to_cgal(o.outer);
    std::vector<CPolygon> holes;
    for (const Ring& h : o.holes) holes.push_back(to_cgal(h));
    // One skeleton serves every depth: offsetting is a sweep of it (Felkel & Obdrzalek, and
    // the CGAL manual's "offset polygons from a straight skeleton").
    const auto ss = CGAL::create_interior_straight_skeleton_2(outer.vertices_begin(), outer.vertices_end(),
                                                              holes.begin(), holes.end(), K());
    if (!ss) throw std::runtime_error(fmt::format("CGAL could not build the straight skeleton of obstacle {} '{}'", o.id, o.name));
    double y0 = o.outer[0].y, y1 = y0;
    for (const Vec2& v : o.outer) y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
    int k_lo = 0, k_hi = 0;  // the copies y + k H that can reach [y_lo, y_hi)
    if (lat.periodic_y) {
      k_lo = static_cast<int>(std::floor((lat.y_lo - y1) / H));
      k_hi = static_cast<int>(std::ceil((lat.y_hi - y0) / H));
    }
    for (int layer = 0; layer < lat.layers; ++layer) {
      const double depth = (layer + 0.5) * s;
      auto contours = CGAL::create_offset_polygons_2<CPolygon>(depth, *ss, K());
      // Where the obstacle collapses exactly at this depth (a strip 2k+1 spacings wide) the
      // offset exists or vanishes with the last bit of the input: a hair less depth makes it
      // exist, as the sliver handled below (1e-10 s moves a particle by nothing that matters).
      if (contours.empty()) contours = CGAL::create_offset_polygons_2<CPolygon>(depth * (1 - 1e-10), *ss, K());
      for (const auto& c : contours) {
        Ring ring;
        for (auto it = c->vertices_begin(); it != c->vertices_end(); ++it) ring.push_back({it->x(), it->y()});
        if (ring.size() < 2) continue;
        std::vector<Vec2> at = stations(ring, s);
        // An offset taken exactly where the obstacle collapses (half the width of a strip
        // whose width is a whole number of spacings) is a curve of zero area that runs out
        // and back over itself: one row of particles there, not two.
        double perimeter = 0, area2 = 0;
        for (std::size_t i = 0; i < ring.size(); ++i) {
          const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
          perimeter += norm(sub(b, a)), area2 += a.x * b.y - a.y * b.x;
        }
        if (std::abs(area2) <= 1e-8 * perimeter * s) {  // width area2/perimeter < 1e-8 s
          const double min_gap = 0.51 * perimeter / static_cast<double>(at.size());
          std::vector<Vec2> kept;
          for (const Vec2& p : at)
            if (std::none_of(kept.begin(), kept.end(), [&](Vec2 q) { return norm(sub(p, q)) < min_gap; }))
              kept.push_back(p);
          at = std::move(kept);
        }
        for (const Vec2& p : at) {
          const SurfaceNormal sn = nearest_surface_normal(o, p, tol);
          for (int k = k_lo; k <= k_hi; ++k) {
            const double y = p.y + k * H;
            if (y >= lat.y_lo && y < lat.y_hi) out.push(p.x, y, sn.n.x, sn.n.y, layer, o.id, sn.corner);
          }
        }
      }
    }
  }
  return out;
}

}  // namespace bsph::geom
