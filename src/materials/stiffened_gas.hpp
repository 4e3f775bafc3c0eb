#pragma once
// Stiffened gas, Eq. (18) (Sugiyama et al. for polystyrene foam; Harlow & Amsden for water):
//   p = (gamma - 1) rho u - gamma p_inf,   c^2 = gamma (p + p_inf) / rho.
// p_inf is the paper's b. A state is admissible while p + p_inf > 0, i.e. rho u > p_inf: below,
// the sound speed is imaginary (the material "cavitates"); the model cannot go there.
//
// A pressure cutoff p_min > -p_inf (the hydrodynamic tensile limit of hydrocodes: LS-DYNA's
// *MAT_NULL PC, Autodyn's hydro P_min) makes the material hold no more tension than -p_min:
//   p = max((gamma - 1) rho u - gamma p_inf, p_min),   c^2 = gamma (p + p_inf) / rho,
// and every state of positive density is admissible. A foam torn apart into a near void
// then stops at p_min instead of stopping the run. The force and the work use the same p, so
// energy is still conserved exactly; what is given up is the EOS below p_min
// (docs/decisions.md, "Stiffened gas: tension, and a pressure cutoff"). Without one,
// p_min = -p_inf: the model's own limit.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "materials/eos.hpp"

namespace bsph {

class StiffenedGas final : public Eos {
 public:
  StiffenedGas(double gamma, double p_inf, double p_min) : gamma_(gamma), p_inf_(p_inf), p_min_(p_min) {}
  StiffenedGas(double gamma, double p_inf) : StiffenedGas(gamma, p_inf, -p_inf) {}
  std::string_view kind() const override { return "stiffened_gas"; }
  double gamma() const { return gamma_; }
  double p_inf() const { return p_inf_; }

  PressureSound evaluate(double rho, double u) const override {
    const double p = std::max((gamma_ - 1.0) * rho * u - gamma_ * p_inf_, p_min_);
    return {p, std::sqrt(gamma_ * (p + p_inf_) / rho)};
  }

  double internal_energy(double rho, double p) const override { return (p + gamma_ * p_inf_) / ((gamma_ - 1.0) * rho); }

  std::optional<std::string> inadmissible(double rho, double u) const override {
    if (!(rho > 0.0) || !std::isfinite(rho)) return "density must be positive and finite";
    if (!std::isfinite(u)) return "specific internal energy must be finite";
    if (!(p_min_ > -p_inf_) && !(rho * u > p_inf_))  // no cutoff: the model's own range
      return fmt::format("p + p_inf = (gamma - 1)(rho u - p_inf) must be positive: rho u = {:.6g} Pa is not above "
                         "p_inf = {:.6g} Pa (the pressure would be {:.6g} Pa)",
                         rho * u, p_inf_, (gamma_ - 1.0) * rho * u - gamma_ * p_inf_);
    return std::nullopt;
  }

 private:
  double gamma_, p_inf_, p_min_;  // p_min_ = -p_inf_: no cutoff
};

}  // namespace bsph
