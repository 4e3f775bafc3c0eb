// blastsph command line: run, study, check, reference. Exit codes: 0 done, 1 internal or I/O
// error, 2 bad input (scene, options, output directory), 3 the run went unstable, 128 + the
// signal's number when SIGINT, SIGTERM or SIGHUP stopped it (130, 143, 129).
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/malloc_tuning.hpp"
#include "app/stop_signals.hpp"
#include "io/build_info.hpp"
#include "io/obstacle_loader.hpp"
#include "io/provenance.hpp"
#include "io/reference_run.hpp"
#include "io/run_directory.hpp"
#include "io/scene_parser.hpp"
#include "io/study.hpp"
#include "sim/driver.hpp"
#include "sim/simulation.hpp"
#include "sph/vector_isa.hpp"

namespace {

constexpr int exit_bad_input = 2;
constexpr int exit_unstable = 3;

// A run a signal stopped: what it kept, and the exit code 128 + the signal's number.
int report_stopped(const bsph::StoppedRun& e, const std::filesystem::path& out) {
  fmt::print(stderr,
             "blastsph: {} stopped the run after step {} at t = {:.6g} s; its state there is the last snapshot of {} "
             "and the checkpoint {}, and {} has status \"interrupted\"\n"
             "blastsph: continue it with: blastsph run --restart {}\n",
             bsph::signal_name(e.signal), e.step, e.time, (out / "particles.pvd").string(), e.checkpoint.string(),
             (out / "summary.json").string(), out.string());
  return 128 + e.signal;
}

void print_scene_error(const bsph::SceneError& e) {
  for (const auto& issue : e.issues()) fmt::print(stderr, "{}\n", issue.str());
  fmt::print(stderr, "blastsph: the scene has {} problem{}; nothing was run\n", e.issues().size(),
             e.issues().size() == 1 ? "" : "s");
}

// The run in one line, what each of its pieces reports (io/run_directory.hpp), and where the
// output is.
void print_run_report(const nlohmann::json& s, const std::vector<std::string>& lines, const std::filesystem::path& out) {
  fmt::print("blastsph: {} done: {} particles, {} steps to t = {:.6g} s, wall {:.3g} s, CPU {:.3g} s, "
             "{:.3g} particle-updates/s\n",
             s["scene"]["name"].get<std::string>(), s["particles"].get<long>(), s["steps"].get<long>(),
             s["time_reached"].get<double>(), s["wall_s"].get<double>(), s["cpu_s"].get<double>(),
             s["particle_updates_per_s"].get<double>());
  for (const auto& line : lines) fmt::print("{}\n", line);
  fmt::print("  output: {} ({} snapshots; open it in ParaView)\n", (out / "particles.pvd").string(),
             s["snapshots"].get<long>());
  fmt::print("          {}, {}\n", (out / "summary.json").string(), (out / "scene.resolved.toml").string());
}

// A ParaView script: installed next to the program (P/bin/blastsph, P/share/blastsph/paraview),
// or, in a build tree, in the source tree it was built from.
std::string paraview_script(const std::string& name) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = self.parent_path().parent_path() / "share" / "blastsph" / "paraview" / name;
    if (std::filesystem::is_regular_file(installed, ec)) return installed.string();
  }
  return std::string(BLASTSPH_PARAVIEW_DIR) + "/" + name;
}

