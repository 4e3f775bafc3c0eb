// Scenes with rigid obstacles (cases/trap/): the solver runs blastsph-geometry at the
// scene's spacing, drops the lattice cells the obstacles cover and makes their surfaces by
// mirror images of the fluid (boundaries/obstacle_mirrors.hpp) or, where a test says so, by
// the paper's skew-gradient wall particles or the same lattice as fixed ghosts
// (boundaries/skew_gradient_walls.hpp, boundaries/mirror_points.hpp).
// Bounds: docs/validation.md, "Obstacles: geometry tool, mirror-image surfaces, skew-gradient walls (cases/trap/)",
// the item each test names.
#include <gtest/gtest.h>

#include <cmath>

#include "support/quiescent_ratios.hpp"
#include "support/scene_run.hpp"

namespace bsph {
namespace {

// The Mach 9.4 reflection with the wall at x = 1 m given as a polygon (the slab of
// flat_wall.geometry.toml) against the same strip with a mirror x_max face at x = 1: both
// lattices are the same at dx 5e-3 (1.1 and 1.0 m are whole numbers of spacings), so the two
// runs differ only in the order of the sums: their L1 errors agree to round-off, and no
// particle is ever inside. The reflected pressure's bound, 1 %, is several times its measured
// error at 8e-3, 5e-3 and 4e-3 (item "Flat wall as a polygon").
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

// The same reflection with the slab's surface made by the wall lattice (dx 8e-3, 0.3 ms).
// As fixed ghosts (each taking the fluid at its mirror point) it matches the mirror surface:
// reflected pressure +0.32 % (mirror +0.15 %), the reflected shock 1.02 spacings ahead of the
// exact one (mirror 1.08), L1(rho) 0.274 (mirror 0.259). With the paper's skew-gradient state
// the same checks fire: +9.7 %, 7.2 spacings, 1.63, since every layer carries one wall
// particle's average over a support of fluid, which reflects the arriving stream's velocity
// into the gas already at rest (item "The wall treatments under the blast"). Bounds: about
// 1.3-3 times the fixed ghosts' errors, below half the skew-gradient ones.
TEST(FlatWallPolygon, FixedGhostsReflectTheMach9ShockAsTheMirrorsDo) {
  auto run = [](const char* treatment) {
    const auto s = test::run_case("cases/trap/flat_wall_reflection.toml",
                                  {"resolution.spacing=8e-3", "output.interval=0",
                                   std::string("obstacles.treatment=\"") + treatment + "\""});
    EXPECT_EQ(s["status"], "completed") << treatment;
    EXPECT_EQ(s["obstacles"]["treatment"], treatment);
    EXPECT_EQ(s["obstacles"]["left_inside_max"].get<long>(), 0) << treatment;
    return s["errors"];
  };
  const auto ghosts = run("fixed_ghosts"), skew = run("skew_gradient");
  auto p_error = [](const nlohmann::json& e) { return std::abs(e["metrics"]["reflected_pressure_relative_error"].get<double>()); };
  auto shock_error = [](const nlohmann::json& e) {
    return std::abs(e["metrics"]["reflected_shock_x_error_in_spacings"].get<double>());
  };
  auto l1 = [](const nlohmann::json& e) { return e["L1"]["density"].get<double>(); };
  EXPECT_LT(p_error(ghosts), 0.01);
  EXPECT_LT(shock_error(ghosts), 2.0);
  EXPECT_LT(l1(ghosts), 0.36);
  EXPECT_GT(p_error(skew), 0.05);  // the checks can fail: the paper's state fails them
  EXPECT_GT(shock_error(skew), 4.0);
  EXPECT_GT(l1(skew), 0.8);
}

// The Mach 9.4 blast (the paper's Friedlander inflow) into the trap at dx 8e-3 until the
// shock has crossed both arrays (0.45 ms). The surfaces hold: at a step's end at most one
// particle is inside an obstacle (counted before the put-back moves it), just inside at the
// wedges' acute corners and tips, where images would fall outside the wedge and are dropped;
// every one is put back and counted, and none is left inside after a step. The bounds are
// twice the measured counts and depth over 0.45 ms (item "Under the Mach 9.4 blast").
TEST(ShockTrap, HoldsTheMach9BlastAtCoarseResolution) {
  const auto s = test::run_case("cases/trap/shock_trap.toml", {"resolution.spacing=8e-3", "scene.end_time=4.5e-4"});
  ASSERT_EQ(s["status"], "completed");
  const auto& o = s["obstacles"];
  EXPECT_EQ(o["obstacles"].get<int>(), 12);
  EXPECT_LE(o["particles_inside_max"].get<long>(), 2);
  EXPECT_EQ(o["left_inside_max"].get<long>(), 0);
  EXPECT_LE(o["bounced"].get<long>(), 75);
  EXPECT_LT(o["bounced_deepest_m"].get<double>(), 3.2e-4);
  RecordProperty("bounced", std::to_string(o["bounced"].get<long>()));
}

// The count above can fail: without the put-back (obstacles.put_back = false) the particles
// that slip in at the tips stay there, the count at the steps' ends finds them, and the check
// after the step agrees with it.
TEST(ShockTrap, WithoutThePutBackTheSlippedParticlesAreCountedInside) {
  const auto s = test::run_case("cases/trap/shock_trap.toml",
                                {"resolution.spacing=8e-3", "scene.end_time=4.5e-4", "obstacles.put_back=false"});
  ASSERT_EQ(s["status"], "completed");
  const auto& o = s["obstacles"];
  EXPECT_FALSE(o["put_back"].get<bool>());
  EXPECT_EQ(o["bounced"].get<long>(), 0);
  EXPECT_GE(o["particles_inside_max"].get<long>(), 1);
  EXPECT_EQ(o["left_inside_max"], o["particles_inside_max"]);
  EXPECT_EQ(o["particle_steps_left_inside"], o["particle_steps_inside"]);
}

// Regular reflection of a Mach 2 shock from a 60 degree ramp (cases/trap/oblique_wedge.toml)
// against two-shock theory: omega = 19.79 deg between the reflected shock and the ramp,
// measured over 12-36 mm from the ramp. The angle's errors at dx 4e-3, 2e-3 and 1e-3 are
// within the finder's scatter, with no trend. The bounds are twice the 4e-3 errors of the
// angle and of the pressure behind it (item "Oblique reflection from a single ramp against
// two-shock theory").
TEST(ObliqueWedge, ReflectedShockAngleFollowsTwoShockTheory) {
  const auto s = test::run_case("cases/trap/oblique_wedge.toml", {"resolution.spacing=4e-3", "output.interval=0"});
  ASSERT_EQ(s["status"], "completed");
  const auto& m = s["errors"]["metrics"];
  ASSERT_EQ(m["regular_reflection_possible"].get<double>(), 1.0);
  EXPECT_NEAR(m["reflected_angle_deg_exact"].get<double>(), 19.79, 0.01);
  EXPECT_LT(std::abs(m["reflected_angle_error_deg"].get<double>()), 0.5);
  EXPECT_LT(std::abs(m["reflected_pressure_relative_error"].get<double>()), 0.11);
  EXPECT_GE(s["errors"]["samples"].get<int>(), 6);
  EXPECT_LE(s["obstacles"]["particles_inside_max"].get<long>(), 2);  // 1 measured, at the ramp's top corner
  EXPECT_EQ(s["obstacles"]["left_inside_max"].get<long>(), 0);
}

// Air at rest around the trap (2 ms, about six sound crossings of the domain's height), at dx
// 4e-3 with the mirror surfaces. The density at t = 0 departs from the ambient where the
// lattice is cut by the slanted faces and where the two faces' images overlap inside the
// wedges near their bases. The bounds guard the measured smallest density, largest speed,
// mass-weighted rms speed and density spread over 1 .. 2 ms ([stillness]), energy drift and
// put-back count (item "Quiescent air around the trap", the 4e-3 row) against getting worse;
// that the noise is a discretisation error is the next test's.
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
// spacing (late means over 1 .. 2 ms: the table of item "Quiescent air around the trap"). The
// bounds and why: tests/support/quiescent_ratios.hpp. 8e-3 is left out: there a wedge's base
// is five spacings wide, little more than one support. 2e-3 against 1e-3 is
// tests/long/quiescent_trap_long_test.cpp.
TEST(QuiescentTrap, NoiseFallsWithTheSpacing) {
  test::expect_quiescent_noise_halves("4e-3", "2e-3");
}

// The paper's skew-gradient walls (Eqs. 28-31) hold air at rest around the trap for 10 ms (31
// sound crossings of the domain's height, 6.8 of its length), with the particles found inside
// a wedge's tip during a step put back (boundaries/obstacle_put_back.hpp; without that some
// sat inside the tips). Measured at dx 4e-3 as here (no snapshots) and with a snapshot every
// ms, which moves the step times (item "Skew-gradient walls"): mass-weighted rms speed and
// density spread over 9 .. 10 ms, energy drift, put-back count, largest speed. The bounds are
// the larger of each pair with a quarter to spare (the energy's: twice), so that a change
// that heats or stirs the air fails. With the predictor-corrector, as measured: the leapfrog
// heats the air several times faster here, and a scene that combines the two is warned.
TEST(QuiescentTrap, SkewGradientWallsHoldItAtRestForTenMilliseconds) {
  const auto s = test::run_case("cases/trap/quiescent_trap.toml",
                                {"obstacles.treatment=skew_gradient", "scene.end_time=1e-2", "stillness.from=9e-3",
                                 "time.integrator=\"predictor_corrector\""});
  ASSERT_EQ(s["status"], "completed");
  const auto& o = s["obstacles"];
  EXPECT_EQ(o["treatment"], "skew_gradient");
  EXPECT_LE(o["particles_inside_max"].get<long>(), 4);  // 2 measured, at the tips
  EXPECT_EQ(o["left_inside_max"].get<long>(), 0);
  EXPECT_LE(o["bounced"].get<long>(), 400);
  EXPECT_LT(std::abs(s["conservation"]["energy"]["relative_drift"].get<double>()), 3.2e-3);
  EXPECT_LT(s["stillness"]["rms_speed"]["late_mean"].get<double>(), 7.8);
  EXPECT_LT(s["stillness"]["density_spread"]["late_mean"].get<double>(), 0.025);
  EXPECT_LT(s["extremes"]["max_speed"]["value"].get<double>(), 120.0);
}

// Air at rest around the trap with the fixed ghosts, at 4e-3 over 2 ms with the scene's
// integrator (leapfrog): rms speed 2.42 m/s over 1 .. 2 ms, density spread 0.0077, energy
// +0.039 %, 31 put back (item "The wall treatments under the blast"; the skew-gradient walls
// with their better integrator: 5.05 m/s, 0.0155, +0.11 %). The rms bound is the goal we set
// for a wall treatment that also holds the blast (5 m/s); the others 1.5-2 times the measured.
TEST(QuiescentTrap, FixedGhostsHoldItAtRest) {
  const auto s = test::run_case("cases/trap/quiescent_trap.toml", {"obstacles.treatment=\"fixed_ghosts\""});
  ASSERT_EQ(s["status"], "completed");
  const auto& o = s["obstacles"];
  EXPECT_EQ(o["treatment"], "fixed_ghosts");
  EXPECT_EQ(o["left_inside_max"].get<long>(), 0);
  EXPECT_LE(o["bounced"].get<long>(), 60);
  EXPECT_LT(s["stillness"]["rms_speed"]["late_mean"].get<double>(), 5.0);
  EXPECT_LT(s["stillness"]["density_spread"]["late_mean"].get<double>(), 0.012);
  EXPECT_LT(std::abs(s["conservation"]["energy"]["relative_drift"].get<double>()), 8e-4);
}

// And its noise falls with the spacing: the late mean of the rms speed over 1 .. 2 ms at 4e-3
// below 0.8 of the one at 8e-3 (item "Skew-gradient walls", with and without snapshots). The
// density spread falls slowly and unevenly: it sits in the first two spacings from the wall
// particles, an error of the kernel sums next to the wall lattice, so it is bounded here, not
// asked to fall.
// The counts the quiescent tests bound can fail: the skew-gradient walls let the air at rest
// drift into the wedges' tips, and without the put-back it stays there (7 inside at once at
// 4e-3 over 2 ms, measured), found both at the steps' ends and after them. The mirror
// surfaces, whose quiescent runs find none at 4e-3 and 2e-3, hold it with or without.
TEST(QuiescentTrap, WithoutThePutBackAirSitsInsideTheSkewGradientTips) {
  const auto s = test::run_case("cases/trap/quiescent_trap.toml",
                                {"obstacles.treatment=skew_gradient", "time.integrator=\"predictor_corrector\"",
                                 "obstacles.put_back=false"});
  ASSERT_EQ(s["status"], "completed");
  const auto& o = s["obstacles"];
  EXPECT_EQ(o["bounced"].get<long>(), 0);
  EXPECT_GE(o["particles_inside_max"].get<long>(), 3);
  EXPECT_EQ(o["left_inside_max"], o["particles_inside_max"]);
}

TEST(QuiescentTrap, SkewGradientNoiseFallsWithTheSpacing) {
  auto rms = [](const char* dx) {
    const auto s = test::run_case("cases/trap/quiescent_trap.toml",
                                  {"obstacles.treatment=skew_gradient", std::string("resolution.spacing=") + dx,
                                   "time.integrator=\"predictor_corrector\""});
    EXPECT_LE(s["obstacles"]["particles_inside_max"].get<long>(), 6) << dx;  // 3 and 2 measured
    EXPECT_EQ(s["obstacles"]["left_inside_max"].get<long>(), 0) << dx;
    EXPECT_LT(s["stillness"]["density_spread"]["late_mean"].get<double>(), 0.025) << dx;
    return s["stillness"]["rms_speed"]["late_mean"].get<double>();
  };
  const double coarse = rms("8e-3"), fine = rms("4e-3");
  EXPECT_LT(fine / coarse, 0.8) << coarse << " -> " << fine;
}

}  // namespace
}  // namespace bsph
