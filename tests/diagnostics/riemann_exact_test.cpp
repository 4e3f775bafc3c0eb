// Tests of the exact Riemann solver (src/diagnostics/riemann_exact.*): Toro's published star
// states, the sampled wave structure, conservation across shocks, stiffened gases across a
// material interface, vacuum generation, input validation, and the Noble-Abel stiffened gas
// (covolume b), whose formulas are checked against the conservation laws, the adiabatic law and
// the characteristic equations rather than against restatements of themselves.
#include "diagnostics/riemann_exact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace bsph::riemann {
namespace {

constexpr Gas kIdeal{1.4, 0.0};
const Gas kWater{4.4, 6e8};  // stiffened-gas water, p_inf in Pa
const Gas kAir{1.4, 0.0};

State mirrored(const State& w) { return {w.rho, -w.u, w.p}; }

// The NASG (q = 0) relations, written out again here rather than taken from the solver:
// e = (p + gamma p_inf)(1/rho - b)/(gamma - 1), c^2 = gamma (p + p_inf) / (rho (1 - b rho)).
double nasg_energy(const Gas& g, double rho, double p) {
  return (p + g.gamma * g.p_inf) * (1.0 / rho - g.b) / (g.gamma - 1.0);
}
double nasg_sound_speed(const Gas& g, double rho, double p) {
  return std::sqrt(g.gamma * (p + g.p_inf) / (rho * (1.0 - g.b * rho)));
}

// Toro's pressure function (4.6)/(4.7) in P = p + p_inf, with the covolume forms of Toro's
// covolume gas (1st ed., Sec. 4.7): A_K = 2 (1 - b rho_K) / ((gamma+1) rho_K) and the
// rarefaction prefactor 2 c_K (1 - b rho_K) / (gamma-1). Written out again here so that the
// solver's p* is checked against an independent statement of the equations, not against itself
// (the covolume forms themselves are checked against conservation and characteristics below).
double pressure_function(double p, const State& w, const Gas& g) {
  const double big_p = p + g.p_inf;
  const double big_pk = w.p + g.p_inf;
  if (p > w.p) {
    const double a = 2.0 * (1.0 - g.b * w.rho) / ((g.gamma + 1.0) * w.rho);
    const double b = (g.gamma - 1.0) / (g.gamma + 1.0) * big_pk;
    return (big_p - big_pk) * std::sqrt(a / (big_p + b));
  }
  const double c = nasg_sound_speed(g, w.rho, w.p);
  return 2.0 * c * (1.0 - g.b * w.rho) / (g.gamma - 1.0) *
         (std::pow(big_p / big_pk, (g.gamma - 1.0) / (2.0 * g.gamma)) - 1.0);
}

// Relative residual of (4.5), f_L(p*) + f_R(p*) + u_R - u_L = 0, scaled by the terms it sums.
double pressure_residual(const ExactSolver& s, const State& l, const Gas& gl, const State& r,
                         const Gas& gr) {
  const double fl = pressure_function(s.star().p, l, gl);
  const double fr = pressure_function(s.star().p, r, gr);
  return std::abs(fl + fr + r.u - l.u) / (std::abs(fl) + std::abs(fr) + std::abs(r.u - l.u));
}

// Toro prints each star value rounded to a fixed number of decimals. A correctly rounded value
// lies within half a unit of its last printed digit, so that is the tolerance, read off the
// printed text itself (plus 1e-9 of it for the binary representation of the decimal).
::testing::AssertionResult MatchesPrinted(double actual, const char* printed) {
  const std::string text(printed);
  const auto dot = text.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
  const double value = std::strtod(printed, nullptr);
  const double tolerance = 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9);
  if (std::abs(actual - value) <= tolerance) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out << std::setprecision(12) << actual << " does not round to the published " << printed
      << " (|difference| " << std::abs(actual - value) << " > " << tolerance << ")";
  return ::testing::AssertionFailure() << out.str();
}

void ExpectSameState(const State& actual, const State& expected) {
  EXPECT_DOUBLE_EQ(actual.rho, expected.rho);
  EXPECT_DOUBLE_EQ(actual.u, expected.u);
  EXPECT_DOUBLE_EQ(actual.p, expected.p);
}

// ---------------------------------------------------------------------------------------------
// Toro, Table 4.3: exact star states of his tests 1-5 (ideal gas, gamma = 1.4).

struct ToroRow {
  const char* name;
  State left, right;
  const char *p, *u, *rho_left, *rho_right;  // as printed in the table
  Wave wave_left, wave_right;                // as Toro describes each test
};

// So that test listings (and ctest names) show the test, not the bytes of the parameter.
void PrintTo(const ToroRow& row, std::ostream* os) { *os << row.name; }

// Test 2's u* is zero (the problem is symmetric) and is checked apart from this table.
const ToroRow kTable43[] = {
    {"Test1",
     {1.0, 0.0, 1.0},
     {0.125, 0.0, 0.1},
     "0.30313",
     "0.92745",
     "0.42632",
     "0.26557",
     Wave::Rarefaction,
     Wave::Shock},
    {"Test2",
     {1.0, -2.0, 0.4},
     {1.0, 2.0, 0.4},
     "0.00189",
     nullptr,
     "0.02185",
     "0.02185",
     Wave::Rarefaction,
     Wave::Rarefaction},
    {"Test3",
     {1.0, 0.0, 1000.0},
     {1.0, 0.0, 0.01},
     "460.894",
     "19.5975",
     "0.57506",
     "5.99924",
     Wave::Rarefaction,
     Wave::Shock},
    {"Test4",
     {1.0, 0.0, 0.01},
     {1.0, 0.0, 100.0},
     "46.0950",
     "-6.19633",
     "5.99242",
     "0.57511",
     Wave::Shock,
     Wave::Rarefaction},
};

class ToroTable43 : public ::testing::TestWithParam<ToroRow> {};

