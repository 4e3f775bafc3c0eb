#pragma once
// Collects, while a run goes, what summary.json reports about it: the totals at the start
// (for the conservation drift), how often each time-step limit was the binding one, the
// range of dt, and neighbour and h-solve statistics.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "diagnostics/conservation.hpp"
#include "sim/run_observer.hpp"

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
    dt_min = std::min(dt_min, info.dt_limit);
    dt_max = std::max(dt_max, info.dt_limit);
    ++limit_count[static_cast<int>(info.limit)];
    record_eval(P, info);
    record_minima(P, info.time);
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

  Totals<D> initial;
  double dt_min = std::numeric_limits<double>::infinity(), dt_max = 0.0;
  std::array<long, dt_limit_count> limit_count{};  // indexed by DtLimit
  std::uint64_t evaluations = 0, h_iterations = 0, neighbours = 0, solved = 0, regathers = 0;
  std::size_t ghosts_last = 0, reflected = 0;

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

}  // namespace bsph
