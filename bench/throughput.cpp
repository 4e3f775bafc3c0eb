// Throughput of the numerical core on a 2D periodic lattice with a random velocity
// perturbation (no output, no reference): particle-updates per second (particles advanced
// one full step: two derivative evaluations with the predictor-corrector, one with the
// leapfrog), neighbour pairs per second, wall and CPU seconds and peak memory; median of
// repeats at each thread count.
//
//   build/bench/blastsph_bench [--particles N] [--steps S] [--repeats R] [--eta E]
//                              [--kernel wendland_c6|cubic_spline] [--threads 1,2]
//                              [--integrator predictor_corrector|leapfrog]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include "io/scene_parser.hpp"
#include "sim/simulation.hpp"
#include "sim/step.hpp"

namespace {

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

std::string scene_text(long per_side_x, long per_side_y, double eta, const std::string& kernel,
                       const std::string& integrator) {
  const double dx = 1.0 / per_side_x;
  return fmt::format(R"([scene]
name = "bench"
dimension = 2
end_time = 1.0
[domain]
min = [0.0, 0.0]
max = [1.0, {ly}]
boundary = {{ x = "periodic", y = "periodic" }}
[resolution]
spacing = {dx}
[time]
integrator = "{integrator}"
[kernel]
type = "{kernel}"
eta = {eta}
[[material]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4
[[region]]
material = "gas"
box = {{ min = [0.0, 0.0], max = [1.0, {ly}] }}
density = 1.0
pressure = 1.0
velocity_noise = 0.1
seed = 7
)",
                     fmt::arg("ly", per_side_y * dx), fmt::arg("dx", dx), fmt::arg("kernel", kernel), fmt::arg("eta", eta),
                     fmt::arg("integrator", integrator));
}

struct Sample {
  double wall, cpu, ups, pairs_per_s, ngb, passes;
};

Sample run_once(const bsph::Scene& scene, int steps) {
  auto sim = bsph::assemble<2>(scene);
  auto& P = sim->particles;
  bsph::Derivatives<2> f;
  auto integrator = bsph::make_integrator<2>(sim->driver.integrator, sim->driver.timestep, sim->evaluator->support());
  const double evaluations_per_step = sim->driver.integrator.leapfrog ? 1.0 : 2.0;
  bsph::first_evaluation(*sim->evaluator, P, f, 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  std::uint64_t pairs = 0, passes = 0;
  double t = 0.0;
  for (int s = 0; s < steps; ++s) {
    const double dt = bsph::choose_timestep(P, f, sim->driver.timestep).dt;
    bsph::step_once(*sim->evaluator, integrator, P, f, t, dt, [&](bsph::EvalReport&& rep) {
      pairs += rep.density.neighbours;  // pairs within 2h, self included, per evaluation
      passes += rep.density.iterations;
    });
    t += dt;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double updates = static_cast<double>(P.n_real) * steps;
  return {wall, cpu_seconds() - c0, updates / wall, static_cast<double>(pairs) / wall,
          static_cast<double>(pairs) / (evaluations_per_step * updates),
          static_cast<double>(passes) / (evaluations_per_step * updates)};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"blastsph throughput benchmark (2D periodic lattice, random velocities)"};
  long particles = 100000;
  int steps = 20, repeats = 5;
  double eta = 2.0;
  std::string kernel = "wendland_c6", integrator = "predictor_corrector";
  std::vector<int> threads = {1, 2};
  app.add_option("--particles", particles, "about this many particles");
  app.add_option("--steps", steps, "steps per repeat");
  app.add_option("--repeats", repeats, "repeats per thread count (median reported)");
  app.add_option("--eta", eta, "h = eta V^(1/2); 2.0 ~ 50 neighbours, 1.49 ~ 28");
  app.add_option("--kernel", kernel, "wendland_c6 or cubic_spline");
  app.add_option("--threads", threads, "thread counts")->delimiter(',');
  app.add_option("--integrator", integrator, "predictor_corrector or leapfrog")
      ->check(CLI::IsMember({"predictor_corrector", "leapfrog"}));
  CLI11_PARSE(app, argc, argv);

  // A strip 4:1 keeps the periodic box from being square, like a tube.
  const long ny = std::max(8L, static_cast<long>(std::lround(std::sqrt(particles / 4.0))));
  const long nx = std::max(8L, particles / ny);
  const bsph::Scene scene = bsph::parse_scene_text(scene_text(nx, ny, eta, kernel, integrator), "bench");
  fmt::print("# 2D periodic lattice {} x {} = {} particles, kernel {}, eta {}, {}, {} steps x {} repeats\n", nx, ny,
             nx * ny, kernel, eta, integrator, steps, repeats);
  fmt::print("{:>7} {:>10} {:>10} {:>14} {:>14} {:>10} {:>9} {:>10}\n", "threads", "wall_s", "cpu_s", "updates/s",
             "pairs/s", "neighbours", "h_passes", "rss_MiB");
  for (int t : threads) {
    omp_set_num_threads(t);
    std::vector<Sample> s;
    for (int r = 0; r < repeats; ++r) s.push_back(run_once(scene, steps));
    auto med = [&](auto key) {
      std::vector<double> v;
      for (auto& x : s) v.push_back(key(x));
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    };
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    fmt::print("{:>7} {:>10.3f} {:>10.3f} {:>14.4g} {:>14.4g} {:>10.2f} {:>9.3f} {:>10.1f}\n", t,
               med([](const Sample& x) { return x.wall; }), med([](const Sample& x) { return x.cpu; }),
               med([](const Sample& x) { return x.ups; }), med([](const Sample& x) { return x.pairs_per_s; }),
               med([](const Sample& x) { return x.ngb; }), med([](const Sample& x) { return x.passes; }),
               ru.ru_maxrss / 1024.0);
  }
  return 0;
}
