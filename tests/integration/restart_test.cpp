// A run continued from a checkpoint gives the same files, bit for bit, as the run that was
// never stopped: every snapshot, every CSV history, summary.json (but for the run's own cost).
// Each case runs to its end with checkpoint.interval a fraction of its end time, then a copy
// of its directory continues from the last checkpoint that run left. With every integrator
// on Sod 2D; the planar base case (inflow, outflow, wall load, switches) restarted in the
// Friedlander's positive phase and after it; a trap with mirror images, multimass foam and
// the put-back; the skew-gradient quiescent trap; a burning charge and the axisymmetric
// blast. bench/restart_runs.sh does the same for the 30 small scenes that use every piece.
// And the refusals: another build, a changed scene, a state that does not fit, a damaged file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "io/checkpoint_file.hpp"
#include "io/run_directory.hpp"
#include "io/scene_parser.hpp"
#include "support/command.hpp"
#include "support/integrators.hpp"
#include "support/run_files.hpp"
#include "support/temp_dir.hpp"

namespace bsph {
namespace {
namespace fs = std::filesystem;

struct RestartCase {
  std::string scene;
  std::vector<std::string> set;
  double fraction;  // checkpoint.interval over the end time
};

Scene with_checkpoints(const RestartCase& c) {
  const double end = parse_scene_file(test::source_path(c.scene), c.set).info.end_time;
  auto set = c.set;
  set.push_back(fmt::format("checkpoint.interval={:.17g}", c.fraction * end));
  return parse_scene_file(test::source_path(c.scene), set);
}

// Runs `scene` into dir/full, continues a copy of it (dir/again) from its checkpoint with the
// scene the checkpoint holds, as `blastsph run --restart DIR` does, and returns what differs
// between the two ("" nothing); `restarted` receives the restart's summary.
std::string restart_differences(const Scene& scene, const test::TempDir& dir, nlohmann::json* restarted = nullptr) {
  const fs::path full = dir / "full", again = dir / "again";
  fs::remove_all(full);
  fs::remove_all(again);
  run_scene(scene, {full, 2, false, false});
  fs::copy(full, again, fs::copy_options::recursive);
  const Checkpoint ck = read_checkpoint(again);
  EXPECT_GT(ck.header.step, 0);
  EXPECT_LT(ck.header.time, scene.info.end_time);
  RunOptions opt{again, 2, false, false};
  opt.restart = &ck;
  const auto summary = run_scene(parse_scene_text(ck.header.scene, ck.header.source), opt);
  EXPECT_EQ(summary["restarted_from"]["step"].get<long>(), ck.header.step);
  if (restarted) *restarted = summary;
  return test::run_differences(full, again);
}

// Sod 1D with a checkpoint at 0.11 s of its 0.2 s, and `more` overrides after.
Scene sod_1d_checkpointed(std::vector<std::string> more = {}) {
  more.insert(more.begin(), "checkpoint.interval=0.11");
  return parse_scene_file(test::source_path("cases/sod_1d.toml"), more);
}

class RestartWithEachIntegrator : public testing::TestWithParam<std::string> {};

TEST_P(RestartWithEachIntegrator, ContinuesSod2dBitForBit) {
  test::TempDir dir("restart");
  for (double fraction : {0.55, 0.29}) {
    const Scene scene = with_checkpoints(
        {"cases/sod_2d.toml", test::with_integrator({"resolution.spacing=0.02"}, GetParam()), fraction});
    EXPECT_EQ(restart_differences(scene, dir), "") << fraction;
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, RestartWithEachIntegrator, testing::Values("predictor_corrector", "leapfrog", "individual_steps"));

// Individual time steps where their bins spread and the limiter wakes particles (a hot core
// in quiet gas): the bins carry over.
TEST(Restart, ContinuesIndividualStepsOnSedovBitForBit) {
  test::TempDir dir("restart");
  const Scene scene = with_checkpoints(
      {"cases/stability/sedov_2d.toml", test::with_integrator({"resolution.spacing=0.02"}, "individual_steps"), 0.55});
  nlohmann::json s;
  EXPECT_EQ(restart_differences(scene, dir, &s), "");
  EXPECT_GT(s["time_bins"]["wakeups"].get<long>(), 0);
}

// Inflow, outflow, the wall's load and the switches (open faces take the global step);
// restarted at 0.25 ms, inside the Friedlander's positive phase (0.5 ms), and at 1.1 ms,
// after it, where the inflow holds the ambient state.
TEST(Restart, ContinuesThePlanarBaseCaseBitForBit) {
  test::TempDir dir("restart");
  for (const char* integrator : {"predictor_corrector", "leapfrog"}) {
    const std::vector<RestartCase> cases{
        {"cases/planar/unprotected_1d.toml",
         test::with_integrator({"resolution.spacing=8e-3", "scene.end_time=4.5e-4"}, integrator), 0.25e-3 / 4.5e-4},
        {"cases/planar/unprotected_1d.toml", test::with_integrator({"resolution.spacing=8e-3"}, integrator),
         1.1e-3 / 2e-3}};
    for (const auto& c : cases) {
      nlohmann::json s;
      EXPECT_EQ(restart_differences(with_checkpoints(c), dir, &s), "") << integrator << " " << c.fraction;
      EXPECT_TRUE(s.contains("wall_load") && s.contains("open_boundaries"));
    }
  }
}

// Mirror images, their put-back and the multimass foam in the trap, with the switches and
// an open face.
TEST(Restart, ContinuesTheFoamTrapBitForBit) {
  test::TempDir dir("restart");
  const Scene scene = with_checkpoints(
      {"cases/trap/aqueous_foam_trap.toml", {"resolution.spacing=1.2e-2", "scene.end_time=6e-4"}, 0.55});
  ASSERT_TRUE(scene.multimass.enabled);
  nlohmann::json s;
  EXPECT_EQ(restart_differences(scene, dir, &s), "");
  EXPECT_GT(s["obstacles"]["bounced"].get<long>(), 0);
}

// The skew-gradient walls, whose wall particles keep their last state between steps.
TEST(Restart, ContinuesTheSkewGradientQuiescentTrapBitForBit) {
  test::TempDir dir("restart");
  const Scene scene = with_checkpoints({"cases/trap/quiescent_trap.toml",
                                        {"resolution.spacing=8e-3", "scene.end_time=5e-4", "stillness.from=2.5e-4",
                                         "obstacles.treatment=skew_gradient"},
                                        0.55});
  EXPECT_EQ(restart_differences(scene, dir), "");
}

// A charge restarted while its detonation front runs through it (the slab, at 55 % of its
// run; its last particle is lit after the end),
// and the hemisphere in axisymmetric SPH with its gauges against Kingery-Bulmash.
TEST(Restart, ContinuesABurningChargeAndTheAxisymmetricBlastBitForBit) {
  test::TempDir dir("restart");
  nlohmann::json s;
  EXPECT_EQ(restart_differences(with_checkpoints({"cases/explosives/detonation_slab_1d.toml", {}, 0.55}), dir, &s), "");
  EXPECT_TRUE(s["burn"]["charges"][0]["burnt_at_s"].is_null()) << s["burn"];
  EXPECT_GT(s["burn"]["charges"][0]["burnt_fraction_end"].get<double>(), 0.5);
  EXPECT_EQ(restart_differences(with_checkpoints({"cases/explosives/free_air_hemisphere.toml",
                                                  {"resolution.spacing=2e-2", "scene.end_time=4e-4",
                                                   "output.interval=1e-4"},
                                                  0.55}),
                                dir, &s),
            "");
  EXPECT_TRUE(s.contains("blast"));
}

// The comparison sees a difference: a restart that continues with another CFL number
// (forced) changes the snapshots after the checkpoint, and summary.json.
TEST(Restart, TheComparisonSeesAChangedContinuation) {
  test::TempDir dir("restart");
  const fs::path full = dir / "full", again = dir / "again";
  run_scene(sod_1d_checkpointed(), {full, 2, false, false});
  fs::copy(full, again, fs::copy_options::recursive);
  const Checkpoint ck = read_checkpoint(again);
  RunOptions opt{again, 2, false, false};
  opt.restart = &ck;
  opt.force = true;
  run_scene(sod_1d_checkpointed({"time.cfl=0.2"}), opt);
  const std::string diff = test::run_differences(full, again);
  EXPECT_NE(diff.find("particles_00004.vtp"), std::string::npos) << diff;
  EXPECT_NE(diff.find("summary.json"), std::string::npos) << diff;
  EXPECT_EQ(diff.find("particles_00001.vtp"), std::string::npos) << diff;  // before the checkpoint
}

// Another build's checkpoint, or a changed scene, is refused with what differs, unless
// forced; a forced restart with a longer end time extends the run.
TEST(Restart, RefusesAnotherBuildOrAChangedSceneUnlessForced) {
  test::TempDir dir("restart");
  const Scene scene = sod_1d_checkpointed();
  run_scene(scene, {dir / "run", 2, false, false});
  Checkpoint ck = read_checkpoint(dir / "run");
  RunOptions opt{dir / "run", 2, false, false};
  opt.restart = &ck;

  const Scene extended = sod_1d_checkpointed({"scene.end_time=0.25"});
  try {
    run_scene(extended, opt);
    ADD_FAILURE() << "a changed scene was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("the scene differs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("end_time = 0.25"), std::string::npos) << e.what();
  }
  opt.force = true;
  const auto s = run_scene(extended, opt);
  EXPECT_EQ(s["status"], "completed");
  EXPECT_DOUBLE_EQ(s["time_reached"].get<double>(), 0.25);
  opt.force = false;

  CheckpointHeader other = ck.header;
  other.build = "blastsph 0.0 0000000000000000";
  write_checkpoint(dir / "run", other, ck.state);
  const Checkpoint foreign = read_checkpoint(dir / "run");
  opt.restart = &foreign;
  try {
    run_scene(scene, opt);
    ADD_FAILURE() << "another build's checkpoint was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("another build"), std::string::npos) << e.what();
  }
  opt.force = true;
  EXPECT_EQ(run_scene(scene, opt)["status"], "completed");
}

// A state that does not fit the scene (here: the switches' fields, which the checkpoint's
// scene did not have) is refused even when forced, and so are damaged files (the file ends
// with a hash of all before it); through the command line: exit 2, the message, and the
// run's files untouched.
TEST(Restart, RefusesAStateThatDoesNotFitOrADamagedFile) {
  test::TempDir dir("restart");
  const fs::path run = dir / "run";
  run_scene(sod_1d_checkpointed(), {run, 2, false, false});
  const Checkpoint ck = read_checkpoint(run);
  RunOptions opt{run, 2, false, false};
  opt.restart = &ck;
  opt.force = true;
  try {
    run_scene(sod_1d_checkpointed({"viscosity.switch=cullen_dehnen"}), opt);
    ADD_FAILURE() << "a state without the switches' fields was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("does not fit this scene"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("optional fields"), std::string::npos) << e.what();
  }

  const std::string summary = test::read_text((run / "summary.json").string());
  const std::string bytes = test::read_text(checkpoint_file(run).string());
  struct Damage {
    std::string content;
    const char* message;
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 3] ^= 0x10;
  const std::vector<Damage> damaged{{bytes.substr(0, bytes.size() / 2), "is damaged or cut short"},
                                    {flipped, "is damaged or cut short"},
                                    {bytes.substr(0, 30), "header is incomplete"},
                                    {"not a checkpoint at all\n", "is not a blastsph checkpoint"},
                                    {"", "is not a blastsph checkpoint"}};
  for (const Damage& d : damaged) {
    std::ofstream(checkpoint_file(run), std::ios::binary) << d.content;
    const auto r = test::run_command(std::string(BLASTSPH_BINARY) + " run -q --restart " + run.string() + " --force");
    EXPECT_EQ(r.code, 2) << d.message << "\n" << r.output;
    EXPECT_NE(r.output.find(d.message), std::string::npos) << r.output;
    EXPECT_EQ(test::read_text((run / "summary.json").string()), summary) << d.message;
  }
  // Every cut and every flipped byte, at 40 places through the file (the header's scene text
  // and sizes included), is refused before any of it is used.
  for (std::size_t k = 1; k <= 40; ++k) {
    const std::size_t at = k * (bytes.size() - 1) / 41;
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x01);
    for (const std::string& content : {bytes.substr(0, at), bad}) {
      std::ofstream(checkpoint_file(run), std::ios::binary) << content;
      EXPECT_THROW(read_checkpoint(run), CheckpointError) << "byte " << at << " of " << bytes.size();
    }
  }
  std::ofstream(checkpoint_file(run), std::ios::binary) << bytes;
  EXPECT_NO_THROW(read_checkpoint(run));
  fs::remove(checkpoint_file(run));
  const auto r = test::run_command(std::string(BLASTSPH_BINARY) + " run -q --restart " + run.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("has no checkpoint"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace bsph