TEST_P(ToroTable43, StarStateMatchesPublishedDigits) {
  const ToroRow& row = GetParam();
  const ExactSolver s(row.left, kIdeal, row.right, kIdeal);
  const Star& star = s.star();
  EXPECT_FALSE(star.vacuum);
  EXPECT_TRUE(MatchesPrinted(star.p, row.p));
  if (row.u != nullptr) {
    EXPECT_TRUE(MatchesPrinted(star.u, row.u));
  } else {
    // Published as 0: held to 1e-5 absolute, and since by symmetry it is in fact exactly zero,
    // exactly.
    EXPECT_NEAR(star.u, 0.0, 1e-5);
    EXPECT_EQ(star.u, 0.0);
  }
  EXPECT_TRUE(MatchesPrinted(star.rho_left, row.rho_left));
  EXPECT_TRUE(MatchesPrinted(star.rho_right, row.rho_right));
  EXPECT_EQ(star.left, row.wave_left);
  EXPECT_EQ(star.right, row.wave_right);
  EXPECT_GE(star.iterations, 1);
  EXPECT_LE(star.iterations, 10);
  EXPECT_LT(pressure_residual(s, row.left, kIdeal, row.right, kIdeal), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Tests1To4, ToroTable43, ::testing::ValuesIn(kTable43),
                         [](const auto& info) { return std::string(info.param.name); });

// Test 5 is the collision of the right shock of test 3 with the left shock of test 4; its data
// are those star states rounded to 6 figures. The published star state of
// test 5 is that of the unrounded data: solved from the rounded inputs, p* = 1691.647 and
// u* = 8.689774, which do not round to the printed 1691.64 and 8.68975.
TEST(ToroTable43, Test5FromUnroundedStarStatesOfTests3And4) {
  const ExactSolver t3({1.0, 0.0, 1000.0}, kIdeal, {1.0, 0.0, 0.01}, kIdeal);
  const ExactSolver t4({1.0, 0.0, 0.01}, kIdeal, {1.0, 0.0, 100.0}, kIdeal);
  const State left{t3.star().rho_right, t3.star().u, t3.star().p};
  const State right{t4.star().rho_left, t4.star().u, t4.star().p};
  // Those inputs are what Table 4.1 prints, to its digits.
  EXPECT_TRUE(MatchesPrinted(left.rho, "5.99924"));
  EXPECT_TRUE(MatchesPrinted(left.u, "19.5975"));
  EXPECT_TRUE(MatchesPrinted(left.p, "460.894"));
  EXPECT_TRUE(MatchesPrinted(right.rho, "5.99242"));
  EXPECT_TRUE(MatchesPrinted(right.u, "-6.19633"));
  EXPECT_TRUE(MatchesPrinted(right.p, "46.0950"));

  const ExactSolver s(left, kIdeal, right, kIdeal);
  EXPECT_TRUE(MatchesPrinted(s.star().p, "1691.64"));
  EXPECT_TRUE(MatchesPrinted(s.star().u, "8.68975"));
  EXPECT_TRUE(MatchesPrinted(s.star().rho_left, "14.2823"));
  EXPECT_TRUE(MatchesPrinted(s.star().rho_right, "31.0426"));
  EXPECT_EQ(s.star().left, Wave::Shock);
  EXPECT_EQ(s.star().right, Wave::Shock);
}

// From the printed (rounded) data the star state can only agree to the precision of those
// data: 6 significant figures, relative rounding errors up to 2.6e-6 (in 19.5975), which the
// solution passes on with an O(1) factor (p* moves by 3e-6 relative). So 1e-5 relative here,
// not the printed half-digit.
TEST(ToroTable43, Test5FromPrintedInputsAgreesToInputPrecision) {
  const ExactSolver s({5.99924, 19.5975, 460.894}, kIdeal, {5.99242, -6.19633, 46.0950}, kIdeal);
  EXPECT_NEAR(s.star().p, 1691.64, 1e-5 * 1691.64);
  EXPECT_NEAR(s.star().u, 8.68975, 1e-5 * 8.68975);
  EXPECT_NEAR(s.star().rho_left, 14.2823, 1e-5 * 14.2823);
  EXPECT_NEAR(s.star().rho_right, 31.0426, 1e-5 * 31.0426);
}

// ---------------------------------------------------------------------------------------------
// Sampling.

// Sod's problem (Toro's test 1) at t = 0.25 with the diaphragm at x0 = 0.5: the fan spans
// x ~ 0.204-0.482, the contact is at x ~ 0.732 and the shock at x ~ 0.938.
TEST(Sampling, SodRegionsHoldTheirConstantStates) {
  const State left{1.0, 0.0, 1.0}, right{0.125, 0.0, 0.1};
  const ExactSolver s(left, kIdeal, right, kIdeal);
  const Star& star = s.star();
  const double t = 0.25, x0 = 0.5;
  auto at = [&](double x) { return s.sample((x - x0) / t); };

  ExpectSameState(at(0.0), left);
  ExpectSameState(at(0.15), left);
  const State fan = at(0.35);
  EXPECT_LT(fan.rho, left.rho);
  EXPECT_GT(fan.rho, star.rho_left);
  EXPECT_GT(fan.u, 0.0);
  EXPECT_LT(fan.u, star.u);
  ExpectSameState(at(0.55), {star.rho_left, star.u, star.p});
  ExpectSameState(at(0.70), {star.rho_left, star.u, star.p});
  ExpectSameState(at(0.76), {star.rho_right, star.u, star.p});
  ExpectSameState(at(0.90), {star.rho_right, star.u, star.p});
  ExpectSameState(at(0.95), right);
  ExpectSameState(at(1.0), right);

  // The switches happen at the reported speeds: the fan head moves at -c_L = -sqrt(1.4), the
  // contact at u*, the shock at right_wave_speed().
  EXPECT_DOUBLE_EQ(s.left_wave_speed(), -std::sqrt(1.4));
  const double d = 1e-9;
  ExpectSameState(s.sample(s.left_wave_speed() - d), left);
  EXPECT_LT(s.sample(s.left_wave_speed() + d).rho, left.rho);
  EXPECT_DOUBLE_EQ(s.sample(star.u - d).rho, star.rho_left);
  EXPECT_DOUBLE_EQ(s.sample(star.u + d).rho, star.rho_right);
  ExpectSameState(s.sample(s.right_wave_speed() - d), {star.rho_right, star.u, star.p});
  ExpectSameState(s.sample(s.right_wave_speed() + d), right);
  EXPECT_DOUBLE_EQ(s.left_edge_speed(), star.u);
  EXPECT_DOUBLE_EQ(s.right_edge_speed(), star.u);
}

// Through a left rarefaction fan: density falls and velocity rises monotonically, both join the
// neighbouring constant states continuously, and every point lies on the left state's isentrope
// and Riemann invariant and on the characteristic u - c = xi.
void ExpectLeftFanIsConsistent(const ExactSolver& s, const State& left, const Gas& g) {
  ASSERT_EQ(s.star().left, Wave::Rarefaction);
  const double head = s.left_wave_speed();
  const double rho_tail = s.star().rho_left;
  const double c_tail = rho_tail > 0.0 ? sound_speed(g, rho_tail, s.star().p) : 0.0;
  const double tail = s.left_edge_speed() - c_tail;
  ASSERT_LT(head, tail);
  const double width = tail - head;
  const double c_left = nasg_sound_speed(g, left.rho, left.p);

  // Continuity: a step of 1e-9 of the fan's width into it changes the state by O(1e-9).
  const double d = 1e-9 * width;
  const State in_head = s.sample(head + d);
  const State in_tail = s.sample(tail - d);
  EXPECT_NEAR(in_head.rho, left.rho, 1e-7 * left.rho);
  EXPECT_NEAR(in_head.u, left.u, 1e-7 * c_left);
  EXPECT_NEAR(in_head.p + g.p_inf, left.p + g.p_inf, 1e-7 * (left.p + g.p_inf));
  EXPECT_NEAR(in_tail.rho, rho_tail, 1e-7 * left.rho);
  EXPECT_NEAR(in_tail.u, s.left_edge_speed(), 1e-7 * c_left);
  EXPECT_NEAR(in_tail.p + g.p_inf, s.star().p + g.p_inf, 1e-7 * (left.p + g.p_inf));

  // The NASG isentrope P (1/rho - b)^gamma and Riemann invariant u + 2 c (1 - b rho)/(gamma-1);
  // for b = 0 Toro's P rho^-gamma and u + 2c/(gamma-1).
  const double entropy = (left.p + g.p_inf) * std::pow(1.0 / left.rho - g.b, g.gamma);
  const double invariant = left.u + 2.0 * c_left * (1.0 - g.b * left.rho) / (g.gamma - 1.0);
  double previous_rho = left.rho, previous_u = left.u;
  constexpr int kPoints = 400;
  for (int k = 1; k < kPoints; ++k) {
    const double xi = head + width * k / kPoints;
    const State w = s.sample(xi);
    const double c = nasg_sound_speed(g, w.rho, w.p);
    EXPECT_LT(w.rho, previous_rho) << "at xi = " << xi;
    EXPECT_GT(w.u, previous_u) << "at xi = " << xi;
    EXPECT_NEAR((w.p + g.p_inf) * std::pow(1.0 / w.rho - g.b, g.gamma), entropy, 1e-11 * entropy);
    EXPECT_NEAR(w.u + 2.0 * c * (1.0 - g.b * w.rho) / (g.gamma - 1.0), invariant, 1e-11 * c_left);
    EXPECT_NEAR(w.u - c, xi, 1e-11 * c_left);
    previous_rho = w.rho;
    previous_u = w.u;
  }
  EXPECT_GT(previous_rho, rho_tail);
}

TEST(Sampling, SodFanIsMonotoneContinuousAndIsentropic) {
  const State left{1.0, 0.0, 1.0};
  const ExactSolver s(left, kIdeal, {0.125, 0.0, 0.1}, kIdeal);
  ExpectLeftFanIsConsistent(s, left, kIdeal);
}

TEST(Sampling, StiffenedWaterFanIsMonotoneContinuousAndIsentropic) {
  const State water{1000.0, 0.0, 1e9};
  const ExactSolver s(water, kWater, {1.0, 0.0, 1e5}, kAir);
  ExpectLeftFanIsConsistent(s, water, kWater);
}

// Swapping the sides and negating the velocities mirrors the solution: W'(xi) = W(-xi) with u
// negated. The solver treats both sides with the same formulas, so this holds to the last bit.
void ExpectMirrorSymmetric(const State& l, const Gas& gl, const State& r, const Gas& gr) {
  const ExactSolver a(l, gl, r, gr);
  const ExactSolver b(mirrored(r), gr, mirrored(l), gl);
  EXPECT_DOUBLE_EQ(a.star().p, b.star().p);
  EXPECT_DOUBLE_EQ(a.star().u, -b.star().u);
  EXPECT_DOUBLE_EQ(a.star().rho_left, b.star().rho_right);
  EXPECT_DOUBLE_EQ(a.star().rho_right, b.star().rho_left);
  EXPECT_EQ(a.star().left, b.star().right);
  EXPECT_EQ(a.star().right, b.star().left);
  EXPECT_EQ(a.star().vacuum, b.star().vacuum);
  EXPECT_DOUBLE_EQ(a.left_wave_speed(), -b.right_wave_speed());
  EXPECT_DOUBLE_EQ(a.right_wave_speed(), -b.left_wave_speed());

  const double span = a.right_wave_speed() - a.left_wave_speed();
  const double lo = a.left_wave_speed() - 0.25 * span;
  constexpr int kPoints = 997;  // odd, so no sample falls on a symmetric special point
  for (int k = 0; k < kPoints; ++k) {
    const double xi = lo + 1.5 * span * (k + 0.5) / kPoints;
    const State wa = a.sample(xi);
    const State wb = b.sample(-xi);
    EXPECT_DOUBLE_EQ(wa.rho, wb.rho) << "at xi = " << xi;
    EXPECT_DOUBLE_EQ(wa.u, -wb.u) << "at xi = " << xi;
    EXPECT_DOUBLE_EQ(wa.p, wb.p) << "at xi = " << xi;
  }
}

TEST(Sampling, MirrorSymmetricUnderSwapOfSides) {
  ExpectMirrorSymmetric({1.0, 0.0, 1.0}, kIdeal, {0.125, 0.0, 0.1}, kIdeal);    // Toro 1
  ExpectMirrorSymmetric({1.0, 0.0, 1000.0}, kIdeal, {1.0, 0.0, 0.01}, kIdeal);  // Toro 3
  ExpectMirrorSymmetric({5.99924, 19.5975, 460.894}, kIdeal, {5.99242, -6.19633, 46.0950},
                        kIdeal);                                                    // Toro 5
  ExpectMirrorSymmetric({1000.0, 0.0, 1e9}, kWater, {1.0, 0.0, 1e5}, kAir);         // water/air
  ExpectMirrorSymmetric({1.0, -4.0, 0.4}, kIdeal, {1.0, 4.0, 0.4}, kIdeal);         // vacuum
  ExpectMirrorSymmetric({1000.0, -1000.0, 1e5}, kWater, {1.0, 1000.0, 1e5}, kAir);  // cavity
}

// ---------------------------------------------------------------------------------------------
// Conservation across shocks: in the shock's frame the fluxes of mass, momentum and energy are
// the same on both sides (Rankine-Hugoniot). The states come from sample() just either side of
// the reported shock speed. p* is converged to 1e-12 and u* inherits that, so the fluxes agree
// to ~1e-12; 1e-10 leaves margin.

void ExpectRankineHugoniot(const ExactSolver& s, double shock_speed, const Gas& g) {
  const double d = 1e-9 * (1.0 + std::abs(shock_speed));
  const State a = s.sample(shock_speed - d);
  const State b = s.sample(shock_speed + d);
  ASSERT_GT(std::abs(a.rho - b.rho), 1e-3 * std::max(a.rho, b.rho)) << "no shock here";
  struct Fluxes {
    double mass, momentum, energy;
  };
  auto fluxes = [&](const State& w) {
    const double v = w.u - shock_speed;
    const double m = w.rho * v;
    const double e = nasg_energy(g, w.rho, w.p);
    return Fluxes{m, m * v + w.p, m * (e + w.p / w.rho + 0.5 * v * v)};
  };
  const Fluxes fa = fluxes(a), fb = fluxes(b);
  EXPECT_NEAR(fa.mass, fb.mass, 1e-10 * std::abs(fb.mass));
  EXPECT_NEAR(fa.momentum, fb.momentum, 1e-10 * std::abs(fb.momentum));
  EXPECT_NEAR(fa.energy, fb.energy, 1e-10 * std::abs(fb.energy));
}

TEST(RankineHugoniot, RightShockOfToroTest1) {
  const State left{1.0, 0.0, 1.0}, right{0.125, 0.0, 0.1};
  const ExactSolver s(left, kIdeal, right, kIdeal);
  ASSERT_EQ(s.star().right, Wave::Shock);
  const double shock = s.right_wave_speed();
  // The mass flux rho (u - S) is equal on both sides of the shock.
  const State behind = s.sample(shock - 1e-9), ahead = s.sample(shock + 1e-9);
  ExpectSameState(ahead, right);
  EXPECT_NEAR(behind.rho * (behind.u - shock), ahead.rho * (ahead.u - shock),
              1e-10 * std::abs(ahead.rho * shock));
  ExpectRankineHugoniot(s, shock, kIdeal);
}

TEST(RankineHugoniot, BothShocksOfToroTest5) {
  const ExactSolver s({5.99924, 19.5975, 460.894}, kIdeal, {5.99242, -6.19633, 46.0950}, kIdeal);
  ExpectRankineHugoniot(s, s.left_wave_speed(), kIdeal);
  ExpectRankineHugoniot(s, s.right_wave_speed(), kIdeal);
}

TEST(RankineHugoniot, StiffenedGasShocks) {
  // The air shock driven by high-pressure water, and the two shocks of colliding water columns
  // (water hammer), where the stiffened-gas energy enters the energy flux.
  const ExactSolver air(State{1000.0, 0.0, 1e9}, kWater, State{1.0, 0.0, 1e5}, kAir);
  ExpectRankineHugoniot(air, air.right_wave_speed(), kAir);
  const ExactSolver hammer(State{1000.0, 100.0, 1e5}, kWater, State{1000.0, -100.0, 1e5}, kWater);
  ASSERT_EQ(hammer.star().left, Wave::Shock);
  ASSERT_EQ(hammer.star().right, Wave::Shock);
  EXPECT_EQ(hammer.star().u, 0.0);
  ExpectRankineHugoniot(hammer, hammer.left_wave_speed(), kWater);
  ExpectRankineHugoniot(hammer, hammer.right_wave_speed(), kWater);
}

// ---------------------------------------------------------------------------------------------
// Stiffened gas across a material interface.

TEST(StiffenedGas, WaterAirStarStateSatisfiesBothPressureFunctions) {
  const State water{1000.0, 0.0, 1e9}, air{1.0, 0.0, 1e5};
  const ExactSolver s(water, kWater, air, kAir);
  const Star& star = s.star();
  EXPECT_FALSE(star.vacuum);
  EXPECT_EQ(star.left, Wave::Rarefaction);  // the water expands
  EXPECT_EQ(star.right, Wave::Shock);       // into the air
  EXPECT_GT(star.p, air.p);
  EXPECT_LT(star.p, water.p);

  const double fl = pressure_function(star.p, water, kWater);
  const double fr = pressure_function(star.p, air, kAir);
  EXPECT_LE(std::abs(fl + fr + air.u - water.u), 1e-10 * (std::abs(fl) + std::abs(fr)));
  EXPECT_NEAR(star.u, water.u - fl, 1e-10 * std::abs(star.u));  // (4.9) from either side
  EXPECT_NEAR(star.u, air.u + fr, 1e-10 * std::abs(star.u));

  // Water's star density is on its isentrope in P = p + p_inf.
  EXPECT_NEAR(
      star.rho_left,
      water.rho * std::pow((star.p + kWater.p_inf) / (water.p + kWater.p_inf), 1.0 / kWater.gamma),
      1e-12 * water.rho);

  // Far field and the two sides of the contact.
  ExpectSameState(s.sample(-1e6), water);
  ExpectSameState(s.sample(s.left_wave_speed() - 1.0), water);
  ExpectSameState(s.sample(s.right_wave_speed() + 1.0), air);
  ExpectSameState(s.sample(1e6), air);
  EXPECT_DOUBLE_EQ(s.left_wave_speed(), -sound_speed(kWater, water.rho, water.p));
  EXPECT_DOUBLE_EQ(s.sample(star.u - 1e-6).rho, star.rho_left);
  EXPECT_DOUBLE_EQ(s.sample(star.u + 1e-6).rho, star.rho_right);
}

// ---------------------------------------------------------------------------------------------
// Vacuum.

// Toro Sec. 4.6: with u_R - u_L >= 2c_L/(gamma-1) + 2c_R/(gamma-1) (here 8 > 10 sqrt(0.56) =
// 7.48) the pressure positivity condition fails and a vacuum opens between the two fans.
TEST(Vacuum, GeneratedWhenPressurePositivityFails) {
  const State left{1.0, -4.0, 0.4}, right{1.0, 4.0, 0.4};
  const ExactSolver s(left, kIdeal, right, kIdeal);
  EXPECT_TRUE(s.star().vacuum);
  EXPECT_EQ(s.star().left, Wave::Rarefaction);
  EXPECT_EQ(s.star().right, Wave::Rarefaction);
  EXPECT_EQ(s.sample(0.0).rho, 0.0);
  EXPECT_EQ(s.sample(0.0).p, 0.0);

  const double c = std::sqrt(1.4 * 0.4);
  EXPECT_NEAR(s.left_edge_speed(), -4.0 + 5.0 * c, 1e-14);  // u_L + 2c_L/(gamma-1)
  EXPECT_NEAR(s.right_edge_speed(), 4.0 - 5.0 * c, 1e-14);  // u_R - 2c_R/(gamma-1)
  EXPECT_DOUBLE_EQ(s.left_wave_speed(), -4.0 - c);
  EXPECT_DOUBLE_EQ(s.right_wave_speed(), 4.0 + c);
  for (double xi : {-0.25, -0.1, 0.1, 0.25}) {
    EXPECT_EQ(s.sample(xi).rho, 0.0) << "at xi = " << xi;
  }
  // The fans thin out continuously to zero density at the vacuum fronts.
  const double just_inside = s.sample(s.left_edge_speed() - 1e-4).rho;
  EXPECT_GT(just_inside, 0.0);
  EXPECT_LT(just_inside, 1e-15);
  ExpectSameState(s.sample(-10.0), left);
  ExpectSameState(s.sample(10.0), right);
  ExpectLeftFanIsConsistent(s, left, kIdeal);
}

TEST(Vacuum, NotGeneratedJustShortOfTheCriticalSeparation) {
  const State left{1.0, -3.7, 0.4}, right{1.0, 3.7, 0.4};  // 7.4 < 7.48
  const ExactSolver s(left, kIdeal, right, kIdeal);
  EXPECT_FALSE(s.star().vacuum);
  EXPECT_GT(s.star().p, 0.0);
  EXPECT_LT(s.star().p, 1e-12);
  EXPECT_GT(s.sample(0.0).rho, 0.0);
  EXPECT_LT(pressure_residual(s, left, kIdeal, right, kIdeal), 1e-12);
}

TEST(Vacuum, NearVacuumAcrossAnInterfaceConverges) {
  // Two ideal gases with different gamma, 1e-4 short of the critical separation: p* ~ 1e-30,
  // far below any guess, which Newton must reach without leaving p > 0.
  const Gas helium{5.0 / 3.0, 0.0};
  const double c_air = std::sqrt(1.4 * 0.4), c_he = std::sqrt(5.0 / 3.0 * 0.4);
  const double u = 0.5 * (5.0 * c_air + 3.0 * c_he) - 1e-4;
  const State left{1.0, -u, 0.4}, right{1.0, u, 0.4};
  const ExactSolver s(left, kIdeal, right, helium);
  EXPECT_FALSE(s.star().vacuum);
  EXPECT_GT(s.star().p, 0.0);
  EXPECT_LT(s.star().p, 1e-20);
  EXPECT_LT(pressure_residual(s, left, kIdeal, right, helium), 1e-12);
}

// With two stiffening pressures the media separate once f(p_min) >= 0, p_min = -min(p_inf) = 0
// here: the air expands to zero density, while the water only rarefies to p = 0 and keeps its
// density, ending in a free surface against the vacuum.
TEST(Vacuum, WaterAndAirPulledApartLeaveAWaterFreeSurface) {
  const State water{1000.0, -1000.0, 1e5}, air{1.0, 1000.0, 1e5};
  const ExactSolver s(water, kWater, air, kAir);
  const Star& star = s.star();
  EXPECT_TRUE(star.vacuum);
  EXPECT_EQ(star.p, 0.0);
  EXPECT_GT(star.rho_left, 0.99 * water.rho);  // nearly incompressible water
  EXPECT_EQ(star.rho_right, 0.0);
  EXPECT_NEAR(s.left_edge_speed(), water.u - pressure_function(0.0, water, kWater), 1e-9);
  EXPECT_NEAR(s.right_edge_speed(), air.u - 2.0 * sound_speed(kAir, air.rho, air.p) / 0.4, 1e-9);
  ASSERT_LT(s.left_edge_speed(), s.right_edge_speed());

  ExpectSameState(s.sample(s.left_edge_speed() - 1e-6), {star.rho_left, s.left_edge_speed(), 0.0});
  const double mid = 0.5 * (s.left_edge_speed() + s.right_edge_speed());
  EXPECT_EQ(s.sample(mid).rho, 0.0);
  EXPECT_EQ(s.sample(mid).p, 0.0);
  ExpectSameState(s.sample(-1e5), water);
  ExpectSameState(s.sample(1e5), air);
}

// ---------------------------------------------------------------------------------------------
// A spread of ordinary problems, ideal and stiffened, same and different gases: the solver must
// always converge, and where there is no vacuum the root of (4.5) must lie within delta of p*,
// delta = 1e-10 of p* - p_min (the distance to where a medium runs out of states; p* itself for
// ideal gases) or 4 ulps of p*, whichever is larger. The ulps matter near vacuum with a stiffened
// gas, where p* sits just above -p_inf and a double cannot place it any closer; there f changes
// so steeply that a residual test would fail on the rounding of p* alone.
TEST(Robustness, RandomProblemsConvergeToTheRoot) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double a, double b) {
    return std::exp(std::log(a) + unit(rng) * (std::log(b) - std::log(a)));
  };
  int vacua = 0;
  for (int i = 0; i < 5000; ++i) {
    const Gas gl{1.1 + 4.0 * unit(rng), unit(rng) < 0.5 ? 0.0 : log_uniform(1e3, 1e9)};
    const Gas gr = unit(rng) < 0.3
                       ? gl
                       : Gas{1.1 + 4.0 * unit(rng), unit(rng) < 0.5 ? 0.0 : log_uniform(1e3, 1e9)};
    State l{log_uniform(1e-3, 1e3), 0.0, log_uniform(1e-2, 1e9)};
    State r{log_uniform(1e-3, 1e3), 0.0, log_uniform(1e-2, 1e9)};
    l.u = 4.0 * (unit(rng) - 0.5) * sound_speed(gl, l.rho, l.p);
    r.u = 4.0 * (unit(rng) - 0.5) * sound_speed(gr, r.rho, r.p);
    SCOPED_TRACE("case " + std::to_string(i));
    const ExactSolver s(l, gl, r, gr);
    if (s.star().vacuum) {
      ++vacua;
      continue;
    }
    const double p = s.star().p;
    const double p_min = -std::min(gl.p_inf, gr.p_inf);
    const double ulp = std::nextafter(std::abs(p), 2.0 * std::abs(p) + 1.0) - std::abs(p);
    const double delta = std::max(1e-10 * (p - p_min), 4.0 * ulp);
    auto f = [&](double q) {
      return pressure_function(q, l, gl) + pressure_function(q, r, gr) + r.u - l.u;
    };
    // If p* - delta is not above p_min the bracket's lower end is p_min itself (f < 0 there is
    // what "no vacuum" means).
    EXPECT_LT(f(p - delta > p_min ? p - delta : p_min), 0.0);
    EXPECT_GE(f(p + delta), 0.0);
    EXPECT_GT(s.star().rho_left, 0.0);
    EXPECT_GT(s.star().rho_right, 0.0);
  }
  EXPECT_GT(vacua, 0);  // the spread does reach the vacuum branch
}

