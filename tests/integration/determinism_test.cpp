// The same scene and thread count give the same bits, and so do different thread counts
// (every pair sum is gathered by one thread in cell order); a run repeated from its
// scene.resolved.toml reproduces the original exactly. With both integrators; the leapfrog
// also on the planar base case, whose open faces exchange particles between its steps.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/run_directory.hpp"
#include "io/scene_parser.hpp"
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

INSTANTIATE_TEST_SUITE_P(Integrators, Determinism, testing::Values("predictor_corrector", "leapfrog"));

}  // namespace
}  // namespace bsph
