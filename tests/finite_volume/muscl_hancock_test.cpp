// Tests of the 1D MUSCL-Hancock / HLLC reference solver (src/finite_volume/): convergence to
// the exact Riemann solution for an ideal and a stiffened gas, conservation with the face flux
// totals, the wall pressure of a reflected shock, a prescribed inflow driving a shock, input
// validation, and the diagnostic of a state the EOS cannot hold.
//
// Every bound below comes from runs of this solver (g++ 12.2 -O2, x86-64); the measured value
// is given beside each. Runtime: 800 cells of Sod to t = 0.2 took 14 ms (439 steps).

#include "finite_volume/muscl_hancock.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "diagnostics/riemann_exact.hpp"
#include "finite_volume/hllc_flux.hpp"
#include "materials/ideal_gas.hpp"
#include "materials/stiffened_gas.hpp"
#include "sim/riemann_face.hpp"

namespace bsph::fv {
namespace {

using riemann::ExactSolver;

const riemann::Gas kAir{1.4, 0.0, 0.0};
const riemann::Gas kWater{4.4, 6e8, 0.0};

riemann::State as_state(const Primitive& w) { return {w.rho, w.u, w.p}; }

std::function<Primitive(double)> jump(double x0, Primitive l, Primitive r) {
  return [=](double x) { return x < x0 ? l : r; };
}

// L1 norm of the density error against the exact solution of the jump at x0, sampled at the
// cell centres.
double density_l1(const MusclHancock& s, const ExactSolver& exact, double x0) {
  double sum = 0.0;
  for (std::size_t i = 0; i < s.cells(); ++i)
    sum += std::abs(s.primitive(i).rho - exact.sample((s.centre(i) - x0) / s.time()).rho);
  return sum * s.dx();
}

// ---------------------------------------------------------------------------------------------
// 1. Sod's shock tube.

double sod_l1(std::size_t cells) {
  const IdealGas gas(1.4);
  Config cfg;
  cfg.cells = cells;
  cfg.eos = &gas;
  const Primitive l{1.0, 0.0, 1.0}, r{0.125, 0.0, 0.1};
  MusclHancock s(cfg, jump(0.5, l, r));
  s.advance_to(0.2);
  EXPECT_EQ(s.time(), 0.2);  // the last step is cut to land exactly
  return density_l1(s, ExactSolver(as_state(l), kAir, as_state(r), kAir), 0.5);
}

TEST(MusclHancock, SodConvergesAtTheExpectedRate) {
  // Measured L1(density): N = 100: 5.0924e-3, 200: 2.6206e-3, 400: 1.4368e-3, 800: 8.0074e-4;
  // order 200 -> 800: 0.855 (0.958, 0.867, 0.843 between successive N).
  const std::vector<std::size_t> n{100, 200, 400, 800};
  std::vector<double> l1;
  for (std::size_t cells : n) l1.push_back(sod_l1(cells));
  for (std::size_t k = 1; k < l1.size(); ++k) EXPECT_LT(l1[k], l1[k - 1]) << "N = " << n[k];
  const double order = std::log2(l1[1] / l1[3]) / 2.0;
  EXPECT_GT(order, 0.7);
  EXPECT_LT(l1[2], 2.15e-3);  // 1.5 x the measured 1.4368e-3
}

// A density bump carried at u = 1 through uniform pressure: smooth, so the scheme's second
// order shows. (The bump is narrow enough, e^-36 at the inflow face, that the transmissive
// face's zero-gradient inflow adds nothing; a wider one put a floor of ~2.7e-5 under L1.)
// Measured L1(density) against the exact cell averages at t = 0.4: N = 200: 6.512e-4,
// 400: 1.631e-4, 800: 3.855e-5; order 200 -> 800: 2.04 (L_inf: ~1.4, clipped at the peak).

TEST(MusclHancock, SmoothAdvectionIsSecondOrder) {
  const IdealGas gas(1.4);
  const auto bump = [](double x) { return 1.0 + 0.5 * std::exp(-std::pow((x - 0.3) / 0.06, 2)); };
  auto l1 = [&](std::size_t cells) {
    Config cfg;
    cfg.cells = cells;
    cfg.eos = &gas;
    MusclHancock s(cfg, [&](double x) { return Primitive{bump(x), 1.0, 1.0}; });
    s.advance_to(0.4);
    double sum = 0.0;
    for (std::size_t i = 0; i < cells; ++i) {
      const double a = s.centre(i) - 0.5 * s.dx() - 0.4, b = a + s.dx();
      const double average = (bump(a) + 4.0 * bump(0.5 * (a + b)) + bump(b)) / 6.0;  // Simpson
      sum += std::abs(s.primitive(i).rho - average);
    }
    return sum * s.dx();
  };
  EXPECT_GT(std::log2(l1(200) / l1(800)) / 2.0, 1.8);
}

// ---------------------------------------------------------------------------------------------
// 2. Conservation: the cell sums change only by what the boundary faces pass.

TEST(MusclHancock, WallsConserveMassEnergyAndPassOnlyPressure) {
  // Measured at t = 0.5 (268 steps, past the shock's reflection at t ~ 0.29 and the
  // rarefaction's at t ~ 0.42): relative mass change 2.0e-16, energy -3.2e-16; momentum
  // balance residual 1.1e-16 against a change of 0.288.
  const IdealGas gas(1.4);
  Config cfg;
  cfg.cells = 200;
  cfg.eos = &gas;
  cfg.left.kind = cfg.right.kind = Face::Kind::Wall;
  MusclHancock s(cfg, jump(0.5, {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}));
  const double m0 = s.mass(), e0 = s.energy(), p0 = s.momentum();
  s.advance_to(0.5);
  EXPECT_NEAR(s.mass(), m0, 1e-12 * m0);
  EXPECT_NEAR(s.energy(), e0, 1e-12 * e0);
  EXPECT_EQ(s.left_total().mass, 0.0);
  EXPECT_EQ(s.right_total().energy, 0.0);
  // The walls push: the left one with the high pressure, the right one back after the shock
  // arrives, so the momentum changes, and by exactly the wall pressure impulses.
  EXPECT_GT(std::abs(s.momentum() - p0), 0.1);
  EXPECT_NEAR(s.momentum() - p0, s.left_total().momentum - s.right_total().momentum,
              1e-12 * s.left_total().momentum);
}

TEST(MusclHancock, OpenFacesBalanceTheirFluxTotals) {
  // Measured at t = 0.3: residuals 1.7e-16 (mass, change 0.219), 7.8e-16 (energy, change
  // 0.844), 4.4e-16 (momentum, change 0.579).
  const IdealGas gas(1.4);
  Config cfg;
  cfg.cells = 200;
  cfg.eos = &gas;
  cfg.left.kind = Face::Kind::Prescribed;
  cfg.left.state = [](double t) { return Primitive{1.5, 0.5 + 0.5 * std::sin(20.0 * t), 1.5}; };
  cfg.right.kind = Face::Kind::Transmissive;
  MusclHancock s(cfg, jump(0.5, {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}));
  const double m0 = s.mass(), e0 = s.energy(), p0 = s.momentum();
  s.advance_to(0.3);
  ASSERT_GT(s.mass() - m0, 0.1);  // something did flow in
  EXPECT_NEAR(s.mass() - m0, s.left_total().mass - s.right_total().mass, 1e-12 * s.mass());
  EXPECT_NEAR(s.energy() - e0, s.left_total().energy - s.right_total().energy, 1e-12 * s.energy());
  EXPECT_NEAR(s.momentum() - p0, s.left_total().momentum - s.right_total().momentum, 1e-12 * s.mass());
}

// ---------------------------------------------------------------------------------------------
// 3. The pressure on a wall behind the shock reflected from it.

TEST(MusclHancock, WallPressureIsTheReflectedShockPressure) {
  // Gas at u = +1 meeting a wall at x = 1 is the Riemann problem with its mirror image:
  // p* = 2.92665, the shock leaving at 0.927. Measured over every step from t = 0.2 to 0.5 with
  // 200 cells: |p_wall - p*| / p* <= 1.354e-4 (the wall pressure jitters at that level, step to
  // step); bound 1.5 x. (At t = 0.01 the shock is not yet resolved: -2.0e-2.)
  const IdealGas gas(1.4);
  const double p_star = ExactSolver({1.0, 1.0, 1.0}, kAir, {1.0, -1.0, 1.0}, kAir).star().p;
  Config cfg;
  cfg.cells = 200;
  cfg.eos = &gas;
  cfg.right.kind = Face::Kind::Wall;
  cfg.left.kind = Face::Kind::Prescribed;
  cfg.left.state = [](double) { return Primitive{1.0, 1.0, 1.0}; };
  MusclHancock s(cfg, [](double) { return Primitive{1.0, 1.0, 1.0}; });
  s.advance_to(0.2);
  double worst = 0.0;
  while (s.time() < 0.5) {
    s.step(0.5);
    worst = std::max(worst, std::abs(s.right_flux().momentum - p_star) / p_star);
    EXPECT_EQ(s.right_flux().mass, 0.0);
    EXPECT_EQ(s.right_flux().energy, 0.0);
  }
  EXPECT_LT(worst, 2e-4);
}

// ---------------------------------------------------------------------------------------------
// 4. A prescribed inflow drives a Mach 3 shock into gas at rest.

struct ShockState {
  Primitive post;
  double speed;
};

// Rankine-Hugoniot for a shock of Mach number m into (rho, 0, p) of an ideal gas.
ShockState mach_shock(double gamma, double rho, double p, double m) {
  const double c = std::sqrt(gamma * p / rho);
  const double speed = m * c;
  const double p2 = p * (1.0 + 2.0 * gamma / (gamma + 1.0) * (m * m - 1.0));
  const double rho2 = rho * (gamma + 1.0) * m * m / ((gamma - 1.0) * m * m + 2.0);
  return {{rho2, speed * (1.0 - rho / rho2), p2}, speed};
}

// Where the density first falls through `level`, scanning from the right.
double front_position(const MusclHancock& s, double level) {
  for (std::size_t i = s.cells() - 1; i > 0; --i) {
    const double a = s.primitive(i - 1).rho, b = s.primitive(i).rho;
    if (a >= level && b < level) return s.centre(i - 1) + (a - level) / (a - b) * s.dx();
  }
  return std::nan("");
}

TEST(MusclHancock, PrescribedInflowDrivesTheShockAtItsExactSpeed) {
  // Measured at t = 0.15, shock at 0.5324: the front is off by 0.175 (100 cells) and 0.257
  // (200 cells) cells; bound 2 cells.
  const IdealGas gas(1.4);
  const ShockState shock = mach_shock(1.4, 1.0, 1.0, 3.0);
  // The Rankine-Hugoniot state is the exact solver's shock-only problem: no left wave.
  const ExactSolver exact(as_state(shock.post), kAir, {1.0, 0.0, 1.0}, kAir);
  ASSERT_NEAR(exact.star().p, shock.post.p, 1e-9 * shock.post.p);
  ASSERT_NEAR(exact.right_wave_speed(), shock.speed, 1e-9 * shock.speed);

  for (std::size_t cells : {100, 200}) {
    Config cfg;
    cfg.cells = cells;
    cfg.eos = &gas;
    cfg.left.kind = Face::Kind::Prescribed;
    cfg.left.state = [&](double) { return shock.post; };
    MusclHancock s(cfg, [](double) { return Primitive{1.0, 0.0, 1.0}; });
    // The inflow is 3.9 times faster (|u| + c) than the gas at rest: the first step must
    // already be limited by it, or the face next to it runs at CFL 3.1.
    const double c_post = std::sqrt(1.4 * shock.post.p / shock.post.rho);
    EXPECT_LE(s.step(1.0), cfg.cfl * s.dx() / (shock.post.u + c_post) * (1.0 + 1e-12));
    const double t = 0.15;
    s.advance_to(t);
    const double x = front_position(s, 0.5 * (1.0 + shock.post.rho));
    EXPECT_NEAR(x, shock.speed * t, 2.0 * s.dx()) << cells << " cells";
    EXPECT_NEAR(s.primitive(cells / 4).rho, shock.post.rho, 1e-2 * shock.post.rho) << "behind the shock";
  }
}

// ---------------------------------------------------------------------------------------------
// 5. A stiffened-gas (water) shock tube.

double water_l1(std::size_t cells) {
  const StiffenedGas water(4.4, 6e8);
  Config cfg;
  cfg.cells = cells;
  cfg.eos = &water;
  const Primitive l{1000.0, 0.0, 1e9}, r{1000.0, 0.0, 1e5};
  MusclHancock s(cfg, jump(0.5, l, r));
  s.advance_to(1e-4);  // the rarefaction head (2653 m/s) and the shock (1967 m/s) stay inside
  return density_l1(s, ExactSolver(as_state(l), kWater, as_state(r), kWater), 0.5);
}

TEST(MusclHancock, StiffenedGasShockTubeConverges) {
  // Measured L1(density) [kg/m^2]: N = 200: 1.6999, 800: 0.54776 (ratio 3.10, order 0.82);
  // against densities of 910 .. 1133 kg/m^3 that is 1.7e-3 and 5.5e-4 relative.
  const double coarse = water_l1(200), fine = water_l1(800);
  EXPECT_LT(coarse, 2.55);  // 1.5 x measured
  EXPECT_LT(fine, 0.5 * coarse);
}

// ---------------------------------------------------------------------------------------------
// Toro's Test 5 (Table 4.1: x0 = 0.8, t = 0.012), a strong shock and contact swept left through
// p = 0.01 gas: the Hancock half-step overshoots to negative pressure in a few cells, which then
// take a first-order step. Measured at 200 cells: 63 such fallbacks in 172 steps; without them
// (the evolved states used as they are) the run stops at step 2 with a NaN density in cell 160.
// L1(density) measured: 3.469e-2 (100 cells), 3.265e-2 (200), 9.50e-3 (400); bound 1.5 x at 200.

TEST(MusclHancock, HalfStepFallbackCarriesToroTest5) {
  const IdealGas gas(1.4);
  Config cfg;
  cfg.cells = 200;
  cfg.eos = &gas;
  const Primitive l{1.0, -19.59745, 1000.0}, r{1.0, -19.59745, 0.01};
  MusclHancock s(cfg, jump(0.8, l, r));
  ASSERT_NO_THROW(s.advance_to(0.012));
  EXPECT_LT(density_l1(s, ExactSolver(as_state(l), kAir, as_state(r), kAir), 0.8), 4.9e-2);
}

// ---------------------------------------------------------------------------------------------
// 6. Invalid input.

void expect_invalid(const Config& cfg, const std::string& field,
                    const std::function<Primitive(double)>& initial = [](double) { return Primitive{1.0, 0.0, 1.0}; }) {
  try {
    MusclHancock s(cfg, initial);
    ADD_FAILURE() << "accepted; expected a complaint about " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(MusclHancock, RejectsEachInvalidConfigField) {
  const IdealGas gas(1.4);
  Config good;
  good.eos = &gas;
  EXPECT_NO_THROW(MusclHancock(good, [](double) { return Primitive{1.0, 0.0, 1.0}; }));

  Config c = good;
  c.cells = 3;
  expect_invalid(c, "cells");
  c = good;
  c.x_max = c.x_min;
  expect_invalid(c, "x_max");
  c = good;
  c.x_min = std::nan("");
  expect_invalid(c, "x_min");
  c = good;
  c.eos = nullptr;
  expect_invalid(c, "eos");
  for (double cfl : {0.0, -0.5, 1.01, std::nan("")}) {
    c = good;
    c.cfl = cfl;
    expect_invalid(c, "cfl");
  }
  c = good;
  c.left.kind = Face::Kind::Prescribed;
  expect_invalid(c, "left.state");
  c = good;
  c.right.kind = Face::Kind::Prescribed;
  expect_invalid(c, "right.state");
  c = good;
  c.right.kind = Face::Kind::Prescribed;
  c.right.state = [](double) { return Primitive{-1.0, 0.0, 1.0}; };
  expect_invalid(c, "right.state at t = 0");
  expect_invalid(good, "initial-state function", std::function<Primitive(double)>{});
}

TEST(MusclHancock, RejectsAnInadmissibleInitialStateNamingTheCell) {
  const IdealGas gas(1.4);
  Config cfg;
  cfg.cells = 10;
  cfg.eos = &gas;
  expect_invalid(cfg, "cell 7 (x = 0.75): pressure", jump(0.7, {1.0, 0.0, 1.0}, {1.0, 0.0, -1.0}));
  expect_invalid(cfg, "cell 0 (x = 0.05): density", [](double) { return Primitive{0.0, 0.0, 1.0}; });
  // For water the range ends at p = -p_inf, not at p = 0: -1e8 Pa is a tension it can hold.
  const StiffenedGas water(4.4, 6e8);
  cfg.eos = &water;
  EXPECT_NO_THROW(MusclHancock(cfg, [](double) { return Primitive{1000.0, 0.0, -1e8}; }));
  expect_invalid(cfg, "cell 0 (x = 0.05): pressure", [](double) { return Primitive{1000.0, 0.0, -7e8}; });
}

TEST(MusclHancock, StepRejectsAnEndBeforeNow) {
  const IdealGas gas(1.4);
  Config cfg;
  cfg.eos = &gas;
  MusclHancock s(cfg, [](double) { return Primitive{1.0, 0.0, 1.0}; });
  s.advance_to(0.01);
  EXPECT_THROW(s.step(0.005), std::invalid_argument);
  EXPECT_EQ(s.step(0.01), 0.0);
}

// ---------------------------------------------------------------------------------------------
// 7. A state the EOS cannot hold stops the run, with the place, time and quantity.

TEST(MusclHancock, CavitatingWaterStopsWithTheCellAndQuantity) {
  // Water pulled apart at u = -/+ 20 c: the exact solution has a vacuum between the two
  // rarefactions (any |u| > c / (gamma - 1) does), which the stiffened gas cannot represent
  // (rho e must stay above p_inf). Measured: the run stops at step 8 in cell 48 (x = 0.485),
  // e = 1.40e7 J/kg with rho e = 5.38e8 < p_inf.
  const StiffenedGas water(4.4, 6e8);
  const double c = std::sqrt(4.4 * (1e5 + 6e8) / 1000.0);
  const Primitive l{1000.0, -20.0 * c, 1e5}, r{1000.0, 20.0 * c, 1e5};
  ASSERT_TRUE(ExactSolver(as_state(l), kWater, as_state(r), kWater).star().vacuum);
  Config cfg;
  cfg.eos = &water;
  MusclHancock s(cfg, jump(0.5, l, r));
  double time_before = 0.0, mass_before = 0.0;
  try {
    for (;;) {
      time_before = s.time();
      mass_before = s.mass();
      s.step(1e-4);
      ASSERT_LT(s.time(), 1e-4) << "ran to the end through a vacuum";
    }
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    for (const char* part : {"cell 4", "(x = 0.4", "at t = ", "specific internal energy e = ", "p_inf"})
      EXPECT_NE(what.find(part), std::string::npos) << "missing \"" << part << "\" in: " << what;
  }
  // The failed step is not kept.
  EXPECT_GT(time_before, 0.0);
  EXPECT_EQ(s.time(), time_before);
  EXPECT_EQ(s.mass(), mass_before);
}

TEST(MusclHancock, WaterPulledApartBelowCavitationRunsThrough) {
  // The same at u = -/+ 0.3 c stays above p = -p_inf (exact: no vacuum), so the diagnostic above
  // is the physics, not the scheme failing on a strong rarefaction.
  const StiffenedGas water(4.4, 6e8);
  const double c = std::sqrt(4.4 * (1e5 + 6e8) / 1000.0);
  const Primitive l{1000.0, -0.3 * c, 1e5}, r{1000.0, 0.3 * c, 1e5};
  ASSERT_FALSE(ExactSolver(as_state(l), kWater, as_state(r), kWater).star().vacuum);
  Config cfg;
  cfg.eos = &water;
  MusclHancock s(cfg, jump(0.5, l, r));
  EXPECT_NO_THROW(s.advance_to(1e-4));
}

TEST(MusclHancock, AnInadmissiblePrescribedStateNamesTheFace) {
  const IdealGas gas(1.4);
  Config cfg;
  cfg.eos = &gas;
  cfg.left.kind = Face::Kind::Prescribed;
  cfg.left.state = [](double t) { return Primitive{1.0, 0.0, t < 0.01 ? 1.0 : -1.0}; };
  MusclHancock s(cfg, [](double) { return Primitive{1.0, 0.0, 1.0}; });
  try {
    s.advance_to(0.1);
    ADD_FAILURE() << "ran with a negative inflow pressure";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("left face"), std::string::npos) << what;
    EXPECT_NE(what.find("pressure"), std::string::npos) << what;
  }
}

// ---------------------------------------------------------------------------------------------
// Sampling.

TEST(MusclHancock, AtInterpolatesBetweenCentres) {
  const IdealGas gas(1.4);
  Config cfg;
  cfg.cells = 10;
  cfg.eos = &gas;
  MusclHancock s(cfg, [](double x) { return Primitive{1.0 + x, x, 1.0 + 2.0 * x}; });
  for (std::size_t i = 0; i < s.cells(); ++i) EXPECT_DOUBLE_EQ(s.at(s.centre(i)).rho, s.primitive(i).rho);
  const double mid = 0.5 * (s.centre(3) + s.centre(4));
  EXPECT_NEAR(s.at(mid).u, 0.5 * (s.primitive(3).u + s.primitive(4).u), 1e-14);
  EXPECT_NEAR(s.at(mid).p, 0.5 * (s.primitive(3).p + s.primitive(4).p), 1e-14);
  EXPECT_EQ(s.at(0.0).rho, s.primitive(0).rho);  // constant in the half cells at the faces
  EXPECT_EQ(s.at(0.02).rho, s.primitive(0).rho);
  EXPECT_EQ(s.at(1.0).rho, s.primitive(9).rho);
  EXPECT_THROW(s.at(1.01), std::out_of_range);
  EXPECT_THROW(s.at(std::nan("")), std::out_of_range);
}

// A prescribed ambient at rest outside, gas flowing out through the face at Mach 0.73 inside:
// the Riemann problem at the face is self-similar, so the exact face state holds from the
// first step and the mass that leaves is rho* u* t. With the face's exact state
// (sim/riemann_face.hpp) the grid's outflow matches it to 1e-4 (measured 3.7e-5 at 200
// cells, the first steps' start-up); HLLC across that jump lets 6.1 % too little out
// (measured; its Davis wave speeds put p* at 2.16e6 Pa against the exact 1.69e6, where the
// wave into the domain is a rarefaction, not HLLC's compression), which is why the inflow
// face of `blastsph reference` takes the exact state.
TEST(MusclHancock, ExactFaceStateLetsTheRightMassOutWhereHllcDoesNot) {
  const IdealGas gas(1.4);
  const Primitive ambient{1.0, 0.0, 1e5}, outflow{1.4, -1000.0, 1.9e6};
  const auto face = riemann_face(1.4);
  const auto exact = face({ambient.rho, ambient.p, ambient.u}, {outflow.rho, outflow.p, outflow.u});
  ASSERT_TRUE(exact);
  ASSERT_LT(exact->v, 0.0);
  const double t = 2e-4, expected = exact->rho * exact->v * t;  // mass through the face, +x
  auto left_mass = [&](bool exact_face) {
    Config cfg;
    cfg.cells = 200;
    cfg.eos = &gas;
    cfg.left.kind = Face::Kind::Prescribed;
    cfg.left.state = [&](double) { return ambient; };
    if (exact_face)
      cfg.left.face_state = [&](const Primitive& o, const Primitive& i) -> std::optional<Primitive> {
        const auto q = face({o.rho, o.p, o.u}, {i.rho, i.p, i.u});
        if (!q) return std::nullopt;
        return Primitive{q->rho, q->v, q->p};
      };
    cfg.right.kind = Face::Kind::Transmissive;
    MusclHancock grid(cfg, [&](double) { return outflow; });
    grid.advance_to(t);
    EXPECT_EQ(grid.boundary_fallbacks(), 0u);
    return grid.left_total().mass;
  };
  EXPECT_NEAR(left_mass(true) / expected, 1.0, 1e-4);
  // The diagnostic fires: HLLC's own face lets clearly less out.
  EXPECT_LT(left_mass(false) / expected, 0.97);
}

}  // namespace
}  // namespace bsph::fv
