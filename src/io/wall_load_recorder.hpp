#pragma once
// Records the wall load at t = 0 and after every step: f_w(t) (diagnostics/wall_load.hpp)
// and the impulse I_w(t) = integral of f_w dt (trapezoidal rule over the steps), written as
// wall_load.csv; summary.json gets the measures of the paper's Tables II-III:
//   t_a      time of arrival: the first time f_w reaches 10 % of its peak (as the gauges)
//   f_max    the peak force, and when
//   f_I      the first jump: the largest force before f_w first falls 5 % below its running
//            maximum after t_a (a foam's transmitted shock before the main load; equal to
//            f_max when the first rise is the peak)
//   I_w      at 2 ms (the paper's time), when the run reaches it, and at the end.
// In 1D the force is (p - p0) times `height` (default 1 m), so a 1D run can stand for a 2D
// one of that height.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnostics/wall_load.hpp"
#include "sim/run_observer.hpp"

namespace bsph {

template <int D>
class WallLoadRecorder final : public RunObserver<D> {
 public:
  WallLoadRecorder(WallLoad<D> load, double p0, double scale) : load_(std::move(load)), p0_(p0), scale_(scale) {}

  void on_start(const Particles<D>& P, const StepInfo& info) override { sample(P, info.time); }
  void on_step(const Particles<D>& P, const StepInfo& info) override { sample(P, info.time); }

  std::string csv() const {
    std::string out = "time_s,force_N_per_m,impulse_Ns_per_m\n";
    char buf[96];
    for (std::size_t k = 0; k < t_.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g\n", t_[k], f_[k], I_[k]);
      out += buf;
    }
    return out;
  }

  nlohmann::json summary() const {
    nlohmann::json j{{"p0_Pa", p0_}, {"length_m", load_.length() * (D == 1 ? scale_ : 1.0)}};
    if (t_.empty()) return j;
    std::size_t peak = 0;
    for (std::size_t k = 1; k < f_.size(); ++k)
      if (f_[k] > f_[peak]) peak = k;
    j["f_max_N_per_m"] = f_[peak];
    j["t_max_s"] = t_[peak];
    j["impulse_end_Ns_per_m"] = I_.back();
    j["t_a_s"] = nullptr;
    j["f_first_jump_N_per_m"] = nullptr;
    j["impulse_2ms_Ns_per_m"] = nullptr;
    if (f_[peak] > 0.0) {
      const double level = 0.1 * f_[peak];
      for (std::size_t k = 1; k <= peak; ++k)
        if (f_[k] >= level) {
          const double w = (level - f_[k - 1]) / (f_[k] - f_[k - 1]);
          j["t_a_s"] = t_[k - 1] + w * (t_[k] - t_[k - 1]);
          double run = f_[k];
          std::size_t m = k;
          for (; m < f_.size() && f_[m] >= 0.95 * run; ++m) run = std::max(run, f_[m]);
          j["f_first_jump_N_per_m"] = run;
          break;
        }
    }
    for (std::size_t k = 1; k < t_.size(); ++k)
      if (t_[k] >= 2e-3) {
        const double w = (2e-3 - t_[k - 1]) / (t_[k] - t_[k - 1]);
        j["impulse_2ms_Ns_per_m"] = I_[k - 1] + w * (I_[k] - I_[k - 1]);
        break;
      }
    j["arrival_threshold"] = "f_w = 0.1 f_max";
    return j;
  }

 private:
  void sample(const Particles<D>& P, double t) {
    const double f = scale_ * load_.force(P, p0_);
    I_.push_back(t_.empty() ? 0.0 : I_.back() + 0.5 * (f + f_.back()) * (t - t_.back()));
    t_.push_back(t);
    f_.push_back(f);
  }

  WallLoad<D> load_;
  double p0_, scale_;
  std::vector<double> t_, f_, I_;
};

}  // namespace bsph