// ---------------------------------------------------------------------------------------------
// Input validation.

TEST(Validation, NonPhysicalInputThrowsInvalidArgument) {
  const State ok{1.0, 0.0, 1.0};
  EXPECT_THROW(ExactSolver({0.0, 0.0, 1.0}, kIdeal, ok, kIdeal), std::invalid_argument);
  EXPECT_THROW(ExactSolver(ok, kIdeal, {-1.0, 0.0, 1.0}, kIdeal), std::invalid_argument);
  EXPECT_THROW(ExactSolver({1.0, 0.0, 0.0}, kIdeal, ok, kIdeal), std::invalid_argument);
  EXPECT_THROW(ExactSolver(ok, kIdeal, {1.0, 0.0, -0.5}, kIdeal), std::invalid_argument);
  // p + p_inf <= 0: water may be in tension, but not beyond -p_inf.
  EXPECT_NO_THROW(ExactSolver({1000.0, 0.0, -1e8}, kWater, ok, kIdeal));
  EXPECT_THROW(ExactSolver({1000.0, 0.0, -6e8}, kWater, ok, kIdeal), std::invalid_argument);
  EXPECT_THROW(ExactSolver(ok, Gas{1.0, 0.0}, ok, kIdeal), std::invalid_argument);
  EXPECT_THROW(ExactSolver(ok, kIdeal, ok, Gas{0.5, 0.0}), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ExactSolver({nan, 0.0, 1.0}, kIdeal, ok, kIdeal), std::invalid_argument);
  EXPECT_THROW(ExactSolver(ok, kIdeal, {1.0, nan, 1.0}, kIdeal), std::invalid_argument);
  EXPECT_THROW(ExactSolver(ok, Gas{1.4, nan}, ok, kIdeal), std::invalid_argument);
}

