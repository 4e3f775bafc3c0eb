#pragma once
// The share of a material's particles that has passed x = x_exit, after every step: with the
// equal-volume lattice of the paper's set-up this is n_f V_p0 / V_f0, the volume of foam that
// has left the trap over the foam's initial volume (Figs. 13b, 17b).
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "diagnostics/run_observer.hpp"

namespace bsph {

template <int D>
class MaterialEscape final : public RunObserver<D> {
 public:
  // `name`: the material's, for the summary.
  MaterialEscape(std::int32_t material, std::string name, double x_exit)
      : material_(material), name_(std::move(name)), x_(x_exit) {}

  void on_start(const Particles<D>& P, const StepInfo& info) override {
    initial_ = count(P, false);
    record(P, info.time);
  }
  void on_step(const Particles<D>& P, const StepInfo& info) override { record(P, info.time); }

  std::size_t initial() const { return initial_; }
  double last() const { return share_.empty() ? 0.0 : share_.back(); }
  double peak() const {
    double m = 0.0;
    for (double s : share_) m = std::max(m, s);
    return m;
  }
  std::string csv() const {
    std::string s = "time_s,escaped_fraction\n";
    for (std::size_t k = 0; k < time_.size(); ++k) s += fmt::format("{:.9g},{:.9g}\n", time_[k], share_[k]);
    return s;
  }

  void summarize(nlohmann::json& summary, std::vector<std::string>&) const override {
    summary["escape"] = {{"material", name_}, {"x", x_}, {"particles", initial()}, {"fraction_end", last()},
                         {"fraction_max", peak()}, {"history", "escape.csv"}};
  }
  std::vector<OutputFile> files() const override { return {{"escape.csv", csv()}}; }

  void persist(StateArchive& ar) override {
    ar.section("escape");
    ar(initial_, time_, share_);
  }

 private:
  std::size_t count(const Particles<D>& P, bool passed) const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < P.n_real; ++i) n += P.material[i] == material_ && (!passed || P.x[0][i] > x_);
    return n;
  }
  void record(const Particles<D>& P, double t) {
    time_.push_back(t);
    share_.push_back(initial_ > 0 ? static_cast<double>(count(P, true)) / static_cast<double>(initial_) : 0.0);
  }

  std::int32_t material_;
  std::string name_;
  double x_;
  std::size_t initial_ = 0;
  std::vector<double> time_, share_;
};

}  // namespace bsph
