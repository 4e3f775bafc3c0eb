#pragma once
// The equation-of-state interface every material implements (Sec. II B). The core asks for
// pressure and sound speed from density and specific internal energy; scene set-up asks for
// the internal energy that gives a prescribed (rho, p).
#include <optional>
#include <string>
#include <string_view>

namespace bsph {

struct PressureSound {
  double p;  // Pa
  double c;  // m/s
};

class Eos {
 public:
  virtual ~Eos() = default;
  virtual std::string_view kind() const = 0;

  // Pressure and sound speed at (rho [kg/m^3], u [J/kg]); only called on admissible states.
  virtual PressureSound evaluate(double rho, double u) const = 0;

  // The specific internal energy that gives pressure p at density rho.
  virtual double internal_energy(double rho, double p) const = 0;

  // Why (rho, u) lies outside the model's range, or nothing when it is admissible.
  virtual std::optional<std::string> inadmissible(double rho, double u) const = 0;
};

}  // namespace bsph