TEST(Validation, MessageNamesTheOffendingSide) {
  try {
    ExactSolver({1.0, 0.0, 1.0}, kIdeal, {-2.0, 0.0, 1.0}, kIdeal);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("right"), std::string::npos) << what;
    EXPECT_NE(what.find("density"), std::string::npos) << what;
  }
}

// ---------------------------------------------------------------------------------------------
// Noble-Abel stiffened gas: covolume b, p = (gamma - 1) rho e / (1 - b rho) - gamma p_inf.

// Toro's covolume gas (p_inf = 0) with b rho_L = 0.5 on Sod's data; a NASG liquid (gamma 1.19,
// p_inf 6.217e8 Pa, b 6.61e-4 m^3/kg: Le Metayer & Saurel's (2016) liquid-water fit as recalled,
// not rechecked against the paper, with q dropped; the tests need only that b rho ~ 0.66 and
// p_inf are both large); and an aqueous foam modelled as a covolume gas (b rho = 0.1 at rest).
const Gas kCovolume{1.4, 0.0, 0.5};
const Gas kNasgWater{1.19, 6.217e8, 6.61e-4};
const Gas kFoam{1.441, 0.0, 0.1 / 100.9};

// The state on the isentrope through w0 at density rho: P (1/rho - b)^gamma = const.
State on_isentrope(const State& w0, const Gas& g, double rho) {
  const double big_p =
      (w0.p + g.p_inf) * std::pow((1.0 / w0.rho - g.b) / (1.0 / rho - g.b), g.gamma);
  return {rho, w0.u, big_p - g.p_inf};
}

