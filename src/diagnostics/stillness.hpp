#pragma once
// How still a fluid that should stay at rest stays (cases/trap/quiescent_trap.toml): after
// every step, the mass-weighted rms speed sqrt(sum m v^2 / sum m) and the mass-weighted rms
// spread of the density about its mean, relative to the mean. Both start at what the initial
// lattice gives and are discretisation errors of the boundaries and the lattice; the run
// keeps their largest values (with when) and their time averages from `late_from` to the end,
// which leave out the first transient of the start (docs/validation.md, "Obstacles").
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "diagnostics/conservation.hpp"
#include "diagnostics/run_observer.hpp"

namespace bsph {

template <int D>
class Stillness final : public RunObserver<D> {
 public:
  explicit Stillness(double late_from) : late_from_(late_from) {}

  struct Measure {
    double max = 0.0, max_time = 0.0;
    double late_integral = 0.0;
    void take(double value, double t, double late_dt) {
      if (value > max) {
        max = value;
        max_time = t;
      }
      late_integral += value * late_dt;
    }
  };

  void on_start(const Particles<D>& P, const StepInfo& info) override { record(P, info.time, 0.0); }
  void on_step(const Particles<D>& P, const StepInfo& info) override { record(P, info.time, info.dt); }

  const Measure& rms_speed() const { return speed_; }
  const Measure& density_spread() const { return spread_; }
  double late_from() const { return late_from_; }
  // Time averages over [late_from, the time reached]; 0 when the run did not get there.
  double late_mean(const Measure& m) const { return late_time_ > 0.0 ? m.late_integral / late_time_ : 0.0; }

  std::string csv() const {
    std::string s = "time_s,rms_speed_m_per_s,density_spread\n";
    for (const Row& r : rows_) s += fmt::format("{:.9g},{:.9g},{:.9g}\n", r.t, r.speed, r.spread);
    return s;
  }

  void summarize(nlohmann::json& summary, std::vector<std::string>&) const override {
    auto measure = [&](const Measure& m) {
      return nlohmann::json{{"max", m.max}, {"max_time", m.max_time}, {"late_mean", late_mean(m)}};
    };
    summary["stillness"] = {{"late_from", late_from_},
                            {"rms_speed", measure(speed_)},
                            {"density_spread", measure(spread_)},
                            {"history", "stillness.csv"}};
  }
  std::vector<OutputFile> files() const override { return {{"stillness.csv", csv()}}; }

  void persist(StateArchive& ar) override {
    ar.section("stillness");
    ar(late_time_, speed_, spread_, rows_);
  }

 private:
  void record(const Particles<D>& P, double t, double dt) {
    const Totals<D> sums = totals(P);  // the mass and kinetic energy conservation reports
    if (!(sums.mass > 0.0)) return;
    double mrho = 0.0, mrho2 = 0.0;
    for (std::size_t i = 0; i < P.n_real; ++i) {
      mrho += P.m[i] * P.rho[i];
      mrho2 += P.m[i] * P.rho[i] * P.rho[i];
    }
    const double speed = std::sqrt(2.0 * sums.kinetic / sums.mass), mean = mrho / sums.mass;
    const double spread = std::sqrt(std::max(0.0, mrho2 / sums.mass - mean * mean)) / mean;
    // The part of the step after late_from counts towards the late averages, with the step's
    // end value (the rectangle rule; the steps are many and short).
    const double late_dt = std::clamp(t - late_from_, 0.0, dt);
    late_time_ += late_dt;
    speed_.take(speed, t, late_dt);
    spread_.take(spread, t, late_dt);
    rows_.push_back({t, speed, spread});
  }

  struct Row {
    double t, speed, spread;
  };
  double late_from_;
  double late_time_ = 0.0;
  Measure speed_, spread_;
  std::vector<Row> rows_;
};

}  // namespace bsph
