// Sod's shock tube, cases/sod_1d.toml and cases/sod_2d.toml, against the exact Riemann
// solution at t = 0.2, each at two resolutions. The bounds are the L1 errors measured in the
// convergence runs plus 10 % (room for summation-order changes, not for a change of the
// scheme); the finer run must also be clearly better than the coarser.
// Bounds: docs/validation.md, "Sod's shock tube (cases/sod_1d.toml, cases/sod_2d.toml)".
#include <gtest/gtest.h>

#include "io/run_directory.hpp"
#include "io/scene_parser.hpp"
#include "support/integrators.hpp"
#include "support/temp_dir.hpp"

namespace bsph {
namespace {

struct L1 {
  double density, velocity, pressure, internal_energy;
};

// Each test with each integrator (time.integrator, time.individual_steps) against the same
// bounds, but the energy drift of individual steps, which do not conserve energy to the
// integrator's order (docs/validation.md, "Individual time steps").
class Sod : public testing::TestWithParam<std::string> {};

L1 run_sod_with(const std::string& scene_file, const std::vector<std::string>& overrides,
                nlohmann::json* summary_out = nullptr) {
  test::TempDir dir("sod");
  const Scene scene = parse_scene_file(test::source_path(scene_file), test::with_integrator(overrides, Sod::GetParam()));
  RunOptions opt{dir / "run", 0, false, false};
  const auto s = run_scene(scene, opt);
  if (summary_out) *summary_out = s;
  EXPECT_EQ(s["status"], "completed");
  const auto& e = s["errors"]["L1"];
  return {e["density"], e["velocity"], e["pressure"], e["internal_energy"]};
}

L1 run_sod(const std::string& scene_file, double spacing, nlohmann::json* summary_out = nullptr) {
  return run_sod_with(scene_file, {"resolution.spacing=" + std::to_string(spacing)}, summary_out);
}

void expect_below(const L1& e, const L1& bound, const std::string& what) {
  EXPECT_LT(e.density, bound.density) << what;
  EXPECT_LT(e.velocity, bound.velocity) << what;
  EXPECT_LT(e.pressure, bound.pressure) << what;
  EXPECT_LT(e.internal_energy, bound.internal_energy) << what;
}

void expect_converging(const L1& coarse, const L1& fine) {
  // First-order convergence at shocks gives a ratio near 0.5 per halving of dx; 0.75 fails a
  // scheme that stops converging. Measured ratios:
  // docs/validation.md, "Sod's shock tube (cases/sod_1d.toml, cases/sod_2d.toml)".
  EXPECT_LT(fine.density, 0.75 * coarse.density);
  EXPECT_LT(fine.velocity, 0.75 * coarse.velocity);
  EXPECT_LT(fine.pressure, 0.75 * coarse.pressure);
  EXPECT_LT(fine.internal_energy, 0.75 * coarse.internal_energy);
}

TEST_P(Sod, OneDimensionalAgainstExactSolution) {
  nlohmann::json s;
  const L1 coarse = run_sod("cases/sod_1d.toml", 0.005);
  const L1 fine = run_sod("cases/sod_1d.toml", 0.0025, &s);
  // Bounds: docs/validation.md, "Sod's shock tube (cases/sod_1d.toml, cases/sod_2d.toml)",
  // the sod_1d rows of 200 and 400 particles + 10 %.
  expect_below(coarse, {1.20e-2, 1.89e-2, 1.58e-2, 4.50e-2}, "dx = 0.005");
  expect_below(fine, {6.40e-3, 8.62e-3, 8.09e-3, 2.55e-2}, "dx = 0.0025");
  expect_converging(coarse, fine);
  // Mirror walls do no work: energy is conserved up to the integrator's error; the bound is
  // about ten times the measured drift of the 400-particle row.
  // With individual steps twice their measured drift (docs/validation.md, "Individual time steps").
  const bool individual = GetParam() == "individual_steps";
  EXPECT_LT(s["conservation"]["energy"]["relative_drift"].get<double>(), individual ? 9.3e-5 : 5e-5);
  EXPECT_EQ(s["conservation"]["mass"]["relative_drift"].get<double>(), 0.0);
}

TEST_P(Sod, TwoDimensionalTubeAgainstExactSolution) {
  nlohmann::json s;
  const L1 coarse = run_sod("cases/sod_2d.toml", 0.01);
  const L1 fine = run_sod("cases/sod_2d.toml", 0.005, &s);
  // Bounds: docs/validation.md, "Sod's shock tube (cases/sod_1d.toml, cases/sod_2d.toml)",
  // the sod_2d rows of 1000 and 4000 particles + 10 %; the drift's is about 8x the 4000 row's.
  expect_below(coarse, {1.60e-2, 3.27e-2, 2.22e-2, 6.80e-2}, "dx = 0.01");
  expect_below(fine, {9.40e-3, 1.81e-2, 1.27e-2, 4.28e-2}, "dx = 0.005");
  expect_converging(coarse, fine);
  EXPECT_LT(s["conservation"]["energy"]["relative_drift"].get<double>(), GetParam() == "individual_steps" ? 1.2e-4 : 1e-4);
}

// The lattice start leaves one particle either side of the contact at the wrong density;
// blending the initial jump over one spacing (resolution.jump_width = 1) takes most of that
// away and lowers L1(rho). contact_density_excursion is how far the particles near the
// contact stray outside the two star densities, relative to the jump. Bounds: the blended
// start's values + 10 % (the same with each integrator), and the sharp start's excursion, the
// case where the measure fires; docs/validation.md, "Changes against the classic failures".
TEST_P(Sod, BlendedJumpTakesTheContactsStrayParticlesAway) {
  nlohmann::json sharp, blended;
  run_sod_with("cases/sod_1d.toml", {"resolution.jump_width=0"}, &sharp);
  run_sod_with("cases/sod_1d.toml", {"resolution.jump_width=1"}, &blended);
  EXPECT_GT(sharp["errors"]["metrics"]["contact_density_excursion"].get<double>(), 0.5);
  EXPECT_LT(blended["errors"]["metrics"]["contact_density_excursion"].get<double>(), 0.313);
  EXPECT_LT(blended["errors"]["L1"]["density"].get<double>(), 5.55e-3);
  EXPECT_LT(blended["errors"]["L1"]["velocity"].get<double>(), 8.84e-3);
  EXPECT_LT(blended["errors"]["L1"]["density"].get<double>(), 0.9 * sharp["errors"]["L1"]["density"].get<double>());
}

INSTANTIATE_TEST_SUITE_P(Integrators, Sod, testing::Values("predictor_corrector", "leapfrog", "individual_steps"));

}  // namespace
}  // namespace bsph
