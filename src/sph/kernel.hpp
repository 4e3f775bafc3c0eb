#pragma once
// Kernel evaluation shared by every kernel shape K (a struct with sigma, f(q), df_over_q(q)).
// W(r,h) = sigma h^-D f(q), grad_i W = sigma h^-(D+2) (f'(q)/q) (x_i - x_j),
// dW/dh = -sigma h^-(D+1) (D f + q f').
#include <algorithm>
#include <cmath>

#include "sph/kernel_cubic_spline.hpp"
#include "sph/kernel_wendland_c6.hpp"

namespace bsph {

enum class KernelType { WendlandC6, CubicSpline };

template <int D>
constexpr double inv_pow(double h) {
  const double ih = 1.0 / h;
  if constexpr (D == 1) return ih;
  if constexpr (D == 2) return ih * ih;
  return ih * ih * ih;
}

// h^D for the dimensions the core supports, without std::pow's promotion to a real power.
template <int D>
constexpr double pow_d(double h) {
  if constexpr (D == 1) return h;
  if constexpr (D == 2) return h * h;
  return h * h * h;
}

// The kernel at one smoothing length, its powers of h computed once: loops over neighbours
// then cost one multiply for q and the polynomial, no divisions.
template <class K, int D>
struct KernelAt {
  double ih;  // 1/h
  double wn;  // sigma h^-D
  double gn;  // sigma h^-(D+2)
  explicit KernelAt(double h) : ih(1.0 / h), wn(K::sigma * pow_d<D>(ih)), gn(wn * ih * ih) {}

  double w(double r) const { return wn * K::f(r * ih); }
  double grad_factor(double r) const { return gn * K::df_over_q(r * ih); }
  // W and dW/dh at r: the two sums of the density/h solve.
  void w_dwdh(double r, double& w, double& dwdh) const {
    const double q = r * ih;
    double f, dfq;
    K::f_dfq(q, f, dfq);
    from_shape(q, f, dfq, w, dwdh);
  }
  // The same, 0 at r >= rmax (the support), without a branch: a loop over candidates then
  // vectorises. The polynomial is read at q <= 2 only and its values there are multiplied by
  // 1 or 0, which the compiler may compute for every lane (a select of a product it may not,
  // as the product could trap).
  void w_dwdh_within(double r, double rmax, double& w, double& dwdh) const {
    const double q = std::min(r, rmax) * ih;
    double f, dfq;
    K::f_dfq_inside(q, f, dfq);
    from_shape(q, f, dfq, w, dwdh);
    const double inside = static_cast<double>(r < rmax);
    w = w * inside + 0.0;  // + 0: a masked -0 becomes the scalar form's +0
    dwdh = dwdh * inside + 0.0;
  }

 private:
  // W and dW/dh from the shape f(q) and f'(q)/q.
  void from_shape(double q, double f, double dfq, double& w, double& dwdh) const {
    w = wn * f;
    dwdh = -wn * ih * (D * f + q * q * dfq);
  }
};

// f'(q)/q, 0 at q >= support, without a branch (as KernelAt::w_dwdh_within).
template <class K>
inline double df_over_q_within(double q) {
  return K::df_over_q_inside(std::min(q, K::support)) * static_cast<double>(q < K::support) + 0.0;
}

template <class K, int D>
struct KernelEval {
  static double w(double r, double h) { return K::sigma * inv_pow<D>(h) * K::f(r / h); }

  // Scalar g such that grad_i W(r_ij, h) = g * (x_i - x_j).
  static double grad_factor(double r, double h) {
    const double ih = 1.0 / h;
    return K::sigma * inv_pow<D>(h) * ih * ih * K::df_over_q(r * ih);
  }

  static double dw_dh(double r, double h) {
    const double q = r / h;
    return -K::sigma * inv_pow<D>(h) / h * (D * K::f(q) + q * q * K::df_over_q(q));
  }
};

}  // namespace bsph
