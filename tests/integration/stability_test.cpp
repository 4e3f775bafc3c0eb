// The stiff and extreme cases of cases/stability/, each at the smallest resolution of its
// convergence study (bench/stability_convergence.sh, docs/validation.md): the run completes,
// density, internal energy and pressure stay non-negative throughout, the L1 errors and the
// problem's measures (shock positions, reflected state, plateaus) stay within the measured
// values + 10 %, and the energy drift within twice the measured drift.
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
        // measured: density 0.009627, internal_energy 0.02164, pressure 0.01111, velocity 0.01204; right_shock_x_error 0.00212; energy drift 1.04e-06
        Case{"toro_1", 0.005, {{"density", 0.0106}, {"velocity", 0.0132}, {"pressure", 0.0122}, {"internal_energy", 0.0238}}, {{"right_shock_x_error", 0.00233}}, 2.1e-06},
        // measured: density 0.01399, internal_energy 0.01999, pressure 0.005508, velocity 0.01379; energy drift 0.000292
        Case{"toro_2", 0.005, {{"density", 0.0154}, {"velocity", 0.0152}, {"pressure", 0.00606}, {"internal_energy", 0.022}}, {}, 0.00058},
        // measured: density 0.04725, internal_energy 26.6, pressure 9.605, velocity 0.2756; right_shock_x_error 0.000904; energy drift 7.81e-06
        Case{"toro_3", 0.005, {{"density", 0.052}, {"velocity", 0.303}, {"pressure", 10.6}, {"internal_energy", 29.3}}, {{"right_shock_x_error", 0.000995}}, 1.6e-05},
        // measured: density 0.04619, internal_energy 2.644, pressure 0.9739, velocity 0.09019; left_shock_x_error -0.00103; energy drift 7.77e-06
        Case{"toro_4", 0.005, {{"density", 0.0508}, {"velocity", 0.0992}, {"pressure", 1.07}, {"internal_energy", 2.91}}, {{"left_shock_x_error", 0.00114}}, 1.6e-05},
        // measured: density 0.1587, internal_energy 1.318, pressure 10.25, velocity 0.1014; left_shock_x_error -0.00336, right_shock_x_error 0.00121; energy drift 1.13e-05
        Case{"toro_5", 0.005, {{"density", 0.175}, {"velocity", 0.112}, {"pressure", 11.3}, {"internal_energy", 1.45}}, {{"left_shock_x_error", 0.00369}, {"right_shock_x_error", 0.00133}}, 2.3e-05},
        // measured: density 0.003905, internal_energy 0.05877, pressure 0.0002432, velocity 0.06079; right_shock_x_error 0.802 (4 % of the shock's path; 0.18 at dx 0.005); energy drift 2.44e-05
        Case{"leblanc", 0.02, {{"density", 0.0043}, {"velocity", 0.0669}, {"pressure", 0.000267}, {"internal_energy", 0.0646}}, {{"right_shock_x_error", 0.883}}, 4.9e-05},
        // measured: density 0.06759, internal_energy 2.472e+04, pressure 2.848e+05, velocity 7.91; reflected_density_relative_error 0.000611, reflected_pressure_relative_error 0.000615, reflected_shock_x_error -0.00146; energy drift 4.01e-05
        Case{"mach9_reflection", 0.004, {{"density", 0.0743}, {"velocity", 8.7}, {"pressure", 3.13e+05}, {"internal_energy", 2.72e+04}}, {{"reflected_density_relative_error", 0.000672}, {"reflected_pressure_relative_error", 0.000677}, {"reflected_shock_x_error", 0.00161}}, 8e-05},
        // measured: density 1.009, internal_energy 0.03737, pressure 0.3023, velocity 0.06874; post_shock_density_relative_error -0.103, shock_radius_error 0.0157; energy drift 0.000761
        Case{"noh_2d", 0.02, {{"density", 1.11}, {"velocity", 0.0756}, {"pressure", 0.333}, {"internal_energy", 0.0411}}, {{"post_shock_density_relative_error", 0.114}, {"shock_radius_error", 0.0173}}, 0.0015},
        // measured: density 0.1832, pressure 0.08084, velocity 0.08683; peak_density_relative_error -0.369, shock_radius_error 0.0246; energy drift 0.00385
        // measured (bench/interface_convergence.sh): density 3.243, internal_energy 1.286e+05, pressure 7.266e+06,
        // velocity 50.49; energy drift 1.29e-05; min pressure -4.36e+08 Pa (tension in the water at the start)
        Case{"water_air_tube", 0.0025, {{"density", 3.57}, {"velocity", 55.5}, {"pressure", 8.0e+06}, {"internal_energy", 1.41e+05}}, {}, 2.6e-05, -4.8e+08},
        Case{"sedov_2d", 0.02, {{"density", 0.201}, {"velocity", 0.0955}, {"pressure", 0.0889}}, {{"peak_density_relative_error", 0.406}, {"shock_radius_error", 0.0271}}, 0.0077}),
    [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace bsph
