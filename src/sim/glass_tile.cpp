#include "sim/glass_tile.hpp"

#include <algorithm>
#include <cmath>

#include "sim/splitmix64.hpp"
#include "sph/kernel_wendland_c6.hpp"

namespace bsph {
namespace {

// Cells over a periodic rectangle, at least one support wide. A tile narrower than a few
// supports has few cells, so a neighbour's nearest image is not enough: every image within
// reach is visited (the offsets run over as many cells as the support spans).
struct PeriodicCells {
  std::array<double, 2> L{}, width{};
  std::array<int, 2> nc{}, reach{};
  std::vector<int> first, members;

  PeriodicCells(std::array<double, 2> size, double support) : L(size) {
    for (int d = 0; d < 2; ++d) {
      nc[d] = std::max(1, static_cast<int>(L[d] / support));
      width[d] = L[d] / nc[d];
      reach[d] = static_cast<int>(std::ceil(support / width[d]));
    }
  }
  int cell_of(const std::array<double, 2>& x, int d) const {
    return std::clamp(static_cast<int>(x[d] / width[d]), 0, nc[d] - 1);
  }
  void build(const std::vector<std::array<double, 2>>& x) {
    const int cells = nc[0] * nc[1];
    first.assign(cells + 1, 0);
    for (const auto& p : x) ++first[cell_of(p, 0) + nc[0] * cell_of(p, 1) + 1];
    for (int c = 0; c < cells; ++c) first[c + 1] += first[c];
    members.assign(x.size(), 0);
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < x.size(); ++i) members[fill[cell_of(x[i], 0) + nc[0] * cell_of(x[i], 1)]++] = static_cast<int>(i);
  }
  // f(j, dx, dy) for every particle image j within the offsets' reach of i (i itself included).
  template <class F>
  void for_images(const std::vector<std::array<double, 2>>& x, std::size_t i, F&& f) const {
    const int cx = cell_of(x[i], 0), cy = cell_of(x[i], 1);
    for (int oy = -reach[1]; oy <= reach[1]; ++oy)
      for (int ox = -reach[0]; ox <= reach[0]; ++ox) {
        const int gx = cx + ox, gy = cy + oy;
        const int wx = static_cast<int>(std::floor(static_cast<double>(gx) / nc[0]));
        const int wy = static_cast<int>(std::floor(static_cast<double>(gy) / nc[1]));
        const int c = (gx - wx * nc[0]) + nc[0] * (gy - wy * nc[1]);
        const double sx = wx * L[0], sy = wy * L[1];
        for (int k = first[c]; k < first[c + 1]; ++k) {
          const int j = members[k];
          f(j, x[i][0] - (x[j][0] + sx), x[i][1] - (x[j][1] + sy));
        }
      }
  }
};

}  // namespace

GlassTile make_glass_tile(std::array<double, 2> size, std::array<int, 2> cells, double eta, std::uint64_t seed,
                          double spread_target, int max_iterations) {
  using K = WendlandC6<2>;
  GlassTile g;
  g.size = size;
  g.cells = cells;
  const std::size_t count = static_cast<std::size_t>(cells[0]) * static_cast<std::size_t>(cells[1]);
  const double V = size[0] * size[1] / static_cast<double>(count);
  const double dx = std::sqrt(V), h = eta * dx;
  // A random start. One particle at random in each lattice cell relaxes back towards the
  // lattice (it starts in the lattice's basin: half the particles' phase at the lattice peak
  // returned on a 32 x 32 tile); from random positions the same sweeps end in a glass.
  SplitMix64 rng{seed};
  g.x.resize(count);
  for (auto& p : g.x) p = {rng.unit() * size[0], rng.unit() * size[1]};

  PeriodicCells grid(size, K::support * h);
  // D = 0.3: on a 32 x 32 tile at eta = 2, D = 0.2-0.4 converge alike and 0.5 oscillates at a
  // 10 % spread (docs/decisions.md, "Glass start"); a shift is capped at 0.2 dx so that the
  // closest pairs of the random start cannot throw particles across each other.
  const double D = 0.3, cap = 0.2 * dx;
  const double grad_scale = V * K::sigma / (h * h * h * h);  // V grad W = grad_scale f'(q)/q x_ij
  std::vector<double> n(count);
  std::vector<std::array<double, 2>> shift(count);
  for (g.iterations = 0;; ++g.iterations) {
    grid.build(g.x);
    double mean = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      double sum = 0.0, gx = 0.0, gy = 0.0;
      grid.for_images(g.x, i, [&](int, double rx, double ry) {
        const double q = std::sqrt(rx * rx + ry * ry) / h;
        double f, dfq;
        K::f_dfq(q, f, dfq);
        sum += f;
        gx += dfq * rx;
        gy += dfq * ry;
      });
      n[i] = sum;
      mean += sum;
      // dx_i = -D h^2 grad C_i: f'(q)/q < 0, so the shift points away from the neighbours.
      shift[i] = {-D * h * h * grad_scale * gx, -D * h * h * grad_scale * gy};
    }
    mean /= static_cast<double>(count);
    g.density_spread = 0.0;
    for (double v : n) g.density_spread = std::max(g.density_spread, std::abs(v / mean - 1.0));
    if (g.density_spread < spread_target || g.iterations == max_iterations) break;
    for (std::size_t i = 0; i < count; ++i) {
      const double len = std::hypot(shift[i][0], shift[i][1]);
      const double s = len > cap ? cap / len : 1.0;
      for (int d = 0; d < 2; ++d) {
        double v = g.x[i][d] + s * shift[i][d];
        v -= std::floor(v / size[d]) * size[d];
        g.x[i][d] = v < size[d] ? v : 0.0;  // floor's round-off can leave v == size
      }
    }
  }
  return g;
}

}  // namespace bsph