// The EOS, before the solver: internal_energy() inverts p(rho, e); the isentrope used throughout
// is adiabatic, de = -p dv; and c^2 = (dp/drho)_s on it. Central differences of step h have
// error ~h^2 plus round-off ~eps/h, so 1e-7 relative.
TEST(Nasg, EquationOfStateIsentropeAndSoundSpeedAreConsistent) {
  struct Case {
    Gas g;
    State w;
  };
  const Case cases[] = {{kCovolume, {1.0, 0.0, 1.0}},
                        {kNasgWater, {1000.0, 0.0, 1e5}},
                        {kFoam, {100.9, 0.0, 1e5}},
                        {Gas{1.1, 1e3, 0.9}, {1.0, 0.0, 10.0}}};
  for (const Case& k : cases) {
    const Gas& g = k.g;
    const double e = internal_energy(g, k.w.rho, k.w.p);
    EXPECT_NEAR(e, nasg_energy(g, k.w.rho, k.w.p), 1e-14 * std::abs(e));
    const double p_back = (g.gamma - 1.0) * k.w.rho * e / (1.0 - g.b * k.w.rho) - g.gamma * g.p_inf;
    EXPECT_NEAR(p_back, k.w.p, 1e-12 * (std::abs(k.w.p) + g.p_inf));

    const double h = 1e-5;
    for (double f : {1.0, 0.7, 0.3}) {
      const double rho = f * k.w.rho;
      const State lo = on_isentrope(k.w, g, rho * (1.0 - h));
      const State mid = on_isentrope(k.w, g, rho);
      const State hi = on_isentrope(k.w, g, rho * (1.0 + h));
      const double de_dv = (nasg_energy(g, hi.rho, hi.p) - nasg_energy(g, lo.rho, lo.p)) /
                           (1.0 / hi.rho - 1.0 / lo.rho);
      EXPECT_NEAR(de_dv, -mid.p, 1e-7 * (std::abs(mid.p) + g.p_inf)) << "rho = " << rho;
      const double c2 = (hi.p - lo.p) / (hi.rho - lo.rho);
      const double c = sound_speed(g, rho, mid.p);
      EXPECT_NEAR(c2, c * c, 1e-7 * c * c) << "rho = " << rho;
      EXPECT_NEAR(c, nasg_sound_speed(g, rho, mid.p), 1e-14 * c);
    }
  }
}

