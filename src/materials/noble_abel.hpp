#pragma once
// Noble-Abel pseudo-gas for wet aqueous foam, Eqs. (19)-(22) read with a covolume
// (docs/decisions.md, "Aqueous foam: the liquid fraction as a covolume"): the liquid, a fraction alpha_f0 of the volume at rest, is incompressible
// on the scales of interest, so it acts as a covolume b = alpha_f0 / rho_f0 per unit mass:
//   p = (gamma_f - 1) rho u / (1 - b rho),   c^2 = gamma_f p / (rho (1 - b rho)).
// At rest (alpha_f0 = 0.1, rho_f0 = 100.9 kg/m^3, gamma_f = 1.441, p = 1e5 Pa) c = 40 m/s; the
// paper quotes a measured 36 m/s. Compression towards rho = 1/b (all liquid) is where the
// model ends: states with 1 - b rho <= 0 are inadmissible.
#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "materials/eos.hpp"

namespace bsph {

class NobleAbel final : public Eos {
 public:
  NobleAbel(double gamma, double covolume) : gamma_(gamma), b_(covolume) {}
  std::string_view kind() const override { return "noble_abel"; }
  double gamma() const { return gamma_; }
  double covolume() const { return b_; }

  PressureSound evaluate(double rho, double u) const override {
    const double free = 1.0 - b_ * rho;  // the gas's share of the volume
    const double p = (gamma_ - 1.0) * rho * u / free;
    return {p, std::sqrt(gamma_ * p / (rho * free))};
  }

  double internal_energy(double rho, double p) const override { return p * (1.0 - b_ * rho) / ((gamma_ - 1.0) * rho); }

  std::optional<std::string> inadmissible(double rho, double u) const override {
    if (!(rho > 0.0) || !std::isfinite(rho)) return "density must be positive and finite";
    if (!(b_ * rho < 1.0))
      return fmt::format("compressed to rho = {:.6g} kg/m^3, at or beyond the liquid density 1/b = {:.6g} kg/m^3",
                         rho, 1.0 / b_);
    if (!(u >= 0.0) || !std::isfinite(u)) return "specific internal energy must be non-negative and finite";
    return std::nullopt;
  }

 private:
  double gamma_, b_;
};

}  // namespace bsph
