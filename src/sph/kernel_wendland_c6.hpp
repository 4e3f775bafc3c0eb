#pragma once
// Wendland psi_{3,3} (C6) kernel, the paper's choice (Sec. II F): support 2h, i.e. H = 4 dx
// with h = 2 dx. psi_{3,3} is positive definite up to three dimensions, so the same shape
// serves 1D and 2D; only the normalisation changes with the dimension (Wendland 1995;
// Dehnen & Aly 2012, Table 1 gives the 3D constant; the 1D and 2D ones follow from the
// radial integral of the same polynomial and are checked numerically in the tests).
#include <numbers>

namespace bsph {

template <int D>
struct WendlandC6 {
  static_assert(D >= 1 && D <= 3);
  static constexpr const char* name = "wendland_c6";
  static constexpr double support = 2.0;  // in units of h

  // W(r, h) = sigma / h^D f(q), q = r/h in [0, 2).
  static constexpr double sigma = [] {
    // Normalisation for support radius H = 2h, divided by 2^D to refer it to h.
    if constexpr (D == 1) return (15.0 / 8.0) / 2.0;
    if constexpr (D == 2) return (78.0 / (7.0 * std::numbers::pi)) / 4.0;
    return (1365.0 / (64.0 * std::numbers::pi)) / 8.0;
  }();

  static constexpr double f(double q) {
    const double x = 0.5 * q;
    if (x >= 1.0) return 0.0;
    const double t = 1.0 - x;
    const double t2 = t * t, t4 = t2 * t2, t8 = t4 * t4;
    return t8 * (((32.0 * x + 25.0) * x + 8.0) * x + 1.0);
  }

  // f'(q)/q: finite at q = 0, so the gradient needs no division by r.
  static constexpr double df_over_q(double q) { return 0.5 * q >= 1.0 ? 0.0 : df_over_q_inside(q); }

  // f and f'/q together, sharing (1-x)^7.
  static constexpr void f_dfq(double q, double& f, double& dfq) {
    if (0.5 * q >= 1.0) {
      f = dfq = 0.0;
      return;
    }
    f_dfq_inside(q, f, dfq);
  }

  // The same two for q <= 2 only, without the test: callers that mask the result themselves
  // (sph/kernel.hpp) leave the loop around them free of branches, so it vectorises.
  // d/dx[(1-x)^8 (32x^3+25x^2+8x+1)] = -22 x (1-x)^7 (16x^2+7x+1), and d/dq = d/dx / 2.
  static constexpr double df_over_q_inside(double q) {
    const double x = 0.5 * q;
    const double t = 1.0 - x;
    const double t2 = t * t, t4 = t2 * t2, t7 = t4 * t2 * t;
    return -5.5 * t7 * ((16.0 * x + 7.0) * x + 1.0);
  }
  static constexpr void f_dfq_inside(double q, double& f, double& dfq) {
    const double x = 0.5 * q;
    const double t = 1.0 - x;
    const double t2 = t * t, t4 = t2 * t2, t7 = t4 * t2 * t;
    f = t7 * t * (((32.0 * x + 25.0) * x + 8.0) * x + 1.0);
    dfq = -5.5 * t7 * ((16.0 * x + 7.0) * x + 1.0);
  }
};

}  // namespace bsph