// b = 0 is the stiffened gas: the values printed by the solver before the covolume existed
// (17 digits, Toro's test 1 and water/air) are reproduced to 1e-12, including one fan point.
TEST(Nasg, ZeroCovolumeReproducesTheStiffenedGasSolver) {
  auto expect_rel = [](double actual, double expected) {
    EXPECT_NEAR(actual, expected, 1e-12 * std::abs(expected));
  };
  const ExactSolver sod({1.0, 0.0, 1.0}, Gas{1.4, 0.0, 0.0}, {0.125, 0.0, 0.1}, Gas{1.4, 0.0, 0.0});
  expect_rel(sod.star().p, 0.30313017805064679);
  expect_rel(sod.star().u, 0.92745262004894991);
  expect_rel(sod.star().rho_left, 0.42631942817849516);
  expect_rel(sod.star().rho_right, 0.26557371170530703);
  const State fan = sod.sample(-0.6);
  expect_rel(fan.rho, 0.65141180522615516);
  expect_rel(fan.u, 0.48601329718326935);
  expect_rel(fan.p, 0.54877949377860924);

  const ExactSolver water({1000.0, 0.0, 1e9}, Gas{4.4, 6e8, 0.0}, {1.0, 0.0, 1e5},
                          Gas{1.4, 0.0, 0.0});
  expect_rel(water.star().p, 479690.62512631901);
  expect_rel(water.star().u, 491.9738825995953);
  expect_rel(water.star().rho_left, 800.32761938001954);
  expect_rel(water.star().rho_right, 2.7583306564410384);
  const State wfan = water.sample(-1500.0);
  expect_rel(wfan.rho, 828.53533430826963);
  expect_rel(wfan.u, 427.14808603122964);
  expect_rel(wfan.p, 99340265.277302027);
}

// The solution depends smoothly on b: b rho = 1e-9 moves every value by O(1e-9), so the b != 0
// paths (the fan iteration in particular) have the b = 0 solution as their limit.
TEST(Nasg, TinyCovolumeIsContinuousWithZero) {
  const State left{1.0, 0.0, 1.0}, right{0.125, 0.0, 0.1};
  const ExactSolver a(left, kIdeal, right, kIdeal);
  const ExactSolver b(left, Gas{1.4, 0.0, 1e-9}, right, Gas{1.4, 0.0, 1e-9});
  EXPECT_NEAR(b.star().p, a.star().p, 1e-8 * a.star().p);
  EXPECT_NEAR(b.star().u, a.star().u, 1e-8 * a.star().u);
  EXPECT_NEAR(b.star().rho_left, a.star().rho_left, 1e-8);
  EXPECT_NEAR(b.star().rho_right, a.star().rho_right, 1e-8);
  EXPECT_NE(b.star().p, a.star().p);  // b does enter
  for (double xi : {-1.1, -0.8, -0.5, -0.2, 0.0}) {
    const State wa = a.sample(xi), wb = b.sample(xi);
    EXPECT_NEAR(wb.rho, wa.rho, 1e-8) << "at xi = " << xi;
    EXPECT_NEAR(wb.u, wa.u, 1e-8) << "at xi = " << xi;
    EXPECT_NEAR(wb.p, wa.p, 1e-8) << "at xi = " << xi;
  }
}

// Rankine-Hugoniot with the NASG energy: the shock branch's A_K (and the shock speed and
// post-shock density) are checked here against conservation itself.
TEST(Nasg, ShocksConserveMassMomentumAndEnergy) {
  const ExactSolver sod({1.0, 0.0, 1.0}, kCovolume, {0.125, 0.0, 0.1}, kCovolume);
  ASSERT_EQ(sod.star().right, Wave::Shock);
  ExpectRankineHugoniot(sod, sod.right_wave_speed(), kCovolume);

  // Colliding NASG water columns: two strong shocks in a liquid with b rho = 0.66.
  const ExactSolver hammer({1000.0, 100.0, 1e5}, kNasgWater, {1000.0, -100.0, 1e5}, kNasgWater);
  ASSERT_EQ(hammer.star().left, Wave::Shock);
  ASSERT_EQ(hammer.star().right, Wave::Shock);
  EXPECT_EQ(hammer.star().u, 0.0);
  ExpectRankineHugoniot(hammer, hammer.left_wave_speed(), kNasgWater);
  ExpectRankineHugoniot(hammer, hammer.right_wave_speed(), kNasgWater);

  // A very strong shock in the covolume gas (p*/p_R ~ 1e6): still conservative, and the density
  // stays below the Hugoniot's limit 1 / (mu (1/rho_R - b) + b) < 1/b.
  const State cold{0.125, 0.0, 1e-4};
  const ExactSolver strong({1.0, 0.0, 1000.0}, kCovolume, cold, kCovolume);
  ASSERT_EQ(strong.star().right, Wave::Shock);
  ExpectRankineHugoniot(strong, strong.right_wave_speed(), kCovolume);
  const double mu = 0.4 / 2.4;
  EXPECT_LT(strong.star().rho_right, 1.0 / (mu * (1.0 / cold.rho - kCovolume.b) + kCovolume.b));
  EXPECT_GT(strong.star().rho_right, 0.99 / (mu * (1.0 / cold.rho - kCovolume.b) + kCovolume.b));
}

