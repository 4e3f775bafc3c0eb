#pragma once
// Pressure gauges' histories: the pressure at each [[gauge]] point at t = 0 and after every
// step, kept in memory and written as one CSV (time_s, then <name>_Pa per gauge);
// summary.json gets each gauge's peak, the time of the peak, the time of arrival, and the
// positive phase of the overpressure (diagnostics/positive_phase.hpp). With [blast], the
// gauges are also set against the Kingery-Bulmash fits (diagnostics/blast_comparison.hpp).
// The SPH run (io/gauge_recorder.hpp) and the finite-volume reference (io/reference_run.hpp)
// both keep one, so their files and summaries read alike.
//
// Arrival is the first time the overpressure p - p(0) reaches a fraction (10 %) of the
// gauge's peak overpressure, interpolated linearly between samples: a fraction of the peak
// rather than a fixed pressure, so weak and strong waves are timed alike, and above the
// noise of a smoothed front's foot. A gauge whose peak overpressure stays below 1e-3 of its
// initial pressure reports no arrival (round-off wiggles are not a wave).
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnostics/blast_comparison.hpp"
#include "diagnostics/positive_phase.hpp"
#include "diagnostics/run_observer.hpp"
#include "sim/scene.hpp"
#include "sph/state_archive.hpp"

namespace bsph {

inline constexpr double gauge_arrival_fraction = 0.1;
inline constexpr double gauge_noise_floor = 1e-3;

class GaugeSeries {
 public:
  // p_ has a (possibly empty) history per gauge from the start: a run that fails before its
  // first sample still gets a summary.
  explicit GaugeSeries(const std::vector<GaugeSpec>& gauges, const BlastSpec& blast = {})
      : gauges_(gauges), blast_(blast), p_(gauges.size()) {}

  const std::vector<GaugeSpec>& gauges() const { return gauges_; }
  bool empty() const { return gauges_.empty(); }
  void set_charge_mass(double m) { charge_mass_ = m; }

  // One sample: the pressure at each gauge at time t, in the gauges' order.
  void add(double t, const std::vector<double>& pressures) {
    times_.push_back(t);
    for (std::size_t g = 0; g < gauges_.size(); ++g) p_[g].push_back(pressures[g]);
  }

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

  void summarize(nlohmann::json& summary) const {
    summary["gauges"] = table();
    if (blast_.enabled) summary["blast"] = blast().summary;
  }
  std::vector<OutputFile> files() const {
    if (!blast_.enabled) return {{"gauges.csv", csv()}};
    auto b = blast();
    return {{"gauges.csv", csv()},
            {"blast.csv", std::move(b.per_gauge_csv)},
            {"kingery_bulmash.csv", std::move(b.fits_csv)}};
  }

  void persist(StateArchive& ar) {
    ar.expect(gauges_.size(), "the number of gauges");
    ar(charge_mass_, times_, p_);
  }

 private:
  BlastComparison blast() const {
    std::vector<GaugeBlast> list;
    for (std::size_t g = 0; g < gauges_.size(); ++g) {
      GaugeBlast b;
      b.name = gauges_[g].name;
      double r2 = 0.0;
      for (std::size_t d = 0; d < gauges_[g].position.size() && d < blast_.center.size(); ++d) {
        const double dx = gauges_[g].position[d] - blast_.center[d];
        r2 += dx * dx;
      }
      b.distance = std::sqrt(r2);
      if (!p_[g].empty()) {
        const Reading r = reading(g);
        b.peak_overpressure = p_[g][r.peak] - r.p0;
        b.phase = r.phase;
      }
      list.push_back(std::move(b));
    }
    return compare_with_kingery_bulmash(blast_, charge_mass_, list);
  }

  // A gauge's history read once for the summary and the blast comparison (not empty).
  struct Reading {
    double p0;         // the pressure at t = 0
    std::size_t peak;  // the sample of the largest pressure
    std::optional<PositivePhase> phase;
  };
  Reading reading(std::size_t g) const {
    const auto& p = p_[g];
    std::size_t peak = 0;
    for (std::size_t k = 1; k < p.size(); ++k)
      if (p[k] > p[peak]) peak = k;
    return {p.front(), peak, positive_phase(times_, p, p.front())};
  }

  nlohmann::json table() const {
    nlohmann::json j = nlohmann::json::object();
    for (std::size_t g = 0; g < gauges_.size(); ++g) {
      const auto& p = p_[g];
      nlohmann::json e{{"position_m", gauges_[g].position}};
      if (p.empty()) {
        j[gauges_[g].name] = e;
        continue;
      }
      const Reading r = reading(g);
      const std::size_t peak = r.peak;
      const double p0 = r.p0, rise = p[peak] - p0;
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
      e["peak_overpressure_Pa"] = rise;
      // The positive phase around the peak (null while it has not ended).
      e["positive_impulse_Pa_s"] = nullptr;
      e["positive_duration_s"] = nullptr;
      if (r.phase && r.phase->ended) {
        e["positive_impulse_Pa_s"] = r.phase->impulse;
        e["positive_duration_s"] = r.phase->end - r.phase->start;
      }
      j[gauges_[g].name] = e;
    }
    return j;
  }

  std::vector<GaugeSpec> gauges_;
  BlastSpec blast_;
  double charge_mass_ = 0.0;
  std::vector<double> times_;
  std::vector<std::vector<double>> p_;  // [gauge][sample]
};

}  // namespace bsph
