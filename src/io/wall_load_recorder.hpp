#pragma once
// Records the wall load at t = 0 and after every step (io/wall_load_series.hpp): f_w(t), the
// load on the wall less the ambient's p0 times its area (diagnostics/wall_force_probe.hpp).
// In 1D the load is per unit area, times `height` (default 1 m), so a 1D run can stand for a
// 2D one of that height.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnostics/run_observer.hpp"
#include "diagnostics/wall_force_probe.hpp"
#include "io/wall_load_series.hpp"

namespace bsph {

template <int D>
class WallLoadRecorder final : public RunObserver<D> {
 public:
  // length: the wall's extent (2D; 1 in 1D), for the summary; scale: the 1D height (1 in 2D).
  WallLoadRecorder(const WallForceProbe& probe, double p0, double length, double scale)
      : probe_(probe), p0_(p0), length_(length), scale_(scale) {}

  void on_start(const Particles<D>&, const StepInfo& info) override { sample(info.time); }
  void on_step(const Particles<D>&, const StepInfo& info) override { sample(info.time); }

  void summarize(nlohmann::json& summary, std::vector<std::string>&) const override {
    summary["wall_load"] = series_.table(
        p0_, length_ * scale_, "momentum exchanged with the wall's mirror images (pressure and viscosity pair forces)");
  }
  std::vector<OutputFile> files() const override { return {{"wall_load.csv", series_.csv()}}; }

  void persist(StateArchive& ar) override {
    ar.section("wall load");
    series_.persist(ar);
  }

 private:
  double force(const WallForceProbe::Load& load) const { return scale_ * load.above(p0_); }
  void sample(double t) { series_.add(t, force(probe_.at_full), force(probe_.at_half)); }

  const WallForceProbe& probe_;
  double p0_, length_, scale_;
  WallLoadSeries series_;
};

}  // namespace bsph
