// The same scene and thread count give the same bits, and so do different thread counts
// (every pair sum is gathered by one thread in cell order); a run repeated from its
// scene.resolved.toml reproduces the original exactly. With both integrators; the leapfrog
// also on the planar base case, whose open faces exchange particles between its steps. And
// every instruction set's copy of the hot loops (sph/vector_isa.hpp) gives the same bits.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <cmath>

#include <fmt/format.h>

#include "io/run_directory.hpp"
#include "io/scene_parser.hpp"
#include "sph/vector_isa.hpp"
#include "support/integrators.hpp"
#include "support/temp_dir.hpp"

namespace bsph {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Determinism : public testing::TestWithParam<std::string> {};

TEST_P(Determinism, ThreadCountAndResolvedSceneGiveIdenticalSnapshots) {
  test::TempDir dir("det");
  const Scene scene =
      parse_scene_file(test::source_path("cases/sod_2d.toml"), test::with_integrator({"resolution.spacing=0.01"}, GetParam()));
  run_scene(scene, {dir / "t1", 1, false, false});
  run_scene(scene, {dir / "t2", 2, false, false});
  const Scene again = parse_scene_file((dir / "t2" / "scene.resolved.toml").string());
  run_scene(again, {dir / "re", 2, false, false});
  for (const char* f : {"particles_00000.vtp", "particles_00002.vtp", "particles_00004.vtp"}) {
    const std::string a = slurp(dir / "t1" / f);
    ASSERT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, slurp(dir / "t2" / f)) << f << ": 1 vs 2 threads";
    EXPECT_EQ(a, slurp(dir / "re" / f)) << f << ": rerun from scene.resolved.toml";
  }
  // The resolved scene is a fixed point: resolving it again changes nothing but the source line.
  const std::string r1 = slurp(dir / "t2" / "scene.resolved.toml"), r2 = slurp(dir / "re" / "scene.resolved.toml");
  EXPECT_EQ(r1.substr(r1.find("[conductivity]")), r2.substr(r2.find("[conductivity]")));
}

// Individual time steps on the one case of the suite where their bins spread (a hot core in
// quiet gas), with wake-ups: the limiter's order-free maximum must give the same bits.
TEST(Determinism, IndividualStepsGiveIdenticalSnapshotsOnAnyThreadCount) {
  test::TempDir dir("det");
  const Scene scene = parse_scene_file(test::source_path("cases/stability/sedov_2d.toml"),
                                       test::with_integrator({"resolution.spacing=0.02"}, "individual_steps"));
  const auto s1 = run_scene(scene, {dir / "t1", 1, false, false});
  const auto s2 = run_scene(scene, {dir / "t2", 2, false, false});
  ASSERT_GT(s1["time_bins"]["wakeups"].get<long>(), 0);
  EXPECT_EQ(s1["time_bins"], s2["time_bins"]);
  for (const char* f : {"particles_00001.vtp", "particles_00004.vtp"}) {
    const std::string a = slurp(dir / "t1" / f);
    ASSERT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, slurp(dir / "t2" / f)) << f << ": 1 vs 2 threads";
  }
}

TEST_P(Determinism, OpenFacesGiveIdenticalSnapshotsOnAnyThreadCount) {
  test::TempDir dir("det");
  const Scene scene = parse_scene_file(test::source_path("cases/planar/unprotected.toml"),
                                       {"resolution.spacing=1.2e-2", "scene.end_time=3e-4", "output.interval=1.5e-4",
                                        "time.integrator=\"" + GetParam() + "\""});
  run_scene(scene, {dir / "t1", 1, false, false});
  run_scene(scene, {dir / "t2", 2, false, false});
  for (const char* f : {"particles_00001.vtp", "particles_00002.vtp"}) {
    const std::string a = slurp(dir / "t1" / f);
    ASSERT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, slurp(dir / "t2" / f)) << f << ": 1 vs 2 threads";
  }
}

// The trap with its foam: obstacle images and their put-back, the multimass correction, the
// switches and an open face, 1 against 2 threads; summary.json's obstacle counts and firsts
// too (the first particle found inside is the lowest id, not the first thread's).
TEST(Determinism, TrapWithFoamGivesIdenticalSnapshotsAndObstacleCounts) {
  test::TempDir dir("det");
  const Scene scene = parse_scene_file(test::source_path("cases/trap/aqueous_foam_trap.toml"),
                                       {"resolution.spacing=1.2e-2", "scene.end_time=6e-4", "output.interval=3e-4"});
  ASSERT_TRUE(scene.multimass.enabled);
  const auto s1 = run_scene(scene, {dir / "t1", 1, false, false});
  const auto s2 = run_scene(scene, {dir / "t2", 2, false, false});
  ASSERT_GT(s1["obstacles"]["bounced"].get<long>(), 0);  // there is a first bounce to agree on
  EXPECT_EQ(s1["obstacles"], s2["obstacles"]);
  EXPECT_EQ(s1["conservation"], s2["conservation"]);
  for (const char* f : {"particles_00001.vtp", "particles_00002.vtp"}) {
    const std::string a = slurp(dir / "t1" / f);
    ASSERT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == slurp(dir / "t2" / f)) << f << ": 1 vs 2 threads";
  }
}

