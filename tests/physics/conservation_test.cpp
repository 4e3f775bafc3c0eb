// Conservation in a closed periodic box with random velocities (AV and AC on):
//  - mass and momentum to round-off over many steps (antisymmetric pair terms);
//  - dE/dt = sum m (v.a + du/dt) = 0 to round-off at every evaluation (the semi-discrete
//    scheme conserves energy exactly);
//  - the total-energy drift that remains comes from the time integrator only, so it falls
//    at second order with dt (midpoint rule, Eqs. 32-34; the leapfrog is second order too).
// Each with both integrators (time.integrator).
#include <gtest/gtest.h>

#include <cmath>

#include "diagnostics/conservation.hpp"
#include "io/scene_parser.hpp"
#include "sim/simulation.hpp"

namespace bsph {
namespace {

std::string box_scene(int dim, double cfl, double end_time, double noise, double alpha, const std::string& integrator) {
  const std::string lo = dim == 1 ? "[0.0]" : "[0.0, 0.0]", hi = dim == 1 ? "[1.0]" : "[1.0, 0.5]";
  const std::string bnd = dim == 1 ? R"({ x = "periodic" })" : R"({ x = "periodic", y = "periodic" })";
  return "[scene]\nname = \"box\"\ndimension = " + std::to_string(dim) + "\nend_time = " + std::to_string(end_time) +
         "\n[domain]\nmin = " + lo + "\nmax = " + hi + "\nboundary = " + bnd +
         "\n[resolution]\nspacing = " + (dim == 1 ? "0.005" : "0.02") +
         "\n[time]\ncfl = " + std::to_string(cfl) + "\nintegrator = \"" + integrator + "\"\n[viscosity]\nalpha = " + std::to_string(alpha) +
         "\n[conductivity]\nkappa = " + std::to_string(alpha) +
         "\n[[material]]\nname = \"gas\"\neos = \"ideal_gas\"\ngamma = 1.4\n"
         "[[region]]\nmaterial = \"gas\"\nbox = { min = " + lo + ", max = " + hi +
         " }\ndensity = 1.0\npressure = 1.0\nvelocity_noise = " + std::to_string(noise) + "\nseed = 3\n"
         "[output]\ninterval = 0.0\n";
}

template <int D>
class EnergyRateProbe final : public RunObserver<D> {
 public:
  explicit EnergyRateProbe(const Driver<D>& drv) : drv_(drv) {}
  void on_step(const Particles<D>& P, const StepInfo&) override {
    const auto& f = drv_.derivatives();
    double rate = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < P.n_real; ++i) {
      double va = 0.0;
      for (int d = 0; d < D; ++d) va += P.v[d][i] * f.a[d][i];
      rate += P.m[i] * (va + f.dudt[i]);
      scale += P.m[i] * (std::abs(va) + std::abs(f.dudt[i]));
    }
    worst = std::max(worst, std::abs(rate) / scale);
  }
  double worst = 0.0;

 private:
  const Driver<D>& drv_;
};

template <int D>
struct BoxRun {
  Totals<D> t0, t1;
  double worst_rate = 0.0;
  long steps = 0;
};

template <int D>
BoxRun<D> run_box(const std::string& integrator, double cfl, double end_time, double noise = 0.4, double alpha = 1.0) {
  const Scene scene = parse_scene_text(box_scene(D, cfl, end_time, noise, alpha, integrator), "box.toml");
  auto sim = assemble<D>(scene);
  Driver<D> drv(sim->driver, sim->particles, *sim->evaluator);
  EnergyRateProbe<D> probe(drv);
  drv.add_observer(&probe);
  BoxRun<D> r;
  r.t0 = totals(sim->particles);
  drv.run();
  r.t1 = totals(sim->particles);
  r.worst_rate = probe.worst;
  r.steps = drv.info().step;
  return r;
}

// The energy-rate identity holds at the state an evaluation saw: the predictor-corrector's
// full-step evaluation is at the state after the step, the leapfrog's at the predicted v and
// u its last kick moves away from, so only the first is checked after each step (the pair
// terms are the same for both).
template <int D>
void check_round_off(const BoxRun<D>& r, bool rate_at_step_end) {
  EXPECT_GT(r.steps, 100);
  EXPECT_EQ(r.t0.mass, r.t1.mass);
  // Momentum: compare with the sum of |m v|, the scale at which round-off accumulates.
  const double pscale = std::sqrt(2.0 * r.t0.mass * r.t0.kinetic);
  for (int d = 0; d < D; ++d) EXPECT_LT(std::abs(r.t1.momentum[d] - r.t0.momentum[d]), 1e-13 * pscale) << "axis " << d;
  if (rate_at_step_end) {
    EXPECT_LT(r.worst_rate, 1e-12);
  }
}

class Conservation : public testing::TestWithParam<std::string> {};

TEST_P(Conservation, PeriodicBox1DRoundOff) {
  check_round_off(run_box<1>(GetParam(), 0.25, 0.3), GetParam() == "predictor_corrector");
}
TEST_P(Conservation, PeriodicBox2DRoundOff) {
  check_round_off(run_box<2>(GetParam(), 0.25, 0.8), GetParam() == "predictor_corrector");
}

// What energy error remains is the integrator's. In smooth flow (no AV: its switch-on at
// v_ij . x_ij = 0 is a kink the midpoint rule integrates at first order only) it must fall at
// least at second order with dt: halving the CFL number must cut the drift more than fourfold.
// Measured with this box (noise 0.1, t = 0.5), without and with AV and AC.
// Bounds: docs/validation.md, "Conservation (tests/physics/conservation_test.cpp)".
TEST_P(Conservation, EnergyDriftIsSecondOrderInTime) {
  const auto coarse = run_box<2>(GetParam(), 0.2, 0.5, 0.1, 0.0), fine = run_box<2>(GetParam(), 0.1, 0.5, 0.1, 0.0);
  const double e_coarse = std::abs(coarse.t1.energy() - coarse.t0.energy()) / coarse.t0.energy();
  const double e_fine = std::abs(fine.t1.energy() - fine.t0.energy()) / fine.t0.energy();
  RecordProperty("drift_cfl_0_2", std::to_string(e_coarse));
  RecordProperty("drift_cfl_0_1", std::to_string(e_fine));
  EXPECT_GT(e_coarse / e_fine, 4.0);
}

INSTANTIATE_TEST_SUITE_P(Integrators, Conservation, testing::Values("predictor_corrector", "leapfrog"));

}  // namespace
}  // namespace bsph
