#pragma once
// Cubic B-spline (M4) kernel with support 2h (Monaghan & Lattanzio 1985), offered as the
// classic alternative to Wendland C6 for comparison studies. It is prone to the pairing
// instability at large neighbour numbers (Dehnen & Aly 2012), so keep eta near 1.2-1.3.
#include <numbers>

namespace bsph {

template <int D>
struct CubicSpline {
  static_assert(D >= 1 && D <= 3);
  static constexpr const char* name = "cubic_spline";
  static constexpr double support = 2.0;

  static constexpr double sigma = [] {
    if constexpr (D == 1) return 2.0 / 3.0;
    if constexpr (D == 2) return 10.0 / (7.0 * std::numbers::pi);
    return 1.0 / std::numbers::pi;
  }();

  static constexpr double f(double q) {
    if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return 0.25 * t * t * t;
    }
    return 0.0;
  }

  static constexpr double df_over_q(double q) {
    if (q < 1.0) return -3.0 + 2.25 * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * t * t / q;
    }
    return 0.0;
  }

  static constexpr void f_dfq(double q, double& f_out, double& dfq_out) {
    f_out = f(q);
    dfq_out = df_over_q(q);
  }
  // For q <= 2; the pieces keep their tests (this kernel is the comparison option, not the
  // one the vectorised loops are tuned for).
  static constexpr double df_over_q_inside(double q) { return df_over_q(q); }
  static constexpr void f_dfq_inside(double q, double& f_out, double& dfq_out) { f_dfq(q, f_out, dfq_out); }
};

}  // namespace bsph
