// The stiff and extreme cases of cases/stability/, each at the smallest resolution of its
// convergence study (bench/stability_convergence.sh): the run completes, density, internal
// energy and pressure stay non-negative throughout, the L1 errors and the problem's measures
// (shock positions, reflected state, plateaus) stay within the measured values + 10 %, and
// the energy drift within twice the measured drift.
// Bounds: docs/validation.md, "The stability suite (cases/stability/)" (the first row of each
// case, and the table of its measures), and for water_air_tube (its mm_on 0.0025 row):
// docs/validation.md, "Material interfaces (cases/materials/, cases/stability/water_air_tube.toml)".
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "io/run_directory.hpp"
#include "io/scene_parser.hpp"
#include "support/temp_dir.hpp"

namespace bsph {
namespace {

struct Case {
  std::string name;
  double spacing;
  std::map<std::string, double> l1;       // bounds
  std::map<std::string, double> metrics;  // bounds on |value|
  double energy_drift;
  double min_pressure = 0.0;  // floor on the smallest pressure any particle had (a stiffened
                              // gas admits tension, p > -p_inf)
};

class Stability : public testing::TestWithParam<Case> {};

TEST_P(Stability, CompletesPositiveAndAccurate) {
  const Case& c = GetParam();
  test::TempDir dir("stability");
  const Scene scene = parse_scene_file(test::source_path("cases/stability/" + c.name + ".toml"),
                                       {"resolution.spacing=" + std::to_string(c.spacing), "output.interval=0"});
  const auto s = run_scene(scene, {dir / "run", 0, false, false});
  ASSERT_EQ(s["status"], "completed");
  const auto& pos = s["positivity"];
  EXPECT_GT(pos["min_density"]["value"].get<double>(), 0.0);
  EXPECT_GE(pos["min_internal_energy"]["value"].get<double>(), 0.0);
  EXPECT_GE(pos["min_pressure"]["value"].get<double>(), c.min_pressure);
  for (const auto& [k, bound] : c.l1) {
    const double e = s["errors"]["L1"][k].get<double>();
    RecordProperty("L1_" + k, std::to_string(e));
    EXPECT_LT(e, bound) << "L1 " << k;
  }
  for (const auto& [k, bound] : c.metrics) {
    const double v = s["errors"]["metrics"][k].get<double>();
    RecordProperty(k, std::to_string(v));
    EXPECT_LT(std::abs(v), bound) << k;
  }
  EXPECT_LT(s["conservation"]["energy"]["relative_drift"].get<double>(), c.energy_drift);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, Stability,
    testing::Values(
        Case{"toro_1", 0.005, {{"density", 0.0106}, {"velocity", 0.0132}, {"pressure", 0.0122}, {"internal_energy", 0.0238}}, {{"right_shock_x_error", 0.00233}}, 2.1e-06},
        Case{"toro_2", 0.005, {{"density", 0.0154}, {"velocity", 0.0152}, {"pressure", 0.00606}, {"internal_energy", 0.022}}, {}, 0.00058},
        Case{"toro_3", 0.005, {{"density", 0.052}, {"velocity", 0.303}, {"pressure", 10.6}, {"internal_energy", 29.3}}, {{"right_shock_x_error", 0.000995}}, 1.6e-05},
        Case{"toro_4", 0.005, {{"density", 0.0508}, {"velocity", 0.0992}, {"pressure", 1.07}, {"internal_energy", 2.91}}, {{"left_shock_x_error", 0.00114}}, 1.6e-05},
        Case{"toro_5", 0.005, {{"density", 0.175}, {"velocity", 0.112}, {"pressure", 11.3}, {"internal_energy", 1.45}}, {{"left_shock_x_error", 0.00369}, {"right_shock_x_error", 0.00133}}, 2.3e-05},
        // leblanc: the contact's internal-energy spike pushes the shock far ahead at every
        // resolution (the classic SPH failure), hence a shock bound of the order of a metre.
        Case{"leblanc", 0.02, {{"density", 0.0043}, {"velocity", 0.0669}, {"pressure", 0.000267}, {"internal_energy", 0.0646}}, {{"right_shock_x_error", 0.883}}, 4.9e-05},
        Case{"mach9_reflection", 0.004, {{"density", 0.0743}, {"velocity", 8.7}, {"pressure", 3.13e+05}, {"internal_energy", 2.72e+04}}, {{"reflected_density_relative_error", 0.000672}, {"reflected_pressure_relative_error", 0.000677}, {"reflected_shock_x_error", 0.00161}}, 8e-05},
        Case{"noh_2d", 0.02, {{"density", 1.11}, {"velocity", 0.0756}, {"pressure", 0.333}, {"internal_energy", 0.0411}}, {{"post_shock_density_relative_error", 0.114}, {"shock_radius_error", 0.0173}}, 0.0015},
        // water_air_tube: the floor on the smallest pressure is the measured minimum + 10 %; the
        // water goes into tension at start-up, which a stiffened gas admits (p > -p_inf).
        Case{"water_air_tube", 0.0025, {{"density", 3.57}, {"velocity", 55.5}, {"pressure", 8.0e+06}, {"internal_energy", 1.41e+05}}, {}, 2.6e-05, -4.8e+08},
        Case{"sedov_2d", 0.02, {{"density", 0.201}, {"velocity", 0.0955}, {"pressure", 0.0889}}, {{"peak_density_relative_error", 0.406}, {"shock_radius_error", 0.0271}}, 0.0077}),
    [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace bsph
