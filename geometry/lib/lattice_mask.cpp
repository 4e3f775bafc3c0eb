#include "lattice_mask.hpp"

#include <algorithm>
#include <cmath>

namespace bsph::geom {
namespace {

// x where each edge crosses the line y = yq, with the half-open rule (an edge counts when
// exactly one end is above yq), so that a vertex on the line is counted once.
void crossings(const Ring& r, double yq, std::vector<double>& xs) {
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec2 a = r[i], b = r[(i + 1) % r.size()];
    if ((a.y > yq) != (b.y > yq)) xs.push_back(a.x + (yq - a.y) * (b.x - a.x) / (b.y - a.y));
  }
}

}  // namespace

bool inside(const Obstacle& o, Vec2 p) {
  std::vector<double> xs;
  crossings(o.outer, p.y, xs);
  for (const Ring& h : o.holes) crossings(h, p.y, xs);
  long left = 0;
  for (double x : xs) {
    if (x == p.x) return true;  // on a crossed edge: covered, as in the mask
    left += x < p.x;
  }
  return left % 2 == 1;
}

LatticeMask build_lattice_mask(const std::vector<Obstacle>& obstacles, const Lattice& lat) {
  LatticeMask m;
  m.nx = lat.nx(), m.ny = lat.ny();
  const double dx = lat.dx(), dy = lat.dy(), H = lat.height();
  auto centre_x = [&](long i) { return lat.x_lo + (static_cast<double>(i) + 0.5) * dx; };
  std::vector<double> xs;
  std::vector<std::pair<int, int>> runs;
  for (int j = 0; j < m.ny; ++j) {
    const double yc = lat.y_lo + (j + 0.5) * dy;
    runs.clear();
    for (const Obstacle& o : obstacles) {
      int k_lo = 0, k_hi = 0;
      if (lat.periodic_y) k_lo = -2, k_hi = 2;  // obstacles stay within one period of the domain
      for (int k = k_lo; k <= k_hi; ++k) {
        xs.clear();
        const double yq = yc - k * H;  // the centre seen from the copy at +k H
        crossings(o.outer, yq, xs);
        for (const Ring& h : o.holes) crossings(h, yq, xs);
        std::sort(xs.begin(), xs.end());
        for (std::size_t q = 0; q + 1 < xs.size(); q += 2) {
          // cells with xs[q] <= centre <= xs[q+1] (a particle on the surface would be half in
          // the obstacle, with no image to balance it); the estimate is fixed up exactly
          long a = static_cast<long>(std::floor((xs[q] - lat.x_lo) / dx - 0.5));
          while (a < m.nx && centre_x(a) < xs[q]) ++a;
          while (a > 0 && centre_x(a - 1) >= xs[q]) --a;
          long b = static_cast<long>(std::floor((xs[q + 1] - lat.x_lo) / dx - 0.5));
          while (b < m.nx && centre_x(b) <= xs[q + 1]) ++b;
          while (b > 0 && centre_x(b - 1) > xs[q + 1]) --b;
          a = std::max(a, 0L), b = std::min(b, static_cast<long>(m.nx));
          if (a < b) runs.emplace_back(static_cast<int>(a), static_cast<int>(b));
        }
      }
    }
    if (runs.empty()) continue;
    std::sort(runs.begin(), runs.end());
    LatticeMask::Row row{j, {}};
    for (const auto& r : runs) {
      if (!row.runs.empty() && r.first <= row.runs.back().second)
        row.runs.back().second = std::max(row.runs.back().second, r.second);
      else
        row.runs.push_back(r);
    }
    m.rows.push_back(std::move(row));
  }
  return m;
}

}  // namespace bsph::geom
