#include "sim/glass_tile.hpp"

#include <algorithm>
#include <cmath>

#include "sim/splitmix64.hpp"
#include "sph/cell_grid.hpp"
#include "sph/kernel_wendland_c6.hpp"

namespace bsph {
namespace {

// The tile and its periodic copies out to one support beyond its edges (more than one copy
// per side when the tile is narrower than the support), binned by the solver's cell grid:
// copy k of particle i is point k * count + i.
struct TileImages {
  std::array<std::vector<double>, 2> x;
  CellGrid<2> grid;
  std::array<int, 2> reach{};

  TileImages(std::array<double, 2> size, double support) {
    for (int d = 0; d < 2; ++d) reach[d] = static_cast<int>(std::ceil(support / size[d]));
  }
  void build(const std::vector<std::array<double, 2>>& p, std::array<double, 2> size, double support) {
    for (auto& c : x) c.clear();
    for (int oy = -reach[1]; oy <= reach[1]; ++oy)
      for (int ox = -reach[0]; ox <= reach[0]; ++ox)
        for (const auto& q : p) {
          x[0].push_back(q[0] + ox * size[0]);
          x[1].push_back(q[1] + oy * size[1]);
        }
    grid.build(x, x[0].size(), support);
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

  TileImages images(size, K::support * h);
  // D = 0.3: on a 32 x 32 tile at eta = 2, D = 0.2-0.4 converge alike and 0.5 oscillates at a
  // 10 % spread (docs/decisions.md, "Glass start"); a shift is capped at 0.2 dx so that the
  // closest pairs of the random start cannot throw particles across each other.
  const double D = 0.3, cap = 0.2 * dx;
  const double grad_scale = V * K::sigma / (h * h * h * h);  // V grad W = grad_scale f'(q)/q x_ij
  std::vector<double> n(count);
  std::vector<std::array<double, 2>> shift(count);
  for (g.iterations = 0;; ++g.iterations) {
    images.build(g.x, size, K::support * h);
    double mean = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      double sum = 0.0, gx = 0.0, gy = 0.0;
      images.grid.for_each_within(Vec<2>(g.x[i][0], g.x[i][1]), K::support * h,
                                  [&](std::uint32_t, const Vec<2>& r, double r2) {
                                    double f, dfq;
                                    K::f_dfq(std::sqrt(r2) / h, f, dfq);
                                    sum += f;
                                    gx += dfq * r[0];
                                    gy += dfq * r[1];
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
