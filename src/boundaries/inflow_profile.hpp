#pragma once
// The state an inflow boundary prescribes, as a function of time.
//
// Friedlander blast (paper Eqs. 38-40, after Peng et al.): overpressure
//   p^o(t) = p^o_peak (1 - t/t+) exp(-a t/t+),
// and, behind the shock that state implies (the Rankine-Hugoniot relations for a shock that
// raises p0 by p^o),
//   rho(t) / rho0 = ((g + 1) p^o + 2 g p0) / ((g - 1) p^o + 2 g p0)                  Eq. (39)
//   v_x(t) = sqrt(2 / (g p0)) a0 p^o / sqrt((g + 1) p^o + 2 g p0)                      Eq. (40)
// with a0 = sqrt(g p0 / rho0). The paper's constants: p^o_peak / p0 = 100.924, t+ = 0.5 ms,
// a = 2.72 (Ms 9.4, v_x 2883 m/s at the peak). For t > t+ the paper is silent: `Ambient`
// (the default, docs/decisions.md) holds p0, rho0 and v = 0 from t+ on, where Eqs. (38)-(40)
// themselves reach it; `NegativePhase` keeps Eqs. (38)-(40), whose overpressure goes negative
// (down to -0.9 p0 at t = 1.37 t+) and whose velocity then points out of the domain.
//
// Uniform: a constant state (tests, and a step-function shock driver).
#include <cmath>

namespace bsph {

struct InflowState {
  double rho, p, v;  // kg/m^3, Pa, m/s along the inflow normal (into the domain > 0)
};

struct InflowSpec {
  enum class Profile { Friedlander, Uniform } profile = Profile::Friedlander;
  enum class After { Ambient, NegativePhase } after = After::Ambient;
  double gamma = 1.4;
  double p0 = 1.0e5, rho0 = 1.0;             // ambient
  double peak_ratio = 100.924;               // p^o_peak / p0
  double positive_duration = 0.5e-3;         // t+, s
  double decay = 2.72;                       // a
  InflowState uniform{1.0, 1.0e5, 0.0};      // Profile::Uniform
};

inline double friedlander_overpressure(const InflowSpec& s, double t) {  // Eq. (38)
  if (t >= s.positive_duration && s.after == InflowSpec::After::Ambient) return 0.0;
  const double tau = t / s.positive_duration;
  return s.peak_ratio * s.p0 * (1.0 - tau) * std::exp(-s.decay * tau);
}

inline InflowState inflow_state(const InflowSpec& s, double t) {
  if (s.profile == InflowSpec::Profile::Uniform) return s.uniform;
  const double po = friedlander_overpressure(s, t), g = s.gamma, p0 = s.p0;
  const double a0 = std::sqrt(g * p0 / s.rho0);
  const double rho = s.rho0 * ((g + 1.0) * po + 2.0 * g * p0) / ((g - 1.0) * po + 2.0 * g * p0);  // Eq. (39)
  const double v = std::sqrt(2.0 / (g * p0)) * a0 * po / std::sqrt((g + 1.0) * po + 2.0 * g * p0);  // Eq. (40)
  return {rho, p0 + po, v};
}

}  // namespace bsph
