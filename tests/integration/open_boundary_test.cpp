// Open faces (boundaries/open_buffers.hpp) and the wall load (diagnostics/wall_force_probe.hpp):
//  - a steady uniform stream through inflow and outflow buffers stays uniform over many
//    passes, with the particle count constant;
//  - a step-function inflow drives the Rankine-Hugoniot shock (exact Riemann solution);
//  - the outflow lets a weak wave leave: far less comes back than from a mirror wall;
//  - a uniform state loads a wall with exactly (p - p0) A; behind a reflected shock the load
//    is the Rankine-Hugoniot reflected pressure;
//  - the planar base case at its coarsest resolution: t_a, f_max and I_w(2 ms) within the
//    bounds of its convergence runs; the 2D scene agrees with the 1D one;
//  - gas flows out through the inflow face: a steady outflow leaves at its own rate, and the
//    planar case's domain holds the finite-volume reference's mass and energy at 2 ms with
//    the Riemann face, not with the paper's prescribed buffer.
// Bounds: docs/validation.md, "Open boundaries and the planar base case (cases/planar/)";
// they are the measured values + 10 % unless said otherwise. Every test runs with both
// integrators (time.integrator), the leapfrog against the predictor-corrector's bounds
// (docs/validation.md, "Integrators: predictor-corrector and leapfrog").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "io/reference_run.hpp"
#include "support/scene_run.hpp"
#include "support/stepper.hpp"

