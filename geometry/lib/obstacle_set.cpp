#include "obstacle_set.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <fmt/format.h>

#include "io/scene_error.hpp"

namespace bsph::geom {
namespace {

// Exact constructions: a union's new vertices are intersections of input edges, and the
// Boolean set operations are only guaranteed for an exact kernel (CGAL manual,
// "2D Regularized Boolean Set-Operations", Sec. 1).
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_2;
using Segment = K::Segment_2;
using Polygon = CGAL::Polygon_2<K>;
using Pwh = CGAL::Polygon_with_holes_2<K>;

std::string at(const Ring& r, std::size_t i) { return fmt::format("vertex {} ({}, {})", i, r[i].x, r[i].y); }

Polygon to_cgal(const Ring& r, double dy = 0) {
  Polygon p;
  for (const Vec2& v : r) p.push_back(Point(v.x, v.y + dy));
  return p;
}

// Exactly collinear vertices (where a union split an edge) carry no shape: dropping them
// keeps the straight skeleton and the corner test (turn > 1 degree) free of zero-length work.
Ring to_ring(const Polygon& p) {
  std::vector<Point> pts(p.vertices_begin(), p.vertices_end());
  bool changed = true;
  while (changed && pts.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < pts.size() && pts.size() > 3; ++i) {
      const Point& a = pts[(i + pts.size() - 1) % pts.size()];
      const Point& c = pts[(i + 1) % pts.size()];
      if (CGAL::collinear(a, pts[i], c)) {
        pts.erase(pts.begin() + static_cast<long>(i));
        changed = true;
      }
    }
  }
  Ring r;
  for (const Point& q : pts) r.push_back({CGAL::to_double(q.x()), CGAL::to_double(q.y())});
  return r;
}

struct Box {
  double y0, y1;
};
Box ybox(const Ring& r) {
  Box b{r[0].y, r[0].y};
  for (const Vec2& v : r) b.y0 = std::min(b.y0, v.y), b.y1 = std::max(b.y1, v.y);
  return b;
}

}  // namespace

std::optional<std::string> polygon_problem(const InputPolygon& p, bool* clockwise) {
  const Ring& r = p.ring;
  const std::size_t n = r.size();
  if (n < 3) return fmt::format("{} has {} vertices; a polygon needs at least 3", p.label, n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (r[i].x == r[j].x && r[i].y == r[j].y)
      return fmt::format("{}: {} repeats vertex {}{}", p.label, at(r, j), i,
                         j == 0 ? " (leave the ring open: the last vertex joins the first by itself)" : "");
  }
  const Polygon P = to_cgal(r);
  bool all_collinear = true;
  for (std::size_t i = 2; i < n && all_collinear; ++i) all_collinear = CGAL::collinear(P[0], P[1], P[i]);
  if (all_collinear) return fmt::format("{} has zero area (its {} vertices are collinear)", p.label, n);
  if (!P.is_simple()) {
    // is_simple() says whether, not where: find the first pair of edges that meet where they
    // should not (non-neighbours meeting at all, neighbours overlapping along a segment).
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const Segment si(P[i], P[(i + 1) % n]), sj(P[j], P[(j + 1) % n]);
        const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
        bool bad = false;
        if (!neighbours) bad = CGAL::do_intersect(si, sj);
        else if (auto x = CGAL::intersection(si, sj)) bad = boost::get<Segment>(&*x) != nullptr;
        if (bad)
          return fmt::format("{} is not simple: its edge from {} to {} crosses the edge from {} to {}", p.label,
                             at(r, j), at(r, (j + 1) % n), at(r, i), at(r, (i + 1) % n));
      }
    return fmt::format("{} is not simple", p.label);
  }
  // Rounded input (0.03 is not a double) makes exactly collinear points rare: a simple
  // sliver whose area is below 1e-12 of its bounding box squared is called flat too.
  const CGAL::Bbox_2 bb = P.bbox();
  const double diag2 = (bb.xmax() - bb.xmin()) * (bb.xmax() - bb.xmin()) + (bb.ymax() - bb.ymin()) * (bb.ymax() - bb.ymin());
  if (std::abs(CGAL::to_double(P.area())) <= 1e-12 * diag2)
    return fmt::format("{} has zero area (its {} vertices are collinear to rounding)", p.label, n);
  if (clockwise) *clockwise = P.orientation() == CGAL::CLOCKWISE;
  return std::nullopt;
}

