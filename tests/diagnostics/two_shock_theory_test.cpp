// Tests of two-shock theory (src/diagnostics/two_shock_theory.*) against its two limits that
// have answers of their own: a ramp at 90 degrees is a normal reflection (the exact Riemann
// solver's wall state), and a vanishing shock reflects as sound does (angle of reflection =
// angle of incidence); and a shallow ramp, which reflects as a Mach reflection.
#include "diagnostics/two_shock_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "diagnostics/riemann_exact.hpp"

namespace bsph {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kGamma = 1.4;

// Air at 1 kg/m^3 and 1 bar, and the Rankine-Hugoniot state behind a shock of Mach Ms in it.
struct Incident {
  double S, rho1, u1, p1;
};
Incident incident(double Ms) {
  const double c0 = std::sqrt(kGamma * 1e5), S = Ms * c0;
  const double rho1 = (kGamma + 1.0) * Ms * Ms / ((kGamma - 1.0) * Ms * Ms + 2.0);
  return {S, rho1, S * (1.0 - 1.0 / rho1), 1e5 * (1.0 + 2.0 * kGamma / (kGamma + 1.0) * (Ms * Ms - 1.0))};
}

TEST(TwoShockTheory, SteepRampTendsToTheNormalReflection) {
  const Incident in = incident(2.0);
  const riemann::Gas air{kGamma, 0.0};
  const riemann::ExactSolver wall({in.rho1, in.u1, in.p1}, air, {in.rho1, -in.u1, in.p1}, air);
  const double p_normal = wall.star().p;
  double last = INFINITY;
  for (double theta : {85.0, 89.0, 89.9}) {
    const auto r = regular_reflection(kGamma, in.S, in.rho1, in.u1, in.p1, theta * kDeg);
    ASSERT_TRUE(r) << theta;
    const double err = std::abs(r->pressure / p_normal - 1.0);
    EXPECT_LT(err, last) << theta;  // it converges
    last = err;
  }
  EXPECT_LT(last, 1e-4);
}

TEST(TwoShockTheory, WeakShockReflectsLikeSound) {
  for (double theta : {50.0, 60.0, 75.0}) {
    const Incident in = incident(1.0001);
    const auto r = regular_reflection(kGamma, in.S, in.rho1, in.u1, in.p1, theta * kDeg);
    ASSERT_TRUE(r) << theta;
    // The incident front meets the ramp at 90 - theta; so does the reflected one.
    EXPECT_NEAR(r->wall_angle / kDeg, 90.0 - theta, 0.05) << theta;
    // A rigid wall reflects a sound wave's overpressure whole, at any angle.
    EXPECT_NEAR((r->pressure - in.p1) / (in.p1 - 1e5), 1.0, 0.01) << theta;
  }
}

TEST(TwoShockTheory, ShallowRampHasNoRegularReflection) {
  const Incident in = incident(2.0);
  EXPECT_FALSE(regular_reflection(kGamma, in.S, in.rho1, in.u1, in.p1, 30.0 * kDeg));
  const auto r = regular_reflection(kGamma, in.S, in.rho1, in.u1, in.p1, 60.0 * kDeg);
  ASSERT_TRUE(r);
  // The reflected shock turns the flow back by exactly the incident shock's deflection.
  EXPECT_NEAR(oblique_shock_deflection(kGamma, r->mach_1, r->shock_angle), r->deflection, 1e-12);
  EXPECT_GT(r->pressure, in.p1);
}

}  // namespace
}  // namespace bsph
