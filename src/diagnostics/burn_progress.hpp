#pragma once
// How far the scene's charges have burnt (physics/programmed_burn.hpp), per explosive
// material: the mass-weighted burn fraction after every step, the time the last particle
// finished burning, and the detonation the burn imposes against the products' own
// (materials/chapman_jouguet.hpp): D against D_CJ, and the pressure of the weak state on the
// Rayleigh line of D, which is what a burn faster than D_CJ leaves behind its front
// (docs/validation.md, "Detonation").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnostics/run_observer.hpp"
#include "materials/chapman_jouguet.hpp"

namespace bsph {

struct Charge {
  std::int32_t material;
  std::string name;
  const Jwl* eos;
  double D, e0;  // m/s, J/kg
};

template <int D>
class BurnProgress final : public RunObserver<D> {
 public:
  explicit BurnProgress(std::vector<Charge> charges) : charges_(std::move(charges)), state_(charges_.size()) {}

  void on_start(const Particles<D>& P, const StepInfo& info) override {
    record(P, info.time);
    for (State& s : state_) s.mass0 = s.mass;
  }
  void on_step(const Particles<D>& P, const StepInfo& info) override { record(P, info.time); }

  double burnt(std::size_t k) const { return state_[k].burnt; }

  void summarize(nlohmann::json& summary, std::vector<std::string>&) const override {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t k = 0; k < charges_.size(); ++k) {
      const Charge& c = charges_[k];
      const DetonationState cj = chapman_jouguet(*c.eos, c.e0);
      const auto crossings = rayleigh_crossings(*c.eos, c.e0, 0.0, c.D);
      list.push_back({{"material", c.name},
                      {"mass", state_[k].mass0},
                      {"chemical_energy_J", state_[k].mass0 * c.e0},
                      {"burnt_fraction_end", state_[k].burnt},
                      {"burnt_at_s", state_[k].done ? nlohmann::json(*state_[k].done) : nlohmann::json(nullptr)},
                      {"D_m_per_s", c.D},
                      {"D_CJ_m_per_s", cj.D},
                      {"p_CJ_Pa", cj.p},
                      {"rho_CJ_kg_per_m3", cj.rho},
                      {"p_weak_Pa", crossings ? nlohmann::json(crossings->weak.p) : nlohmann::json(nullptr)}});
    }
    summary["burn"] = {{"charges", list},
                       {"note", "mass per unit area in 1D, per unit depth in 2D; p_weak: the weak state on the "
                                "Rayleigh line of D, which a burn faster than D_CJ leaves behind its front"}};
  }

  void persist(StateArchive& ar) override {
    ar.section("burn progress");
    ar.expect(charges_.size(), "the number of charges");
    ar(state_);
  }

 private:
  struct State {
    double mass0 = 0.0;  // at the start (the multimass correction moves mass across the charge's surface)
    double mass = 0.0, burnt = 0.0;
    std::optional<double> done;
  };

  void record(const Particles<D>& P, double t) {
    for (std::size_t k = 0; k < charges_.size(); ++k) {
      double m = 0.0, mf = 0.0;
      for (std::size_t i = 0; i < P.n_real; ++i)
        if (P.material[i] == charges_[k].material && P.burn_time[i] > 0.0) {
          m += P.m[i];
          mf += P.m[i] * P.burn_fraction[i];
        }
      State& s = state_[k];
      s.mass = m;
      s.burnt = m > 0.0 ? mf / m : 0.0;
      if (!s.done && m > 0.0 && mf == m) s.done = t;
    }
  }

  std::vector<Charge> charges_;
  std::vector<State> state_;
};

}  // namespace bsph
