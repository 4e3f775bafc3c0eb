// scene.resolved.toml gives back the scene it was written from: the keys a user may change
// from their defaults survive the round trip (a key the writer forgot reverts to its default
// when the resolved scene is run again).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>

#include <fmt/format.h>

#include "io/scene_parser.hpp"
#include "io/scene_writer.hpp"
#include "support/scene_run.hpp"

namespace bsph {
namespace {

const std::string glass_box = R"([scene]
name = "g"
dimension = 2
end_time = 0.1
[domain]
min = [0.0, 0.0]
max = [0.2, 0.2]
boundary = { x = "periodic", y = "periodic" }
[resolution]
spacing = 0.01
start = "glass"
max_particles = 1000
[[material]]
name = "air"
eos = "ideal_gas"
gamma = 1.4
[[region]]
material = "air"
box = { min = [0.0, 0.0], max = [0.2, 0.2] }
density = 1.0
pressure = 1.0
[output]
interval = 0
)";

TEST(ResolvedScene, KeepsTheStartAndTheParticleLimit) {
  const Scene s = parse_scene_text(glass_box, "g.toml", {});
  ASSERT_EQ(s.start, ParticleStart::Glass);
  ASSERT_EQ(s.max_particles, 1000.0);
  const Scene again = parse_scene_text(resolved_scene_toml(s), "g.resolved.toml", {});
  EXPECT_EQ(again.start, ParticleStart::Glass);
  EXPECT_EQ(again.max_particles, 1000.0);
  // And the defaults stay defaults.
  const Scene lattice = parse_scene_text(glass_box, "g.toml", {"resolution.start=lattice"});
  const std::string text = resolved_scene_toml(lattice);
  EXPECT_EQ(text.find("start"), std::string::npos) << text;
}

TEST(ResolvedScene, ATimeStepBoundIsKeptAndNoBoundIsLeftOut) {
  const Scene bounded = parse_scene_text(glass_box, "g.toml", {"time.dt_max=1e-3"});
  EXPECT_EQ(parse_scene_text(resolved_scene_toml(bounded), "r.toml", {}).time.dt_max, 1e-3);
  const Scene free = parse_scene_text(glass_box, "g.toml", {});
  const std::string text = resolved_scene_toml(free);
  EXPECT_EQ(text.find("dt_max"), std::string::npos) << text;  // infinity has no TOML a scene may hold
  EXPECT_TRUE(std::isinf(parse_scene_text(text, "r.toml", {}).time.dt_max));
}

TEST(ResolvedScene, KeepsTheCheckpointTimes) {
  const Scene s = parse_scene_text(glass_box, "g.toml", {"checkpoint.interval=0.02", "checkpoint.wall_minutes=30"});
  const Scene again = parse_scene_text(resolved_scene_toml(s), "r.toml", {});
  EXPECT_EQ(again.checkpoint.interval, 0.02);
  EXPECT_EQ(again.checkpoint.wall_minutes, 30.0);
  EXPECT_EQ(resolved_scene_toml(parse_scene_text(glass_box, "g.toml", {})).find("checkpoint"), std::string::npos);
}

// The blast comparison survives (a resolved scene without it had dropped summary.json's `blast`
// and blast.csv from a rerun, and from a restart).
TEST(ResolvedScene, KeepsTheBlastComparison) {
  const Scene s = parse_scene_file(test::source_path("cases/explosives/free_air_hemisphere.toml"));
  ASSERT_TRUE(s.blast.enabled);
  const Scene again = parse_scene_text(resolved_scene_toml(s), "r.toml", {});
  EXPECT_TRUE(again.blast.enabled);
  EXPECT_EQ(again.blast.tnt_pressure, s.blast.tnt_pressure);
  EXPECT_EQ(again.blast.tnt_impulse, s.blast.tnt_impulse);
  EXPECT_EQ(again.blast.center, s.blast.center);
}

// Each obstacle treatment survives (the wall lattice's two states are one class in the solver).
TEST(ResolvedScene, KeepsTheObstacleTreatment) {
  for (const auto t : {ObstacleTreatment::Mirror, ObstacleTreatment::SkewGradient, ObstacleTreatment::FixedGhosts}) {
    const char* name = t == ObstacleTreatment::Mirror ? "mirror" : t == ObstacleTreatment::SkewGradient ? "skew_gradient" : "fixed_ghosts";
    const Scene s = parse_scene_file(test::source_path("cases/trap/shock_trap.toml"), {std::string("obstacles.treatment=") + name});
    ASSERT_EQ(s.obstacles.treatment, t) << name;
    EXPECT_EQ(parse_scene_text(resolved_scene_toml(s), "r.toml", {}).obstacles.treatment, t) << name;
  }
}

TEST(ResolvedScene, KeepsTheConductivityLawAndItsSignalSpeed) {
  const std::string sedov = test::source_path("cases/stability/sedov_2d.toml");
  for (const auto law : {ConductivityLaw::GradientRate, ConductivityLaw::Laplacian, ConductivityLaw::Sphenix}) {
    const char* name = law == ConductivityLaw::GradientRate ? "gradient_rate" : law == ConductivityLaw::Laplacian ? "laplacian" : "sphenix";
    const Scene s = parse_scene_file(sedov, {std::string("conductivity.switch=") + name, "conductivity.signal=pressure_and_velocity"});
    ASSERT_EQ(s.conductivity.params.law, law) << name;
    const Scene again = parse_scene_text(resolved_scene_toml(s), "r.toml", {});
    EXPECT_EQ(again.conductivity.params.law, law) << name;
    EXPECT_TRUE(again.conductivity.switched) << name;
    EXPECT_TRUE(again.conductivity.velocity_signal) << name;
    EXPECT_EQ(again.conductivity.params.decay, s.conductivity.params.decay) << name;
    EXPECT_TRUE(again.warnings.empty()) << name << ": " << (again.warnings.empty() ? "" : again.warnings[0]);
  }
}

TEST(ResolvedScene, KeepsTheInterfacePressure) {
  const std::string tube = test::source_path("cases/stability/water_air_tube.toml");
  for (const bool riemann : {false, true}) {
    const Scene s = parse_scene_file(tube, {std::string("interfaces.pressure=") + (riemann ? "riemann" : "particles")});
    ASSERT_EQ(s.interfaces.riemann, riemann);
    EXPECT_EQ(parse_scene_text(resolved_scene_toml(s), "r.toml", {}).interfaces.riemann, riemann);
  }
}

// Every shipped scene's resolved form parses again (the run writes it; a user reruns it).
TEST(ResolvedScene, EveryShippedCaseParsesAgain) {
  int resolved = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::source_path("cases"))) {
    if (e.path().extension() != ".toml" || e.path().string().ends_with(".geometry.toml")) continue;
    const Scene s = parse_scene_file(e.path().string(), {});
    const std::string text = resolved_scene_toml(s);
    EXPECT_NO_THROW(parse_scene_text(text, e.path().string() + " (resolved)", {})) << e.path();
    // Numbers as short as round-tripping allows (no 0.050000000000000003): each float with n
    // significant digits reads back exactly, and none with n - 1 digits would.
    const std::regex number(R"((?:^|[\s\[,=])([-+]?\d+\.\d+(?:e[-+]?\d+)?|[-+]?\d+e[-+]?\d+)(?=[\s,\]]|$))");
    for (std::sregex_iterator it(text.begin(), text.end(), number), end; it != end; ++it) {
      const std::string t = (*it)[1];
      const double v = std::stod(t);
      std::string mantissa = t.substr(0, t.find('e'));
      std::erase_if(mantissa, [](char c) { return !std::isdigit(static_cast<unsigned char>(c)); });
      mantissa.erase(0, std::min(mantissa.find_first_not_of('0'), mantissa.size()));
      while (mantissa.size() > 1 && mantissa.back() == '0') mantissa.pop_back();
      const int n = static_cast<int>(mantissa.size());
      if (n > 1) {
        EXPECT_NE(std::stod(fmt::format("{:.{}e}", v, n - 2)), v) << t << " could be shorter, in " << e.path();
      }
    }
    ++resolved;
  }
  EXPECT_GE(resolved, 22);
}