ObstacleSet build_obstacles(const std::vector<InputPolygon>& polys, const Lattice& lat) {
  ObstacleSet out;
  std::vector<SceneIssue> issues;
  const double H = lat.height();
  std::vector<Ring> rings;
  for (const InputPolygon& p : polys) {
    bool cw = false;
    if (auto problem = polygon_problem(p, &cw)) {
      issues.push_back({p.src.where, p.src.key, *problem});
      rings.emplace_back();
      continue;
    }
    Ring r = p.ring;
    if (cw) {
      std::reverse(r.begin(), r.end());
      out.notes.push_back(fmt::format("{} was clockwise: reoriented counter-clockwise", p.label));
    }
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (r[i].x < lat.x_lo || r[i].x > lat.x_hi) {
        issues.push_back({p.src.where, p.src.key,
                          fmt::format("{} leaves the domain in x: {} is outside [{}, {}]", p.label, at(r, i), lat.x_lo,
                                      lat.x_hi)});
        break;
      }
      if (!lat.periodic_y && (r[i].y < lat.y_lo || r[i].y > lat.y_hi)) {
        issues.push_back({p.src.where, p.src.key,
                          fmt::format("{} leaves the domain in y: {} is outside [{}, {}] (periodic_y is false)",
                                      p.label, at(r, i), lat.y_lo, lat.y_hi)});
        break;
      }
    }
    if (lat.periodic_y) {
      // Periodic geometry has no preferred copy: take the one whose middle is in the domain,
      // so that the solver's test at y and y +- H always sees it.
      const Box b = ybox(r);
      const double k = std::floor((0.5 * (b.y0 + b.y1) - lat.y_lo) / H);
      if (k != 0)
        for (Vec2& v : r) v.y -= k * H;
    }
    rings.push_back(std::move(r));
  }
  if (!issues.empty()) throw SceneError(issues);

  const std::size_t n = rings.size();
  std::vector<Polygon> P;
  std::vector<Box> box;
  for (const Ring& r : rings) P.push_back(to_cgal(r)), box.push_back(ybox(r));
  std::vector<CGAL::Bbox_2> bb;
  for (const Polygon& p : P) bb.push_back(p.bbox());

  // Polygon i overlaps (or touches: CGAL::join then yields one polygon) polygon j moved by s*H.
  struct Link {
    std::size_t j;
    int s;
  };
  std::vector<std::vector<Link>> links(n);
  auto joins = [&](std::size_t i, std::size_t j, int s) {
    if (bb[i].xmax() < bb[j].xmin() || bb[j].xmax() < bb[i].xmin()) return false;
    if (box[i].y1 < box[j].y0 + s * H || box[j].y1 + s * H < box[i].y0) return false;
    Pwh u;
    return CGAL::join(P[i], s == 0 ? P[j] : to_cgal(rings[j], s * H), u);
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i; j < n; ++j) {
      int s_lo = 0, s_hi = 0;
      if (lat.periodic_y) {
        s_lo = static_cast<int>(std::ceil((box[i].y0 - box[j].y1) / H));
        s_hi = static_cast<int>(std::floor((box[i].y1 - box[j].y0) / H));
      }
      for (int s = s_lo; s <= s_hi; ++s) {
        if (i == j && s == 0) continue;
        if (!joins(i, j, s)) continue;
        if (i == j)
          throw SceneError({{polys[i].src.where, polys[i].src.key,
                             fmt::format("{} overlaps or touches its own periodic copy {} H away: an obstacle "
                                         "across the whole periodic height is not supported",
                                         polys[i].label, s)}});
        links[i].push_back({j, s});
        links[j].push_back({i, -s});
      }
    }

  // Connected groups, each member with the copy (shift) that joins the group's first member.
  std::vector<int> group(n, -1), shift(n, 0);
  int next_id = 0;
  for (std::size_t root = 0; root < n; ++root) {
    if (group[root] >= 0) continue;
    std::vector<std::size_t> members{root};
    std::queue<std::size_t> q;
    group[root] = next_id, shift[root] = 0, q.push(root);
    while (!q.empty()) {
      const std::size_t i = q.front();
      q.pop();
      for (const Link& l : links[i]) {
        if (group[l.j] < 0) {
          group[l.j] = next_id, shift[l.j] = shift[i] + l.s;
          q.push(l.j), members.push_back(l.j);
        } else if (shift[l.j] != shift[i] + l.s) {
          throw SceneError({{polys[l.j].src.where, polys[l.j].src.key,
                             fmt::format("{} and {} belong to a chain of overlapping obstacles that wraps around the "
                                         "periodic height: such a barrier is not supported",
                                         polys[l.j].label, polys[i].label)}});
        }
      }
    }
    ++next_id;
    std::sort(members.begin(), members.end());

    CGAL::Polygon_set_2<K> set;
    for (std::size_t m : members) set.join(shift[m] == 0 ? P[m] : to_cgal(rings[m], shift[m] * H));
    std::vector<Pwh> parts;
    set.polygons_with_holes(std::back_inserter(parts));
    for (const Pwh& part : parts) {
      Obstacle o;
      o.id = static_cast<int>(out.obstacles.size());
      o.name = polys[root].name;
      o.outer = to_ring(part.outer_boundary());
      for (auto h = part.holes_begin(); h != part.holes_end(); ++h) o.holes.push_back(to_ring(*h));
      if (members.size() > 1) {
        std::string who;
        for (std::size_t m : members)
          who += fmt::format("{}{}{}", who.empty() ? "" : ", ", polys[m].label,
                             shift[m] ? fmt::format(" (copy at {:+d} H)", shift[m]) : "");
        out.notes.push_back(fmt::format("obstacle {} '{}' joins {} polygons: {}{}", o.id, o.name, members.size(), who,
                                        o.holes.empty() ? "" : fmt::format("; it has {} hole(s)", o.holes.size())));
      }
      const Box b = ybox(o.outer);
      if (lat.periodic_y && (b.y0 < lat.y_lo - H || b.y1 > lat.y_hi + H))
        throw SceneError({{polys[root].src.where, polys[root].src.key,
                           fmt::format("obstacle '{}' reaches y in [{}, {}], beyond one period of the domain "
                                       "(the solver looks at y and y +- H only)",
                                       o.name, b.y0, b.y1)}});
      out.obstacles.push_back(std::move(o));
    }
  }
  return out;
}

}  // namespace bsph::geom
