#pragma once
// Records the wall load at t = 0 and after every step: f_w(t), the load on the wall less the
// ambient's p0 times its area (diagnostics/wall_force_probe.hpp), and the impulse I_w(t),
// the sum over steps of dt f_w(t + dt/2): with the midpoint-rule integrator that is exactly
// the momentum the wall has taken from the fluid. Both go to wall_load.csv; summary.json gets
// the measures of the paper's Tables II-III:
//   t_a      time of arrival: the first time f_w reaches 10 % of its peak (as the gauges)
//   f_max    the peak force, and when
//   f_I      the first jump: the largest force before f_w first falls 5 % below its running
//            maximum after t_a (a foam's transmitted shock before the main load; equal to
//            f_max when the first rise is the peak)
//   I_w      at 2 ms (the paper's time), when the run reaches it, and at the end
//   f_end    the load at the end.
// In 1D the load is per unit area, times `height` (default 1 m), so a 1D run can stand for a
// 2D one of that height.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnostics/wall_force_probe.hpp"
#include "diagnostics/run_observer.hpp"

namespace bsph {

template <int D>
class WallLoadRecorder final : public RunObserver<D> {
 public:
  // length: the wall's extent (2D; 1 in 1D), for the summary; scale: the 1D height (1 in 2D).
  WallLoadRecorder(const WallForceProbe& probe, double p0, double length, double scale)
      : probe_(probe), p0_(p0), length_(length), scale_(scale) {}

  void on_start(const Particles<D>&, const StepInfo& info) override { sample(info.time); }
  void on_step(const Particles<D>&, const StepInfo& info) override { sample(info.time); }

  std::string csv() const {
    std::string out = "time_s,force_N_per_m,impulse_Ns_per_m\n";
    char buf[96];
    for (std::size_t k = 0; k < t_.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g\n", t_[k], f_[k], I_[k]);
      out += buf;
    }
    return out;
  }

  void summarize(nlohmann::json& summary, std::vector<std::string>&) const override { summary["wall_load"] = table(); }
  std::vector<OutputFile> files() const override { return {{"wall_load.csv", csv()}}; }



  void persist(StateArchive& ar) override {
    ar.section("wall load");
    ar(t_, f_, I_);
  }

 private:
  nlohmann::json table() const {
    nlohmann::json j{{"p0_Pa", p0_}, {"length_m", length_ * scale_},
                    {"method", "momentum exchanged with the wall's mirror images (pressure and viscosity pair forces)"}};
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
  }  double force(const WallForceProbe::Load& load) const { return scale_ * load.above(p0_); }

  void sample(double t) {
    const double f = force(probe_.at_full);
    I_.push_back(t_.empty() ? 0.0 : I_.back() + force(probe_.at_half) * (t - t_.back()));
    t_.push_back(t);
    f_.push_back(f);
  }

  const WallForceProbe& probe_;
  double p0_, length_, scale_;
  std::vector<double> t_, f_, I_;
};

}  // namespace bsph