// The rarefaction fans: isentropic, on the characteristic u - c = xi and the NASG Riemann
// invariant, monotone and continuous at head and tail (ExpectLeftFanIsConsistent), in a
// covolume gas, a NASG liquid expanding into air, and the covolume gas near its limit b rho -> 1.
TEST(Nasg, FansAreIsentropicAndFollowTheirCharacteristic) {
  const State sod_left{1.0, 0.0, 1.0};
  ExpectLeftFanIsConsistent(ExactSolver(sod_left, kCovolume, {0.125, 0.0, 0.1}, kCovolume),
                            sod_left, kCovolume);
  const State water{1000.0, 0.0, 1e9};
  ExpectLeftFanIsConsistent(ExactSolver(water, kNasgWater, {1.0, 0.0, 1e5}, kAir), water,
                            kNasgWater);
  const Gas dense{1.2, 0.0, 0.999};  // b rho_L = 0.999
  const State packed{1.0, 0.0, 1.0};
  ExpectLeftFanIsConsistent(ExactSolver(packed, dense, {0.01, 0.0, 1e-3}, dense), packed, dense);
}

// The rarefaction branch of f_K, checked against its definition: u*_L - u_L is the integral of
// c drho / rho along the isentrope from rho*_L to rho_L (Toro (4.19) for a general EOS),
// evaluated here by Gauss-Legendre quadrature with the NASG c, not in closed form. The variable
// is s = ln(1/rho - b), drho/rho = -(w / (w + b)) ds with w = 1/rho - b: in ln rho the integrand
// c ~ 1/(1 - b rho) has a near-pole just beyond rho_L when b rho_L -> 1, which uniform panels
// resolve badly; in s it is smooth.
TEST(Nasg, RarefactionBranchIsTheIntegralOfTheCharacteristic) {
  struct Case {
    State left;
    Gas gl;
    State right;
    Gas gr;
  };
  const Case cases[] = {
      {{1.0, 0.0, 1.0}, kCovolume, {0.125, 0.0, 0.1}, kCovolume},
      {{1000.0, 0.0, 1e9}, kNasgWater, {1.0, 0.0, 1e5}, kAir},
      {{1.0, 0.0, 1.0}, Gas{1.2, 0.0, 0.999}, {0.01, 0.0, 1e-3}, Gas{1.2, 0.0, 0.999}},
  };
  // 5-point Gauss-Legendre nodes and weights on [-1, 1].
  const double x5[] = {0.0, 0.5384693101056831, -0.5384693101056831, 0.9061798459386640,
                       -0.9061798459386640};
  const double w5[] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                       0.2369268850561891, 0.2369268850561891};
  for (const Case& k : cases) {
    const ExactSolver s(k.left, k.gl, k.right, k.gr);
    ASSERT_EQ(s.star().left, Wave::Rarefaction);
    const double lo = std::log(1.0 / k.left.rho - k.gl.b);
    const double hi = std::log(1.0 / s.star().rho_left - k.gl.b);
    constexpr int kPanels = 400;
    double integral = 0.0;
    for (int i = 0; i < kPanels; ++i) {
      const double a = lo + (hi - lo) * i / kPanels, b = lo + (hi - lo) * (i + 1) / kPanels;
      for (int j = 0; j < 5; ++j) {
        const double free_volume = std::exp(0.5 * (a + b) + 0.5 * (b - a) * x5[j]);
        const double rho = 1.0 / (free_volume + k.gl.b);
        const State w = on_isentrope(k.left, k.gl, rho);
        integral += 0.5 * (b - a) * w5[j] * nasg_sound_speed(k.gl, rho, w.p) * free_volume * rho;
      }
    }
    EXPECT_NEAR(s.star().u - k.left.u, integral, 1e-11 * std::abs(integral));
    // And the star density is on the isentrope at p*.
    EXPECT_NEAR(on_isentrope(k.left, k.gl, s.star().rho_left).p + k.gl.p_inf,
                s.star().p + k.gl.p_inf, 1e-12 * (s.star().p + k.gl.p_inf));
  }
}

// A physical case: a high-pressure air driver (ideal, rho 10, p 1e7 Pa) shocking an
// aqueous foam at rest (covolume gas gamma 1.441, b = 0.1/100.9 m^3/kg, rho 100.9 kg/m^3,
// p 1e5 Pa; c ~ 40 m/s, so the shock is strong).
TEST(Nasg, AirDriverShocksAqueousFoam) {
  const State driver{10.0, 0.0, 1e7}, foam{100.9, 0.0, 1e5};
  const ExactSolver s(driver, kAir, foam, kFoam);
  const Star& star = s.star();
  EXPECT_FALSE(star.vacuum);
  EXPECT_EQ(star.left, Wave::Rarefaction);
  EXPECT_EQ(star.right, Wave::Shock);
  EXPECT_GT(star.p, foam.p);
  EXPECT_LT(star.p, driver.p);

  const double fl = pressure_function(star.p, driver, kAir);
  const double fr = pressure_function(star.p, foam, kFoam);
  EXPECT_LE(std::abs(fl + fr + foam.u - driver.u), 1e-10 * (std::abs(fl) + std::abs(fr)));
  EXPECT_NEAR(star.u, driver.u - fl, 1e-10 * std::abs(star.u));
  EXPECT_NEAR(star.u, foam.u + fr, 1e-10 * std::abs(star.u));

  // Compressed, but never to 1/b: the Hugoniot bounds it by 1 / (mu (1/rho_f - b) + b).
  EXPECT_GT(star.rho_right, foam.rho);
  EXPECT_LT(star.rho_right, 1.0 / kFoam.b);
  const double mu = (kFoam.gamma - 1.0) / (kFoam.gamma + 1.0);
  EXPECT_LT(star.rho_right, 1.0 / (mu * (1.0 / foam.rho - kFoam.b) + kFoam.b));
  EXPECT_GT(1.0 - kFoam.b * star.rho_right, 0.0);

  ExpectRankineHugoniot(s, s.right_wave_speed(), kFoam);
  ExpectLeftFanIsConsistent(s, driver, kAir);
  ExpectSameState(s.sample(s.right_wave_speed() + 1e-6), foam);
  EXPECT_DOUBLE_EQ(s.sample(star.u + 1e-9).rho, star.rho_right);
}

TEST(Nasg, MirrorSymmetricUnderSwapOfSides) {
  ExpectMirrorSymmetric({10.0, 0.0, 1e7}, kAir, {100.9, 0.0, 1e5}, kFoam);
  ExpectMirrorSymmetric({1.0, 0.0, 1.0}, kCovolume, {0.125, 0.0, 0.1}, kCovolume);
  ExpectMirrorSymmetric({1000.0, 0.0, 1e9}, kNasgWater, {1.0, 0.0, 1e5}, kAir);
  ExpectMirrorSymmetric({1000.0, 30.0, 1e5}, kNasgWater, {1000.0, -100.0, 1e6}, kWater);
  ExpectMirrorSymmetric({1.0, -4.0, 0.4}, kCovolume, {1.0, 4.0, 0.4}, kCovolume);  // vacuum
}

