// Scenes with rigid obstacles (cases/trap/): the solver runs blastsph-geometry at the
// scene's spacing, drops the lattice cells the obstacles cover and makes their surfaces by
// mirror images of the fluid (boundaries/obstacle_mirrors.hpp) or, where a test says so, by
// the paper's skew-gradient wall particles (boundaries/skew_gradient_walls.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "support/quiescent_ratios.hpp"
#include "support/scene_run.hpp"

namespace bsph {
namespace {

// The Mach 9.4 reflection with the wall at x = 1 m given as a polygon (the slab of
// flat_wall.geometry.toml) against the same strip with a mirror x_max face at x = 1: both
// lattices are the same at dx 5e-3 (1.1 and 1.0 m are whole numbers of spacings), so the two
// runs differ only in the order of the sums. Measured: L1 errors equal to 1.5e-12
// (relative), no particle ever inside; reflected pressure -0.15 % from exact (+0.25 % at
// 8e-3, +0.14 % at 4e-3, docs/validation.md).
TEST(FlatWallPolygon, ReflectsTheMach9ShockExactlyAsTheMirrorWall) {
  const std::vector<std::string> coarse{"resolution.spacing=5e-3"};
  const auto polygon = test::run_case("cases/trap/flat_wall_reflection.toml", coarse);

  std::string text = test::read_text(test::source_path("cases/trap/flat_wall_reflection.toml"));
  const auto cut = text.find("\n[obstacles]\n"), resume = text.find("\n[output]\n");
  ASSERT_NE(cut, std::string::npos);
  ASSERT_NE(resume, std::string::npos);
  text.erase(cut, resume - cut);
  auto overrides = coarse;
  overrides.push_back("domain.max=[1.0, 0.08]");
  overrides.push_back("region[1].box.max=[1.0, 0.08]");
  overrides.push_back("output.interval=0");
  test::TempDir dir("mirror_strip");
  const auto mirror =
      run_scene(parse_scene_text(text, test::source_path("cases/trap/flat_wall_reflection.toml"), overrides), {dir / "run", 0, false, false});

  ASSERT_EQ(polygon["status"], "completed");
  ASSERT_EQ(mirror["status"], "completed");
  EXPECT_EQ(polygon["steps"], mirror["steps"]);
  for (const char* q : {"density", "velocity", "pressure", "internal_energy"}) {
    const double a = polygon["errors"]["L1"][q].get<double>(), b = mirror["errors"]["L1"][q].get<double>();
    EXPECT_LT(std::abs(a / b - 1.0), 1e-9) << q;
  }
  const auto& o = polygon["obstacles"];
  EXPECT_EQ(o["particles_inside_max"].get<long>(), 0);
  EXPECT_EQ(o["bounced"].get<long>(), 0);
  EXPECT_LT(std::abs(polygon["errors"]["metrics"]["reflected_pressure_relative_error"].get<double>()), 0.01);
}

// The Mach 9.4 blast (the paper's Friedlander inflow) into the trap at dx 8e-3 until the
// shock has crossed both arrays (0.45 ms). The surfaces hold: no particle is inside an
// obstacle after any step. During the steps some are found just inside, at the wedges' acute
// corners and tips, where images would fall outside the wedge and are dropped; they are put
// back and counted. Measured: 37 of them, none deeper than 1.6e-4 m (0.02 dx), over 0.45 ms
// (175 and 2.9e-4 m to 2 ms; docs/validation.md, "Obstacles"). The bounds are twice those.
TEST(ShockTrap, HoldsTheMach9BlastAtCoarseResolution) {
  const auto s = test::run_case("cases/trap/shock_trap.toml", {"resolution.spacing=8e-3", "scene.end_time=4.5e-4"});
  ASSERT_EQ(s["status"], "completed");
  const auto& o = s["obstacles"];
  EXPECT_EQ(o["obstacles"].get<int>(), 12);
  EXPECT_EQ(o["particles_inside_max"].get<long>(), 0);
  EXPECT_LE(o["bounced"].get<long>(), 75);
  EXPECT_LT(o["bounced_deepest_m"].get<double>(), 3.2e-4);
  RecordProperty("bounced", std::to_string(o["bounced"].get<long>()));
}

// Regular reflection of a Mach 2 shock from a 60 degree ramp (cases/trap/oblique_wedge.toml)
// against two-shock theory: omega = 19.79 deg between the reflected shock and the ramp.
// Measured over the same 12-36 mm from the ramp: 20.04 deg at dx 4e-3, 19.93 at 2e-3, 19.52
// at 1e-3 (errors +0.25, +0.14, -0.27 deg: within the finder's scatter, no trend); the
// pressure behind it -5.6, -4.6, -4.2 % from theory (docs/validation.md). The bounds are
// twice the 4e-3 errors.
TEST(ObliqueWedge, ReflectedShockAngleFollowsTwoShockTheory) {
  const auto s = test::run_case("cases/trap/oblique_wedge.toml", {"resolution.spacing=4e-3", "output.interval=0"});
  ASSERT_EQ(s["status"], "completed");
  const auto& m = s["errors"]["metrics"];
  ASSERT_EQ(m["regular_reflection_possible"].get<double>(), 1.0);
  EXPECT_NEAR(m["reflected_angle_deg_exact"].get<double>(), 19.79, 0.01);
  EXPECT_LT(std::abs(m["reflected_angle_error_deg"].get<double>()), 0.5);
  EXPECT_LT(std::abs(m["reflected_pressure_relative_error"].get<double>()), 0.11);
  EXPECT_GE(s["errors"]["samples"].get<int>(), 6);
  EXPECT_EQ(s["obstacles"]["particles_inside_max"].get<long>(), 0);
}

// Air at rest around the trap (2 ms, about six sound crossings of the domain's height).
// Measured at dx 4e-3 with the mirror surfaces: density 0.75 .. 1.62 at t = 0 (the lattice
// cut by the slanted faces, and the two faces' images overlapping inside the wedges near
// their bases), 0.69 at least over the run; the largest speed 266 m/s at 12 us, 84 .. 176
// m/s at 0.5 .. 2 ms; mass-weighted rms speed 28.9 m/s and density spread 0.052 averaged
// over 1 .. 2 ms ([stillness]; c0 = 374 m/s); energy drift 5.2 %; no particle inside after
// a step, 0 put back (2 without the snapshots' step times). The bounds guard these numbers
// against getting worse; that the noise is a discretisation error is the next test's.
TEST(QuiescentTrap, RunsAndItsNoiseStaysWhereItWasMeasured) {
  const auto s = test::run_case("cases/trap/quiescent_trap.toml", {});
  ASSERT_EQ(s["status"], "completed");
  const auto& o = s["obstacles"];
  EXPECT_EQ(o["obstacles"].get<int>(), 12);  // 2 arrays x 3 columns x 2 rows, wedges across y = 0 merged with their copies
  EXPECT_EQ(o["particles_inside_max"].get<long>(), 0);
  EXPECT_LE(o["bounced"].get<long>(), 10);
  EXPECT_GT(s["positivity"]["min_density"]["value"].get<double>(), 0.6);
  EXPECT_LT(s["extremes"]["max_speed"]["value"].get<double>(), 350.0);
  EXPECT_LT(std::abs(s["conservation"]["energy"]["relative_drift"].get<double>()), 0.08);
  EXPECT_LT(s["stillness"]["rms_speed"]["late_mean"].get<double>(), 35.0);
  EXPECT_LT(s["stillness"]["density_spread"]["late_mean"].get<double>(), 0.065);
}

// The noise of air at rest around the trap is a discretisation error: it falls with the
// spacing. Measured (late means over 1 .. 2 ms; docs/validation.md, "Obstacles"):
//   dx      rms speed   density spread   energy drift   wall s (2 threads)
//   8e-3    39.1 m/s    0.053            9.2 %          1.6
//   4e-3    28.9 m/s    0.052            5.2 %          6.9
//   2e-3    13.8 m/s    0.029            1.85 %         46
//   1e-3    6.9 m/s     0.018            0.68 %         307 (ctest -L long)
// The bounds and why: tests/support/quiescent_ratios.hpp. 8e-3 is left out: there a wedge's
// base is five spacings wide, little more than one support. 2e-3 against 1e-3 is
// tests/long/quiescent_trap_long_test.cpp.
TEST(QuiescentTrap, NoiseFallsWithTheSpacing) {
  test::expect_quiescent_noise_halves("4e-3", "2e-3");
}

// The paper's skew-gradient walls (Eqs. 28-31) hold air at rest around the trap for 10 ms (31
// sound crossings of the domain's height, 6.8 of its length), with the particles found inside
// a wedge's tip during a step put back (boundaries/obstacle_put_back.hpp; without that up to
// 7 sat inside the tips at once). Measured at dx 4e-3 as here (no snapshots; with one every
// ms, which moves the step times, in brackets; docs/validation.md, "Obstacles"): mass-weighted
// rms speed over 9 .. 10 ms 5.81 (6.27) m/s, density spread 0.0165 (0.0202), energy +0.020
// (+0.159) %, 323 (211) put back and none inside after a step, largest speed 96 m/s. The
// bounds are the larger of each pair with a quarter to spare (the energy's: twice), so that a
// change that heats or stirs the air fails.
TEST(QuiescentTrap, SkewGradientWallsHoldItAtRestForTenMilliseconds) {
  const auto s = test::run_case("cases/trap/quiescent_trap.toml",
                                {"obstacles.treatment=skew_gradient", "scene.end_time=1e-2", "stillness.from=9e-3"});
  ASSERT_EQ(s["status"], "completed");
  const auto& o = s["obstacles"];
  EXPECT_EQ(o["treatment"], "skew_gradient");
  EXPECT_EQ(o["particles_inside_max"].get<long>(), 0);
  EXPECT_LE(o["bounced"].get<long>(), 400);
  EXPECT_LT(std::abs(s["conservation"]["energy"]["relative_drift"].get<double>()), 3.2e-3);
  EXPECT_LT(s["stillness"]["rms_speed"]["late_mean"].get<double>(), 7.8);
  EXPECT_LT(s["stillness"]["density_spread"]["late_mean"].get<double>(), 0.025);
  EXPECT_LT(s["extremes"]["max_speed"]["value"].get<double>(), 120.0);
}

// And its noise falls with the spacing: late means of the rms speed over 1 .. 2 ms 7.22 and
// 5.08 m/s at 8e-3 and 4e-3 as here (ratio 0.70; 7.87, 5.05 and 3.22 m/s at 8e-3, 4e-3 and
// 2e-3 with snapshots, ratios 0.64 and 0.64; 2.05 at 1e-3). The density spread falls slowly
// and unevenly (0.0181, 0.0154 here; 0.0191, 0.0155, 0.0148, 0.0089 with snapshots): it sits
// in the first two spacings from the wall particles (0.039 there at 2e-3, 0.004 beyond 16
// mm), an error of the kernel sums next to the wall lattice, so it is bounded here, not
// asked to fall.
TEST(QuiescentTrap, SkewGradientNoiseFallsWithTheSpacing) {
  auto rms = [](const char* dx) {
    const auto s = test::run_case("cases/trap/quiescent_trap.toml",
                                  {"obstacles.treatment=skew_gradient", std::string("resolution.spacing=") + dx});
    EXPECT_EQ(s["obstacles"]["particles_inside_max"].get<long>(), 0) << dx;
    EXPECT_LT(s["stillness"]["density_spread"]["late_mean"].get<double>(), 0.025) << dx;
    return s["stillness"]["rms_speed"]["late_mean"].get<double>();
  };
  const double coarse = rms("8e-3"), fine = rms("4e-3");
  EXPECT_LT(fine / coarse, 0.8) << coarse << " -> " << fine;
}

}  // namespace
}  // namespace bsph
