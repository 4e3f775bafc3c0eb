// Tests of the exact Sedov-Taylor solution (src/diagnostics/sedov_exact.*).
//
// Two kinds of check:
//   * published numbers (Kamm & Timmes, LA-UR-07-2849, "KT", whose Tables 1-4 are quoted here as
//     transcribed in LANL ExactPack's tests/test_sedov_doebling.py); each tolerance is half a
//     unit in the last printed digit, widened only by what the rounding of a printed *input*
//     (lambda) can change, and say so where they are used;
//   * physics the solution must satisfy whatever any table says: the Euler equations (by finite
//     differences of at()), the Rankine-Hugoniot state at the shock, conservation of mass and
//     of energy, and the behaviour at the origin.
#include "diagnostics/sedov_exact.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace {

using bsph::sedov::Profile;
using bsph::sedov::SedovSolution;

constexpr double kPi = std::numbers::pi;

// Surface measure of the KT energy convention: dV = A_j r^(j-1) dr, A_j = 1, 2 pi, 4 pi.
double area(int j) { return j == 1 ? 1.0 : (j == 2 ? 2.0 * kPi : 4.0 * kPi); }

// Composite 5-point Gauss-Legendre on [a, b]: independent of the solver's own quadrature (which
// works in a different variable), and it never evaluates the end points.
double integrate(const std::function<double(double)>& f, double a, double b, int panels) {
  constexpr std::array<double, 5> x = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                       0.5384693101056831, 0.9061798459386640};
  constexpr std::array<double, 5> w = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                       0.4786286704993665, 0.2369268850561891};
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int i = 0; i < panels; ++i) {
    const double mid = a + (i + 0.5) * h;
    for (int k = 0; k < 5; ++k) sum += w[k] * f(mid + 0.5 * h * x[k]);
  }
  return 0.5 * h * sum;
}

struct Case {
  int j;
  double gamma;
};

const std::vector<Case> kStandardCases = {{1, 1.4},       {2, 1.4},       {3, 1.4},
                                          {1, 5.0 / 3.0}, {2, 5.0 / 3.0}, {3, 5.0 / 3.0}};

// ---------------------------------------------------------------------------------------------
// Published energy constants.

// KT's standard spherical test: gamma = 1.4, rho0 = 1, E = 0.851072 puts the shock at r = 1 at
// t = 1, i.e. alpha = 0.851072 in the convention of sedov_exact.hpp (dV = 4 pi r^2 dr). Six
// printed digits: |alpha - 0.851072| <= 0.5e-6, and r_s = (E/alpha)^(1/5) then lies within
// 0.5e-6 / (5 * 0.851072) = 1.2e-7 of 1.
TEST(SedovExact, SphericalGamma14MatchesKammTimmesStandardTest) {
  const SedovSolution s(3, 1.4, 0.851072, 1.0);
  EXPECT_NEAR(s.alpha(), 0.851072, 0.5e-6);
  EXPECT_NEAR(s.shock_radius(1.0), 1.0, 1.2e-7);
  // xi0 = alpha^(-1/5) = 1.0328 (KT; also Taylor's / Sedov's classical 1.033).
  EXPECT_NEAR(s.xi0(), 1.0328, 0.5e-4);
}

// KT Table 4 (gamma = 1.4, uniform density) prints the kinetic energy integral J1 to six
// digits; it agrees with ours to within half a unit of the last digit in all geometries.
TEST(SedovExact, KineticEnergyIntegralMatchesKammTimmesTable4) {
  EXPECT_NEAR(SedovSolution(1, 1.4, 1.0, 1.0).energy_integrals().j1, 0.197928, 0.5e-6);
  EXPECT_NEAR(SedovSolution(2, 1.4, 1.0, 1.0).energy_integrals().j1, 6.54053e-2, 0.5e-7);
  EXPECT_NEAR(SedovSolution(3, 1.4, 1.0, 1.0).energy_integrals().j1, 2.96269e-2, 0.5e-7);
}

