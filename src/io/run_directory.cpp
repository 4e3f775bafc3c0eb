#include "io/run_directory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <regex>

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include "io/atomic_file.hpp"
#include "io/build_info.hpp"
#include "io/checkpoint_file.hpp"
#include "io/diagnostics.hpp"
#include "io/obstacle_loader.hpp"
#include "io/progress_reporter.hpp"
#include "io/provenance.hpp"
#include "io/run_recorder.hpp"
#include "io/scene_writer.hpp"
#include "io/state_script.hpp"
#include "io/vtk_series_writer.hpp"
#include "sim/simulation.hpp"
#include "sph/vector_isa.hpp"

namespace bsph {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The files a run writes, its own and its diagnostics' (io/diagnostics.cpp), each possibly
// under its temporary name; --overwrite removes only these, never anything else in DIR.
bool is_run_file(const std::string& name) {
  static const std::regex own(R"((particles(_\d+)?\.(pvd|vtp)|summary\.json|scene\.resolved\.toml|failure\.vtp|state\.py|profiles\.csv)(\.tmp\.\d+)?)");
  static const std::regex temp(R"((.*)\.tmp\.\d+)");
  if (std::regex_match(name, own)) return true;
  std::smatch m;
  const std::string base = std::regex_match(name, m, temp) ? m[1].str() : name;
  const auto& files = diagnostic_files();
  return std::find(files.begin(), files.end(), base) != files.end();
}

// An earlier run's files in `dir`, its checkpoint included (and nothing else there); with
// `temporaries_only`, only the temporaries a killed run left (a restart's clean-up).
void remove_run_files(const fs::path& dir, bool temporaries_only = false) {
  auto temporary = [](const fs::path& p) { return p.filename().string().find(".tmp.") != std::string::npos; };
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && is_run_file(e.path().filename().string()) && (!temporaries_only || temporary(e.path())))
      fs::remove(e.path());
  const fs::path saved = dir / "checkpoint";
  std::error_code ec;
  if (!fs::is_directory(saved, ec)) return;
  static const std::regex ours(R"(state\.bin(\.tmp\.\d+)?)");
  for (const auto& e : fs::directory_iterator(saved))
    if (std::regex_match(e.path().filename().string(), ours) && (!temporaries_only || temporary(e.path())))
      fs::remove(e.path());
  if (fs::is_empty(saved, ec)) fs::remove(saved, ec);
}

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

double peak_rss_mib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// The failing particle in words: identity, place, the state that failed, and the range of
// density, internal energy and pressure among its neighbours (within 2h), so a user can
// tell a lone bad particle from a region going wrong.
template <int D>
std::string describe_fault(const Simulation<D>& sim, const RunFailure& f) {
  const auto& P = sim.particles;
  const std::size_t i = f.fault.index;
  if (i >= P.n_real) return fmt::format("{}: {} (at step {}, t = {:.9g} s)", f.fault.quantity, f.fault.detail, f.step, f.time);
  std::string where = "(";
  for (int d = 0; d < D; ++d) where += fmt::format("{}{:.6g}", d ? ", " : "", P.x[d][i]);
  where += ") m";
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  std::size_t count = 0;
  for (std::size_t j = 0; j < P.n_real; ++j) {
    if (j == i) continue;
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) r2 += (P.x[d][j] - P.x[d][i]) * (P.x[d][j] - P.x[d][i]);
    if (!(r2 < 4.0 * P.h[i] * P.h[i])) continue;
    const double q[3] = {P.rho[j], P.u[j], P.p[j]};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], q[k]);
      hi[k] = std::max(hi[k], q[k]);
    }
    ++count;
  }
  std::string around = count == 0 ? "no neighbours within 2h"
                                  : fmt::format("its {} neighbours within 2h have rho {:.4g} .. {:.4g} kg/m^3, "
                                                "u {:.4g} .. {:.4g} J/kg, p {:.4g} .. {:.4g} Pa",
                                                count, lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
  std::string more = f.fault.others.empty() ? "" : fmt::format("; {} more particles have the same fault", f.fault.others.size());
  return fmt::format("particle id {} (material \"{}\") at x = {}: {}: {} (rho = {:.6g} kg/m^3, u = {:.6g} J/kg, "
                     "p = {:.6g} Pa, h = {:.6g} m); {}; during step {} from t = {:.9g} s{}",
                     P.id[i], sim.materials[P.material[i]].name, where, f.fault.quantity, f.fault.detail, P.rho[i],
                     P.u[i], P.p[i], P.h[i], around, f.step + 1, f.time, more);
}