int run_study_command(const std::string& scene_path, const std::vector<double>& resolutions,
                      const std::vector<std::string>& variant_texts, const std::vector<std::string>& overrides,
                      const std::string& out_dir, int threads, int repeats, bool overwrite, bool quiet,
                      const std::string& command_line) {
  bsph::StudyOptions opt;
  opt.scene_path = scene_path;
  opt.resolutions = resolutions;
  opt.overrides = overrides;
  opt.threads = threads;
  opt.repeats = repeats;
  opt.overwrite = overwrite;
  opt.progress = !quiet;
  opt.command_line = command_line;
  opt.plot_script = paraview_script("study_plot.py");
  try {
    for (const auto& v : variant_texts) opt.variants.push_back(bsph::parse_variant(v));
    const auto name = bsph::parse_scene_file(scene_path, overrides).info.name;
    opt.out = out_dir.empty() ? std::filesystem::path("out") / ("study_" + name) : std::filesystem::path(out_dir);
    bsph::install_stop_signals();
    const auto result = bsph::run_study(opt);
    if (!quiet) {
      fmt::print("{}", bsph::study_table(result));
      fmt::print("study: {} runs; table {}; plot {}\n", result.rows.size(), (opt.out / "study.csv").string(),
                 result.plot_message);
    }
    // The runs and study.csv are what the study is for; a plot that fails is worth a warning.
    if (!result.plotted) spdlog::warn("study: every run is in {}, but the plot failed: {}", (opt.out / "study.csv").string(),
                                      result.plot_message);
    return result.all_completed ? 0 : exit_unstable;
  } catch (const bsph::SceneError& e) {
    print_scene_error(e);
    return exit_bad_input;
  } catch (const bsph::OutputDirError& e) {
    fmt::print(stderr, "blastsph: {}\n", e.what());
    return exit_bad_input;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "blastsph: {}\n", e.what());
    return exit_bad_input;
  } catch (const bsph::StoppedRun& e) {
    fmt::print(stderr, "blastsph: {} stopped the study at t = {:.6g} s of one of its runs (its files are whole, "
                       "status \"interrupted\", its state in {}); study.csv holds the rows so far, the runs after it "
                       "were not started\n",
               bsph::signal_name(e.signal), e.time, e.checkpoint.string());
    return 128 + e.signal;
  } catch (const std::exception& e) {
    fmt::print(stderr, "blastsph: error: {}\n", e.what());
    return 1;
  }
}

