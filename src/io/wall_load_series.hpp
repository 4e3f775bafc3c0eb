#pragma once
// A wall load's history: f_w(t) at t = 0 and after every step, and the impulse I_w(t), the
// sum over steps of dt f_w(t + dt/2) (with the midpoint-rule integrator exactly the momentum
// the wall has taken from the fluid). Both go to wall_load.csv; summary.json gets the
// measures of the paper's Tables II-III:
//   t_a      time of arrival: the first time f_w reaches 10 % of its peak (as the gauges)
//   f_max    the peak force, and when
//   f_I      the first jump: the largest force before f_w first falls 5 % below its running
//            maximum after t_a (a foam's transmitted shock before the main load; equal to
//            f_max when the first rise is the peak)
//   I_w      at 2 ms (the paper's time), when the run reaches it, and at the end
//   f_end    the load at the end.
// The SPH run (io/wall_load_recorder.hpp) and the finite-volume reference
// (io/reference_run.hpp) both keep one, so their files and summaries read alike.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sph/state_archive.hpp"

namespace bsph {

class WallLoadSeries {
 public:
  // f: the load at time t; f_half: the load at the middle of the step that ended at t.
  void add(double t, double f, double f_half) {
    I_.push_back(t_.empty() ? 0.0 : I_.back() + f_half * (t - t_.back()));
    t_.push_back(t);
    f_.push_back(f);
  }

  std::string csv() const {
    std::string out = "time_s,force_N_per_m,impulse_Ns_per_m\n";
    char buf[96];
    for (std::size_t k = 0; k < t_.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g\n", t_[k], f_[k], I_[k]);
      out += buf;
    }
    return out;
  }

  // length: the wall's extent (the 1D height); method: how f_w was measured.
  nlohmann::json table(double p0, double length, const std::string& method) const {
    nlohmann::json j{{"p0_Pa", p0}, {"length_m", length}, {"method", method}};
    if (t_.empty()) return j;
    std::size_t peak = 0;
    for (std::size_t k = 1; k < f_.size(); ++k)
      if (f_[k] > f_[peak]) peak = k;
    j["f_max_N_per_m"] = f_[peak];
    j["t_max_s"] = t_[peak];
    j["impulse_end_Ns_per_m"] = I_.back();
    j["f_end_N_per_m"] = f_.back();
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

  void persist(StateArchive& ar) { ar(t_, f_, I_); }

 private:
  std::vector<double> t_, f_, I_;
};

}  // namespace bsph
