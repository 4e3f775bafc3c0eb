#pragma once
// Pressure gauges in an SPH run: each [[gauge]] point's pressure by the kernel interpolation
// of the particles (diagnostics/point_interpolation.hpp), at t = 0 and after every step, into
// a GaugeSeries (io/gauge_series.hpp: gauges.csv and summary.json "gauges", "blast").
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnostics/point_interpolation.hpp"
#include "diagnostics/run_observer.hpp"
#include "io/gauge_series.hpp"
#include "sim/scene.hpp"

namespace bsph {

template <int D>
class GaugeRecorder final : public RunObserver<D> {
 public:
  GaugeRecorder(const std::vector<GaugeSpec>& gauges, KernelType kernel, const BlastSpec& blast = {})
      : series_(gauges, blast), kernel_(kernel), blast_(blast.enabled) {
    for (const auto& g : gauges) {
      std::array<double, D> x{};
      for (int d = 0; d < D; ++d) x[d] = g.position[d];
      points_.push_back(x);
    }
  }

  void on_start(const Particles<D>& P, const StepInfo& info) override {
    sample(P, info.time);
    // The charge: every particle with a burn (sim/initial_conditions.cpp lights the explosive).
    if (!blast_) return;
    double charge = 0.0;
    for (std::size_t i = 0; i < P.n_real; ++i)
      if (!P.burn_time.empty() && P.burn_time[i] > 0.0) charge += P.m[i];
    series_.set_charge_mass(charge);
  }
  void on_step(const Particles<D>& P, const StepInfo& info) override { sample(P, info.time); }

  bool empty() const { return series_.empty(); }
  void summarize(nlohmann::json& summary, std::vector<std::string>&) const override { series_.summarize(summary); }
  std::vector<OutputFile> files() const override { return series_.files(); }

  void persist(StateArchive& ar) override {
    ar.section("gauges");
    series_.persist(ar);
  }

 private:
  void sample(const Particles<D>& P, double t) {
    pressures_.resize(points_.size());
    for (std::size_t g = 0; g < points_.size(); ++g) pressures_[g] = interpolate_at<D>(kernel_, P, P.p, points_[g]);
    series_.add(t, pressures_);
  }

  GaugeSeries series_;
  KernelType kernel_;
  bool blast_;
  std::vector<std::array<double, D>> points_;
  std::vector<double> pressures_;
};

}  // namespace bsph
