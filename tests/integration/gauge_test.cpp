// Pressure gauges on the Sod tube (cases/sod_1d.toml, shock speed 1.75216 from the exact
// solution): one in the path of the shock, one on each mirror wall where no wave arrives by
// t = 0.2. gauges.csv has a row per step and a column per gauge; summary.json the arrival.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "support/scene_run.hpp"

namespace bsph {
namespace {

using test::read_text;

TEST(Gauges, TimeTheShockAndHoldTheStateAtTheWalls) {
  test::TempDir dir("gauges");
  const std::string text = read_text(test::source_path("cases/sod_1d.toml")) +
                           "\n[[gauge]]\nname = \"G\"\nposition = [0.2]\n"
                           "[[gauge]]\nname = \"right_wall\"\nposition = [0.5]\n"
                           "[[gauge]]\nname = \"left_wall\"\nposition = [-0.5]\n";
  const Scene scene = parse_scene_text(text, "sod_gauges.toml", {"output.interval=0"});
  const auto s = run_scene(scene, {dir / "run", 0, false, false});
  ASSERT_EQ(s["status"], "completed");
  const auto& g = s["gauges"];

  // Arrival at 10 % of the rise: the foot of the smoothed shock comes early by a nearly fixed
  // number of spacings of shock travel at every resolution (first order in time); bound
  // 2.2 dx. The peak is the post-shock pressure 0.30313 with the scheme's overshoot; bound
  // 1.2 %.
  // Bounds: docs/validation.md, "Sod's shock tube (cases/sod_1d.toml, cases/sod_2d.toml)".
  const double exact = 0.2 / 1.75216, dx = 0.0025, speed = 1.75216;
  const double ta = g["G"]["arrival_time_s"].get<double>();
  RecordProperty("arrival_error", std::to_string(ta - exact));
  EXPECT_LT(std::abs(ta - exact), 2.2 * dx / speed);
  EXPECT_NEAR(g["G"]["peak_pressure_Pa"].get<double>(), 0.30313, 0.012 * 0.30313);
  EXPECT_NEAR(g["G"]["initial_pressure_Pa"].get<double>(), 0.1, 1e-4);

  // Nothing reaches the walls: their gauges keep the initial state (Shepard-normalised, so
  // the uniform state next to a mirror is reproduced), and report no arrival.
  EXPECT_TRUE(g["right_wall"]["arrival_time_s"].is_null());
  EXPECT_TRUE(g["left_wall"]["arrival_time_s"].is_null());
  EXPECT_NEAR(g["right_wall"]["peak_pressure_Pa"].get<double>(), 0.1, 1e-4);
  EXPECT_NEAR(g["left_wall"]["peak_pressure_Pa"].get<double>(), 1.0, 1e-3);

  const std::string csv = read_text((dir / "run" / "gauges.csv").string());
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header, "time_s,G_Pa,right_wall_Pa,left_wall_Pa");
  long rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, s["steps"].get<long>() + 1);  // t = 0 and every step
}

}  // namespace
}  // namespace bsph