// Vacuum with a covolume: the criterion and the fronts use the NASG Riemann invariant,
// u_L + 2 c_L (1 - b rho_L)/(gamma-1) and u_R - 2 c_R (1 - b rho_R)/(gamma-1). With b rho = 0.5
// the critical separation 10 c (1 - b rho) = 5.29 is half of what the ideal-gas 10 c = 10.58
// would give, so u = -/+4 (separation 8) lies between them and tells the two apart.
TEST(Nasg, VacuumUsesTheCovolumeRiemannInvariant) {
  const State left{1.0, -4.0, 0.4}, right{1.0, 4.0, 0.4};
  const double c = nasg_sound_speed(kCovolume, 1.0, 0.4);
  const double front = 2.0 * c * (1.0 - kCovolume.b * 1.0) / 0.4;  // 2 c (1 - b rho)/(gamma-1)
  ASSERT_LT(2.0 * front, 8.0);
  ASSERT_GT(2.0 * 2.0 * c / 0.4, 8.0);
  const ExactSolver s(left, kCovolume, right, kCovolume);
  EXPECT_TRUE(s.star().vacuum);
  EXPECT_EQ(s.star().rho_left, 0.0);
  EXPECT_EQ(s.star().rho_right, 0.0);
  EXPECT_NEAR(s.left_edge_speed(), left.u + front, 1e-14);
  EXPECT_NEAR(s.right_edge_speed(), right.u - front, 1e-14);
  EXPECT_EQ(s.sample(0.0).rho, 0.0);
  const double just_inside = s.sample(s.left_edge_speed() - 1e-4).rho;
  EXPECT_GT(just_inside, 0.0);
  EXPECT_LT(just_inside, 1e-12);
  ExpectLeftFanIsConsistent(s, left, kCovolume);

  // 1% short of the critical separation there is no vacuum, and p* is tiny but positive.
  const double u = 0.99 * front;
  const State l2{1.0, -u, 0.4}, r2{1.0, u, 0.4};
  const ExactSolver near(l2, kCovolume, r2, kCovolume);
  EXPECT_FALSE(near.star().vacuum);
  EXPECT_GT(near.star().p, 0.0);
  EXPECT_LT(near.star().p, 1e-10);
  EXPECT_LT(pressure_residual(near, l2, kCovolume, r2, kCovolume), 1e-12);
}

// A spread of NASG problems (b rho up to 0.95 on each side, ideal, stiffened and covolume gases
// mixed): the solver converges to the root of the NASG pressure equation (bracketed as in
// Robustness.RandomProblemsConvergeToTheRoot), every density stays below 1/b, and sampled fan
// points lie on their characteristic and isentrope.
TEST(Nasg, RandomProblemsConvergeAndSampleConsistently) {
  std::mt19937_64 rng(20250301);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double a, double b) {
    return std::exp(std::log(a) + unit(rng) * (std::log(b) - std::log(a)));
  };
  int vacua = 0, fans = 0;
  for (int i = 0; i < 3000; ++i) {
    State l{log_uniform(1e-3, 1e3), 0.0, 0.0};
    State r{log_uniform(1e-3, 1e3), 0.0, 0.0};
    auto gas_for = [&](double rho_max) {
      return Gas{1.1 + 4.0 * unit(rng), unit(rng) < 0.5 ? 0.0 : log_uniform(1e3, 1e9),
                 unit(rng) < 0.2 ? 0.0 : 0.95 * unit(rng) / rho_max};
    };
    const bool same = unit(rng) < 0.3;
    const Gas gl = gas_for(same ? std::max(l.rho, r.rho) : l.rho);
    const Gas gr = same ? gl : gas_for(r.rho);
    l.p = log_uniform(1e-2, 1e9);
    r.p = log_uniform(1e-2, 1e9);
    l.u = 4.0 * (unit(rng) - 0.5) * nasg_sound_speed(gl, l.rho, l.p);
    r.u = 4.0 * (unit(rng) - 0.5) * nasg_sound_speed(gr, r.rho, r.p);
    SCOPED_TRACE("case " + std::to_string(i));
    const ExactSolver s(l, gl, r, gr);
    const Star& star = s.star();
    if (star.vacuum) {
      ++vacua;
    } else {
      const double p = star.p;
      const double p_min = -std::min(gl.p_inf, gr.p_inf);
      const double ulp = std::nextafter(std::abs(p), 2.0 * std::abs(p) + 1.0) - std::abs(p);
      const double delta = std::max(1e-10 * (p - p_min), 4.0 * ulp);
      auto f = [&](double q) {
        return pressure_function(q, l, gl) + pressure_function(q, r, gr) + r.u - l.u;
      };
      EXPECT_LT(f(p - delta > p_min ? p - delta : p_min), 0.0);
      EXPECT_GE(f(p + delta), 0.0);
      EXPECT_GT(star.rho_left, 0.0);
      EXPECT_GT(star.rho_right, 0.0);
    }
    EXPECT_GT(1.0 - gl.b * star.rho_left, 0.0);
    EXPECT_GT(1.0 - gr.b * star.rho_right, 0.0);

    // Inside each fan (away from a zero-density tail, where c -> 0 and the relative checks
    // lose their meaning): u -/+ c = xi and the isentrope, relative to the fan's own scales.
    auto check_fan = [&](const State& w0, const Gas& g, double sign, double head, double tail) {
      ++fans;
      const double c0 = nasg_sound_speed(g, w0.rho, w0.p);
      const double entropy = (w0.p + g.p_inf) * std::pow(1.0 / w0.rho - g.b, g.gamma);
      for (double t : {0.1, 0.5, 0.9}) {
        const double xi = head + t * (tail - head);
        const State w = s.sample(xi);
        ASSERT_GT(w.rho, 0.0);
        EXPECT_GT(1.0 - g.b * w.rho, 0.0);
        const double c = nasg_sound_speed(g, w.rho, w.p);
        EXPECT_NEAR(w.u + sign * c, xi, 1e-10 * (c0 + std::abs(w0.u))) << "xi = " << xi;
        EXPECT_NEAR((w.p + g.p_inf) * std::pow(1.0 / w.rho - g.b, g.gamma), entropy,
                    1e-10 * entropy)
            << "xi = " << xi;
      }
    };
    if (star.left == Wave::Rarefaction && star.rho_left > 0.0) {
      const double tail = s.left_edge_speed() - nasg_sound_speed(gl, star.rho_left, star.p);
      check_fan(l, gl, -1.0, s.left_wave_speed(), tail);
    }
    if (star.right == Wave::Rarefaction && star.rho_right > 0.0) {
      const double tail = s.right_edge_speed() + nasg_sound_speed(gr, star.rho_right, star.p);
      check_fan(r, gr, +1.0, s.right_wave_speed(), tail);
    }
  }
  EXPECT_GT(vacua, 0);
  EXPECT_GT(fans, 1000);
}

TEST(Nasg, StateMustLeaveFreeVolume) {
  const State ok{1.0, 0.0, 1.0};
  EXPECT_NO_THROW(ExactSolver(ok, Gas{1.4, 0.0, 0.999}, ok, kIdeal));
  EXPECT_THROW(ExactSolver(ok, Gas{1.4, 0.0, 1.0}, ok, kIdeal), std::invalid_argument);
  EXPECT_THROW(ExactSolver(ok, kIdeal, ok, Gas{1.4, 0.0, 2.0}), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ExactSolver(ok, Gas{1.4, 0.0, nan}, ok, kIdeal), std::invalid_argument);
  EXPECT_THROW(ExactSolver(ok, kIdeal, ok, Gas{1.4, 0.0, std::numeric_limits<double>::infinity()}),
               std::invalid_argument);
  for (const bool right_side : {false, true}) {
    try {
      const Gas bad{1.4, 0.0, 1.5};
      if (right_side) {
        ExactSolver(ok, kIdeal, ok, bad);
      } else {
        ExactSolver(ok, bad, ok, kIdeal);
      }
      FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(right_side ? "right" : "left"), std::string::npos) << what;
      EXPECT_EQ(what.find(right_side ? "left" : "right"), std::string::npos) << what;
      EXPECT_NE(what.find("1 - b rho"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace bsph::riemann
