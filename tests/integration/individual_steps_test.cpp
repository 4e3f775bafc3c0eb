// Individual time steps (sph/individual_steps.hpp) on a hot spot in uniform gas at rest: two
// particles given 2.7e4 times the internal energy of the rest (c 160x theirs), so that the
// bins spread over 9 levels. With the limiter (neighbours' CFL, bins within a factor of 4,
// wake-ups) the run conserves energy to a few 1e-3 and no particle's pressure falls below
// the ambient one; without it, the cold neighbours step past the hot spot's push and the
// energy is off by tens of per cent: the case where the check fires; with 100x the energy
// it fails outright, and stops cleanly. The time-bin histogram of summary.json accounts for
// every particle-update.
// Bounds: docs/validation.md, "Individual time steps" (the hot-spot rows).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/run_directory.hpp"
#include "io/scene_parser.hpp"
#include "sim/driver.hpp"
#include "support/scene_run.hpp"
#include "support/temp_dir.hpp"

namespace bsph {
namespace {

const std::string hot_spot = R"([scene]
name = "hot_spot"
dimension = 2
end_time = 0.02

[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
boundary = { x = "periodic", y = "periodic" }

[resolution]
spacing = 0.025

[time]
integrator = "leapfrog"
individual_steps = true
step_levels = 12

[[material]]
name = "gas"
eos = "ideal_gas"
gamma = 1.6666666666666667

[[region]]
material = "gas"
box = { min = [0.0, 0.0], max = [1.0, 1.0] }
density = 1.0
pressure = 1.0

[[energy_deposit]]
center = [0.5, 0.5125]
energy = 50.0
radius = 0.02

[output]
interval = 0.0
)";

nlohmann::json run_hot_spot(bool limiter, std::vector<std::string> overrides = {}) {
  test::TempDir dir("hot");
  overrides.push_back(std::string("time.step_limiter=") + (limiter ? "true" : "false"));
  const Scene scene = parse_scene_text(hot_spot, "hot_spot.toml", overrides);
  try {
    return run_scene(scene, {dir / "run", 0, false, false});
  } catch (const UnstableRun&) {
    return nlohmann::json::parse(test::read_text((dir / "run" / "summary.json").string()));
  }
}

TEST(IndividualSteps, HotSpotStaysStableWithTheLimiter) {
  const auto s = run_hot_spot(true);
  ASSERT_EQ(s["status"], "completed");
  const double drift = s["conservation"]["energy"]["relative_drift"].get<double>();
  RecordProperty("energy_drift", std::to_string(drift));
  EXPECT_LT(drift, 1.4e-2);
  EXPECT_GT(s["positivity"]["min_pressure"]["value"].get<double>(), 0.999);
  // The histogram: every update counted once, the bins spread, the quiet gas in the
  // coarsest, and the limiter woke particles.
  const auto& bins = s["time_bins"];
  std::uint64_t sum = 0;
  for (const auto& b : bins["updates_by_bin"]) sum += b.get<std::uint64_t>();
  EXPECT_EQ(sum, s["particle_updates"].get<std::uint64_t>());
  EXPECT_GE(bins["updates_by_bin"].size(), 8u);
  EXPECT_GT(bins["updates_by_bin"][0].get<std::uint64_t>(), 0u);
  EXPECT_GT(bins["wakeups"].get<long>(), 0);
  EXPECT_LT(sum, static_cast<std::uint64_t>(s["particles"].get<long>()) * bins["evaluations"].get<std::uint64_t>());
}

// 100x the energy and no limiter: a cold neighbour's internal energy goes negative within
// its long step, and the run stops there, at that time, with the failing state kept.
TEST(IndividualSteps, WithoutTheLimiterAHotterSpotStopsCleanlyWhereItFails) {
  const auto s = run_hot_spot(false, {"energy_deposit[0].energy=5000"});
  ASSERT_EQ(s["status"], "failed");
  const auto& f = s["failure"];
  EXPECT_EQ(f["quantity"], "time step");
  const std::string message = f["message"];
  EXPECT_NE(message.find("is not positive and finite"), std::string::npos) << message;
  EXPECT_NE(message.find("at t = "), std::string::npos) << message;
  EXPECT_EQ(f["snapshot"], "failure.vtp");
}

TEST(IndividualSteps, WithoutTheLimiterTheHotSpotLosesItsEnergyBalance) {
  const auto s = run_hot_spot(false);
  ASSERT_EQ(s["status"], "completed");
  EXPECT_GT(s["conservation"]["energy"]["relative_drift"].get<double>(), 0.2);
  EXPECT_EQ(s["time_bins"]["wakeups"].get<long>(), 0);
}

}  // namespace
}  // namespace bsph