// KT Table 4's internal-energy integral J2 (0.175834, 4.95650e-2, 2.11647e-2), and hence its
// alpha (0.538548, 0.984041, 0.851060), is *not* reproduced to six digits: ours is larger by
// 4.4e-4, 4.1e-5 and 1.8e-5 relative. The discrepancy is KT's: the J2 integrand is
// lambda^(j-1) h, with h(0) != 0, integrated in V, where dlambda/dV is singular at V_0 (J1's
// integrand vanishes there, and J1 agrees); the error is largest for the planar weight
// lambda^0 and smallest for the spherical lambda^2, as such an end-point error would be. (The
// same table's spherical alpha, 0.851060, contradicts KT's own 0.851072 standard test above,
// and ExactPack marks six-digit agreement with these entries as an expected failure.) An
// independent integration of the similarity ODEs, and the energy-conservation test below,
// both agree with our alpha to 1e-8. So Table 4's J2 is only held to the 5e-4 relative its
// quadrature evidently had.
TEST(SedovExact, InternalEnergyIntegralMatchesKammTimmesTable4ToItsQuadratureAccuracy) {
  const std::array<double, 3> kt_j2 = {0.175834, 4.95650e-2, 2.11647e-2};
  for (int j = 1; j <= 3; ++j) {
    const double j2 = SedovSolution(j, 1.4, 1.0, 1.0).energy_integrals().j2;
    EXPECT_NEAR(j2 / kt_j2[j - 1], 1.0, 5e-4) << "j = " << j;
    EXPECT_GT(j2, kt_j2[j - 1]) << "j = " << j;
  }
}

// alpha for gamma = 1.4 to six digits: spherical 0.851072 (KT's standard test), cylindrical
// 0.984074 (KT Table 4's 0.984041 carries its J2 error, see above), planar 0.538743 (no
// correct six-digit value was found in print; KT Table 4's 0.538548 carries the J2 error).
// All three agree with a direct ODE integration to 1e-8.
TEST(SedovExact, AlphaGamma14AllGeometries) {
  EXPECT_NEAR(SedovSolution(1, 1.4, 1.0, 1.0).alpha(), 0.538743, 0.5e-6);
  EXPECT_NEAR(SedovSolution(2, 1.4, 1.0, 1.0).alpha(), 0.984074, 0.5e-6);
  EXPECT_NEAR(SedovSolution(3, 1.4, 1.0, 1.0).alpha(), 0.851072, 0.5e-6);
}

// gamma = 5/3, spherical: the widely quoted xi0 = 1.15167 (r_s = 1.15167 (E t^2/rho0)^(1/5),
// as used for supernova remnants, e.g. Ostriker & McKee 1988), six digits: +-0.5e-5. Its
// alpha = xi0^-5 = 0.49359.
TEST(SedovExact, SphericalGamma53ShockConstant) {
  const SedovSolution s(3, 5.0 / 3.0, 1.0, 1.0);
  EXPECT_NEAR(s.xi0(), 1.15167, 0.5e-5);
  EXPECT_NEAR(s.alpha(), 0.49359, 0.5e-5);
}