template <int D>
json run_d(const Scene& scene, const RunOptions& opt, const WallGeometry* obstacles, std::vector<std::string>* report) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  auto sim = assemble<D>(scene, obstacles);
  const std::size_t initial_particles = sim->particles.n_real;  // a restart's store holds the checkpoint's
  for (const auto& note : sim->lattice) {
    std::string sp;
    for (double s : note.spacing) sp += fmt::format("{}{:.6g}", sp.empty() ? "" : " x ", s);
    spdlog::info("region {}: {} particles, lattice spacing {} m", note.region, note.particles, sp);
  }
  for (const auto& note : sim->notes) spdlog::info("{}", note);

  // The diagnostics the scene asks for (io/diagnostics.cpp), then the run's own observers.
  SnapshotLabel label{scene.info.name, {}, scene.spacing, version_line("blastsph")};
  for (const auto& m : scene.materials) label.materials.push_back(m.name);
  VtkSeriesWriter<D> writer(opt.out, scene.output.fields,
                            {{"alpha", scene.viscosity.alpha},
                             {"kappa", scene.conductivity.kappa},
                             {"burn_fraction", 1.0}},
                            std::move(label));
  ProgressReporter<D> progress(scene.info.end_time, opt.progress);
  RunRecorder<D> recorder;
  const auto diagnostics = make_diagnostics<D>({scene, *sim, obstacles});
  std::vector<RunObserver<D>*> observers;
  for (const auto& d : diagnostics) observers.push_back(d.get());
  observers.push_back(&recorder);
  observers.push_back(&writer);
  observers.push_back(&progress);
  Driver<D> driver(sim->driver, sim->particles, *sim->evaluator);
  for (auto* o : observers) driver.add_observer(o);

  // Checkpoints at the scene's [checkpoint] times and when a signal stops the run.
  const std::string resolved = resolved_scene_toml(scene);
  long checkpoints = 0;
  StepInfo last_checkpoint;
  std::string buffer;
  driver.on_checkpoint([&](const StepInfo& at) {
    StateArchive ar = StateArchive::saving(std::move(buffer));
    driver.persist(ar);
    write_checkpoint(opt.out, {build_id(), resolved, scene.source, D, at.time, at.step}, ar.bytes());
    buffer = ar.release();
    ++checkpoints;
    last_checkpoint = at;
  });
  if (const Checkpoint* c = opt.restart) {
    try {
      StateArchive ar = StateArchive::loading(c->state);
      driver.persist(ar);
      if (!ar.at_end()) throw StateMismatch("it holds more state than this run has");
    } catch (const StateMismatch& e) {
      throw CheckpointError(fmt::format("{} does not fit this scene: {}", c->file.string(), e.what()));
    }
    // Only now that the state fits: what a killed run left half written goes, and the scene
    // is written as it continues (changed only with --force).
    remove_run_files(opt.out, true);
    write_file_atomic(opt.out / "scene.resolved.toml", resolved);
    write_file_atomic(opt.out / "state.py", state_script(scene));
    spdlog::info("continuing from {} at step {}, t = {:.9g} s", c->file.string(), c->header.step, c->header.time);
  }

  json summary;
  summary["blastsph_version"] = BLASTSPH_VERSION;
  summary["provenance"] = provenance(opt.command_line);
  summary["scene"] = {{"name", scene.info.name}, {"source", scene.source}, {"dimension", D}};
  summary["particles"] = initial_particles;
  summary["threads"] = omp_get_max_threads();
  summary["vector_isa"] = vector_isa_name(vector_isa());
  std::optional<RunFailure> failure;
  if (const Checkpoint* c = opt.restart)
    summary["restarted_from"] = {{"checkpoint", "checkpoint/state.bin"}, {"time", c->header.time}, {"step", c->header.step}};
  try {
    if (opt.restart)
      driver.resume();
    else
      driver.run();
  } catch (const UnstableRun& e) {
    failure = e.failure;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = cpu_seconds() - cpu0;
  const StepInfo& info = driver.info();
  const auto& P = sim->particles;

  summary["status"] = failure ? "failed" : info.stopped_by ? "interrupted" : "completed";
  const std::string continue_with = fmt::format("blastsph run --restart {}", opt.out.string());
  if (info.stopped_by)
    summary["interrupted"] = {{"signal", info.stopped_by},
                              {"time", info.time},
                              {"step", info.step},
                              {"checkpoint", "checkpoint/state.bin"},
                              {"continue", continue_with}};
  summary["end_time"] = scene.info.end_time;
  summary["time_reached"] = info.time;
  summary["particles_final"] = P.n_real;  // differs from particles where open faces exchange them
  summary["steps"] = info.step;
  summary["wall_s"] = wall;
  summary["cpu_s"] = cpu;
  summary["particle_updates"] = info.particle_updates;
  summary["particle_updates_per_s"] = wall > 0 ? static_cast<double>(info.particle_updates) / wall : 0.0;
  summary["peak_memory_mib"] = peak_rss_mib();
  if (const TimeBinStats* bins = info.bins) {
    // Bin b: steps of 1/2^b of the macro step; a global step would have updated every
    // particle at each evaluation.
    std::size_t top = 0;
    for (std::size_t b = 0; b < bins->updates.size(); ++b)
      if (bins->updates[b] > 0) top = b + 1;
    const std::vector<std::uint64_t> by_bin(bins->updates.begin(), bins->updates.begin() + top);
    summary["time_bins"] = {{"evaluations", bins->evaluations}, {"wakeups", bins->wakeups}, {"updates_by_bin", by_bin}};
  }
  // Each piece writes its own part, also after a failure (the histories up to it are kept).
  // The boundaries first: the conservation report balances what crossed the open faces, the
  // obstacles' line reports what the surfaces put back.
  std::vector<std::string> observed, bounded;
  for (const auto& b : sim->boundaries) b->summarize(summary, bounded);
  for (const auto* o : observers) {
    o->summarize(summary, observed);
    for (const OutputFile& f : o->files()) write_file_atomic(opt.out / f.name, f.content);
  }
  if (checkpoints > 0)
    observed.push_back(fmt::format("  checkpoint: {} (the last of {} written by this run, at step {}, t = {:.6g} s); "
                                   "continue with {}",
                                   checkpoint_file(opt.out).string(), checkpoints, last_checkpoint.step,
                                   last_checkpoint.time, continue_with));
  if (report) {
    report->insert(report->end(), observed.begin(), observed.end());
    report->insert(report->end(), bounded.begin(), bounded.end());
  }
  if (failure) {
    const std::string message = describe_fault(*sim, *failure);
    std::vector<std::uint8_t> flags(P.n_real, 0);
    if (failure->fault.index < P.n_real) flags[failure->fault.index] = 1;
    for (std::size_t k : failure->fault.others)
      if (k < P.n_real) flags[k] = 1;
    writer.write_vtp(P, info, opt.out / "failure.vtp", &flags);
    summary["failure"] = {{"message", message},
                          {"quantity", failure->fault.quantity},
                          {"particle_id", failure->fault.index < P.n_real ? json(P.id[failure->fault.index]) : json(nullptr)},
                          {"flagged_particles", 1 + failure->fault.others.size()},
                          {"step", failure->step + 1},
                          {"time", failure->time},
                          {"snapshot", "failure.vtp"}};
  }
  write_file_atomic(opt.out / "summary.json", summary.dump(2) + "\n");
  if (failure) {
    RunFailure f = *failure;
    f.fault.detail = describe_fault(*sim, *failure);
    throw UnstableRun(f);
  }
  if (info.stopped_by) throw StoppedRun(info.stopped_by, info.time, info.step, checkpoint_file(opt.out));
  return summary;
}

}  // namespace