int run_reference_command(const bsph::Scene& scene, const std::string& out_dir, std::size_t cells, bool overwrite,
                          bool quiet, const std::string& command_line) {
  bsph::ReferenceRunOptions opt;
  opt.command_line = command_line;
  opt.out = out_dir.empty() ? std::filesystem::path("out") / (scene.info.name + "_reference") : std::filesystem::path(out_dir);
  opt.cells = cells;
  opt.overwrite = overwrite;
  try {
    std::vector<std::string> report;
    const auto s = bsph::run_reference(scene, opt, &report);
    if (quiet) return 0;
    fmt::print("blastsph: {} reference done: {} cells of {:.4g} m, {} steps to t = {:.6g} s, wall {:.3g} s\n",
               scene.info.name, s["cells"].get<long>(), s["cell_width_m"].get<double>(), s["steps"].get<long>(),
               s["time_reached"].get<double>(), s["wall_s"].get<double>());
    for (const auto& line : report) fmt::print("{}\n", line);
    fmt::print("  output: {} (profiles.csv, gauges.csv, wall_load.csv as a run writes them)\n",
               (opt.out / "summary.json").string());
  } catch (const bsph::OutputDirError& e) {
    fmt::print(stderr, "blastsph: {}\n", e.what());
    return exit_bad_input;
  } catch (const std::invalid_argument& e) {  // what the grid cannot solve, or a state it cannot start from
    fmt::print(stderr, "blastsph: {}\n", e.what());
    return exit_bad_input;
  } catch (const std::runtime_error& e) {  // the grid's state became inadmissible
    fmt::print(stderr, "blastsph: the reference went unstable: {}; nothing was written\n", e.what());
    return exit_unstable;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bsph::tune_malloc();
  auto logger = spdlog::stderr_color_mt("blastsph");
  logger->set_pattern("blastsph: %v");
  spdlog::set_default_logger(logger);

  CLI::App app{"blastsph: compressible SPH for blast waves, foams and shock traps.\n"
               "Exit status: 0 done, 1 internal or I/O error, 2 bad input, 3 the run went unstable, 128 + N stopped by "
               "signal N."};
  app.require_subcommand(1);
  app.set_version_flag("--version", bsph::version_line("blastsph"));
  const std::string command_line = bsph::shell_command_line(argc, argv);

  std::string scene_path;
  std::vector<std::string> overrides;
  std::string out_dir;
  int threads = 0;
  bool overwrite = false, quiet = false;

  auto* run = app.add_subcommand("run", "Run a scene and write its output directory");
  std::string restart_dir;
  bool force = false;
  run->add_option("scene", scene_path,
                  "Scene file (TOML, see docs/scene-format.md); with --restart, optional (default: the checkpoint's "
                  "own)");
  auto* out_opt = run->add_option("--out,-o", out_dir, "Output directory (default: out/<scene name>)");
  auto* restart_opt = run->add_option("--restart", restart_dir,
                                      "Continue the run in this output directory from its checkpoint "
                                      "(DIR/checkpoint/state.bin); its files are continued in place")
                          ->excludes(out_opt);
  run->add_flag("--force", force,
                "With --restart: continue even from a checkpoint of another build, or with a changed scene")
      ->needs(restart_opt);
  run->add_option("--set", overrides,
                  "Override a scene value by its dotted key, e.g. --set resolution.spacing=0.001 "
                  "--set region[1].density=0.125 (repeatable; validated like the file)")
      ->take_all();
  run->add_option("--threads,-j", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  run->add_flag("--overwrite", overwrite, "Replace the files of an earlier run in the output directory")
      ->excludes(restart_opt);
  run->add_flag("--quiet,-q", quiet, "Quiet: no progress, no notes, no report; only warnings and errors (stderr)");
  std::string isa_text = "auto";
  run->add_option("--vector-isa", isa_text,
                  "Instruction set of the hot loops: auto (the CPU's widest), baseline, avx2 or avx512; "
                  "all give the same results (docs/performance.md, \"The hot loops in the CPU's vector width\")")
      ->check(CLI::IsMember({"auto", "baseline", "avx2", "avx512"}));

  std::vector<double> resolutions;
  std::vector<std::string> variant_texts;
  int repeats = 1;
  auto* study = app.add_subcommand("study", "Run a scene at several resolutions (and variants): error against run time");
  study->add_option("scene", scene_path, "Scene file (TOML)")->required();
  study->add_option("--resolutions,-r", resolutions, "Particle spacings in m, e.g. 0.005,0.0025,0.00125")
      ->required()
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  study->add_option("--variant", variant_texts,
                    "A variant as name:key=value[,key=value...], e.g. cd:viscosity.switch=cullen_dehnen "
                    "(repeatable; without any, one variant named base)")
      ->take_all();
  study->add_option("--set", overrides, "Override a scene value for every run (as for run)")->take_all();
  study->add_option("--out,-o", out_dir, "Output directory (default: out/study_<scene name>)");
  study->add_option("--threads,-j", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  study->add_option("--repeats", repeats, "Runs per point; wall and CPU seconds are their medians (default 1)")
      ->check(CLI::PositiveNumber);
  study->add_flag("--overwrite", overwrite, "Replace the files of an earlier study in the output directory");
  study->add_flag("--quiet,-q", quiet, "Quiet: no progress, no notes, no table; only warnings and errors (stderr)");

  std::size_t reference_cells = 0;
  auto* reference = app.add_subcommand(
      "reference", "Solve a 1D scene on a fine finite-volume grid (MUSCL-Hancock, HLLC): a converged answer to compare "
                   "a run with (docs/validation.md)");
  reference->add_option("scene", scene_path, "Scene file (TOML), 1D, one material")->required();
  reference->add_option("--cells", reference_cells,
                        fmt::format("Grid cells (default: {} per particle spacing of the scene)",
                                    bsph::finite_volume_cells_per_spacing))
      ->check(CLI::PositiveNumber);
  reference->add_option("--set", overrides, "Override a scene value by its dotted key (as for run)")->take_all();
  reference->add_option("--out,-o", out_dir, "Output directory (default: out/<scene name>_reference)");
  reference->add_flag("--overwrite", overwrite, "Replace the files of an earlier run in the output directory");
  reference->add_flag("--quiet,-q", quiet, "Quiet: no report; only warnings and errors (stderr)");

  auto* check = app.add_subcommand("check", "Validate a scene without running it");
  check->add_option("scene", scene_path, "Scene file (TOML)")->required();
  check->add_option("--set", overrides, "Override a scene value by its dotted key (as for run)")->take_all();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : exit_bad_input;
  }

  if (quiet) spdlog::set_level(spdlog::level::warn);

  if (study->parsed()) return run_study_command(scene_path, resolutions, variant_texts, overrides, out_dir, threads,
                                                repeats, overwrite, quiet, command_line);

  if (run->parsed() && scene_path.empty() && restart_dir.empty()) {
    fmt::print(stderr, "blastsph: a scene file is required (or, for run, --restart DIR)\nRun with --help for more "
                       "information.\n");
    return exit_bad_input;
  }
  // A restart reads its checkpoint first: without a scene file it continues the checkpoint's.
  std::optional<bsph::Checkpoint> checkpoint;
  if (run->parsed() && !restart_dir.empty()) {
    try {
      checkpoint = bsph::read_checkpoint(restart_dir);
    } catch (const bsph::CheckpointError& e) {
      fmt::print(stderr, "blastsph: --restart {}: {}\n", restart_dir, e.what());
      return exit_bad_input;
    }
  }

  bsph::Scene scene;
  try {
    scene = checkpoint && scene_path.empty()
                ? bsph::parse_scene_text(checkpoint->header.scene, checkpoint->header.source, overrides)
                : bsph::parse_scene_file(scene_path, overrides);
  } catch (const bsph::SceneError& e) {
    print_scene_error(e);
    return exit_bad_input;
  }

  for (const auto& w : scene.warnings) spdlog::warn("{}: warning: {}", scene_path, w);

  if (reference->parsed()) return run_reference_command(scene, out_dir, reference_cells, overwrite, quiet, command_line);

  if (check->parsed()) {
    std::size_t particles = 0;
    const auto mats = bsph::build_materials(scene);
    std::vector<bsph::LatticeNote> notes;
    if (scene.info.dimension == 1) particles = bsph::build_particles<1>(scene, mats, &notes).n_real;
    if (scene.info.dimension == 2) {
      std::optional<bsph::WallGeometry> obstacles;
      try {
        if (scene.obstacles.enabled) {
          const bsph::ScratchDir scratch;
          obstacles = bsph::load_obstacles(scene, scratch.path);
        }
      } catch (const bsph::SceneError& e) {
        print_scene_error(e);
        return exit_bad_input;
      }
      particles = bsph::build_particles<2>(scene, mats, &notes, obstacles ? &*obstacles : nullptr).n_real;
    }
    fmt::print("{}: scene \"{}\" is valid: {}D, {} particles, end time {:g} s\n", scene_path, scene.info.name,
               scene.info.dimension, particles, scene.info.end_time);
    return 0;
  }

  try {
    bsph::choose_vector_isa(isa_text == "auto" ? std::nullopt : std::optional(bsph::vector_isa_named(isa_text)));
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "blastsph: --vector-isa {}: {}\n", isa_text, e.what());
    return exit_bad_input;
  }

  const std::filesystem::path out = !restart_dir.empty() ? std::filesystem::path(restart_dir)
                                    : out_dir.empty()       ? std::filesystem::path("out") / scene.info.name
                                                            : std::filesystem::path(out_dir);
  bsph::RunOptions opt{out, threads, overwrite, !quiet};
  opt.restart = checkpoint ? &*checkpoint : nullptr;
  opt.force = force;
  opt.command_line = command_line;
  try {
    if (!checkpoint) bsph::check_output_dir(out, overwrite);
  } catch (const bsph::OutputDirError& e) {
    fmt::print(stderr, "blastsph: {}\n", e.what());
    return exit_bad_input;
  }
  try {
    std::vector<std::string> report;
    bsph::install_stop_signals();
    const auto summary = bsph::run_scene(scene, opt, &report);
    if (!quiet) print_run_report(summary, report, out);
  } catch (const bsph::SceneError& e) {  // the obstacles' geometry, checked before anything is written
    print_scene_error(e);
    return exit_bad_input;
  } catch (const bsph::OutputDirError& e) {
    fmt::print(stderr, "blastsph: {}\n", e.what());
    return exit_bad_input;
  } catch (const bsph::CheckpointError& e) {
    fmt::print(stderr, "blastsph: --restart {}: {}\n", restart_dir, e.what());
    return exit_bad_input;
  } catch (const bsph::StoppedRun& e) {
    return report_stopped(e, out);
  } catch (const bsph::UnstableRun& e) {
    fmt::print(stderr, "blastsph: the run went unstable: {}\n", e.failure.fault.detail);
    fmt::print(stderr, "blastsph: earlier snapshots are intact in {}; the failing state is in {} (field \"fault\")\n",
               (out / "particles.pvd").string(), (out / "failure.vtp").string());
    return exit_unstable;
  } catch (const std::exception& e) {
    fmt::print(stderr, "blastsph: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