// alpha = A_j (J1/2 + J2/(gamma-1)) is KT's definition, and r_s, U_s follow from it.
TEST(SedovExact, AlphaShockRadiusAndSpeedAreConsistent) {
  for (const Case& c : kStandardCases) {
    const double E = 2.5, rho0 = 0.7;
    const SedovSolution s(c.j, c.gamma, E, rho0);
    const auto ji = s.energy_integrals();
    EXPECT_NEAR(s.alpha(), area(c.j) * (0.5 * ji.j1 + ji.j2 / (c.gamma - 1.0)), 1e-14);
    const double n = c.j + 2.0;
    for (double t : {0.1, 1.0, 7.0}) {
      const double rs = s.shock_radius(t);
      EXPECT_NEAR(s.alpha() * rho0 * std::pow(rs, n) / (t * t) / E, 1.0, 1e-13);
      EXPECT_NEAR(s.xi0() * std::pow(E * t * t / rho0, 1.0 / n) / rs, 1.0, 1e-14);
      const double h = 1e-4 * t;
      const double drdt = (s.shock_radius(t + h) - s.shock_radius(t - h)) / (2.0 * h);
      EXPECT_NEAR(s.shock_speed(t) / drdt, 1.0, 1e-8);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Published profiles: KT Tables 1-3 (gamma = 1.4), lambda, V, f, g, h printed to four decimals.
// The value at the printed lambda may differ from the printed one by the rounding of the value
// (0.5e-4) plus the slope times the rounding of lambda (|q'| 0.5e-4).

struct TableRow {
  double lambda, V, f, g, h;
};

void check_table(int j, const std::vector<TableRow>& rows) {
  const SedovSolution s(j, 1.4, 1.0, 1.0);
  for (const TableRow& row : rows) {
    const auto p = s.similarity(row.lambda);
    const double dl = 1e-6;
    const auto lo = s.similarity(row.lambda - dl);
    const auto hi = s.similarity(std::min(1.0, row.lambda + dl));
    const double span = std::min(1.0, row.lambda + dl) - (row.lambda - dl);
    const auto tol = [&](double qlo, double qhi) {
      return 0.5e-4 + std::abs(qhi - qlo) / span * 0.5e-4 + 1e-9;
    };
    EXPECT_NEAR(p.V, row.V, tol(lo.V, hi.V)) << "j=" << j << " lambda=" << row.lambda;
    EXPECT_NEAR(p.f, row.f, tol(lo.f, hi.f)) << "j=" << j << " lambda=" << row.lambda;
    EXPECT_NEAR(p.g, row.g, tol(lo.g, hi.g)) << "j=" << j << " lambda=" << row.lambda;
    EXPECT_NEAR(p.h, row.h, tol(lo.h, hi.h)) << "j=" << j << " lambda=" << row.lambda;
  }
}

TEST(SedovExact, PlanarProfileMatchesKammTimmesTable1) {
  check_table(1, {{0.9797, 0.5500, 0.9699, 0.8620, 0.9159},
                  {0.9420, 0.5400, 0.9157, 0.6662, 0.7917},
                  {0.9013, 0.5300, 0.8598, 0.5159, 0.6922},
                  {0.8565, 0.5200, 0.8017, 0.3981, 0.6119},
                  {0.8050, 0.5100, 0.7390, 0.3020, 0.5458},
                  {0.7419, 0.5000, 0.6677, 0.2201, 0.4905},
                  {0.7029, 0.4950, 0.6263, 0.1823, 0.4661},
                  {0.6553, 0.4900, 0.5780, 0.1453, 0.4437},
                  {0.5925, 0.4850, 0.5173, 0.1075, 0.4230},
                  {0.5396, 0.4820, 0.4682, 0.0826, 0.4112},
                  {0.4912, 0.4800, 0.4244, 0.0641, 0.4037},
                  {0.4589, 0.4790, 0.3957, 0.0535, 0.4001},
                  {0.4161, 0.4780, 0.3580, 0.0415, 0.3964},
                  {0.3480, 0.4770, 0.2988, 0.0263, 0.3929},
                  {0.2810, 0.4765, 0.2410, 0.0153, 0.3911},
                  {0.2320, 0.4763, 0.1989, 0.0095, 0.3905},
                  {0.1680, 0.4762, 0.1440, 0.0042, 0.3901},
                  {0.1040, 0.4762, 0.0891, 0.0013, 0.3900}});
}

TEST(SedovExact, CylindricalProfileMatchesKammTimmesTable2) {
  check_table(2,
              {{0.9998, 0.4166, 0.9996, 0.9972, 0.9984}, {0.9802, 0.4100, 0.9645, 0.7651, 0.8658},
               {0.9644, 0.4050, 0.9374, 0.6281, 0.7829}, {0.9476, 0.4000, 0.9097, 0.5161, 0.7122},
               {0.9295, 0.3950, 0.8812, 0.4233, 0.6513}, {0.9096, 0.3900, 0.8514, 0.3450, 0.5982},
               {0.8725, 0.3820, 0.7999, 0.2427, 0.5266}, {0.8442, 0.3770, 0.7638, 0.1892, 0.4884},
               {0.8094, 0.3720, 0.7226, 0.1415, 0.4545}, {0.7629, 0.3670, 0.6720, 0.0974, 0.4241},
               {0.7242, 0.3640, 0.6327, 0.0718, 0.4074}, {0.6894, 0.3620, 0.5990, 0.0545, 0.3969},
               {0.6390, 0.3600, 0.5521, 0.0362, 0.3867}, {0.5745, 0.3585, 0.4943, 0.0208, 0.3794},
               {0.5180, 0.3578, 0.4448, 0.0123, 0.3760}, {0.4748, 0.3575, 0.4074, 0.0079, 0.3746},
               {0.4222, 0.3573, 0.3620, 0.0044, 0.3737}, {0.3654, 0.3572, 0.3133, 0.0021, 0.3732},
               {0.3000, 0.3572, 0.2572, 0.0008, 0.3730}, {0.2500, 0.3571, 0.2143, 0.0003, 0.3729},
               {0.2000, 0.3571, 0.1714, 0.0001, 0.3729}, {0.1500, 0.3571, 0.1286, 0.0000, 0.3729},
               {0.1000, 0.3571, 0.0857, 0.0000, 0.3729}});
}

TEST(SedovExact, SphericalProfileMatchesKammTimmesTable3) {
  check_table(3, {{0.9913, 0.3300, 0.9814, 0.8388, 0.9116},
                  {0.9773, 0.3250, 0.9529, 0.6454, 0.7992},
                  {0.9622, 0.3200, 0.9238, 0.4984, 0.7082},
                  {0.9342, 0.3120, 0.8745, 0.3248, 0.5929},
                  {0.9080, 0.3060, 0.8335, 0.2275, 0.5238},
                  {0.8747, 0.3000, 0.7872, 0.1508, 0.4674},
                  {0.8359, 0.2950, 0.7398, 0.0968, 0.4273},
                  {0.7950, 0.2915, 0.6952, 0.0620, 0.4021},
                  {0.7493, 0.2890, 0.6497, 0.0379, 0.3857},
                  {0.6788, 0.2870, 0.5844, 0.0174, 0.3732},
                  {0.5794, 0.2860, 0.4971, 0.0052, 0.3672},
                  {0.4560, 0.2857, 0.3909, 0.0009, 0.3656},
                  {0.3600, 0.2857, 0.3086, 0.0001, 0.3655},
                  {0.2960, 0.2857, 0.2537, 0.0000, 0.3655},
                  {0.2000, 0.2857, 0.1714, 0.0000, 0.3655},
                  {0.1040, 0.2857, 0.0891, 0.0000, 0.3655}});
}

// The root finder: f = x1 lambda = a V lambda exactly, so f / (a V lambda_requested) - 1 is the
// relative error of lambda(V) at the V returned, i.e. of the solve. V must also stay inside
// [V_0, V_2] and grow with lambda.
TEST(SedovExact, RootSolveForVIsAccurateAndMonotone) {
  for (const Case& c : kStandardCases) {
    const SedovSolution s(c.j, c.gamma, 1.0, 1.0);
    const double n = c.j + 2.0;
    const double a = 0.25 * n * (c.gamma + 1.0);
    const double v0 = 2.0 / (n * c.gamma), v2 = 4.0 / (n * (c.gamma + 1.0));
    double prev_v = v0;
    for (double lam = 1e-6; lam < 1.0; lam = lam < 0.9 ? lam * 1.5 : 1.0 - 0.5 * (1.0 - lam)) {
      const auto p = s.similarity(lam);
      EXPECT_NEAR(p.f / (a * p.V * lam), 1.0, 1e-12) << "j=" << c.j << " lambda=" << lam;
      EXPECT_GE(p.V, prev_v);
      EXPECT_LE(p.V, v2 * (1.0 + 1e-15));
      prev_v = p.V;
      if (1.0 - lam < 1e-12) break;
    }
    const auto shock = s.similarity(1.0);
    EXPECT_NEAR(shock.V, v2, 1e-15);
    EXPECT_NEAR(shock.f, 1.0, 1e-14);
    EXPECT_NEAR(shock.g, 1.0, 1e-14);
    EXPECT_NEAR(shock.h, 1.0, 1e-14);
    EXPECT_NEAR(s.similarity(0.0).V, v0, 1e-15);
  }
}

// ---------------------------------------------------------------------------------------------
// The shock.

TEST(SedovExact, PostShockIsStrongShockRankineHugoniotState) {
  for (const Case& c : kStandardCases) {
    const double rho0 = 1.7;
    const SedovSolution s(c.j, c.gamma, 3.0, rho0);
    for (double t : {0.2, 1.0, 4.0}) {
      const double us = s.shock_speed(t);
      const Profile ps = s.post_shock(t);
      EXPECT_NEAR(ps.rho / (rho0 * (c.gamma + 1.0) / (c.gamma - 1.0)), 1.0, 1e-14);
      EXPECT_NEAR(ps.v / (2.0 / (c.gamma + 1.0) * us), 1.0, 1e-14);
      EXPECT_NEAR(ps.p / (2.0 / (c.gamma + 1.0) * rho0 * us * us), 1.0, 1e-14);
      // The three jump conditions across a shock moving at us into (rho0, 0, 0): mass,
      // momentum, energy fluxes in the shock frame.
      const double w = us - ps.v;  // post-shock speed relative to the shock
      EXPECT_NEAR(ps.rho * w / (rho0 * us), 1.0, 1e-13);
      EXPECT_NEAR((ps.rho * w * w + ps.p) / (rho0 * us * us), 1.0, 1e-13);
      const double h2 = c.gamma / (c.gamma - 1.0) * ps.p / ps.rho + 0.5 * w * w;
      EXPECT_NEAR(h2 / (0.5 * us * us), 1.0, 1e-13);
    }
  }
}

TEST(SedovExact, ProfileTendsToPostShockStateAndIsAmbientBeyond) {
  for (const Case& c : kStandardCases) {
    const double rho0 = 1.3;
    const SedovSolution s(c.j, c.gamma, 0.8, rho0);
    const double t = 0.6;
    const double rs = s.shock_radius(t);
    const Profile ps = s.post_shock(t);
    const Profile at_shock = s.at(rs, t);
    EXPECT_NEAR(at_shock.rho / ps.rho, 1.0, 1e-13);
    EXPECT_NEAR(at_shock.v / ps.v, 1.0, 1e-13);
    EXPECT_NEAR(at_shock.p / ps.p, 1.0, 1e-13);
    // Approaching from inside, the error shrinks in proportion to the distance (the profile's
    // logarithmic slopes at the shock are O(10)).
    for (double eps : {1e-4, 1e-6, 1e-8, 1e-10}) {
      const Profile in = s.at(rs * (1.0 - eps), t);
      EXPECT_NEAR(in.rho / ps.rho, 1.0, 100.0 * eps) << "eps=" << eps;
      EXPECT_NEAR(in.v / ps.v, 1.0, 100.0 * eps) << "eps=" << eps;
      EXPECT_NEAR(in.p / ps.p, 1.0, 100.0 * eps) << "eps=" << eps;
      EXPECT_LT(in.rho, ps.rho);
    }
    for (double x : {1.0 + 1e-12, 1.001, 2.0, 1e3}) {
      const Profile out = s.at(rs * x, t);
      EXPECT_EQ(out.rho, rho0);
      EXPECT_EQ(out.v, 0.0);
      EXPECT_EQ(out.p, 0.0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Conservation, integrating at() in r (a different variable and rule from the solver's own
// energy quadrature, so this checks alpha and the profiles together).

TEST(SedovExact, TotalEnergyEqualsBlastEnergyAtTwoTimes) {
  for (const Case& c : kStandardCases) {
    const double E = 1.9, rho0 = 0.45;
    const SedovSolution s(c.j, c.gamma, E, rho0);
    for (double t : {0.3, 2.5}) {
      const double rs = s.shock_radius(t);
      const double energy = integrate(
          [&](double r) {
            const Profile q = s.at(r, t);
            return area(c.j) * std::pow(r, c.j - 1) *
                   (0.5 * q.rho * q.v * q.v + q.p / (c.gamma - 1.0));
          },
          0.0, rs, 2000);
      EXPECT_NEAR(energy / E, 1.0, 1e-6) << "j=" << c.j << " gamma=" << c.gamma << " t=" << t;
    }
  }
}

TEST(SedovExact, SweptUpMassEqualsAmbientMass) {
  for (const Case& c : kStandardCases) {
    const double rho0 = 2.2;
    const SedovSolution s(c.j, c.gamma, 0.3, rho0);
    const double t = 1.7;
    const double rs = s.shock_radius(t);
    const double mass = integrate(
        [&](double r) { return area(c.j) * std::pow(r, c.j - 1) * s.at(r, t).rho; }, 0.0, rs, 2000);
    const double ambient = rho0 * area(c.j) * std::pow(rs, c.j) / c.j;
    EXPECT_NEAR(mass / ambient, 1.0, 1e-6) << "j=" << c.j << " gamma=" << c.gamma;
  }
}

// The whole standard range, including near the special gamma = 2 and, in spherical geometry,
// close to the singular gamma = 7: the closed form must still conserve mass and energy.
TEST(SedovExact, ConservationAcrossTheStandardGammaRange) {
  for (int j = 1; j <= 3; ++j) {
    for (double gamma : {1.1, 1.3, 1.9999, 2.0001, 2.5, 3.0, 6.0}) {
      const SedovSolution s(j, gamma, 1.0, 1.0);
      const double t = 1.0;
      const double rs = s.shock_radius(t);
      const auto moment = [&](bool energy) {
        return integrate(
            [&](double r) {
              const Profile q = s.at(r, t);
              const double dens = energy ? 0.5 * q.rho * q.v * q.v + q.p / (gamma - 1.0) : q.rho;
              return area(j) * std::pow(r, j - 1) * dens;
            },
            0.0, rs, 4000);
      };
      EXPECT_NEAR(moment(true), 1.0, 1e-6) << "j=" << j << " gamma=" << gamma;
      EXPECT_NEAR(moment(false) / (area(j) * std::pow(rs, j) / j), 1.0, 1e-6)
          << "j=" << j << " gamma=" << gamma;
    }
  }
}

// Spherical gamma -> 7 from below approaches KT's singular case, whose solution is the simple
// f = lambda, g = lambda, h = lambda^3 (V constant). Its energy integral, from the convention
// of sedov_exact.hpp, is alpha = 4 pi 8/(25 (gamma^2 - 1)) int_0^1 (g f^2 + h) lambda^2 dlambda
// = 4 pi 8/(25 * 48) * 2/6 = 2 pi / 225 (KT's singular-case formula gives the same). The
// standard closed form, whose constant d diverges there, must get there smoothly: the
// approach is O(7 - gamma).
TEST(SedovExact, SphericalGammaNearSevenApproachesTheSingularSolution) {
  const SedovSolution s(3, 7.0 - 1e-5, 1.0, 1.0);
  EXPECT_NEAR(s.alpha() / (2.0 * kPi / 225.0), 1.0, 1e-4);
  for (double lam : {0.1, 0.5, 0.9}) {
    const auto p = s.similarity(lam);
    EXPECT_NEAR(p.f, lam, 1e-4);
    EXPECT_NEAR(p.g, lam, 1e-4);
    EXPECT_NEAR(p.h, lam * lam * lam, 1e-4);
  }
}

// ---------------------------------------------------------------------------------------------
// The Euler equations themselves, by fourth-order central differences of at() in r and t:
//   rho_t + (rho v)_r + (j-1) rho v / r = 0,
//   v_t + v v_r + p_r / rho = 0,
//   (p_t + v p_r) - gamma (p / rho) (rho_t + v rho_r) = 0   (entropy along particle paths).
// Each residual is measured against the sum of the magnitudes of its terms (observed: ~1e-11;
// truncation of the differences is ~1e-9). This checks the closed form (exponents and all)
// independently of the tables.
TEST(SedovExact, ProfileSatisfiesTheEulerEquations) {
  for (const Case& c : kStandardCases) {
    const SedovSolution s(c.j, c.gamma, 1.0, 1.0);
    const double t = 1.0;
    const double rs = s.shock_radius(t);
    for (double xi : {0.1, 0.3, 0.5, 0.7, 0.9, 0.97}) {
      const double r = xi * rs;
      const double hr = 2e-4 * rs, ht = 2e-4 * t;
      const auto d = [](const std::function<Profile(double)>& q, double x, double h) {
        const Profile m2 = q(x - 2 * h), m1 = q(x - h), p1 = q(x + h), p2 = q(x + 2 * h);
        const auto fd = [&](double a2, double a1, double b1, double b2) {
          return (a2 - 8.0 * a1 + 8.0 * b1 - b2) / (12.0 * h);
        };
        return std::array<double, 4>{
            fd(m2.rho, m1.rho, p1.rho, p2.rho), fd(m2.v, m1.v, p1.v, p2.v),
            fd(m2.p, m1.p, p1.p, p2.p),
            fd(m2.rho * m2.v, m1.rho * m1.v, p1.rho * p1.v, p2.rho * p2.v)};
      };
      const auto dr = d([&](double x) { return s.at(x, t); }, r, hr);
      const auto dt = d([&](double x) { return s.at(r, x); }, t, ht);
      const Profile q = s.at(r, t);
      const double geo = (c.j - 1) * q.rho * q.v / r;
      const double mass = dt[0] + dr[3] + geo;
      const double mass_scale = std::abs(dt[0]) + std::abs(dr[3]) + std::abs(geo);
      const double mom = dt[1] + q.v * dr[1] + dr[2] / q.rho;
      const double mom_scale = std::abs(dt[1]) + std::abs(q.v * dr[1]) + std::abs(dr[2] / q.rho);
      const double ent = (dt[2] + q.v * dr[2]) - c.gamma * q.p / q.rho * (dt[0] + q.v * dr[0]);
      const double ent_scale = std::abs(dt[2]) + std::abs(q.v * dr[2]) +
                               c.gamma * q.p / q.rho * (std::abs(dt[0]) + std::abs(q.v * dr[0]));
      EXPECT_LT(std::abs(mass), 1e-6 * mass_scale) << "j=" << c.j << " xi=" << xi;
      EXPECT_LT(std::abs(ent), 1e-6 * ent_scale) << "j=" << c.j << " xi=" << xi;
      // Near the origin p is flat to ~lambda^((2(gamma-1)+j)/(gamma-1)) (lambda^9.5 for
      // j = 3, gamma = 1.4), so a finite difference of p keeps only a few digits of p_r, and
      // p_r / rho divides that by a vanishing density: at xi = 0.1 the momentum residual is
      // round-off (1e-5 of its terms), not a property of the solution. Checked from 0.3 on.
      if (xi >= 0.3) {
        EXPECT_LT(std::abs(mom), 1e-6 * mom_scale) << "j=" << c.j << " xi=" << xi;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The origin: in the standard case the density vanishes there, as lambda^(j/(gamma-1))
// (the exponent al3/(-al2) of the closed form), while the pressure tends to a finite positive
// value. KT Tables 1-3 give that value for gamma = 1.4 (their h flattens to 0.3900, 0.3729,
// 0.3655 by lambda ~ 0.1; four printed decimals, +-0.5e-4).
TEST(SedovExact, DensityVanishesAndPressureStaysFiniteAtTheOrigin) {
  for (const Case& c : kStandardCases) {
    const SedovSolution s(c.j, c.gamma, 1.0, 1.0);
    const double t = 1.0;
    const double rs = s.shock_radius(t);
    const Profile ps = s.post_shock(t);
    const Profile o = s.at(0.0, t);
    EXPECT_EQ(o.rho, 0.0);
    EXPECT_EQ(o.v, 0.0);
    EXPECT_GT(o.p, 0.0);
    EXPECT_TRUE(std::isfinite(o.p));
    double prev = ps.rho;
    for (double lam : {1e-1, 1e-2, 1e-4, 1e-6, 1e-10}) {
      const Profile q = s.at(lam * rs, t);
      EXPECT_LT(q.rho, prev);
      // p - p(0) ~ u ~ lambda^(1/(-al2)) = lambda^((2(gamma-1)+j)/(gamma-1)): the pressure
      // is flat to that order at the centre.
      const double order = (2.0 * (c.gamma - 1.0) + c.j) / (c.gamma - 1.0);
      EXPECT_NEAR(q.p / o.p, 1.0, 10.0 * std::pow(lam, order)) << "lambda=" << lam;
      prev = q.rho;
    }
    EXPECT_LT(s.at(1e-6 * rs, t).rho, 1e-6 * ps.rho);
    const double slope =
        std::log(s.at(1e-6 * rs, t).rho / s.at(1e-8 * rs, t).rho) / std::log(100.0);
    EXPECT_NEAR(slope, c.j / (c.gamma - 1.0), 1e-6) << "j=" << c.j << " gamma=" << c.gamma;
  }
  const std::array<double, 3> kt_h0 = {0.3900, 0.3729, 0.3655};
  for (int j = 1; j <= 3; ++j) {
    const SedovSolution s(j, 1.4, 1.0, 1.0);
    EXPECT_NEAR(s.at(0.0, 1.0).p / s.post_shock(1.0).p, kt_h0[j - 1], 0.5e-4) << "j=" << j;
  }
}

// ---------------------------------------------------------------------------------------------
// Inputs.

TEST(SedovExact, RejectsInvalidAndUnsupportedInput) {
  EXPECT_THROW(SedovSolution(0, 1.4, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SedovSolution(4, 1.4, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SedovSolution(3, 1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SedovSolution(3, 0.5, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SedovSolution(3, std::nan(""), 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SedovSolution(3, 1.4, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SedovSolution(3, 1.4, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SedovSolution(3, 1.4, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(SedovSolution(3, 1.4, INFINITY, 1.0), std::invalid_argument);
  // The special cases this module does not implement.
  for (int j = 1; j <= 3; ++j) EXPECT_THROW(SedovSolution(j, 2.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SedovSolution(3, 7.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SedovSolution(3, 8.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_NO_THROW(SedovSolution(1, 8.0, 1.0, 1.0));
  EXPECT_NO_THROW(SedovSolution(2, 8.0, 1.0, 1.0));

  const SedovSolution s(3, 1.4, 1.0, 1.0);
  EXPECT_THROW(s.shock_radius(0.0), std::invalid_argument);
  EXPECT_THROW(s.shock_radius(-1.0), std::invalid_argument);
  EXPECT_THROW(s.at(-0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(s.at(0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(s.at(std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(s.similarity(1.5), std::invalid_argument);
  EXPECT_THROW(s.similarity(-0.5), std::invalid_argument);
}

}  // namespace