void remove_earlier_run(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) remove_run_files(dir);
}

void check_output_dir(const fs::path& out, bool overwrite) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) throw OutputDirError(out.string() + " exists and is not a directory");
  std::vector<std::string> ours;
  for (const auto& e : fs::directory_iterator(out, ec))
    if (is_run_file(e.path().filename().string())) ours.push_back(e.path().filename().string());
  if (fs::exists(checkpoint_file(out), ec)) ours.push_back("checkpoint/state.bin");
  if (!ours.empty() && !overwrite)
    throw OutputDirError(fmt::format("{} already holds a run ({} and {} more files); choose another --out or pass "
                                     "--overwrite to replace that run's files",
                                     out.string(), ours.front(), ours.size() - 1));
}

json run_scene(const Scene& scene, const RunOptions& opt, std::vector<std::string>* report) {
  if (const Checkpoint* c = opt.restart) {
    if (c->header.dimension != scene.info.dimension)
      throw CheckpointError(fmt::format("{} holds a {}D run; the scene is {}D", c->file.string(), c->header.dimension,
                                        scene.info.dimension));
    if (!opt.force) check_checkpoint_matches(*c, resolved_scene_toml(scene));
  } else {
    check_output_dir(opt.out, opt.overwrite);
  }
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  // Obstacles first, in a scratch directory: bad geometry leaves no half-made run behind.
  std::optional<WallGeometry> obstacles;
  if (scene.obstacles.enabled) {
    const ScratchDir scratch;
    obstacles = load_obstacles(scene, scratch.path);
    const fs::path dest = opt.out / "geometry";
    if (fs::exists(dest) && !fs::exists(dest / "walls.txt"))
      throw OutputDirError(fmt::format("{} exists and is not a run's geometry (no walls.txt); move it or choose another --out",
                                       dest.string()));
    fs::create_directories(opt.out);
    fs::remove_all(dest);
    fs::copy(scratch.path, dest, fs::copy_options::recursive);
    obstacles->source = (dest / "walls.txt").string();
  }
  fs::create_directories(opt.out);
  if (!opt.restart) {
    remove_run_files(opt.out);
    write_file_atomic(opt.out / "scene.resolved.toml", resolved_scene_toml(scene));
    write_file_atomic(opt.out / "state.py", state_script(scene));
  }
  switch (scene.info.dimension) {
    case 1: return run_d<1>(scene, opt, nullptr, report);
    case 2: return run_d<2>(scene, opt, obstacles ? &*obstacles : nullptr, report);
  }
  throw std::logic_error("unsupported dimension");
}

}  // namespace bsph
