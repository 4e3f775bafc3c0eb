// The multimass exchange with an obstacle's mirror images handed back to their sources
// (boundaries/image_exchange_return.hpp). Fluid of unequal masses around a wedge, all moving
// towards it, exchanges mass with the wedge's images; without the return the reals' masses
// do not sum to a constant, with it they do, and so does their total energy (the
// conservative form trades donor-cell mass, momentum and energy; the images' velocities keep
// the speed of their sources).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "boundaries/image_exchange_return.hpp"
#include "boundaries/obstacle_mirrors.hpp"
#include "physics/image_trades.hpp"
#include "physics/multimass_correction.hpp"
#include "sph/kernel_wendland_c6.hpp"
#include "sph/pair_loop.hpp"
#include "sph/wide_neighbours.hpp"

namespace bsph {
namespace {

using K = WendlandC6<2>;
using Term = MultimassCorrection<MultimassForm::Conservative>;

struct Rates {
  std::array<std::vector<double>, 2> a;
  std::vector<double> dudt, dmdt;
  double mass = 0.0, energy = 0.0, scale = 0.0;  // sum dm/dt, d/dt of total energy, sum |dm/dt|
};

Rates totals(const Particles<2>& P, Rates r) {
  for (std::size_t i = 0; i < P.n_real; ++i) {
    const double v2 = P.v[0][i] * P.v[0][i] + P.v[1][i] * P.v[1][i];
    r.mass += r.dmdt[i];
    r.scale += std::abs(r.dmdt[i]);
    r.energy += r.dmdt[i] * (0.5 * v2 + P.u[i]) +
                P.m[i] * (P.v[0][i] * r.a[0][i] + P.v[1][i] * r.a[1][i] + r.dudt[i]);
  }
  return r;
}

TEST(ImageExchangeReturn, MassAndEnergyTradedWithImagesAreConserved) {
  WallGeometry g;
  g.domain_lo = {-1.0, -1.0};
  g.domain_hi = {2.0, 2.0};
  Obstacle wedge;
  wedge.id = 0;
  wedge.outer.vertices = {{0.0, 0.0}, {0.6, 0.15}, {0.0, 0.3}};  // a thin wedge pointing along +x
  wedge.lo = {0.0, 0.0};
  wedge.hi = {0.6, 0.3};
  g.obstacles.push_back(wedge);
  ObstacleMirrors mirrors(g, /*no_slip=*/false);

  // A jittered lattice around the wedge, unequal masses, moving towards its centre.
  Particles<2> P;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.004, 0.004), spread(0.0, 1.0);
  const double dx = 0.02;
  for (double x = -0.2; x < 0.8; x += dx)
    for (double y = -0.2; y < 0.5; y += dx) {
      const double px = x + jitter(rng), py = y + jitter(rng);
      if (wedge.contains(px, py)) continue;
      const std::size_t i = P.size();
      P.resize(i + 1);
      P.x[0][i] = px;
      P.x[1][i] = py;
      P.v[0][i] = -200.0 * (px - 0.2);
      P.v[1][i] = -200.0 * (py - 0.15);
      P.m[i] = 1.0 + 2.0 * spread(rng);
      P.h[i] = 1.2 * dx;
      P.n[i] = 1.0 / (dx * dx);
      P.rho[i] = P.m[i] * P.n[i];
      P.p[i] = 1e5 * (1.0 + spread(rng));
      P.u[i] = 2.5e5 * (1.0 + spread(rng));
      P.c[i] = 374.0;
      P.omega[i] = 1.0;
      P.id[i] = static_cast<std::int64_t>(i);
    }
  P.n_real = P.size();
  mirrors.inject(P, K::support * 1.2 * dx);
  mirrors.refresh(P);
  ASSERT_GT(mirrors.count(), 20u);

  CellGrid<2> grid;
  grid.build(P.x, P.size(), K::support * 1.2 * dx / 3.0);
  PairCache cache;
  fill_pair_cache<K, 2>(P, cache);
  WideNeighbours wide;
  wide.build(P, grid, K::support, wide.choose_cap(P, 1.2 * dx));
  Rates r;
  for (auto& a : r.a) a.assign(P.n_real, 0.0);
  r.dudt.assign(P.n_real, 0.0);
  r.dmdt.assign(P.n_real, 0.0);
  const std::tuple<Term> terms{Term{}};
  PairLoop<2, K, Term>::run(P, grid, cache, wide, r.a, r.dudt, r.dmdt, terms);

  const Rates before = totals(P, r);
  ASSERT_GT(before.scale, 0.0);
  // What the images take is not given back: mass is not conserved.
  // Bounds: docs/validation.md, "Obstacles: geometry tool, mirror-image surfaces, skew-gradient walls (cases/trap/)",
  // item "Mass in the foam runs" (the measured imbalance without the return).
  EXPECT_GT(std::abs(before.mass), 1e-5 * before.scale);

  GhostTable own;  // no box ghosts: every ghost is its own
  own.reset(P.n_real);
  own.grow(P.size());
  const ImageTrades<2, K, Term> trades(std::get<0>(terms));
  ImageExchangeReturn ret;
  ret.apply(P, grid, wide, cache, mirrors, own, trades, r.a, r.dudt, r.dmdt);
  const Rates after = totals(P, r);
  EXPECT_LT(std::abs(after.mass), 1e-13 * after.scale);
  const double energy_scale = after.scale * 5e5;  // |dm/dt| times a typical specific energy
  EXPECT_LT(std::abs(after.energy), 1e-12 * energy_scale) << "before: " << before.energy;
}

}  // namespace
}  // namespace bsph
