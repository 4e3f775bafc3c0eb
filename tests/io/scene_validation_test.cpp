// Every kind of bad scene input gets `file:line:column: key: what was expected`.
#include <gtest/gtest.h>

#include <string>

#include "io/scene_parser.hpp"
#include "support/scene_run.hpp"

namespace bsph {
namespace {

const std::string good = R"([scene]
name = "t"
dimension = 1
end_time = 0.1

[domain]
min = [0.0]
max = [1.0]
boundary = { x = "mirror" }

[resolution]
spacing = 0.01

[[material]]
name = "air"
eos = "ideal_gas"
gamma = 1.4

[[region]]
material = "air"
box = { min = [0.0], max = [1.0] }
density = 1.0
pressure = 1.0
)";

// Replaces the first occurrence of `from` in the good scene.
std::string with(const std::string& from, const std::string& to) {
  std::string s = good;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::string issues_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return test::scene_issues(text, overrides);
}

// The same for a shipped scene file with overrides.
std::string issues_of_file(const std::string& path, const std::vector<std::string>& overrides) {
  try {
    parse_scene_file(path, overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "scene was accepted";
  return "";
}

TEST(SceneValidation, GoodSceneParses) {
  const Scene s = parse_scene_text(good, "good.toml");
  EXPECT_EQ(s.info.dimension, 1);
  EXPECT_DOUBLE_EQ(s.kernel.eta, 2.0);
  EXPECT_DOUBLE_EQ(s.regions[0].velocity[0], 0.0);
}

TEST(SceneValidation, UnknownKeyIsNamedWithItsLineAndASuggestion) {
  const auto e = issues_of(with("spacing = 0.01", "spacing = 0.01\nspaceing = 0.02"));
  EXPECT_NE(e.find("bad.toml:13:1: resolution.spaceing: unknown key (did you mean \"spacing\"?)"), std::string::npos) << e;
}

TEST(SceneValidation, UnknownTableIsReported) {
  const auto e = issues_of(good + "\n[viscosty]\nalpha = 1.0\n");
  EXPECT_NE(e.find("viscosty: unknown key (did you mean \"viscosity\"?)"), std::string::npos) << e;
}

TEST(SceneValidation, WrongTypeSaysWhatWasExpected) {
  const auto e = issues_of(with("end_time = 0.1", "end_time = \"soon\""));
  EXPECT_NE(e.find("bad.toml:4:12: scene.end_time: expected a number > 0, got the string \"soon\""), std::string::npos) << e;
}

TEST(SceneValidation, MissingValueIsReportedAtItsTable) {
  const auto e = issues_of(with("end_time = 0.1\n", ""));
  EXPECT_NE(e.find("bad.toml:1:1: scene.end_time: missing; expected a number > 0"), std::string::npos) << e;
}

TEST(SceneValidation, OutOfRangeValue) {
  const auto e = issues_of(good + "\n[time]\ncfl = 2.0\n");
  EXPECT_NE(e.find("time.cfl: expected a number in (0, 1], got the number 2"), std::string::npos) << e;
  const auto d = issues_of(with("dimension = 1", "dimension = 3"));
  EXPECT_NE(d.find("scene.dimension: expected an integer in [1, 2], got the integer 3"), std::string::npos) << d;
}

// [checkpoint] needs a time of one kind or the other, each positive.
TEST(SceneValidation, CheckpointTimesArePositiveAndOneIsGiven) {
  const auto none = issues_of(good + "\n[checkpoint]\n");
  EXPECT_NE(none.find("checkpoint.interval: missing; expected a time in s of simulated time"), std::string::npos) << none;
  const auto negative = issues_of(good + "\n[checkpoint]\ninterval = -1\nwall_minutes = 0\n");
  EXPECT_NE(negative.find("checkpoint.interval: expected a number > 0, got the integer -1"), std::string::npos) << negative;
  EXPECT_NE(negative.find("checkpoint.wall_minutes: expected a number > 0, got the integer 0"), std::string::npos)
      << negative;
  const auto unknown = issues_of(good + "\n[checkpoint]\ninterval = 0.01\nevery = 3\n");
  EXPECT_NE(unknown.find("checkpoint.every"), std::string::npos) << unknown;
  const Scene s = parse_scene_text(good + "\n[checkpoint]\nwall_minutes = 20\n", "good.toml", {});
  EXPECT_EQ(s.checkpoint.wall_minutes, 20.0);
  EXPECT_EQ(s.checkpoint.interval, 0.0);
}

TEST(SceneValidation, StillnessAveragesStartBeforeTheEnd) {
  const auto e = issues_of(good + "\n[stillness]\nfrom = 0.1\n");
  EXPECT_NE(e.find("bad.toml:26:8: stillness.from: expected a time before the end time (0.1 s)"), std::string::npos) << e;
  const Scene s = parse_scene_text(good + "\n[stillness]\n", "good.toml", {});
  EXPECT_TRUE(s.stillness.enabled);
  EXPECT_DOUBLE_EQ(s.stillness.late_from, 0.05);  // half the end time
}

TEST(SceneValidation, RegionOutsideTheDomain) {
  const auto e = issues_of(with("box = { min = [0.0], max = [1.0] }", "box = { min = [0.0], max = [1.5] }"));
  EXPECT_NE(e.find("bad.toml:21:28: region[0].box.max: region outside the domain"), std::string::npos) << e;
}

TEST(SceneValidation, NegativeDensityAndPressure) {
  const auto d = issues_of(with("density = 1.0", "density = -1.0"));
  EXPECT_NE(d.find("bad.toml:22:11: region[0].density: expected a number > 0, got the number -1"), std::string::npos) << d;
  const auto p = issues_of(with("pressure = 1.0", "pressure = -5.0"));
  EXPECT_NE(p.find("region[0].pressure: expected a pressure the ideal_gas material \"air\" admits"), std::string::npos) << p;
}

// A stiffened gas's pressure cutoff lies at or above -p_inf, and a region starts at or above it.
TEST(SceneValidation, StiffenedGasCutoffIsAboveMinusPInfAndBelowTheRegionsPressure) {
  const std::string sg = with("eos = \"ideal_gas\"\ngamma = 1.4", "eos = \"stiffened_gas\"\npreset = \"polystyrene\"");
  EXPECT_NO_THROW(parse_scene_text(sg, "t.toml", {"region[0].pressure=1e5", "material[0].p_min=0"}));
  const auto below = issues_of(sg, {"material[0].p_min=-3e6"});
  EXPECT_NE(below.find("material[0].p_min: expected p_min >= -p_inf = -2.07e+06 Pa"), std::string::npos) << below;
  const auto start = issues_of(sg, {"region[0].pressure=1e5", "material[0].p_min=2e5"});
  EXPECT_NE(start.find("region[0].pressure: expected a pressure at or above the stiffened_gas material \"air\"'s "
                       "cutoff p_min = 200000 Pa"),
            std::string::npos)
      << start;
}

// An explosive region (`detonation`) takes its state from its JWL material and must be lit
// faster than its products' own detonation.
TEST(SceneValidation, ExplosiveRegionsTakeTheirStateFromAJwlMaterial) {
  // The good scene with its air region made a pentolite charge by `region`.
  const std::string box = "box = { min = [0.0], max = [1.0] }\n";
  const std::string air_region = "material = \"air\"\n" + box + "density = 1.0\npressure = 1.0";
  const std::string charge = "material = \"charge\"\n" + box + "detonation = { point = [0.0] }";
  const std::string pentolite = "[[material]]\nname = \"charge\"\neos = \"jwl\"\npreset = \"pentolite\"\n\n";
  auto explosive = [&](const std::string& region) {
    std::string s = with(air_region, region);
    return s.insert(s.find("[[material]]"), pentolite);
  };
  const Scene ok = parse_scene_text(explosive(charge), "charge.toml");
  ASSERT_TRUE(ok.regions[0].detonation.has_value());
  EXPECT_EQ(ok.regions[0].density, 1650.0);
  EXPECT_EQ(ok.regions[0].detonation->velocity, 7500.0);
  EXPECT_EQ(ok.regions[0].detonation->width, 1.5);

  const auto state = issues_of(explosive(charge + "\ndensity = 1650.0"));
  EXPECT_NE(state.find("region[0].density: expected no `density` in an explosive region"), std::string::npos) << state;
  EXPECT_EQ(state.find("unknown key"), std::string::npos) << state;
  const auto gas = issues_of(with("density = 1.0", "detonation = { point = [0.0] }"));
  EXPECT_NE(gas.find("region[0].detonation: expected a region of a \"jwl\" material"), std::string::npos) << gas;
  const auto point = issues_of(explosive("material = \"charge\"\n" + box + "detonation = { width = 2.0 }"));
  EXPECT_NE(point.find("region[0].detonation.point"), std::string::npos) << point;
  const auto slow = issues_of(explosive(charge), {"material[0].detonation_velocity=7300"});
  EXPECT_NE(slow.find("above its products' own Chapman-Jouguet speed D_CJ = 7360.13 m/s"), std::string::npos) << slow;
}

TEST(SceneValidation, ReferencesMustResolve) {
  const auto e = issues_of(with("material = \"air\"", "material = \"water\""));
  EXPECT_NE(e.find("region[0].material: expected \"air\", got the string \"water\""), std::string::npos) << e;
  const auto k = issues_of(with("eos = \"ideal_gas\"", "eos = \"ideal\""));
  EXPECT_NE(k.find("material[0].eos: expected \"ideal_gas\", \"stiffened_gas\", \"noble_abel\" or \"jwl\", got the "
                   "string \"ideal\""),
            std::string::npos)
      << k;
  EXPECT_EQ(k.find("gamma: unknown key"), std::string::npos) << k;  // no cascade from the bad eos
}

TEST(SceneValidation, VectorLengthAndBoundaryRules) {
  const auto v = issues_of(with("density = 1.0", "density = 1.0\nvelocity = [1.0, 2.0]"));
  EXPECT_NE(v.find("region[0].velocity: expected an array of 1 number (one per dimension); it has 2"), std::string::npos) << v;
  const auto b = issues_of(with("boundary = { x = \"mirror\" }", "boundary = { x_min = \"periodic\", x_max = \"mirror\" }"));
  EXPECT_NE(b.find("a periodic boundary needs both faces of the axis periodic"), std::string::npos) << b;
}

TEST(SceneValidation, SyntaxErrorHasALocation) {
  const auto e = issues_of(with("spacing = 0.01", "spacing = = 0.01"));
  EXPECT_NE(e.find("bad.toml:12:"), std::string::npos) << e;
}

TEST(SceneValidation, ManyIssuesAreReportedTogether) {
  std::string s = with("density = 1.0", "density = -1.0");
  s.replace(s.find("spacing = 0.01"), 14, "spacing = -0.01");
  const auto e = issues_of(s);
  EXPECT_NE(e.find("resolution.spacing"), std::string::npos) << e;
  EXPECT_NE(e.find("region[0].density"), std::string::npos) << e;
}

TEST(SceneValidation, GaugesNeedAUniqueNameAndAPointInTheDomain) {
  const Scene ok = parse_scene_text(good + "[[gauge]]\nname = \"S1\"\nposition = [0.19]\n", "good.toml");
  ASSERT_EQ(ok.gauges.size(), 1u);
  EXPECT_EQ(ok.gauges[0].name, "S1");
  const auto outside = issues_of(good + "[[gauge]]\nname = \"S1\"\nposition = [1.5]\n");
  EXPECT_NE(outside.find("gauge[0].position: the gauge lies outside the domain: along x at 1.5 m"), std::string::npos) << outside;
  const auto twice = issues_of(good + "[[gauge]]\nname = \"A\"\nposition = [0.1]\n[[gauge]]\nname = \"A\"\nposition = [0.2]\n");
  EXPECT_NE(twice.find("a gauge named \"A\" is already defined"), std::string::npos) << twice;
  const auto spaces = issues_of(good + "[[gauge]]\nname = \"S 1\"\nposition = [0.1]\n");
  EXPECT_NE(spaces.find("gauge[0].name: expected a non-empty name of letters"), std::string::npos) << spaces;
  const auto missing = issues_of(good + "[[gauge]]\nname = \"S1\"\n");
  EXPECT_NE(missing.find("gauge[0].position"), std::string::npos) << missing;
}

TEST(SceneValidation, OpenFacesAndTheirTables) {
  const auto wrong_face = issues_of(good, {"domain.boundary={x_min=\"mirror\",x_max=\"inflow\"}"});
  EXPECT_NE(wrong_face.find("domain.boundary.x_max: an inflow face can only be x_min"), std::string::npos) << wrong_face;
  const auto no_table = issues_of(good, {"domain.boundary={x_min=\"inflow\",x_max=\"mirror\"}"});
  EXPECT_NE(no_table.find("inflow: missing; expected an [inflow] table"), std::string::npos) << no_table;
  const auto stray = issues_of(good + "[inflow]\nmaterial = \"air\"\n");
  EXPECT_NE(stray.find("needs domain.boundary.x_min = \"inflow\""), std::string::npos) << stray;
  const std::vector<std::string> inflow_face{"domain.boundary={x_min=\"inflow\",x_max=\"mirror\"}"};
  const auto bad_face = issues_of(good + "[inflow]\nmaterial = \"air\"\nface = \"ghost\"\n", inflow_face);
  EXPECT_NE(bad_face.find("inflow.face"), std::string::npos) << bad_face;
  EXPECT_NE(bad_face.find("\"riemann\""), std::string::npos) << bad_face;
  EXPECT_EQ(parse_scene_text(good + "[inflow]\nmaterial = \"air\"\n", "good.toml", inflow_face).inflow->face,
            InflowBoundarySpec::Face::Riemann);
  // A finite-volume reference needs a scene the 1D grid can solve.
  const auto fv_ok = parse_scene_text(good + "[reference]\ntype = \"finite_volume\"\ncells = 400\n", "good.toml");
  EXPECT_EQ(fv_ok.reference.kind, ReferenceSpec::Kind::FiniteVolume);
  EXPECT_EQ(fv_ok.reference.cells, 400u);
  const auto fv_2d = issues_of(good + "[reference]\ntype = \"finite_volume\"\n",
                               {"scene.dimension=2", "domain.min=[0.0,0.0]", "domain.max=[1.0,0.1]"});
  EXPECT_NE(fv_2d.find("reference.type: the finite-volume reference cannot solve this scene: it is 2D"), std::string::npos)
      << fv_2d;
  const auto wall = issues_of(good + "[wall_load]\nface = \"x_max\"\n");
  EXPECT_NE(wall.find("wall_load.p0: missing"), std::string::npos) << wall;
  const Scene ok = parse_scene_text(good + "[wall_load]\np0 = 0.5\nheight = 0.12\n", "good.toml");
  EXPECT_TRUE(ok.wall_load.enabled);
  EXPECT_DOUBLE_EQ(ok.wall_load.height, 0.12);
}

TEST(SceneValidation, IntegratorIsOneOfTwo) {
  // The leapfrog is the default (docs/decisions.md, "The leapfrog as the default").
  EXPECT_TRUE(parse_scene_text(good, "good.toml").time.leapfrog);
  EXPECT_FALSE(parse_scene_text(good, "good.toml", {"time.integrator=\"predictor_corrector\""}).time.leapfrog);
  const auto unknown = issues_of(good, {"time.integrator=\"rk4\""});
  EXPECT_NE(unknown.find("time.integrator"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("leapfrog"), std::string::npos) << unknown;
}

TEST(SceneValidation, IndividualStepsNeedTheLeapfrogAndTheBoxFacesOnly) {
  const Scene ok = parse_scene_text(good, "good.toml", {"time.integrator=\"leapfrog\"", "time.individual_steps=true"});
  EXPECT_TRUE(ok.time.individual_steps);
  EXPECT_EQ(ok.time.step_levels, 8);
  EXPECT_TRUE(parse_scene_text(good, "good.toml", {"time.individual_steps=true"}).time.individual_steps);
  const auto pc = issues_of(good, {"time.integrator=\"predictor_corrector\"", "time.individual_steps=true"});
  EXPECT_NE(pc.find("time.individual_steps: individual time steps need the leapfrog, not integrator = "
                    "\"predictor_corrector\""),
            std::string::npos)
      << pc;
  const auto stray = issues_of(good, {"time.step_levels=4"});
  EXPECT_NE(stray.find("time.step_levels: only with individual_steps = true"), std::string::npos) << stray;
  const auto levels = issues_of(good, {"time.integrator=\"leapfrog\"", "time.individual_steps=true", "time.step_levels=31"});
  EXPECT_NE(levels.find("time.step_levels"), std::string::npos) << levels;
  const auto mm = issues_of(good, {"time.integrator=\"leapfrog\"", "time.individual_steps=true", "multimass.enabled=true"});
  EXPECT_NE(mm.find("time.individual_steps: individual time steps work with the box's mirror and periodic faces only; "
                    "this scene has the multimass correction"),
            std::string::npos)
      << mm;
  const auto open = issues_of(good + "[inflow]\nmaterial = \"air\"\n",
                              {"domain.boundary={x_min=\"inflow\",x_max=\"mirror\"}", "time.integrator=\"leapfrog\"",
                               "time.individual_steps=true"});
  EXPECT_NE(open.find("this scene has open faces"), std::string::npos) << open;
}

TEST(SceneValidation, GlassStartNeedsAPeriodicTwoDimensionalBox) {
  const std::string sod2d = test::source_path("bench/swift/sod_2d.toml");
  EXPECT_EQ(parse_scene_file(sod2d, {"resolution.start=\"glass\""}).start, ParticleStart::Glass);
  EXPECT_EQ(parse_scene_file(sod2d, {}).start, ParticleStart::Lattice);
  const auto one_d = issues_of(good, {"resolution.start=\"glass\""});
  EXPECT_NE(one_d.find("resolution.start: expected \"lattice\": a glass start is a 2D set-up"), std::string::npos) << one_d;
  const auto mirror = issues_of_file(sod2d, {"resolution.start=\"glass\"", "domain.boundary={x=\"mirror\",y=\"periodic\"}"});
  EXPECT_NE(mirror.find("resolution.start: a glass start needs every face of the box periodic"), std::string::npos) << mirror;
  const auto other = issues_of_file(sod2d, {"resolution.start=\"hexagonal\""});
  EXPECT_NE(other.find("resolution.start"), std::string::npos) << other;
  const auto trap = issues_of_file(test::source_path("cases/trap/shock_trap.toml"),
                                   {"resolution.start=\"glass\"", "domain.boundary={x=\"periodic\",y=\"periodic\"}"});
  EXPECT_NE(trap.find("a glass start does not run with [obstacles]"), std::string::npos) << trap;
}

TEST(SceneValidation, JumpWidthIsAFewSpacingsAndNotWithObstacles) {
  EXPECT_EQ(parse_scene_file(test::source_path("cases/sod_1d.toml"), {"resolution.jump_width=1"}).jump_width, 1.0);
  EXPECT_EQ(parse_scene_file(test::source_path("cases/sod_1d.toml")).jump_width, 0.0);
  const auto negative = issues_of(good, {"resolution.jump_width=-1"});
  EXPECT_NE(negative.find("resolution.jump_width"), std::string::npos) << negative;
  const auto trap = issues_of_file(test::source_path("cases/trap/shock_trap.toml"), {"resolution.jump_width=1"});
  EXPECT_NE(trap.find("resolution.jump_width: expected 0: blended jumps do not run with [obstacles] yet"),
            std::string::npos)
      << trap;
}

// The laws' own keys: each law's defaults, a key of another law warned about and ignored, an
// unknown law or signal speed refused.
TEST(SceneValidation, ConductivityLawsAndTheirKeys) {
  const std::string sedov = test::source_path("cases/stability/sedov_2d.toml");
  const Scene paper = parse_scene_file(sedov);
  EXPECT_EQ(paper.conductivity.params.law, ConductivityLaw::GradientRate);
  EXPECT_EQ(paper.conductivity.params.decay, ConductivitySwitchParams::gradient_rate_decay);
  EXPECT_FALSE(paper.conductivity.velocity_signal);
  const Scene price = parse_scene_file(sedov, {"conductivity.switch=laplacian"});
  EXPECT_EQ(price.conductivity.params.law, ConductivityLaw::Laplacian);
  EXPECT_EQ(price.conductivity.params.decay, ConductivitySwitchParams::laplacian_decay);
  EXPECT_TRUE(price.warnings.empty());
  EXPECT_EQ(parse_scene_file(sedov, {"conductivity.switch=laplacian", "conductivity.decay=0.3"}).conductivity.params.decay, 0.3);
  const Scene sphenix = parse_scene_file(sedov, {"conductivity.switch=sphenix", "conductivity.beta_kappa=0.5",
                                                 "conductivity.signal=pressure_and_velocity"});
  EXPECT_EQ(sphenix.conductivity.params.law, ConductivityLaw::Sphenix);
  EXPECT_EQ(sphenix.conductivity.params.beta, 0.5);
  EXPECT_TRUE(sphenix.conductivity.velocity_signal);
  const auto warned = [&](std::vector<std::string> overrides, const std::string& text) {
    const auto w = parse_scene_file(sedov, overrides).warnings;
    EXPECT_EQ(w.size(), 1u) << overrides.back();
    if (!w.empty()) {
      EXPECT_NE(w[0].find(text), std::string::npos) << w[0];
    }
  };
  warned({"conductivity.switch=sphenix", "conductivity.decay=0.3"}, "conductivity.decay is not used with switch = \"sphenix\"");
  warned({"conductivity.switch=laplacian", "conductivity.eps_kappa=2"}, "conductivity.eps_kappa is only used with switch = \"gradient_rate\"");
  warned({"conductivity.beta_kappa=2"}, "conductivity.beta_kappa is only used with switch = \"sphenix\"");
  const auto law = issues_of_file(sedov, {"conductivity.switch=price"});
  EXPECT_NE(law.find("conductivity.switch"), std::string::npos) << law;
  EXPECT_NE(law.find("laplacian"), std::string::npos) << law;
  const auto signal = issues_of_file(sedov, {"conductivity.signal=velocity"});
  EXPECT_NE(signal.find("conductivity.signal"), std::string::npos) << signal;
  EXPECT_NE(signal.find("pressure_and_velocity"), std::string::npos) << signal;
}

TEST(SceneValidation, InterfacePressureIsParticlesOrRiemannAndNotAxisymmetric) {
  const std::string tube = test::source_path("cases/stability/water_air_tube.toml");
  EXPECT_FALSE(parse_scene_file(tube).interfaces.riemann);
  EXPECT_TRUE(parse_scene_file(tube, {"interfaces.pressure=riemann"}).interfaces.riemann);
  const auto bad = issues_of_file(tube, {"interfaces.pressure=exact"});
  EXPECT_NE(bad.find("interfaces.pressure"), std::string::npos) << bad;
  EXPECT_NE(bad.find("riemann"), std::string::npos) << bad;
  const auto rz = issues_of_file(test::source_path("cases/explosives/free_air_hemisphere.toml"), {"interfaces.pressure=riemann"});
  EXPECT_NE(rz.find("interfaces.pressure = \"riemann\""), std::string::npos) << rz;
}

TEST(SceneValidation, ConductivityViscousLimiterNeedsTheViscositySwitch) {
  const std::string sedov = test::source_path("cases/stability/sedov_2d.toml");
  EXPECT_TRUE(parse_scene_file(sedov, {"conductivity.viscous_limiter=true"}).conductivity.params.viscous_limiter);
  const auto constant = issues_of_file(sedov, {"conductivity.viscous_limiter=true", "viscosity.switch=\"none\""});
  EXPECT_NE(constant.find("conductivity.viscous_limiter: expected false: the limiter caps kappa by the viscosity "
                          "switch's alpha"),
            std::string::npos)
      << constant;
}

TEST(SceneValidation, ObstacleTreatmentAndItsKeys) {
  const std::string trap = std::string(BLASTSPH_SOURCE_DIR) + "/cases/trap/shock_trap.toml";
  EXPECT_EQ(parse_scene_file(trap).obstacles.treatment, ObstacleTreatment::Mirror);
  EXPECT_EQ(parse_scene_file(trap, {"obstacles.treatment=skew_gradient", "obstacles.skew=5"}).obstacles.skew, 5.0);
  auto issues = [&](const std::vector<std::string>& o) { return issues_of_file(trap, o); };
  const auto skew = issues({"obstacles.skew=5"});
  EXPECT_NE(skew.find("obstacles.skew: only with treatment = \"skew_gradient\""), std::string::npos) << skew;
  const auto kind = issues({"obstacles.treatment=walls"});
  EXPECT_NE(kind.find("obstacles.treatment"), std::string::npos) << kind;
  EXPECT_NE(kind.find("skew_gradient"), std::string::npos) << kind;
  EXPECT_NE(kind.find("fixed_ghosts"), std::string::npos) << kind;
  EXPECT_EQ(parse_scene_file(trap, {"obstacles.treatment=fixed_ghosts"}).obstacles.treatment, ObstacleTreatment::FixedGhosts);
  const auto ghost_skew = issues({"obstacles.treatment=fixed_ghosts", "obstacles.gradient=\"as_printed\""});
  EXPECT_NE(ghost_skew.find("obstacles.gradient: only with treatment = \"skew_gradient\" (the fixed_ghosts treatment"),
            std::string::npos)
      << ghost_skew;
  EXPECT_TRUE(parse_scene_file(trap, {"obstacles.treatment=fixed_ghosts"}).warnings.empty());
  // With the leapfrog the skew-gradient walls warn that the predictor-corrector holds air at
  // rest better; with the predictor-corrector, or the mirrors, nothing is said.
  const auto warned = parse_scene_file(trap, {"obstacles.treatment=skew_gradient"}).warnings;
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_NE(warned[0].find("time.integrator = \"predictor_corrector\""), std::string::npos) << warned[0];
  EXPECT_TRUE(parse_scene_file(trap, {"obstacles.treatment=skew_gradient", "time.integrator=\"predictor_corrector\""})
                  .warnings.empty());
  EXPECT_TRUE(parse_scene_file(trap).warnings.empty());
}

TEST(SceneValidation, ObliqueReflectionReferenceKeys) {
  const std::string wedge = std::string(BLASTSPH_SOURCE_DIR) + "/cases/trap/oblique_wedge.toml";
  const Scene s = parse_scene_file(wedge);
  EXPECT_EQ(s.reference.kind, ReferenceSpec::Kind::ObliqueReflection);
  EXPECT_NEAR(s.reference.wedge_angle, 60.0 * 3.14159265358979 / 180.0, 1e-12);
  auto issues = [&](const std::vector<std::string>& o) { return issues_of_file(wedge, o); };
  const auto steep = issues({"reference.wedge_angle=90"});
  EXPECT_NE(steep.find("reference.wedge_angle: expected a number in (0, 90)"), std::string::npos) << steep;
  const auto bands = issues({"reference.bands=[0.03, 0.01]"});
  EXPECT_NE(bands.find("reference.bands: expected [n_lo, n_hi]"), std::string::npos) << bands;
  const auto moving = issues({"reference.right={density=1.0, pressure=1e5, velocity=10.0}"});
  EXPECT_NE(moving.find("gas ahead of the shock at rest"), std::string::npos) << moving;
}

TEST(SceneValidation, OverridesAreValidatedLikeTheFile) {
  const Scene s = parse_scene_text(good, "good.toml", {"resolution.spacing=0.005", "region[0].density=2",
                                                       "kernel.type=cubic_spline", "viscosity.alpha=0.5"});
  EXPECT_DOUBLE_EQ(s.spacing, 0.005);
  EXPECT_DOUBLE_EQ(s.regions[0].density, 2.0);
  EXPECT_EQ(s.kernel.type, KernelType::CubicSpline);
  EXPECT_DOUBLE_EQ(s.viscosity.alpha, 0.5);

  const auto bad = issues_of(good, {"region[0].density=-3"});
  EXPECT_NE(bad.find("--set region[0].density=-3: region[0].density: expected a number > 0"), std::string::npos) << bad;
  const auto typo = issues_of(good, {"viscosity.alpah=1"});
  EXPECT_NE(typo.find("--set viscosity.alpah=1: viscosity.alpah: unknown key (did you mean \"alpha\"?)"), std::string::npos) << typo;
  const auto index = issues_of(good, {"region[3].density=1"});
  EXPECT_NE(index.find("index 3 is out of range"), std::string::npos) << index;
  const auto form = issues_of(good, {"resolution.spacing"});
  EXPECT_NE(form.find("expected key=value"), std::string::npos) << form;
}


// Input that once crashed the parser (found by fuzzing) is now an issue like any other.
TEST(SceneValidation, ReferenceWithoutADomainIsAnIssueNotACrash) {
  const std::string riemann = "\n[[region]]\nmaterial = \"air\"\nbox = { min = [0.5], max = [1.0] }\ndensity = 0.125\n"
                              "pressure = 0.1\n[reference]\ntype = \"riemann\"\n";
  const std::string two = with("box = { min = [0.0], max = [1.0] }", "box = { min = [0.0], max = [0.5] }") + riemann;
  EXPECT_NO_THROW(parse_scene_text(two, "two.toml", {}));  // the good pair of states, with a domain
  const auto no_min = issues_of(two, {"domain.min=[]"});
  EXPECT_NE(no_min.find("domain.min: expected an array of 1 number"), std::string::npos) << no_min;
  EXPECT_EQ(no_min.find("reference.window"), std::string::npos) << no_min;  // no cascade
  const auto no_table = issues_of(two, {"domain=1"});
  EXPECT_NE(no_table.find("domain: expected a table"), std::string::npos) << no_table;
  const auto wall = issues_of(two, {"domain=1", "reference.type=\"wall_reflection\""});
  EXPECT_NE(wall.find("domain: expected a table"), std::string::npos) << wall;
  const auto advection = issues_of(good + "[reference]\ntype = \"advection\"\n", {"domain=1"});
  EXPECT_NE(advection.find("domain: expected a table"), std::string::npos) << advection;
}

TEST(SceneValidation, ReferenceStatesTheExactSolverCannotTakeAreRefusedBeforeTheRun) {
  const std::string two = with("box = { min = [0.0], max = [1.0] }", "box = { min = [0.0], max = [0.5] }") +
                          "\n[[region]]\nmaterial = \"air\"\nbox = { min = [0.5], max = [1.0] }\ndensity = 0.125\n"
                          "pressure = 0.1\n[reference]\ntype = \"riemann\"\n";
  const auto vacuum = issues_of(two, {"region[1].pressure=0"});
  EXPECT_NE(vacuum.find("reference.type: expected states the exact solver can take"), std::string::npos) << vacuum;
  EXPECT_NE(vacuum.find("right pressure must be finite with p + p_inf > 0"), std::string::npos) << vacuum;
  const auto wall = issues_of(two, {"region[0].pressure=0", "reference.type=\"wall_reflection\""});
  EXPECT_NE(wall.find("left pressure"), std::string::npos) << wall;
}

TEST(SceneValidation, InfinityIsNotANumberAnyKeyTakes) {
  const auto end = issues_of(good, {"scene.end_time=inf"});
  EXPECT_NE(end.find("scene.end_time: expected a number > 0, got inf, which is not a finite number"), std::string::npos)
      << end;
  const auto lo = issues_of(good, {"domain.min=[-inf]"});
  EXPECT_NE(lo.find("domain.min: expected an array of 1 number, got -inf, which is not a finite number"),
            std::string::npos)
      << lo;
  const auto nan = issues_of(good, {"region[0].velocity=[nan]"});
  EXPECT_NE(nan.find("region[0].velocity"), std::string::npos) << nan;
}

TEST(SceneValidation, OverridesThatAreNotTomlOrTooLargeAnIndexAreIssues) {
  for (const std::string bad : {"scene.name=a\nb", "scene.name=\"a\nb\"", "scene.name=a\x01" "b",
                                "scene.name=a\x7f" "b", "scene.name=a\xff" "b"}) {
    const auto r = issues_of(good, {bad});
    EXPECT_NE(r.find("scene.name: expected a TOML value or a plain word"), std::string::npos) << r;
  }
  const auto huge = issues_of(good, {"region[99999999999999999999].density=1"});
  EXPECT_NE(huge.find("region has 1 entries; index 99999999999999999999 is out of range"), std::string::npos) << huge;
}

TEST(SceneValidation, ASpacingThatWouldFillTheMemoryIsRefusedBeforeAllocating) {
  // 1e12 particles: refused by the estimate (the lattice would not fit in memory).
  const auto r = issues_of(good, {"resolution.spacing=1e-12"});
  EXPECT_NE(r.find("resolution.spacing: this spacing fills the domain with about 1e+12 particles, more than "
                   "resolution.max_particles = 2e+07"),
            std::string::npos)
      << r;
  // The limit is the scene's to raise, and the estimate counts the whole domain.
  EXPECT_NO_THROW(parse_scene_text(good, "good.toml", {"resolution.spacing=1e-5", "resolution.max_particles=2e5"}));
  const auto low = issues_of(good, {"resolution.max_particles=99"});
  EXPECT_NE(low.find("about 100 particles, more than resolution.max_particles = 99"), std::string::npos) << low;
}

TEST(SceneValidation, AMissingFileNamesNoLineOrColumn) {
  try {
    parse_scene_file("/nonexistent/scene.toml", {});
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scene.toml: cannot open: No such file or directory\n");
  }
  try {
    parse_scene_file(test::source_path("cases"), {});
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), test::source_path("cases") + ": cannot open: it is a directory\n");
  }
}

}  // namespace
}  // namespace bsph
