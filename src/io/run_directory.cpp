#include "io/run_directory.hpp"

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
#include "diagnostics/material_escape.hpp"
#include "diagnostics/obstacle_penetration.hpp"
#include "diagnostics/stillness.hpp"
#include "io/gauge_recorder.hpp"
#include "io/obstacle_loader.hpp"
#include "io/progress_reporter.hpp"
#include "io/run_recorder.hpp"
#include "io/scene_writer.hpp"
#include "io/state_script.hpp"
#include "io/vtk_series_writer.hpp"
#include "io/wall_load_recorder.hpp"
#include "sim/reference.hpp"
#include "sim/simulation.hpp"

namespace bsph {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The files a run writes; --overwrite removes only these, never anything else in DIR.
bool is_run_file(const std::string& name) {
  static const std::regex pattern(R"((particles(_\d+)?\.(pvd|vtp)|summary\.json|scene\.resolved\.toml|failure\.vtp|reference\.csv|gauges\.csv|wall_load\.csv|escape\.csv|stillness\.csv|state\.py)(\.tmp\.\d+)?)");
  return std::regex_match(name, pattern);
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

json conservation_entry(double initial, double final, double drift) {
  return {{"initial", initial}, {"final", final}, {"relative_drift", drift}};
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
json run_d(const Scene& scene, const RunOptions& opt, const WallGeometry* obstacles) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  auto sim = assemble<D>(scene, obstacles);
  for (const auto& note : sim->lattice) {
    std::string sp;
    for (double s : note.spacing) sp += fmt::format("{}{:.6g}", sp.empty() ? "" : " x ", s);
    spdlog::info("region {}: {} particles, lattice spacing {} m", note.region, note.particles, sp);
  }

  for (const auto& note : sim->notes) spdlog::info("{}", note);
  VtkSeriesWriter<D> writer(opt.out, scene.output.fields,
                            {{"alpha", scene.viscosity.alpha}, {"kappa", scene.conductivity.kappa}});
  ProgressReporter<D> progress(scene.info.end_time, opt.progress);
  RunRecorder<D> recorder;
  Driver<D> driver(sim->driver, sim->particles, *sim->evaluator);
  driver.add_observer(&recorder);
  driver.add_observer(&writer);
  driver.add_observer(&progress);
  GaugeRecorder<D> gauges(scene.gauges, scene.kernel.type);
  if (!gauges.empty()) driver.add_observer(&gauges);
  std::unique_ptr<WallLoadRecorder<D>> wall_load;
  if (scene.wall_load.enabled) {
    const auto& w = scene.wall_load;
    double length = 1.0;
    if constexpr (D == 2) length = sim->box.hi[1 - w.axis] - sim->box.lo[1 - w.axis];
    wall_load = std::make_unique<WallLoadRecorder<D>>(*sim->wall, w.p0, length, D == 1 ? w.height : 1.0);
    driver.add_observer(wall_load.get());
  }

  std::unique_ptr<ObstaclePenetration<D>> penetration;
  if (obstacles) {
    penetration = std::make_unique<ObstaclePenetration<D>>(*obstacles);
    driver.add_observer(penetration.get());
  }
  std::unique_ptr<MaterialEscape<D>> escape;
  if (scene.escape.enabled) {
    std::int32_t mat = 0;
    while (sim->materials[mat].name != scene.escape.material) ++mat;
    escape = std::make_unique<MaterialEscape<D>>(mat, scene.escape.x);
    driver.add_observer(escape.get());
  }
  std::unique_ptr<Stillness<D>> stillness;
  if (scene.stillness.enabled) {
    stillness = std::make_unique<Stillness<D>>(scene.stillness.late_from);
    driver.add_observer(stillness.get());
  }

  json summary;
  summary["blastsph_version"] = BLASTSPH_VERSION;
  summary["scene"] = {{"name", scene.info.name}, {"source", scene.source}, {"dimension", D}};
  summary["particles"] = sim->particles.n_real;
  summary["threads"] = omp_get_max_threads();
  std::optional<RunFailure> failure;
  try {
    driver.run();
  } catch (const UnstableRun& e) {
    failure = e.failure;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = cpu_seconds() - cpu0;
  const StepInfo& info = driver.info();
  const auto& P = sim->particles;

  summary["status"] = failure ? "failed" : "completed";
  summary["end_time"] = scene.info.end_time;
  summary["time_reached"] = info.time;
  summary["particles_final"] = P.n_real;  // differs from particles where open faces exchange them
  summary["steps"] = info.step;
  summary["wall_s"] = wall;
  summary["cpu_s"] = cpu;
  summary["particle_updates"] = info.particle_updates;
  summary["particle_updates_per_s"] = wall > 0 ? static_cast<double>(info.particle_updates) / wall : 0.0;
  summary["peak_memory_mib"] = peak_rss_mib();
  summary["snapshots"] = writer.entries().size();
  const double solved = static_cast<double>(std::max<std::uint64_t>(recorder.solved, 1));
  summary["neighbours"] = {{"mean_within_2h", static_cast<double>(recorder.neighbours) / solved},
                           {"h_iterations_mean", static_cast<double>(recorder.h_iterations) / solved},
                           {"h_regathers", recorder.regathers}};
  auto extreme = [](const auto& m) { return json{{"value", m.value}, {"time", m.time}}; };
  summary["positivity"] = {{"min_density", extreme(recorder.min_rho)},
                           {"min_internal_energy", extreme(recorder.min_u)},
                           {"min_pressure", extreme(recorder.min_p)}};
  summary["extremes"] = {{"max_speed", extreme(recorder.max_speed)}, {"max_density", extreme(recorder.max_rho)}};
  summary["ghosts"] = recorder.ghosts_last;
  summary["wall_reflections"] = recorder.reflected;
  json binding;
  for (int k = 0; k < dt_limit_count; ++k) binding[dt_limit_names[k]] = recorder.limit_count[k];
  summary["timestep"] = {{"dt_min", info.step ? recorder.dt_min : 0.0}, {"dt_max", recorder.dt_max}, {"binding", binding}};
  const Totals<D> t1 = totals(P);
  const Drift<D> dr = drift(recorder.initial, t1);
  double p0 = 0, p1 = 0;
  for (int d = 0; d < D; ++d) {
    p0 += recorder.initial.momentum[d] * recorder.initial.momentum[d];
    p1 += t1.momentum[d] * t1.momentum[d];
  }
  summary["conservation"] = {
      {"mass", conservation_entry(recorder.initial.mass, t1.mass, dr.mass)},
      {"momentum", conservation_entry(std::sqrt(p0), std::sqrt(p1), dr.momentum)},
      {"energy", conservation_entry(recorder.initial.energy(), t1.energy(), dr.energy)},
      {"note", "momentum drift is |P - P0| / sqrt(2 M E0); mirror walls exchange momentum with the fluid"}};
  if (!failure) {
    if (auto e = evaluate_reference(scene.reference, P, info.time, scene.spacing, &scene)) {
      json window = scene.reference.kind == ReferenceSpec::Kind::Noh || scene.reference.kind == ReferenceSpec::Kind::Sedov
                        ? json{{"r_max", scene.reference.r_max}}
                        : json{scene.reference.window[0], scene.reference.window[1]};
      summary["errors"] = {{"reference", e->kind}, {"time", info.time}, {"window", window}, {"samples", e->samples},
                           {"L1", e->l1}, {"metrics", e->metrics}};
      if (!e->profile_csv.empty()) summary["errors"]["profile"] = "reference.csv";
      if (!e->profile_csv.empty()) write_file_atomic(opt.out / "reference.csv", e->profile_csv);
    }
  }
  if (penetration) {
    json o = {{"obstacles", obstacles->obstacles.size()},
              {"geometry", "geometry/walls.vtp"},
              {"particles_inside_max", penetration->most},
              {"particle_steps_inside", penetration->particle_steps}};
    if (const auto* w = sim->obstacles.get()) {
      o["treatment"] = "skew_gradient";
      o["wall_particles"] = w->surface_count();
      o["virtual_particles"] = w->size() - w->surface_count();
      o["dry_wall_particles_last"] = info.eval ? info.eval->dry_walls : 0;
    }
    if (const auto* m = sim->mirrors.get()) {
      o["treatment"] = "mirror";
      o["images_last"] = m->count();
    }
    // Found inside at an evaluation (half steps included) and put back: a leak the step
    // observer alone could miss.
    if (const ObstaclePutBack* pb = sim->put_back.get()) {
      o["bounced"] = pb->bounced();
      o["bounced_deepest_m"] = pb->deepest();
      if (const auto& b = pb->first_bounce(); pb->bounced() > 0)
        o["first_bounced"] = {{"particle_id", b.id}, {"time", b.time}, {"x", {b.x[0], b.x[1]}}, {"obstacle", b.obstacle}};
    }
    if (penetration->seen)
      o["first_inside"] = {{"time", penetration->first_time}, {"particle_id", penetration->first_id},
                           {"x", {penetration->first_x[0], penetration->first_x[1]}}};
    summary["obstacles"] = o;
  }
  if (escape) {
    write_file_atomic(opt.out / "escape.csv", escape->csv());
    summary["escape"] = {{"material", scene.escape.material}, {"x", scene.escape.x}, {"particles", escape->initial()},
                         {"fraction_end", escape->last()}, {"fraction_max", escape->peak()}, {"history", "escape.csv"}};
  }
  if (stillness) {
    write_file_atomic(opt.out / "stillness.csv", stillness->csv());
    auto measure = [&](const auto& m) {
      return json{{"max", m.max}, {"max_time", m.max_time}, {"late_mean", stillness->late_mean(m)}};
    };
    summary["stillness"] = {{"late_from", stillness->late_from()},
                            {"rms_speed", measure(stillness->rms_speed())},
                            {"density_spread", measure(stillness->density_spread())},
                            {"history", "stillness.csv"}};
  }
  if (wall_load) {  // also after a failure, up to it
    write_file_atomic(opt.out / "wall_load.csv", wall_load->csv());
    summary["wall_load"] = wall_load->summary();
  }
  if (sim->open) {
    const auto& c = sim->open->counts();
    // The fluid's mass changes only by what crosses the faces, so this balance is the open
    // system's conservation check (the drifts above include the fluxes).
    const double balance = (t1.mass - recorder.initial.mass - (c.mass_in - c.mass_out)) / recorder.initial.mass;
    summary["open_boundaries"] = {{"entered", c.entered}, {"absorbed_at_inflow", c.absorbed}, {"left_at_outflow", c.left},
                                  {"mass_in", c.mass_in}, {"mass_out", c.mass_out},
                                  {"mass_balance_relative", balance},
                                  {"note", "mass, momentum and energy cross the open faces: conservation drifts include the fluxes; "
                                           "mass_balance_relative = (M - M0 - (mass_in - mass_out)) / M0"}};
  }
  if (!gauges.empty()) {  // also after a failure: the histories up to it are kept
    write_file_atomic(opt.out / "gauges.csv", gauges.csv());
    summary["gauges"] = gauges.summary();
  }
  if (failure) {
    const std::string message = describe_fault(*sim, *failure);
    std::vector<std::uint8_t> flags(P.n_real, 0);
    if (failure->fault.index < P.n_real) flags[failure->fault.index] = 1;
    for (std::size_t k : failure->fault.others)
      if (k < P.n_real) flags[k] = 1;
    writer.write_vtp(P, info.time, opt.out / "failure.vtp", &flags);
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
  return summary;
}


}  // namespace

void check_output_dir(const fs::path& out, bool overwrite) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) throw OutputDirError(out.string() + " exists and is not a directory");
  std::vector<std::string> ours;
  for (const auto& e : fs::directory_iterator(out, ec))
    if (is_run_file(e.path().filename().string())) ours.push_back(e.path().filename().string());
  if (!ours.empty() && !overwrite)
    throw OutputDirError(fmt::format("{} already holds a run ({} and {} more files); choose another --out or pass "
                                     "--overwrite to replace that run's files",
                                     out.string(), ours.front(), ours.size() - 1));
}

json run_scene(const Scene& scene, const RunOptions& opt) {
  check_output_dir(opt.out, opt.overwrite);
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
  for (const auto& e : fs::directory_iterator(opt.out))
    if (is_run_file(e.path().filename().string())) fs::remove(e.path());
  write_file_atomic(opt.out / "scene.resolved.toml", resolved_scene_toml(scene));
  write_file_atomic(opt.out / "state.py", state_script(scene));
  switch (scene.info.dimension) {
    case 1: return run_d<1>(scene, opt, nullptr);
    case 2: return run_d<2>(scene, opt, obstacles ? &*obstacles : nullptr);
  }
  throw std::logic_error("unsupported dimension");
}

}  // namespace bsph
