#include "io/reference_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "io/gauge_series.hpp"
#include "io/provenance.hpp"
#include "io/run_directory.hpp"
#include "io/scene_writer.hpp"
#include "io/wall_load_series.hpp"
#include "sim/finite_volume_scene.hpp"
#include "sim/simulation.hpp"

namespace bsph {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The grid's state on its cells at the output times, as profiles.csv.
void add_profile(const fv::MusclHancock& grid, std::string& csv) {
  char line[200];
  for (std::size_t i = 0; i < grid.cells(); ++i) {
    const fv::Primitive w = grid.primitive(i);
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", grid.time(), grid.centre(i), w.rho, w.u, w.p,
                  grid.internal_energy(i));
    csv += line;
  }
}

json totals(double initial, double final_value) { return {{"initial", initial}, {"final", final_value}}; }

}  // namespace

json run_reference(const Scene& scene, const ReferenceRunOptions& opt, std::vector<std::string>* report) {
  const MaterialTable materials = build_materials(scene);
  fv::MusclHancock grid = finite_volume_grid(scene, materials, opt.cells);  // refuses what it cannot solve
  check_output_dir(opt.out, opt.overwrite);
  const double x_min = scene.domain.min[0], x_max = scene.domain.max[0];

  // The wall load: the momentum flux through the wall face, less p0, per unit area times the
  // 1D height; each step's flux is that of its Hancock half-step states (time-centred).
  const WallLoadSpec& wl = scene.wall_load;
  WallLoadSeries load;
  auto wall_force = [&] {
    const fv::Flux& f = wl.side == 1 ? grid.right_flux() : grid.left_flux();
    return (f.momentum - wl.p0) * wl.height;
  };
  GaugeSeries gauges(scene.gauges, scene.blast);
  std::vector<double> pressures(scene.gauges.size());
  auto sample = [&] {
    for (std::size_t g = 0; g < scene.gauges.size(); ++g) pressures[g] = grid.at(scene.gauges[g].position[0]).p;
    gauges.add(grid.time(), pressures);
  };
  std::string profiles = "time_s,x_m,density_kg_m3,velocity_m_s,pressure_Pa,internal_energy_J_kg\n";

  const double mass0 = grid.mass(), energy0 = grid.energy(), momentum0 = grid.momentum();
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  sample();
  if (wl.enabled) {
    const double p = grid.at(wl.side == 1 ? x_max : x_min).p;
    load.add(0.0, (p - wl.p0) * wl.height, 0.0);
  }
  add_profile(grid, profiles);
  const double end = scene.info.end_time, interval = scene.output.interval;
  std::size_t next_output = 1;
  while (grid.time() < end) {
    const double target = interval > 0.0 ? std::min(end, static_cast<double>(next_output) * interval) : end;
    grid.step(target);
    sample();
    if (wl.enabled) {
      const double f = wall_force();  // the step's time-centred flux stands for its end and its middle
      load.add(grid.time(), f, f);
    }
    if (grid.time() >= target) {
      add_profile(grid, profiles);
      ++next_output;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;

  json summary{{"blastsph_version", BLASTSPH_VERSION},
               {"provenance", provenance(opt.command_line)},
               {"kind", "finite_volume_reference"},
               {"scheme", "MUSCL-Hancock on primitive variables, van Leer limiter, HLLC flux (Toro, Secs. 14.4, 10.4)"},
               {"scene", {{"name", scene.info.name}, {"source", scene.source}}},
               {"status", "completed"},
               {"cells", grid.cells()},
               {"cell_width_m", grid.dx()},
               {"steps", grid.steps()},
               {"end_time", end},
               {"time_reached", grid.time()},
               {"wall_s", wall},
               {"cpu_s", cpu},
               {"boundary_fallbacks", grid.boundary_fallbacks()}};
  // The domain's totals, per unit area, as the SPH run's summary states them for its particles.
  summary["conservation"] = {
      {"mass", totals(mass0, grid.mass())},
      {"momentum", totals(momentum0, grid.momentum())},
      {"energy", totals(energy0, grid.energy())},
      {"through_faces",
       {{"mass_in", grid.left_total().mass - grid.right_total().mass},
        {"energy_in", grid.left_total().energy - grid.right_total().energy}}},
      {"note", "totals over the grid's cells; through_faces: the time integral of the face fluxes, in minus out"}};
  gauges.summarize(summary);
  std::vector<OutputFile> files = gauges.files();
  if (wl.enabled) {
    summary["wall_load"] = load.table(wl.p0, wl.height, "the momentum flux through the wall face (HLLC at the mirrored state)");
    files.push_back({"wall_load.csv", load.csv()});
  }
  files.push_back({"profiles.csv", std::move(profiles)});

  fs::create_directories(opt.out);
  remove_earlier_run(opt.out);
  write_file_atomic(opt.out / "scene.resolved.toml", resolved_scene_toml(scene));
  for (const OutputFile& f : files) write_file_atomic(opt.out / f.name, f.content);
  write_file_atomic(opt.out / "summary.json", summary.dump(2) + "\n");
  if (report)
    report->push_back(fmt::format("  domain at t = {:.6g} s: mass {:.9g}, energy {:.9g} (per unit area); mass balance "
                                  "(M - M0 - in) / M0: {:.2e}",
                                  grid.time(), grid.mass(), grid.energy(),
                                  (grid.mass() - mass0 - (grid.left_total().mass - grid.right_total().mass)) / mass0));
  return summary;
}

}  // namespace bsph