namespace bsph {
namespace {

using test::read_text;

// The scene's overrides plus the integrator under test.
class WithIntegrator : public testing::TestWithParam<std::string> {
 protected:
  std::vector<std::string> with(std::vector<std::string> o) const {
    o.push_back("time.integrator=\"" + GetParam() + "\"");
    return o;
  }
  nlohmann::json run_case(const std::string& file, const std::vector<std::string>& o) const {
    return test::run_case(file, with(o));
  }
};
class OpenBoundaries : public WithIntegrator {};
class WallLoad : public WithIntegrator {};
class PlanarBaseCase : public WithIntegrator {};
class OpenBoundary : public WithIntegrator {};

// 200 m/s through 1 m, 5 passes; as many particles enter as leave. Bounds: about a fifth above
// the measured density and pressure deviations, and one particle either way.
TEST_P(OpenBoundaries, SteadyStreamStaysSteady) {
  test::Stepper<1> st(read_text(test::source_path("cases/validation/steady_inflow.toml")), with({}));
  double worst_rho = 0.0, worst_p = 0.0;
  std::size_t nmin = 1000, nmax = 0;
  while (st.time() < 0.025) {
    st.step(20);
    const auto& P = st.P();
    nmin = std::min(nmin, P.n_real);
    nmax = std::max(nmax, P.n_real);
    for (std::size_t i = 0; i < P.n_real; ++i) {
      worst_rho = std::max(worst_rho, std::abs(P.rho[i] - 1.0));
      worst_p = std::max(worst_p, std::abs(P.p[i] / 1e5 - 1.0));
    }
  }
  RecordProperty("worst_density_deviation", std::to_string(worst_rho));
  RecordProperty("worst_pressure_deviation", std::to_string(worst_p));
  EXPECT_LT(worst_rho, 1.0e-3);
  EXPECT_LT(worst_p, 1.4e-3);
  EXPECT_GE(nmin, 99u);
  EXPECT_LE(nmax, 101u);
}

// At dx 2.5e-3. Bounds: the measured L1 errors and shock position + 10 %.
TEST_P(OpenBoundaries, StepInflowDrivesTheRankineHugoniotShock) {
  const auto s = run_case("cases/validation/step_inflow.toml", {});
  ASSERT_EQ(s["status"], "completed");
  const auto& e = s["errors"];
  EXPECT_LT(e["L1"]["density"].get<double>(), 8.7e-3);
  EXPECT_LT(e["L1"]["pressure"].get<double>(), 2360.0);
  EXPECT_LT(e["L1"]["velocity"].get<double>(), 2.01);
  EXPECT_LT(std::abs(e["metrics"]["right_shock_x_error"].get<double>()), 5.2e-4);
  EXPECT_GT(s["open_boundaries"]["entered"].get<long>(), 0);
  // The fluid's mass changes only by what crosses the faces.
  EXPECT_LT(std::abs(s["open_boundaries"]["mass_balance_relative"].get<double>()), 1e-12);
}

// A weak Riemann problem (p 0.11 | 0.1) whose shock leaves through x = 0.5 by t = 0.6: L1
// pressure over [0, 0.5] against the exact solution, with the outflow and with a mirror wall
// there. Bounds: the outflow's measured value + 10 %, and below 0.3 of the mirror wall's.
TEST_P(OpenBoundaries, OutflowLetsAWeakWaveLeave) {
  const std::vector<std::string> weak{"region[0].density=0.1375", "region[0].pressure=0.11", "scene.end_time=0.6",
                                      "reference.window=[0.0,0.5]"};
  auto open = weak, wall = weak;
  open.push_back("domain.boundary={x_min=\"mirror\",x_max=\"outflow\"}");
  const double l1_open = run_case("cases/sod_1d.toml", open)["errors"]["L1"]["pressure"].get<double>();
  const double l1_wall = run_case("cases/sod_1d.toml", wall)["errors"]["L1"]["pressure"].get<double>();
  RecordProperty("L1_pressure_outflow", std::to_string(l1_open));
  RecordProperty("L1_pressure_mirror", std::to_string(l1_wall));
  EXPECT_LT(l1_open, 3.0e-4);
  EXPECT_LT(l1_open, 0.3 * l1_wall);
}

// A uniform state at rest at p = 3e5 in a 2D box, walls at x: the load above p0 is exactly
// (p - p0) A, A the wall's area as the particles see it, which differs from H by the
// lattice's quadrature of the pressure integral (A / H - 1 for both kernels, measured:
// docs/validation.md, "Open boundaries and the planar base case (cases/planar/)").
TEST_P(WallLoad, UniformStateGivesPressureTimesHeight) {
  const std::string scene = R"([scene]
name = "uniform"
dimension = 2
end_time = 1.0
[domain]
min = [0.0, 0.0]
max = [0.2, 0.12]
boundary = { x = "mirror", y = "periodic" }
[resolution]
spacing = 0.005
[[material]]
name = "air"
eos = "ideal_gas"
gamma = 1.4
[[region]]
material = "air"
box = { min = [0.0, 0.0], max = [0.2, 0.12] }
density = 1.0
pressure = 3.0e5
[wall_load]
face = "x_max"
p0 = 1.0e5
)";
  for (const char* kernel : {"wendland_c6", "cubic_spline"}) {
    test::Stepper<2> st(scene, with({std::string("kernel.type=\"") + kernel + "\""}));
    auto& P = st.P();
    const double p = P.p[0];  // the lattice's pressure (uniform to round-off)
    for (std::size_t i = 0; i < P.n_real; ++i) ASSERT_NEAR(P.p[i], p, 1e-9 * p);
    const auto& load = st.sim().wall_probe->at_full;
    RecordProperty(kernel, std::to_string(load.area / 0.12 - 1.0));
    EXPECT_NEAR(load.above(1e5), (p - 1e5) * load.area, 1e-12 * p * 0.12) << kernel;
    EXPECT_NEAR(load.area, 0.12, 5e-4 * 0.12) << kernel;  // twice the Wendland quadrature error
  }
}

// A Mach 9.4 shock reflecting from the wall (cases/stability/mach9_reflection.toml): once the
// reflected shock has left, the load is the Rankine-Hugoniot reflected pressure; the peak at
// the reflection overshoots (start-up). The bound on load / (p_r - p0) - 1, 1e-3, holds at
// the three spacings measured; the pressure sampled at the wall instead was a few percent
// high at every dx.
TEST_P(WallLoad, ReflectedShockGivesTheRankineHugoniotPressure) {
  const auto s = run_case("cases/stability/mach9_reflection.toml",
                          {"resolution.spacing=2e-3", "wall_load.face=\"x_max\"", "wall_load.p0=1e5"});
  ASSERT_EQ(s["status"], "completed");
  const double pr = s["errors"]["metrics"]["reflected_pressure_exact"].get<double>();
  const auto& w = s["wall_load"];
  RecordProperty("f_max_ratio", std::to_string(w["f_max_N_per_m"].get<double>() / (pr - 1e5)));
  EXPECT_NEAR(w["f_end_N_per_m"].get<double>(), pr - 1e5, 1e-3 * (pr - 1e5));
}

// The planar base case in 1D at 8e-3 (cases/planar/unprotected_1d.toml). Bounds: the measured
// value at 8e-3 within a third of its distance to the 2e-3 value, or 0.5 %, whichever is more
// (the 1D rows of the planar base case's table).
TEST_P(PlanarBaseCase, ArrivalPeakAndImpulseAtTheWall) {
  const auto s = run_case("cases/planar/unprotected_1d.toml", {"resolution.spacing=8e-3"});
  ASSERT_EQ(s["status"], "completed");
  const auto& w = s["wall_load"];
  const double ta = w["t_a_s"].get<double>(), fmax = w["f_max_N_per_m"].get<double>();
  const double impulse = w["impulse_2ms_Ns_per_m"].get<double>();
  RecordProperty("t_a_s", std::to_string(ta));
  RecordProperty("f_max", std::to_string(fmax));
  RecordProperty("impulse_2ms", std::to_string(impulse));
  EXPECT_NEAR(ta, 0.3147e-3, 0.005 * 0.3147e-3);
  EXPECT_NEAR(fmax, 6.005e6, std::max(0.005 * 6.005e6, (6.220e6 - 6.005e6) / 3.0));
  EXPECT_NEAR(impulse, 1526.0, std::max(0.005 * 1526.0, (1526.0 - 1493.3) / 3.0));
  EXPECT_GT(s["open_boundaries"]["entered"].get<long>(), 0);
}

// The base case is one-dimensional: the 2D scene (15 rows, periodic in y) must give the 1D
// scene's wall load at the same spacing (the 2D peak is smoother, and the gap closes with dx).
// Bounds: the measured gaps (2D / 1D - 1) at 8e-3 with a margin of about a tenth (I_w: 0.1 %).
// Before the inflow columns were made isotropic the 2D arrival was early and the impulse high
// by far more: this test catches that.
TEST_P(PlanarBaseCase, TwoDimensionalRunAgreesWithTheOneDimensional) {
  const auto s1 = run_case("cases/planar/unprotected_1d.toml", {"resolution.spacing=8e-3"});
  const auto s2 = run_case("cases/planar/unprotected.toml", {"resolution.spacing=8e-3"});
  ASSERT_EQ(s1["status"], "completed");
  ASSERT_EQ(s2["status"], "completed");
  auto gap = [&](const char* key) {
    const double a = s1["wall_load"][key].get<double>(), b = s2["wall_load"][key].get<double>();
    RecordProperty(key, std::to_string(b / a - 1.0));
    return b / a - 1.0;
  };
  EXPECT_NEAR(gap("t_a_s"), -0.0047, 0.0005);
  EXPECT_LT(std::abs(gap("impulse_2ms_Ns_per_m")), 0.001);
  EXPECT_NEAR(gap("f_max_N_per_m"), -0.057, 0.006);
  EXPECT_LT(std::abs(s2["open_boundaries"]["mass_balance_relative"].get<double>()), 1e-12);
}

// The multimass correction trades no mass with the inflow buffer's particles, whose mass is
// prescribed: once the foam's mass differences spread through the air back to x_min, those
// trades leaked mass out of the run's balance. The bound is the round-off bound of the tests
// above; the balances before, in "Mass in the foam runs":
// docs/validation.md, "Obstacles: geometry tool, mirror-image surfaces, skew-gradient walls (cases/trap/)".
// With the leapfrog, a particle that leaves between steps also takes its half of its pairs'
// last mass trades with it, while its partners' halves come in their next first kick; the
// open faces book that half with the mass that left (docs/decisions.md, "The leapfrog as the
// default, the paper's predictor-corrector one key away"). Without it the leapfrog's balance
// was 3.1e-8 on the 1D polystyrene barrier and -8.8e-6 on the 2D aqueous barrier (gas flows
// back out through the inflow face after 0.8 ms), so the round-off bound fires there.
TEST_P(OpenBoundary, MultimassTradesNoMassWithTheInflowBuffer) {
  for (const char* scene : {"cases/planar/polystyrene_foam_barrier_1d.toml", "cases/planar/aqueous_foam_barrier.toml"}) {
    const auto s = run_case(scene, {"resolution.spacing=1.2e-2", "output.interval=0"});
    ASSERT_EQ(s["status"], "completed") << scene;
    ASSERT_GT(s["open_boundaries"]["absorbed_at_inflow"].get<long>(), 100) << scene;  // gas did leave
    EXPECT_LT(std::abs(s["open_boundaries"]["mass_balance_relative"].get<double>()), 1e-12) << scene;
  }
}

// A uniform stream flows out through the inflow face, whose outside state is the same: the
// Riemann face state is the stream's, the buffer moves out with it and new columns start at
// the face. Over 0.5 ms (before the mirror's rarefaction arrives) the domain loses rho v t to
// within one particle and the stream near the face stays uniform. Bounds: the measured
// deviations (3.4e-4 in p, 1.04e-3 in v, both integrators) about tripled.
TEST_P(OpenBoundaries, SteadyOutflowLeavesThroughTheInflowFace) {
  const std::string scene = R"(
[scene]
name = "outflow_through_inflow_face"
dimension = 1
end_time = 5.0e-4
[domain]
min = [0.0]
max = [1.0]
boundary = { x_min = "inflow", x_max = "mirror" }
[resolution]
spacing = 4.0e-3
[[material]]
name = "air"
eos = "ideal_gas"
preset = "air"
[[region]]
material = "air"
box = { min = [0.0], max = [1.0] }
density = 1.0
pressure = 1.0e5
velocity = [-100.0]
[inflow]
material = "air"
profile = "uniform"
density = 1.0
pressure = 1.0e5
velocity = -100.0
)";
  test::Stepper<1> st(scene, with({}));
  while (st.time() < 5e-4) st.step(1);
  const auto& P = st.P();
  double mass = 0.0, worst_p = 0.0, worst_v = 0.0;
  for (std::size_t i = 0; i < P.n_real; ++i) {
    mass += P.m[i];
    if (P.x[0][i] > 0.3) continue;
    worst_p = std::max(worst_p, std::abs(P.p[i] / 1e5 - 1.0));
    worst_v = std::max(worst_v, std::abs(P.v[0][i] / -100.0 - 1.0));
  }
  RecordProperty("worst_pressure_deviation", std::to_string(worst_p));
  RecordProperty("worst_velocity_deviation", std::to_string(worst_v));
  EXPECT_NEAR(mass, 1.0 - 100.0 * st.time(), 1.0 * 4e-3 + 1e-12);
  EXPECT_LT(worst_p, 1e-3);
  EXPECT_LT(worst_v, 3e-3);
}

