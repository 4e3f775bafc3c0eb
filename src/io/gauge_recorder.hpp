#pragma once
// Pressure gauges: the pressure at each [[gauge]] point at t = 0 and after every step, kept
// in memory and written as one CSV (time_s, then <name>_Pa per gauge); summary.json gets each
// gauge's peak, the time of the peak and the time of arrival.
//
// Arrival is the first time the overpressure p - p(0) reaches a fraction (10 %) of the
// gauge's peak overpressure, interpolated linearly between samples: a fraction of the peak
// rather than a fixed pressure, so weak and strong waves are timed alike, and above the
// noise of a smoothed front's foot. A gauge whose peak overpressure stays below 1e-3 of its
// initial pressure reports no arrival (round-off wiggles are not a wave).
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnostics/point_interpolation.hpp"
#include "diagnostics/run_observer.hpp"
#include "sim/scene.hpp"

namespace bsph {

inline constexpr double gauge_arrival_fraction = 0.1;
inline constexpr double gauge_noise_floor = 1e-3;

template <int D>
class GaugeRecorder final : public RunObserver<D> {
 public:
  // p_ has a (possibly empty) history per gauge from the start: a run that fails before its
  // first sample still gets a summary.
  GaugeRecorder(const std::vector<GaugeSpec>& gauges, KernelType kernel)
      : gauges_(gauges), kernel_(kernel), p_(gauges.size()) {
    for (const auto& g : gauges_) {
      std::array<double, D> x{};
      for (int d = 0; d < D; ++d) x[d] = g.position[d];
      points_.push_back(x);
    }
  }

  void on_start(const Particles<D>& P, const StepInfo& info) override { sample(P, info.time); }
  void on_step(const Particles<D>& P, const StepInfo& info) override { sample(P, info.time); }

  bool empty() const { return gauges_.empty(); }

  std::string csv() const {
    std::string out = "time_s";
    for (const auto& g : gauges_) out += "," + g.name + "_Pa";
    out += "\n";
    char buf[32];
    for (std::size_t k = 0; k < times_.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.9g", times_[k]);
      out += buf;
      for (std::size_t g = 0; g < gauges_.size(); ++g) {
        std::snprintf(buf, sizeof buf, ",%.9g", p_[g][k]);
        out += buf;
      }
      out += "\n";
    }
    return out;
  }

  void summarize(nlohmann::json& summary, std::vector<std::string>&) const override { summary["gauges"] = table(); }
  std::vector<OutputFile> files() const override { return {{"gauges.csv", csv()}}; }



 private:
  nlohmann::json table() const {
    nlohmann::json j = nlohmann::json::object();
    for (std::size_t g = 0; g < gauges_.size(); ++g) {
      const auto& p = p_[g];
      nlohmann::json e{{"position_m", gauges_[g].position}};
      if (p.empty()) {
        j[gauges_[g].name] = e;
        continue;
      }
      std::size_t peak = 0;
      for (std::size_t k = 1; k < p.size(); ++k)
        if (p[k] > p[peak]) peak = k;
      const double p0 = p.front(), rise = p[peak] - p0;
      e["initial_pressure_Pa"] = p0;
      e["peak_pressure_Pa"] = p[peak];
      e["peak_time_s"] = times_[peak];
      e["arrival_time_s"] = nullptr;
      if (rise > gauge_noise_floor * std::abs(p0) && rise > 0.0) {
        const double level = p0 + gauge_arrival_fraction * rise;
        for (std::size_t k = 1; k <= peak; ++k)
          if (p[k] >= level) {
            const double w = (level - p[k - 1]) / (p[k] - p[k - 1]);
            e["arrival_time_s"] = times_[k - 1] + w * (times_[k] - times_[k - 1]);
            break;
          }
      }
      e["arrival_threshold"] = "p - p(0) = 0.1 (p_peak - p(0)), if p_peak - p(0) > 1e-3 |p(0)|";
      j[gauges_[g].name] = e;
    }
    return j;
  }  void sample(const Particles<D>& P, double t) {
    times_.push_back(t);
    for (std::size_t g = 0; g < gauges_.size(); ++g)
      p_[g].push_back(interpolate_at<D>(kernel_, P, P.p, points_[g]));
  }

  std::vector<GaugeSpec> gauges_;
  KernelType kernel_;
  std::vector<std::array<double, D>> points_;
  std::vector<double> times_;
  std::vector<std::vector<double>> p_;  // [gauge][sample]
};

}  // namespace bsph