// The AVX2 and AVX-512 copies only widen vectors: no FMA, no reordered sum. On the trap
// (obstacle images, multimass correction, switches, an open face) and on Sod 1D, each copy the
// CPU has against the baseline. A density one ulp off in the baseline's scene changes the
// snapshots, so the comparison sees a difference of that size.
TEST(Determinism, EveryVectorIsaGivesIdenticalSnapshots) {
  if (!BSPH_ISA_DISPATCH) GTEST_SKIP() << "a build for the host CPU has one copy of the hot loops";
  test::TempDir dir("isa");
  struct Case {
    const char* scene;
    std::vector<std::string> set;
    const char* snapshot;
  };
  const std::vector<Case> cases{
      {"cases/trap/aqueous_foam_trap.toml", {"resolution.spacing=8e-3", "scene.end_time=2e-4", "output.interval=1e-4"},
       "particles_00002.vtp"},
      {"cases/sod_1d.toml", {}, "particles_00004.vtp"}};
  int compared = 0;
  for (const Case& c : cases) {
    const Scene scene = parse_scene_file(test::source_path(c.scene), c.set);
    const std::string name = std::filesystem::path(c.scene).stem().string();
    choose_vector_isa(VectorIsa::baseline);
    run_scene(scene, {dir / (name + "_baseline"), 2, false, false});
    const std::string base = slurp(dir / (name + "_baseline") / c.snapshot);
    ASSERT_FALSE(base.empty()) << c.scene;
    for (const VectorIsa isa : {VectorIsa::avx2, VectorIsa::avx512}) {
      if (!cpu_has(isa)) continue;
      choose_vector_isa(isa);
      const std::string out = name + "_" + std::string(vector_isa_name(isa));
      const auto summary = run_scene(scene, {dir / out, 2, false, false});
      EXPECT_EQ(summary["vector_isa"], vector_isa_name(isa));
      // EXPECT_TRUE, not EXPECT_EQ: a failure names the case instead of printing two snapshots.
      EXPECT_TRUE(base == slurp(dir / out / c.snapshot)) << c.scene << ": " << vector_isa_name(isa) << " vs baseline";
      ++compared;
    }
    choose_vector_isa(VectorIsa::baseline);
    const Scene seen = parse_scene_file(test::source_path(c.scene));
    std::vector<std::string> nudged = c.set;
    const double rho = seen.regions.at(0).density;
    nudged.push_back(fmt::format("region[0].density={:.17g}", std::nextafter(rho, 2.0 * rho)));
    run_scene(parse_scene_file(test::source_path(c.scene), nudged), {dir / (name + "_ulp"), 2, false, false});
    EXPECT_TRUE(base != slurp(dir / (name + "_ulp") / c.snapshot)) << c.scene << ": one ulp of density";
  }
  choose_vector_isa(std::nullopt);
  if (compared == 0) GTEST_SKIP() << "this CPU has neither AVX2 nor AVX-512: only the baseline copy runs";
}

// Output times do not shorten the steps: the planar base case runs the same steps with no
// snapshots between its ends, with one every 2.5e-4 s and with one every 1e-4 s, and its
// wall load, gauges and summary are the same bits (before, steps were cut to land on output
// times, and the trap's f_max moved by 1.6 % with the interval). A snapshot inside a step
// is the state between the step's ends (tests/sph/state_between_steps_test.cpp; its accuracy
// against runs that end at the output time: docs/decisions.md, "Snapshots between steps").
TEST(Determinism, OutputIntervalLeavesTheRunAsItIs) {
  test::TempDir dir("det");
  auto run = [&](const std::string& name, const std::vector<std::string>& o) {
    run_scene(parse_scene_file(test::source_path("cases/planar/unprotected_1d.toml"), o), {dir / name, 0, false, false});
    return dir / name;
  };
  const auto none = run("none", {"resolution.spacing=8e-3", "output.interval=0"});
  for (const char* interval : {"2.5e-4", "1e-4"}) {
    const auto with = run(std::string("every_") + interval, {"resolution.spacing=8e-3", std::string("output.interval=") + interval});
    for (const char* f : {"wall_load.csv", "gauges.csv"}) EXPECT_EQ(slurp(none / f), slurp(with / f)) << f << ", " << interval;
    auto steps = [](const std::filesystem::path& d) {
      const auto j = nlohmann::json::parse(slurp(d / "summary.json"));
      return std::pair{j["steps"].get<long>(), j["conservation"]["energy"]["final"].get<double>()};
    };
    EXPECT_EQ(steps(none), steps(with)) << interval;
  }
}

TEST(VectorIsa, NamesRoundTripAndUnknownNamesAreRefused) {
  for (const VectorIsa isa : {VectorIsa::baseline, VectorIsa::avx2, VectorIsa::avx512})
    EXPECT_EQ(vector_isa_named(vector_isa_name(isa)), isa);
  EXPECT_THROW(vector_isa_named("sse9"), std::invalid_argument);
  EXPECT_TRUE(cpu_has(VectorIsa::baseline));
  if (!BSPH_ISA_DISPATCH) GTEST_SKIP() << "a build for the host CPU has one copy of the hot loops";
  choose_vector_isa(VectorIsa::baseline);
  EXPECT_EQ(vector_isa(), VectorIsa::baseline);
  choose_vector_isa(std::nullopt);
  EXPECT_EQ(vector_isa(), cpu_has(VectorIsa::avx512) ? VectorIsa::avx512
                          : cpu_has(VectorIsa::avx2) ? VectorIsa::avx2
                                                     : VectorIsa::baseline);
}

INSTANTIATE_TEST_SUITE_P(Integrators, Determinism, testing::Values("predictor_corrector", "leapfrog"));

}  // namespace
}  // namespace bsph
