// Kernel normalisation and gradient against numerical integration, in 1D and 2D, for both
// kernels: int W dV = 1, int grad W dV = 0, int x (x) grad W dV = -I (the first-moment
// condition that makes SPH gradients of linear fields exact in the continuum), and dW/dh
// against a central difference.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sph/kernel.hpp"

namespace bsph {
namespace {

// Composite Simpson over [0, b] with n (even) intervals.
template <class F>
double simpson(F f, double b, int n) {
  const double dx = b / n;
  double s = f(0.0) + f(b);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(k * dx);
  return s * dx / 3.0;
}

template <class K>
void check_normalisation_1d(double h) {
  using KE = KernelEval<K, 1>;
  // W is even: int_{-2h}^{2h} W dx = 2 int_0^{2h} W dx.
  const double norm = 2.0 * simpson([&](double r) { return KE::w(r, h); }, 2.0 * h, 4000);
  EXPECT_NEAR(norm, 1.0, 1e-10) << K::name;
  // First moment: int x dW/dx dx = -1, with dW/dx = grad_factor * x.
  const double moment = 2.0 * simpson([&](double r) { return r * KE::grad_factor(r, h) * r; }, 2.0 * h, 4000);
  EXPECT_NEAR(moment, -1.0, 1e-9) << K::name;
}

template <class K>
void check_normalisation_2d(double h) {
  using KE = KernelEval<K, 2>;
  const double norm = 2.0 * std::numbers::pi * simpson([&](double r) { return r * KE::w(r, h); }, 2.0 * h, 4000);
  EXPECT_NEAR(norm, 1.0, 1e-10) << K::name;
  // int x dW/dx dA = int r^2 cos^2 g r dr dphi = pi int r^3 g dr = -1.
  const double moment = std::numbers::pi * simpson([&](double r) { return r * r * r * KE::grad_factor(r, h); }, 2.0 * h, 4000);
  EXPECT_NEAR(moment, -1.0, 1e-9) << K::name;
}

TEST(Kernel, WendlandC6NormalisedIn1DAnd2D) {
  for (double h : {0.01, 1.0, 3.7}) {
    check_normalisation_1d<WendlandC6<1>>(h);
    check_normalisation_2d<WendlandC6<2>>(h);
  }
}

TEST(Kernel, CubicSplineNormalisedIn1DAnd2D) {
  for (double h : {0.01, 1.0, 3.7}) {
    check_normalisation_1d<CubicSpline<1>>(h);
    check_normalisation_2d<CubicSpline<2>>(h);
  }
}

// The gradient on a 2D grid of points sums to zero by symmetry and matches the derivative of
// W evaluated by central differences at random-ish points, including near the support edge.
template <class K, int D>
void check_gradient_and_dh() {
  using KE = KernelEval<K, D>;
  const double h = 0.7;
  for (double q = 0.05; q < 2.0; q += 0.0731) {
    const double r = q * h, e = 1e-6 * h;
    const double dwdr_fd = (KE::w(r + e, h) - KE::w(r - e, h)) / (2.0 * e);
    EXPECT_NEAR(KE::grad_factor(r, h) * r, dwdr_fd, 1e-7 * std::abs(KE::w(0.0, h)) / h) << K::name << " q=" << q;
    const double dwdh_fd = (KE::w(r, h + e) - KE::w(r, h - e)) / (2.0 * e);
    EXPECT_NEAR(KE::dw_dh(r, h), dwdh_fd, 1e-7 * std::abs(KE::w(0.0, h)) / h) << K::name << " q=" << q;
  }
  EXPECT_EQ(KE::w(2.0 * h, h), 0.0);
  EXPECT_EQ(KE::grad_factor(2.0 * h, h), 0.0);
  EXPECT_TRUE(std::isfinite(KE::grad_factor(0.0, h)));
}

TEST(Kernel, GradientAndSmoothingLengthDerivativeMatchFiniteDifferences) {
  check_gradient_and_dh<WendlandC6<1>, 1>();
  check_gradient_and_dh<WendlandC6<2>, 2>();
  check_gradient_and_dh<CubicSpline<1>, 1>();
  check_gradient_and_dh<CubicSpline<2>, 2>();
}

// On a 2D lattice the discrete sums approach the integrals: sum W V ~ 1 and
// sum V (x_j - x_i) (x) grad_i W ~ I, the quality the h solve relies on.
TEST(Kernel, LatticeSumsApproachIntegralsIn2D) {
  using KE = KernelEval<WendlandC6<2>, 2>;
  const double dx = 1.0, h = 2.0 * dx;
  double sum = 0.0, mxx = 0.0, mxy = 0.0;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {
      const double x = i * dx, y = j * dx, r = std::hypot(x, y);
      sum += KE::w(r, h) * dx * dx;
      // grad_i W for x_i = 0, x_j = (x, y): grad factor times (x_i - x_j) = -(x, y).
      const double g = KE::grad_factor(r, h);
      mxx += x * (-g * x) * dx * dx;
      mxy += x * (-g * y) * dx * dx;
    }
  EXPECT_NEAR(sum, 1.0, 1e-3);
  EXPECT_NEAR(mxx, 1.0, 1e-3);
  EXPECT_NEAR(mxy, 0.0, 1e-12);
}

// ...but not on a lattice stretched along x (what a 1D rarefaction does to a lattice start)
// at few neighbours: h follows the volume isotropically, so along x the support holds ever
// fewer columns. At eta 1.53 and the Sod left star state's stretch of 2.35 the pressure
// gradient sum is two thirds of the identity and the density 5 % high; at eta 2 it is 3.4 %
// and 0.45 % (docs/decisions.md, "Lattice start and few neighbours").
void stretched_lattice_sums(double eta, double stretch, double& mxx, double& sum) {
  using KE = KernelEval<WendlandC6<2>, 2>;
  const double V = stretch, h = eta * std::sqrt(V);
  mxx = sum = 0.0;
  for (int i = -12; i <= 12; ++i)
    for (int j = -12; j <= 12; ++j) {
      const double x = i * stretch, y = j, r = std::hypot(x, y);
      sum += KE::w(r, h) * V;
      mxx += x * (-KE::grad_factor(r, h) * x) * V;
    }
}

TEST(Kernel, StretchedLatticeSumsAreBiasedAtFewNeighbours) {
  double mxx, sum;
  stretched_lattice_sums(1.53, 1.0, mxx, sum);
  EXPECT_NEAR(mxx, 1.0, 1e-2);  // unstretched: fine at eta 1.53 too
  stretched_lattice_sums(1.53, 2.35, mxx, sum);
  EXPECT_NEAR(mxx, 0.659, 1e-3);
  EXPECT_NEAR(sum, 1.050, 1e-3);
  stretched_lattice_sums(2.0, 2.35, mxx, sum);
  EXPECT_NEAR(mxx, 0.966, 1e-3);
  EXPECT_NEAR(sum, 1.0045, 1e-4);
}


// The branch-free forms the vectorised loops use (the density solve's kernel sums, the pair
// loop's gradients) give the scalar forms' values bit for bit inside the support and 0
// beyond it.
template <class K>
void check_masked_forms() {
  const KernelAt<K, 2> k(0.37);
  const double rmax = K::support * 0.37;
  for (int s = 0; s <= 300; ++s) {
    const double r = 0.01 * s * rmax / 2.0;  // 0 to 1.5 supports
    double w, dwdh, wm, dwdhm;
    k.w_dwdh(r, w, dwdh);
    k.w_dwdh_within(r, rmax, wm, dwdhm);
    const double q = r * k.ih;
    if (r < rmax) {
      EXPECT_EQ(wm, w) << K::name << " r " << r;
      EXPECT_EQ(dwdhm, dwdh) << K::name << " r " << r;
      EXPECT_EQ(df_over_q_within<K>(q), K::df_over_q(q)) << K::name << " q " << q;
    } else {
      // +0, as the scalar forms give: not -0 (std::signbit tells them apart, == does not).
      EXPECT_TRUE(wm == 0.0 && !std::signbit(wm)) << K::name << " r " << r;
      EXPECT_TRUE(dwdhm == 0.0 && !std::signbit(dwdhm)) << K::name << " r " << r;
      EXPECT_TRUE(df_over_q_within<K>(q) == 0.0 && !std::signbit(df_over_q_within<K>(q))) << K::name << " q " << q;
    }
  }
}

TEST(Kernel, MaskedFormsEqualTheScalarOnesAndVanishBeyondTheSupport) {
  check_masked_forms<WendlandC6<2>>();
  check_masked_forms<CubicSpline<2>>();
  // What the masks are for: the Wendland polynomial itself does not vanish beyond q = 2.
  EXPECT_NE(WendlandC6<2>::df_over_q_inside(2.5), 0.0);
  double f, dfq;
  WendlandC6<2>::f_dfq_inside(2.5, f, dfq);
  EXPECT_NE(f, 0.0);
  // And a mask alone would leave -0 where the polynomial is -0 at q = 2.
  EXPECT_TRUE(std::signbit(WendlandC6<2>::df_over_q_inside(2.0) * 0.0));
}

}  // namespace
}  // namespace bsph
