#pragma once
// Collects, while a run goes, what summary.json reports about it: the totals at the start and
// the end (the conservation drift), how often each time-step limit was the binding one, the
// range of dt, neighbour and h-solve statistics, and the extremes of the state.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "diagnostics/conservation.hpp"
#include "diagnostics/run_observer.hpp"
#include "sph/eval_context.hpp"

namespace bsph {

template <int D>
class RunRecorder final : public RunObserver<D> {
 public:
  void on_start(const Particles<D>& P, const StepInfo& info) override {
    initial = totals(P);
    record_eval(P, info);
    record_minima(P, info.time);
  }
  void on_step(const Particles<D>& P, const StepInfo& info) override {
    ++steps;
    dt_min = std::min(dt_min, info.dt_limit);
    dt_max = std::max(dt_max, info.dt_limit);
    ++limit_count[static_cast<int>(info.limit)];
    record_eval(P, info);
    record_minima(P, info.time);
  }
  void on_failure(const Particles<D>& P, const StepInfo&, const RunFailure&) override { final = totals(P); }
  void on_finish(const Particles<D>& P, const StepInfo&) override { final = totals(P); }

  void summarize(nlohmann::json& summary, std::vector<std::string>& report) const override;
  void persist(StateArchive& ar) override {
    ar.section("run record");
    ar(min_rho, min_u, min_p, max_speed, max_rho, initial, final, dt_min, dt_max, limit_count, evaluations,
       h_iterations, neighbours, solved, regathers, ghosts_last, reflected, steps);
  }

  // Smallest density, internal energy and pressure any particle had at any step, and when;
  // the largest speed and density (how still a fluid at rest stays).
  struct Minimum {
    double value = std::numeric_limits<double>::infinity();
    double time = 0.0;
  };
  Minimum min_rho, min_u, min_p;
  struct Maximum {
    double value = 0.0;
    double time = 0.0;
  };
  Maximum max_speed, max_rho;

  Totals<D> initial, final;
  double dt_min = std::numeric_limits<double>::infinity(), dt_max = 0.0;
  std::array<long, dt_limit_count> limit_count{};  // indexed by DtLimit
  std::uint64_t evaluations = 0, h_iterations = 0, neighbours = 0, solved = 0, regathers = 0;
  std::size_t ghosts_last = 0, reflected = 0;
  long steps = 0;

 private:
  void record_minima(const Particles<D>& P, double t) {
    for (std::size_t i = 0; i < P.n_real; ++i) {
      if (P.rho[i] < min_rho.value) min_rho = {P.rho[i], t};
      if (P.u[i] < min_u.value) min_u = {P.u[i], t};
      if (P.p[i] < min_p.value) min_p = {P.p[i], t};
      if (P.rho[i] > max_rho.value) max_rho = {P.rho[i], t};
      double v2 = 0.0;
      for (int d = 0; d < D; ++d) v2 += P.v[d][i] * P.v[d][i];
      if (v2 > max_speed.value * max_speed.value) max_speed = {std::sqrt(v2), t};
    }
  }

  // Samples the evaluation at the end of each step (the half-step one is alike).
  void record_eval(const Particles<D>& P, const StepInfo& info) {
    if (!info.eval) return;
    ++evaluations;
    solved += P.n_real;
    h_iterations += info.eval->density.iterations;
    neighbours += info.eval->density.neighbours;
    regathers += info.eval->density.regathers;
    ghosts_last = info.eval->ghosts;
    reflected += info.eval->reflected;
  }
};

template <int D>
void RunRecorder<D>::summarize(nlohmann::json& summary, std::vector<std::string>& report) const {
  using nlohmann::json;
  const double solved_count = static_cast<double>(std::max<std::uint64_t>(solved, 1));
  summary["neighbours"] = {{"mean_within_2h", static_cast<double>(neighbours) / solved_count},
                           {"h_iterations_mean", static_cast<double>(h_iterations) / solved_count},
                           {"h_regathers", regathers}};
  auto extreme = [](const auto& m) { return json{{"value", m.value}, {"time", m.time}}; };
  summary["positivity"] = {{"min_density", extreme(min_rho)},
                           {"min_internal_energy", extreme(min_u)},
                           {"min_pressure", extreme(min_p)}};
  summary["extremes"] = {{"max_speed", extreme(max_speed)}, {"max_density", extreme(max_rho)}};
  summary["ghosts"] = ghosts_last;
  summary["wall_reflections"] = reflected;
  json binding;
  for (int k = 0; k < dt_limit_count; ++k) binding[dt_limit_names[k]] = limit_count[k];
  summary["timestep"] = {{"dt_min", steps ? dt_min : 0.0}, {"dt_max", dt_max}, {"binding", binding}};
  const Drift<D> dr = drift(initial, final);
  double p0 = 0, p1 = 0;
  for (int d = 0; d < D; ++d) {
    p0 += initial.momentum[d] * initial.momentum[d];
    p1 += final.momentum[d] * final.momentum[d];
  }
  auto entry = [](double a, double b, double drift) { return json{{"initial", a}, {"final", b}, {"relative_drift", drift}}; };
  summary["conservation"] = {
      {"mass", entry(initial.mass, final.mass, dr.mass)},
      {"momentum", entry(std::sqrt(p0), std::sqrt(p1), dr.momentum)},
      {"energy", entry(initial.energy(), final.energy(), dr.energy)},
      {"note", "momentum drift is |P - P0| / sqrt(2 M E0); mirror walls exchange momentum with the fluid"}};
  // An open system (boundaries/open_buffers.hpp, which writes what crossed its faces): the
  // fluid's mass changes only by what crossed them, so this balance is its conservation check.
  // Its energy and momentum change by what the faces carry and by the work the buffers do,
  // which nothing here adds up: a drift of them would measure the blast, not the scheme, so
  // none is given.
  if (summary.contains("open_boundaries")) {
    auto& c = summary["conservation"];
    for (const char* k : {"momentum", "energy"}) c[k].erase("relative_drift");
    c["note"] = "an open domain: momentum and energy cross its faces and the buffers work on the fluid, so their "
                "change is no drift (no relative_drift given); the mass balance is in open_boundaries";
    auto& o = summary["open_boundaries"];
    const double balance =
        (final.mass - initial.mass - (o["mass_in"].get<double>() - o["mass_out"].get<double>())) / initial.mass;
    o["mass_balance_relative"] = balance;
    report.push_back(fmt::format("  mass balance (M - M0 - in + out) / M0: {:.2e}; momentum and energy cross the open faces",
                                 balance));
  } else {
    report.push_back(fmt::format("  conservation drift: mass {:.2e}, momentum {:.2e}, energy {:.2e}", dr.mass,
                                 dr.momentum, dr.energy));
  }
}

}  // namespace bsph