// ParaView's SPH interpolators (Plot Over Line on particles, the SPH volume interpolator)
// need `mass` and a smoothing length; without `mass` they give silently wrong values (77 MPa
// where the particles hold 4.3 MPa). Every shipped case writes both.
TEST(ShippedCases, WriteMassAndSmoothingLengthForParaViewsInterpolators) {
  int cases = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::source_path("cases"))) {
    if (e.path().extension() != ".toml" || e.path().string().ends_with(".geometry.toml")) continue;
    const auto& fields = parse_scene_file(e.path().string(), {}).output.fields;
    for (const char* f : {"mass", "smoothing_length"})
      EXPECT_NE(std::find(fields.begin(), fields.end(), f), fields.end()) << e.path() << " writes no " << f;
    ++cases;
  }
  EXPECT_GE(cases, 22);
  // The check fires on a scene that leaves them out.
  const std::string scene = test::read_text(test::source_path("cases/sod_1d.toml"));
  const auto lean = parse_scene_text(scene, "s.toml", {"output.fields=[\"density\"]"}).output.fields;
  EXPECT_EQ(std::find(lean.begin(), lean.end(), "mass"), lean.end());
}

// The shortest round trip keeps every double exactly, the awkward ones too, and leaves
// strings and comments alone.
TEST(ResolvedScene, NumbersAreTheShortestThatReadBackExactly) {
  const double awkward[] = {0.05, 0.1 + 0.2, 1.0 / 3.0, 2.0e-6, 6.02214076e23, 100.0, 1e-300, 4.0e-3 * 3.0};
  for (double v : awkward) {
    const Scene s = parse_scene_text(glass_box, "g.toml", {"scene.end_time=" + fmt::format("{:.17g}", v)});
    const std::string text = resolved_scene_toml(s);
    EXPECT_EQ(parse_scene_text(text, "r.toml", {}).info.end_time, v) << fmt::format("{:.17g}", v) << "\n" << text;
  }
  const Scene s = parse_scene_text(glass_box, "g.toml", {"scene.description=\"0.050000000000000003 stays\"",
                                                         "scene.end_time=0.05"});
  const std::string text = resolved_scene_toml(s);
  EXPECT_NE(text.find("end_time = 0.05\n"), std::string::npos) << text;
  EXPECT_NE(text.find("0.050000000000000003 stays"), std::string::npos) << text;
  EXPECT_NE(text.find("interval = 0.0"), std::string::npos) << text;  // a float stays a float
}

}  // namespace
}  // namespace bsph
