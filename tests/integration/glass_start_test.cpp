// The glass start (resolution.start = "glass", sim/glass_tile.hpp): the tile is relaxed to a
// uniform kernel density with no lattice order, it is the same on every run, and Sod 2D
// from it meets the bounds measured for it (docs/validation.md, "Glass start").
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "io/run_directory.hpp"
#include "io/scene_parser.hpp"
#include "sim/glass_tile.hpp"
#include "support/temp_dir.hpp"

namespace bsph {
namespace {

// |sum_j exp(i k.x_j)| / N at the lattice's first peak along x: 1 on a lattice of that
// spacing, about N^-1/2 for particles without lattice order.
double lattice_peak(const GlassTile& g) {
  const double k = 2.0 * std::numbers::pi * g.cells[0] / g.size[0];
  std::complex<double> sum = 0.0;
  for (const auto& p : g.x) sum += std::polar(1.0, k * p[0]);
  return std::abs(sum) / static_cast<double>(g.x.size());
}

double closest_pair(const GlassTile& g) {
  double best = 1e300;
  for (std::size_t i = 0; i < g.x.size(); ++i)
    for (std::size_t j = i + 1; j < g.x.size(); ++j) {
      double r2 = 0.0;
      for (int d = 0; d < 2; ++d) {
        double dx = g.x[i][d] - g.x[j][d];
        dx -= g.size[d] * std::round(dx / g.size[d]);
        r2 += dx * dx;
      }
      best = std::min(best, r2);
    }
  return std::sqrt(best);
}

TEST(GlassTile, RelaxesToAUniformKernelDensityWithoutLatticeOrder) {
  const GlassTile g = make_glass_tile({1.0, 1.0}, {32, 32}, 2.0, 7);
  const double dx = 1.0 / 32.0;
  // Measured on this tile: spread below the 3e-3 target after 142 sweeps, closest pair
  // 0.80 dx, peak 0.029 (docs/validation.md, "Glass start").
  EXPECT_LT(g.density_spread, 3e-3);
  EXPECT_LT(g.iterations, 400);
  EXPECT_GT(closest_pair(g), 0.6 * dx);
  EXPECT_LT(lattice_peak(g), 0.1);
  // The checks fire: the random start before any sweep has a 0.94 spread and pairs 0.02 dx
  // apart; a lattice has the peak 1.
  const GlassTile raw = make_glass_tile({1.0, 1.0}, {32, 32}, 2.0, 7, 3e-3, 0);
  EXPECT_GT(raw.density_spread, 0.1);
  EXPECT_LT(closest_pair(raw), 0.6 * dx);
  GlassTile lattice = raw;
  for (std::size_t k = 0; k < lattice.x.size(); ++k)
    lattice.x[k] = {(static_cast<double>(k % 32) + 0.5) * dx, (static_cast<double>(k / 32) + 0.5) * dx};
  EXPECT_NEAR(lattice_peak(lattice), 1.0, 1e-12);
}

TEST(GlassTile, IsTheSameForTheSameSeedAndDiffersForAnother) {
  const GlassTile a = make_glass_tile({0.5, 0.25}, {16, 8}, 2.0, 11);
  const GlassTile b = make_glass_tile({0.5, 0.25}, {16, 8}, 2.0, 11);
  const GlassTile c = make_glass_tile({0.5, 0.25}, {16, 8}, 2.0, 12);
  ASSERT_EQ(a.x.size(), 128u);
  EXPECT_EQ(a.x, b.x);
  EXPECT_NE(a.x, c.x);
  for (const auto& p : a.x) {
    EXPECT_GE(p[0], 0.0);
    EXPECT_LT(p[0], 0.5);
    EXPECT_GE(p[1], 0.0);
    EXPECT_LT(p[1], 0.25);
  }
}

nlohmann::json run_sod_2d(const std::vector<std::string>& overrides) {
  test::TempDir dir("glass");
  std::vector<std::string> all = overrides;
  all.push_back("output.interval=0");
  const auto s = run_scene(parse_scene_file(test::source_path("bench/swift/sod_2d.toml"), all), {dir / "run", 0, false, false});
  EXPECT_EQ(s["status"], "completed");
  return s;
}

double l1(const nlohmann::json& s, const char* field) { return s["errors"]["L1"][field].get<double>(); }

TEST(GlassStart, SodTwoDimensionalMeetsItsMeasuredBounds) {
  const auto s = run_sod_2d({"resolution.spacing=0.0104", "resolution.start=\"glass\""});
  // 6 x 2 tiles of 32 x 24 particles fill the 192 x 48 cells of the lattice at this spacing.
  EXPECT_EQ(s["particles"], 9216);
  // The run of docs/validation.md, "Glass start" (L1 rho 1.441e-2, v 3.128e-2, p 1.996e-2),
  // + 10 % as the Sod bounds: room for summation order, not for a change of the scheme.
  EXPECT_LT(l1(s, "density"), 1.59e-2);
  EXPECT_LT(l1(s, "velocity"), 3.44e-2);
  EXPECT_LT(l1(s, "pressure"), 2.20e-2);
}

// At ~28 neighbours the lattice start is wrong at every resolution (docs/decisions.md,
// "Lattice start and few neighbours"); the glass start is not.
TEST(GlassStart, HoldsTheSodStarStateAtFewNeighboursWhereTheLatticeFails) {
  const auto glass = run_sod_2d({"resolution.spacing=0.0073", "resolution.start=\"glass\"", "kernel.eta=1.53"});
  const auto lattice = run_sod_2d({"resolution.spacing=0.0073", "kernel.eta=1.53"});
  // Measured (docs/validation.md, "Glass start"): L1(rho) 1.055e-2 from the glass, 1.980e-2
  // from the lattice; the bound is the glass's + 10 %, and the lattice's run shows it fires.
  EXPECT_LT(l1(glass, "density"), 1.16e-2);
  EXPECT_GT(l1(lattice, "density"), 1.16e-2);
}

}  // namespace
}  // namespace bsph