// The planar base case at 4e-3 against the finite-volume reference (`blastsph reference`,
// 4000 cells): the mass and total energy in [0, 1] m at 2 ms. With the Riemann face the
// measured errors are +3.77 % and +6.21 % (against 16000 cells; 4000 cells move the
// reference by 1e-4), converging at first order with dx (docs/validation.md, "The late
// planar flow against the finite-volume reference"); bounds about 1.3x those. The paper's
// prescribed buffer holds the outflow back: +12.6 % and +18.1 % measured, and the test shows
// the check firing on it.
TEST(PlanarBaseCase, DomainHoldsTheFiniteVolumeReferenceMassAndEnergy) {
  test::TempDir dir("reference");
  ReferenceRunOptions opt;
  opt.out = dir / "reference";
  opt.cells = 4000;
  const auto ref = run_reference(parse_scene_file(test::source_path("cases/planar/unprotected_1d.toml"), {}), opt, nullptr);
  ASSERT_EQ(ref["status"], "completed");
  ASSERT_EQ(ref["boundary_fallbacks"].get<long>(), 0);
  auto errors = [&](const std::string& face) {
    const auto s = test::run_case("cases/planar/unprotected_1d.toml", {"inflow.face=\"" + face + "\""});
    EXPECT_EQ(s["status"], "completed");
    const auto& c = s["conservation"];
    const auto& r = ref["conservation"];
    // An open domain gives no energy or momentum drift (the faces carry both; a closed
    // tube's drift is in every Sod test), and its mass balance instead.
    EXPECT_FALSE(c["energy"].contains("relative_drift")) << c;
    EXPECT_FALSE(c["momentum"].contains("relative_drift")) << c;
    EXPECT_LT(std::abs(s["open_boundaries"]["mass_balance_relative"].get<double>()), 1e-12);
    const double dm = c["mass"]["final"].get<double>() / r["mass"]["final"].get<double>() - 1.0;
    const double de = c["energy"]["final"].get<double>() / r["energy"]["final"].get<double>() - 1.0;
    RecordProperty(face + "_mass_error", std::to_string(dm));
    RecordProperty(face + "_energy_error", std::to_string(de));
    return std::pair{dm, de};
  };
  const auto [dm, de] = errors("riemann");
  EXPECT_LT(std::abs(dm), 0.05);
  EXPECT_LT(std::abs(de), 0.08);
  const auto [pm, pe] = errors("prescribed");
  EXPECT_GT(pm, 0.10);
  EXPECT_GT(pe, 0.15);
}

INSTANTIATE_TEST_SUITE_P(Integrators, OpenBoundaries, testing::Values("predictor_corrector", "leapfrog"));
INSTANTIATE_TEST_SUITE_P(Integrators, WallLoad, testing::Values("predictor_corrector", "leapfrog"));
INSTANTIATE_TEST_SUITE_P(Integrators, PlanarBaseCase, testing::Values("predictor_corrector", "leapfrog"));
INSTANTIATE_TEST_SUITE_P(Integrators, OpenBoundary, testing::Values("predictor_corrector", "leapfrog"));

}  // namespace
}  // namespace bsph
