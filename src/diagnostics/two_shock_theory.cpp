#include "diagnostics/two_shock_theory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bsph {

double oblique_shock_deflection(double g, double M, double beta) {
  const double s2 = std::sin(beta) * std::sin(beta);
  const double num = 2.0 / std::tan(beta) * (M * M * s2 - 1.0);
  const double den = M * M * (g + std::cos(2.0 * beta)) + 2.0;
  return std::atan(num / den);
}

std::optional<RegularReflection> regular_reflection(double g, double S, double rho1, double u1, double p1,
                                                    double theta_w) {
  // R moves along the wall at S / cos(theta_w); in its frame the gas behind the incident
  // shock moves at q1 = (u1 - S, -S tan theta_w), the gas ahead along the wall towards R.
  const double qx = u1 - S, qy = -S * std::tan(theta_w);
  const double q = std::hypot(qx, qy);
  const double c1 = std::sqrt(g * p1 / rho1);
  const double M1 = q / c1;
  if (!(M1 > 1.0)) return std::nullopt;
  // Angle between q1 and the direction towards R along the wall, -(cos, sin).
  const double cos_t = -(qx * std::cos(theta_w) + qy * std::sin(theta_w)) / q;
  const double theta1 = std::acos(std::clamp(cos_t, -1.0, 1.0));
  // The deflection rises from 0 at the Mach angle to its largest at beta_max, then falls.
  const double mu = std::asin(1.0 / M1), half_pi = 0.5 * std::numbers::pi;
  double a = mu, b = half_pi;
  for (int k = 0; k < 200; ++k) {  // golden-section search for beta_max
    const double m1 = b - 0.618033988749895 * (b - a), m2 = a + 0.618033988749895 * (b - a);
    if (oblique_shock_deflection(g, M1, m1) < oblique_shock_deflection(g, M1, m2))
      a = m1;
    else
      b = m2;
  }
  const double beta_max = 0.5 * (a + b);
  if (oblique_shock_deflection(g, M1, beta_max) < theta1) return std::nullopt;
  double lo = mu, hi = beta_max;  // the weak root
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (oblique_shock_deflection(g, M1, mid) < theta1 ? lo : hi) = mid;
  }
  const double beta = 0.5 * (lo + hi);
  const double mn2 = std::pow(M1 * std::sin(beta), 2);
  RegularReflection r;
  r.deflection = theta1;
  r.mach_1 = M1;
  r.shock_angle = beta;
  r.wall_angle = beta - theta1;
  r.pressure = p1 * (1.0 + 2.0 * g / (g + 1.0) * (mn2 - 1.0));
  r.density = rho1 * (g + 1.0) * mn2 / ((g - 1.0) * mn2 + 2.0);
  return r;
}

}  // namespace bsph
