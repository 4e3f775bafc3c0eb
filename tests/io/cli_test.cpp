// The command line as a user meets it: exit codes, messages on stderr, and no output
// directory left behind by a rejected scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "io/progress_reporter.hpp"
#include "sph/vector_isa.hpp"
#include "support/command.hpp"
#include "support/run_files.hpp"
#include "support/scene_run.hpp"
#include "support/temp_dir.hpp"

namespace bsph {
namespace {

test::CommandResult run(const std::string& args) { return test::run_command(std::string(BLASTSPH_BINARY) + " " + args); }

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(Cli, HelpExplainsEveryOption) {
  const auto top = run("--help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.output.find("run"), std::string::npos);
  EXPECT_NE(top.output.find("check"), std::string::npos);
  const auto r = run("run --help");
  EXPECT_EQ(r.code, 0);
  for (const char* opt : {"--out", "--set", "--threads", "--overwrite", "--quiet", "--vector-isa"})
    EXPECT_NE(r.output.find(opt), std::string::npos) << opt;
}

TEST(Cli, UnknownOptionIsBadInput) { EXPECT_EQ(run("run --frobnicate x.toml").code, 2); }

TEST(Cli, CheckAcceptsTheShippedCases) {
  int checked = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::source_path("cases"))) {
    // Geometry descriptions (*.geometry.toml) are blastsph-geometry's input, not scenes;
    // checking a scene with [obstacles] runs the tool on its geometry.
    if (e.path().extension() != ".toml" || e.path().string().ends_with(".geometry.toml")) continue;
    const auto r = run("check " + e.path().string());
    EXPECT_EQ(r.code, 0) << e.path() << "\n" << r.output;
    EXPECT_NE(r.output.find("is valid"), std::string::npos) << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 22);
}

// Bad obstacle geometry is bad input: exit code 2, the geometry file's line and the
// offending polygon and vertex in the message, and no run directory.
TEST(Cli, BadObstacleGeometryExitsWithTwoAndCreatesNothing) {
  test::TempDir dir("cli");
  write(dir / "bad.geometry.toml", "[[polygon]]\nname = \"bow\"\nvertices = [[0.5, 0.02], [0.6, 0.08], [0.6, 0.02], [0.5, 0.08]]\n");
  std::string scene = test::read_text(test::source_path("cases/trap/quiescent_trap.toml"));
  scene.replace(scene.find("geometry = \"shock_trap.geometry.toml\""), 37, "geometry = \"bad.geometry.toml\"");
  write(dir / "scene.toml", scene);
  const auto out = dir / "never";
  const auto r = run("run " + (dir / "scene.toml").string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("obstacles.geometry"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bad.geometry.toml:1:1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'bow'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(run("check " + (dir / "scene.toml").string()).code, 2);
}

TEST(Cli, BadSceneExitsWithTwoAndCreatesNothing) {
  test::TempDir dir("cli");
  const auto scene = dir / "bad.toml";
  write(scene, "[scene]\nname = \"x\"\ndimension = 1\nend_time = -1\n");
  const auto out = dir / "never";
  const auto r = run("run " + scene.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.toml:4:12: scene.end_time: expected a number > 0"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(run("check " + scene.string()).code, 2);
  EXPECT_EQ(run("run " + (dir / "missing.toml").string()).code, 2);
}

TEST(Cli, BadOverrideExitsWithTwo) {
  test::TempDir dir("cli");
  const auto out = dir / "never";
  const auto r = run("run " + test::source_path("cases/sod_1d.toml") + " --out " + out.string() +
                     " --set region[1].density=-0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--set region[1].density=-0.1: region[1].density: expected a number > 0"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, AbsurdSpacingExitsWithTwoBeforeAllocating) {
  test::TempDir dir("cli");
  const auto out = dir / "never";
  const auto r = run("run " + test::source_path("cases/sod_2d.toml") + " --out " + out.string() +
                     " --set resolution.spacing=1e-9");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("resolution.spacing: this spacing fills the domain with about"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto missing = run("check " + (dir / "missing.toml").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("missing.toml: cannot open: No such file or directory\n"), std::string::npos) << missing.output;
}

using test::first_broken_file;
std::string slurp(const std::filesystem::path& p) { return test::read_text(p.string()); }

TEST(Cli, TheCompletenessCheckFindsACutSnapshotAndATemporary) {
  test::TempDir dir("cli");
  const auto out = dir / "run";
  const auto r = run("run -q " + test::source_path("cases/sod_1d.toml") + " --out " + out.string() +
                     " --set scene.end_time=0.01 --set output.interval=0.005");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(first_broken_file(out), "");
  const std::string whole = slurp(out / "particles_00001.vtp");
  std::ofstream(out / "particles_00001.vtp", std::ios::binary) << whole.substr(0, whole.size() / 2);
  EXPECT_EQ(first_broken_file(out), "particles_00001.vtp");
  std::ofstream(out / "particles_00001.vtp", std::ios::binary) << whole;
  std::ofstream(out / "summary.json.tmp.1") << "{";
  EXPECT_EQ(first_broken_file(out), "summary.json.tmp.1");
}

// A write that fails (here: each file above a size limit, RLIMIT_FSIZE, from the scene's first
// small files to its later snapshots) stops the run with exit 1 and the file named, and
// leaves only complete files, the .pvd listing only snapshots that are whole. The same run on
// a full tmpfs gives "No space left on device" (docs/output.md).
TEST(Cli, AWriteThatFailsStopsTheRunAndLeavesOnlyCompleteFiles) {
  test::TempDir dir("cli");
  int failed_runs = 0;
  // The snapshots grow from 49 to 174 KiB (zlib), so the limits stop the run at its first
  // files, at its first snapshots and at later ones.
  for (int kib : {1, 6, 24, 100, 165, 168, 171, 173}) {
    const int blocks = 2 * kib;  // sh's ulimit -f counts 512-byte blocks
    const auto out = dir / ("run_" + std::to_string(kib));
    // The shell ignores SIGXFSZ, so that the write past the limit fails with EFBIG.
    const auto [code, output] = test::run_command(
        "sh -c \"ulimit -f " + std::to_string(blocks) + "; trap '' XFSZ; exec " + BLASTSPH_BINARY + " run -q " +
        test::source_path("cases/sod_2d.toml") + " --out " + out.string() + " --set output.interval=0.02\"");
    ASSERT_NE(code, -1) << kib << " KiB: " << output;
    if (std::filesystem::exists(out)) {
      EXPECT_EQ(first_broken_file(out), "") << kib << " KiB";
    }
    if (code == 0) continue;  // every file fitted
    EXPECT_EQ(code, 1) << kib << " KiB: " << output;
    EXPECT_NE(output.find(": File too large"), std::string::npos) << kib << " KiB: " << output;
    EXPECT_NE(output.find("blastsph: error: cannot write " + out.string()), std::string::npos) << output;
    ++failed_runs;
  }
  EXPECT_GE(failed_runs, 6);
}

// SIGINT, SIGTERM and SIGHUP stop a run after its current step: exit code 128 + the signal,
// the state reached kept as the last snapshot (listed in the .pvd), summary.json with status
// "interrupted" and where it stopped. A second signal ends it at once, still leaving only
// whole files.
TEST(Cli, ASignalStopsTheRunAfterAStepAndKeepsItsState) {
  test::TempDir dir("cli");
  struct Case {
    const char* signal;
    int code;
    int signals;
  };
  for (const Case c : {Case{"TERM", 143, 1}, Case{"INT", 130, 1}, Case{"HUP", 129, 1}, Case{"TERM", 143, 2}}) {
    const auto out = dir / (std::string(c.signal) + std::to_string(c.signals));
    // sod_2d at 2.5e-3 m runs for several seconds here; the signal comes after one.
    const std::string kill = c.signals == 1 ? std::string("kill -") + c.signal + " $pid"
                                            : std::string("kill -") + c.signal + " $pid; sleep 0.02; kill -" + c.signal + " $pid";
    const std::string output =
        test::run_command("sh -c '" + std::string(BLASTSPH_BINARY) + " run -q " + test::source_path("cases/sod_2d.toml") +
                          " --out " + out.string() + " --set resolution.spacing=0.0025 & pid=$!; sleep 1; " + kill +
                          "; wait $pid; echo exit=$?'")
            .output;
    EXPECT_NE(output.find("exit=" + std::to_string(c.code)), std::string::npos) << c.signal << "\n" << output;
    EXPECT_EQ(first_broken_file(out), "") << c.signal;
    if (c.signals == 2) continue;  // stopped at once: whatever was whole stays
    EXPECT_NE(output.find(std::string("SIG") + c.signal + " stopped the run after step"), std::string::npos) << output;
    const std::string summary = slurp(out / "summary.json");
    EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
    const std::regex reached("\"time_reached\": ([0-9.e+-]+)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(summary, m, reached)) << summary;
    const double t = std::stod(m[1].str());
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 0.2);  // before the end time
    // The last snapshot is the state at the time reached.
    const std::string pvd = slurp(out / "particles.pvd");
    const std::regex last("timestep=\"([0-9.e+-]+)\" group=\"\" part=\"0\" file=\"[^\"]+\"/>\n  </Collection>");
    ASSERT_TRUE(std::regex_search(pvd, m, last)) << pvd;
    EXPECT_DOUBLE_EQ(std::stod(m[1].str()), t);
    // How to go on, and the checkpoint it names.
    EXPECT_NE(output.find("continue it with: blastsph run --restart " + out.string()), std::string::npos) << output;
    EXPECT_NE(summary.find("\"continue\": \"blastsph run --restart " + out.string()), std::string::npos) << summary;
    EXPECT_TRUE(std::filesystem::exists(out / "checkpoint" / "state.bin"));
  }
}

// A run killed outright (SIGKILL: no handler, no last checkpoint) at any moment, a checkpoint
// being written included, continues from the last whole checkpoint it left, and its files end
// as the uninterrupted run's, bit for bit (what it wrote past that checkpoint is written again).
TEST(Cli, ARunKilledAtAnyMomentContinuesFromItsLastCheckpoint) {
  test::TempDir dir("cli");
  const std::string scene =
      test::source_path("cases/sod_2d.toml") + " --set resolution.spacing=0.0025 --set checkpoint.interval=0.005";
  const auto whole = run("run -q " + scene + " --out " + (dir / "whole").string());
  ASSERT_EQ(whole.code, 0) << whole.output;
  int continued = 0;
  for (const char* delay : {"0.9", "1.7", "2.6", "3.4"}) {
    const auto out = dir / (std::string("killed_") + delay);
    const std::string killed =
        test::run_command("sh -c '" + std::string(BLASTSPH_BINARY) + " run -q " + scene + " --out " + out.string() +
                          " & pid=$!; sleep " + delay + "; kill -KILL $pid; wait $pid; echo exit=$?'")
            .output;
    if (killed.find("exit=137") == std::string::npos) continue;  // it had finished
    if (!std::filesystem::exists(out / "checkpoint" / "state.bin")) continue;  // killed before the first
    const auto again = run("run -q --restart " + out.string());
    ASSERT_EQ(again.code, 0) << delay << " s\n" << again.output;
    EXPECT_EQ(test::run_differences(dir / "whole", out), "") << delay << " s";
    ++continued;
  }
  EXPECT_GE(continued, 2);
}

// A checkpoint that cannot be written stops the run like any failed write, and the one before
// it stays whole: sod_2d's checkpoint is 1.2 MB, its snapshots at most 178 KiB, so under a
// 400 KiB limit the snapshots are written and the checkpoint is not. The run with the earlier
// checkpoint is extended (--force, a later end time) under that limit.
TEST(Cli, ACheckpointThatCannotBeWrittenLeavesTheLastOneWhole) {
  test::TempDir dir("cli");
  const auto out = dir / "run";
  const std::string scene = test::source_path("cases/sod_2d.toml") + " --set checkpoint.interval=0.05";
  const auto r = run("run -q " + scene + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string saved = slurp(out / "checkpoint" / "state.bin");
  ASSERT_GT(saved.size(), 400u * 1024u);
  const auto [code, output] = test::run_command("sh -c \"ulimit -f 800; trap '' XFSZ; exec " + std::string(BLASTSPH_BINARY) +
                                                " run -q " + scene + " --set scene.end_time=0.3 --restart " +
                                                out.string() + " --force\"");
  EXPECT_EQ(code, 1) << output;
  EXPECT_NE(output.find("cannot write " + (out / "checkpoint" / "state.bin").string() + ": File too large"),
            std::string::npos)
      << output;
  EXPECT_TRUE(slurp(out / "checkpoint" / "state.bin") == saved);
  for (const auto& e : std::filesystem::directory_iterator(out / "checkpoint"))
    EXPECT_EQ(e.path().filename(), "state.bin");
  EXPECT_EQ(first_broken_file(out), "");
}

// A study a signal stops keeps the rows it has: study.csv lists the interrupted run, whose
// directory holds its checkpoint.
TEST(Cli, AStudyStoppedByASignalKeepsItsTable) {
  test::TempDir dir("cli");
  const auto out = dir / "study";
  const std::string output =
      test::run_command("sh -c '" + std::string(BLASTSPH_BINARY) + " study -q " + test::source_path("cases/sod_2d.toml") +
                        " --resolutions 0.0025,0.002 --out " + out.string() +
                        " & pid=$!; sleep 1.5; kill -TERM $pid; wait $pid; echo exit=$?'")
          .output;
  EXPECT_NE(output.find("exit=143"), std::string::npos) << output;
  EXPECT_NE(output.find("study.csv holds the rows so far"), std::string::npos) << output;
  const std::string csv = slurp(out / "study.csv");
  EXPECT_NE(csv.find("base,0.0025,interrupted"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("0.002,"), std::string::npos) << csv;  // not started
  EXPECT_TRUE(std::filesystem::exists(out / "base" / "dx_0.0025" / "checkpoint" / "state.bin"));
}

// A run a signal stopped, continued with --restart, ends with the files of the run that was
// never stopped, bit for bit: the snapshot the stop added is replaced by the series' own.
TEST(Cli, ARunStoppedByASignalContinuesBitForBit) {
  test::TempDir dir("cli");
  const std::string scene = test::source_path("cases/sod_2d.toml") + " --set resolution.spacing=0.0025";
  const auto whole = run("run -q " + scene + " --out " + (dir / "whole").string());
  ASSERT_EQ(whole.code, 0) << whole.output;
  const auto out = dir / "stopped";
  const std::string stopped =
      test::run_command("sh -c '" + std::string(BLASTSPH_BINARY) + " run -q " + scene + " --out " + out.string() +
                        " & pid=$!; sleep 1.5; kill -TERM $pid; wait $pid; echo exit=$?'")
          .output;
  ASSERT_NE(stopped.find("exit=143"), std::string::npos) << stopped;
  const auto again = run("run --restart " + out.string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("continuing from " + (out / "checkpoint" / "state.bin").string()), std::string::npos)
      << again.output;
  EXPECT_EQ(test::run_differences(dir / "whole", out), "");
  // With the scene file named again it is the same restart; an option that changes it is refused.
  const auto changed = run("run -q " + scene + " --set time.cfl=0.2 --restart " + out.string());
  EXPECT_EQ(changed.code, 2) << changed.output;
  EXPECT_NE(changed.output.find("the scene differs"), std::string::npos) << changed.output;
  EXPECT_NE(changed.output.find("cfl = 0.2"), std::string::npos) << changed.output;
}

// --version and summary.json name the commit the binary was built from: the checkout's HEAD
// at build time (this test runs right after the build, so it is HEAD now), or "unknown"
// outside a git checkout; the summary also says when, where and by which command line.
TEST(Cli, VersionAndProvenanceNameTheBuildAndTheRun) {
  const auto head = test::run_command("git -C " + test::source_path("") + " rev-parse HEAD");
  const std::string expected = head.code == 0 ? head.output.substr(0, 40) : "unknown";
  const auto v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.output.rfind("blastsph " + std::string(BLASTSPH_VERSION) + " (commit " + expected.substr(0, 12), 0), 0u)
      << v.output << " against the checkout's " << expected << " (a binary built before the last commit: rebuild)";
  test::TempDir dir("cli");
  const auto out = dir / "run";
  const auto r = run("run -q " + test::source_path("cases/sod_1d.toml") + " --out " + out.string() +
                     " --set scene.end_time=0.01 --set 'scene.description=\"it'\\''s\"'");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = nlohmann::json::parse(test::read_text((out / "summary.json").string()));
  const auto& p = s["provenance"];
  std::string commit = p["commit"].get<std::string>();
  if (commit.ends_with("-dirty")) commit.resize(commit.size() - 6);
  EXPECT_EQ(commit, expected);
  EXPECT_EQ(p["version"], BLASTSPH_VERSION);
  EXPECT_FALSE(p["build_type"].get<std::string>().empty());
  EXPECT_FALSE(p["compiler"].get<std::string>().empty());
  EXPECT_FALSE(p["host"].get<std::string>().empty());
  EXPECT_TRUE(std::regex_match(p["date_utc"].get<std::string>(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")))
      << p["date_utc"];
  // The command line pastes back: the quoted override comes back as the shell took it.
  const std::string line = p["command_line"].get<std::string>();
  EXPECT_NE(line.find(" run -q " + test::source_path("cases/sod_1d.toml")), std::string::npos) << line;
  EXPECT_NE(line.find("'scene.description=\"it'\\''s\"'"), std::string::npos) << line;
}

// On an 80-column terminal the progress bar is redrawn in place: every redraw starts with a
// carriage return and is at most 79 columns wide, and all of them share one line. Without the
// fit the line was 124 columns, and the terminal wrapped each redraw onto new lines.
TEST(Cli, ProgressBarFitsAnEightyColumnTerminal) {
  EXPECT_LE(progress_line(0.5, std::string(200, 'x'), 80).size(), 79u);
  EXPECT_GT(progress_line(0.5, std::string(200, 'x'), 200).size(), 79u);  // the case the fit prevents
  EXPECT_EQ(progress_line(1.0, "t", 80), "[########################] 100%  t");
  test::TempDir dir("cli");
  const auto r = test::run_in_terminal(std::string(BLASTSPH_BINARY) + " run " + test::source_path("cases/sod_2d.toml") +
                                           " --out " + (dir / "run").string() + " --set output.interval=0",
                                       80);
  ASSERT_EQ(r.code, 0) << r.output;
  // The progress line: from the first redraw to the newline that ends it.
  const auto from = r.output.find("\r[");
  ASSERT_NE(from, std::string::npos) << r.output;
  const auto to = r.output.find("\r\n", from + 1);
  ASSERT_NE(to, std::string::npos);
  const std::string progress = r.output.substr(from, to - from);
  EXPECT_EQ(progress.find('\n'), std::string::npos);
  int redraws = 0;
  for (std::size_t at = 0; (at = progress.find('\r', at)) != std::string::npos; ++at) {
    auto end = progress.find('\r', at + 1);
    std::string one = progress.substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1);
    if (const auto k = one.find("\x1b[K"); k != std::string::npos) one.erase(k);
    EXPECT_LE(one.size(), 79u) << one;
    EXPECT_EQ(one.rfind("[", 0), 0u) << one;
    ++redraws;
  }
  EXPECT_GE(redraws, 2) << progress;
  RecordProperty("redraws", redraws);
}

// An instruction set that is not one of the names is bad input, and so is one this CPU lacks
// (shown where the CPU lacks one); nothing is written either way.
TEST(Cli, UnknownOrMissingVectorIsaExitsWithTwo) {
  test::TempDir dir("cli");
  const auto out = dir / "never";
  const std::string scene = test::source_path("cases/sod_1d.toml");
  const auto r = run("run " + scene + " --out " + out.string() + " --vector-isa sse9");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--vector-isa: sse9 not in {auto,baseline,avx2,avx512}"), std::string::npos) << r.output;
  for (const char* isa : {"avx2", "avx512"}) {
    if (cpu_has(vector_isa_named(isa))) continue;
    const auto m = run("run " + scene + " --out " + out.string() + " --vector-isa " + isa);
    EXPECT_EQ(m.code, 2) << isa;
    EXPECT_NE(m.output.find("this CPU does not have"), std::string::npos) << m.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, RunWritesItsDirectoryAndRefusesToOverwriteIt) {
  test::TempDir dir("cli");
  const auto out = dir / "sod";
  const std::string args = "run " + test::source_path("cases/sod_1d.toml") + " --out " + out.string() +
                           " --set resolution.spacing=0.01";
  const auto r = run(args);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("L1 errors"), std::string::npos) << r.output;
  // Quiet means quiet: the same run with -q prints nothing, and -q keeps warnings.
  const auto q = run("run -q " + test::source_path("cases/sod_1d.toml") + " --out " + (dir / "quiet").string() +
                     " --set resolution.spacing=0.01");
  EXPECT_EQ(q.code, 0);
  EXPECT_EQ(q.output, "");
  const auto warned = run("run -q " + test::source_path("cases/stability/sedov_2d.toml") + " --out " +
                          (dir / "warned").string() + " --set scene.end_time=1e-4 --set conductivity.switch=sphenix " +
                          "--set conductivity.decay=0.3");
  EXPECT_EQ(warned.code, 0) << warned.output;
  EXPECT_NE(warned.output.find("warning: conductivity.decay is not used"), std::string::npos) << warned.output;
  EXPECT_NE(r.output.find((out / "particles.pvd").string()), std::string::npos) << r.output;
  for (const char* f : {"particles.pvd", "particles_00000.vtp", "summary.json", "scene.resolved.toml", "reference.csv"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  write(out / "my_notes.txt", "keep me");
  const auto again = run(args);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  const auto forced = run(args + " --overwrite");
  EXPECT_EQ(forced.code, 0) << forced.output;
  EXPECT_TRUE(std::filesystem::exists(out / "my_notes.txt"));  // only the run's own files are replaced
  for (const auto& e : std::filesystem::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << "leftover temporary " << e.path();
}

// `blastsph reference`: a 1D scene on the finite-volume grid writes what a run writes (the
// same summary tables and CSVs, plus profiles.csv at the output times) and, like a run,
// refuses to overwrite without --overwrite; a scene the grid cannot solve (2D, two
// materials) is bad input that names the reason and creates nothing.
TEST(Cli, ReferenceWritesARunsFilesAndRefusesWhatAGridCannotSolve) {
  test::TempDir dir("cli");
  const auto out = dir / "reference";
  const std::string args =
      "reference " + test::source_path("cases/planar/unprotected_1d.toml") + " --out " + out.string() + " --cells 400";
  const auto r = run(args);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("400 cells"), std::string::npos) << r.output;
  for (const char* f : {"summary.json", "scene.resolved.toml", "profiles.csv", "gauges.csv", "wall_load.csv"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  const auto summary = nlohmann::json::parse(test::read_text((out / "summary.json").string()));
  EXPECT_EQ(summary["kind"], "finite_volume_reference");
  EXPECT_EQ(summary["cells"], 400);
  for (const char* key : {"conservation", "gauges", "wall_load"}) EXPECT_TRUE(summary.contains(key)) << key;
  // One profile at t = 0 and one per output interval (2.5e-4 s to 2 ms), 400 cells each.
  const std::string profiles = test::read_text((out / "profiles.csv").string());
  EXPECT_EQ(std::count(profiles.begin(), profiles.end(), '\n'), 1 + 9 * 400);
  const auto again = run(args);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(run(args + " --overwrite").code, 0);

  const auto two_d = dir / "two_d";
  const auto r2 = run("reference " + test::source_path("cases/sod_2d.toml") + " --out " + two_d.string());
  EXPECT_EQ(r2.code, 2) << r2.output;
  EXPECT_NE(r2.output.find("it is 2D"), std::string::npos) << r2.output;
  EXPECT_FALSE(std::filesystem::exists(two_d));
  const auto mixed = dir / "mixed";
  const auto r3 = run("reference " + test::source_path("cases/materials/air_polystyrene_tube.toml") + " --out " +
                      mixed.string());
  EXPECT_EQ(r3.code, 2) << r3.output;
  EXPECT_NE(r3.output.find("two materials"), std::string::npos) << r3.output;
  EXPECT_FALSE(std::filesystem::exists(mixed));
}

}  // namespace
}  // namespace bsph
