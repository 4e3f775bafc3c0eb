// Scenes with rigid obstacles (cases/trap/): the solver runs blastsph-geometry at the
// scene's spacing, drops the lattice cells the obstacles cover and drives their wall
// particles by the skew-gradient treatment (Eqs. 28-31).
#include <gtest/gtest.h>

#include "support/scene_run.hpp"

namespace bsph {
namespace {

// Air at rest around the trap (2 ms, about six sound crossings of the domain's height).
// Measured at dx 4e-3: density 0.880 .. 1.157 at t = 0 (the fluid lattice cut by the wedges'
// faces does not sit at the wall particles' spacing from them), 0.818 .. 1.112 at 2 ms;
// speeds up to 35 m/s (0.09 c0, rms 5.5 m/s) that do not decay; at most 7 particles at a
// time inside the wedges' tips, which no wall particle resolves at this spacing
// (docs/validation.md, "Obstacles"). The bounds guard those numbers against getting worse;
// they are not a claim that the air stays at rest.
TEST(QuiescentTrap, RunsAndItsNoiseStaysWhereItWasMeasured) {
  const auto s = test::run_case("cases/trap/quiescent_trap.toml", {});
  ASSERT_EQ(s["status"], "completed");
  const auto& o = s["obstacles"];
  EXPECT_EQ(o["obstacles"].get<int>(), 12);  // 2 arrays x 3 columns x 2 rows, wedges across y = 0 merged with their copies
  EXPECT_EQ(o["dry_wall_particles_last"].get<long>(), 0);
  EXPECT_LE(o["particles_inside_max"].get<long>(), 10);
  EXPECT_GT(s["positivity"]["min_density"]["value"].get<double>(), 0.78);
  RecordProperty("particles_inside_max", std::to_string(o["particles_inside_max"].get<long>()));
}

}  // namespace
}  // namespace bsph
