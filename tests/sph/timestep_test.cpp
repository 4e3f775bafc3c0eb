// The time-step limits (sph/timestep.hpp): in an axisymmetric scene the density-change limit
// also bounds the step by the ring's radius, C r/|v_r|, so that no step carries a ring across
// most of its distance to the axis; a planar scene, where x is no radius, has no such limit.
// A material whose model ends at a density (the Noble-Abel foam's 1/b) bounds the step of a
// particle compressed towards it by C_n (rho_max - rho)/(d rho/dt).
#include <gtest/gtest.h>

#include "sph/particles.hpp"
#include "sph/predictor_corrector.hpp"
#include "sph/timestep.hpp"

namespace bsph {
namespace {

TEST(Timestep, RingRadiusBoundsTheStepInAxisymmetricScenes) {
  Particles<2> P;
  const std::size_t i = P.add_real();
  P.x[0][i] = 1e-3;  // a ring 1 mm from the axis, moving towards it at 100 m/s
  P.x[1][i] = 0.0;
  P.v[0][i] = -100.0;
  P.v[1][i] = 0.0;
  P.h[i] = 1e-2;
  P.c[i] = 300.0;
  P.n[i] = 1e4;
  P.u[i] = 2.5e5;
  P.m[i] = 1e-6;
  P.dndt[i] = 0.0;
  Derivatives<2> f;
  f.resize(1);
  TimestepParams prm;
  // Planar: the CFL limit, 0.25 h / (|v| + c).
  const auto planar = choose_timestep(P, f, prm);
  EXPECT_EQ(planar.limit, DtLimit::Cfl);
  EXPECT_DOUBLE_EQ(planar.dt, 0.25 * 1e-2 / 400.0);
  // Rings: C_n r / |v_r| = 0.3 * 1e-3 / 100 binds.
  prm.rings = true;
  const auto rings = choose_timestep(P, f, prm);
  EXPECT_EQ(rings.limit, DtLimit::DensityChange);
  EXPECT_DOUBLE_EQ(rings.dt, 0.3 * 1e-3 / 100.0);
  // Far from the axis the CFL limit binds again.
  P.x[0][i] = 1.0;
  EXPECT_EQ(choose_timestep(P, f, prm).limit, DtLimit::Cfl);
}

// The aqueous foam + trap at 2e-3 m once stopped with a particle crushed from below 1/b to
// 1030 kg/m^3 in one step: the relative limit C_n n/|dn/dt| lets a particle at 970 kg/m^3 gain
// 30 % in a step, the ceiling only 30 % of its gap to 1009.
TEST(Timestep, ADensityCeilingBoundsTheApproachToIt) {
  Particles<1> P;
  const std::size_t i = P.add_real();
  P.x[0][i] = 0.0;
  P.v[0][i] = 0.0;
  P.h[i] = 1e-2;
  P.c[i] = 1.0;  // the CFL limit far away
  P.m[i] = 2e-3;
  P.n[i] = 970.0 / 2e-3;  // rho = 970
  P.rho[i] = 970.0;
  P.u[i] = 4e4;
  P.dndt[i] = 1e6 * P.n[i];  // compressed at 1e6 /s
  Derivatives<1> f;
  f.resize(1);
  TimestepParams prm;
  const auto relative = choose_timestep(P, f, prm);  // without a ceiling
  EXPECT_EQ(relative.limit, DtLimit::DensityChange);
  EXPECT_DOUBLE_EQ(relative.dt, 0.3 / 1e6);
  EXPECT_GT(970.0 * (1.0 + 1e6 * relative.dt), 1009.0);  // the step that overshoots 1/b
  prm.density_ceiling = {1009.0};
  const auto ceiling = choose_timestep(P, f, prm);
  EXPECT_EQ(ceiling.limit, DtLimit::DensityChange);
  EXPECT_DOUBLE_EQ(ceiling.dt, 0.3 * (1009.0 - 970.0) / (970.0 * 1e6));
  EXPECT_LT(970.0 * (1.0 + 1e6 * ceiling.dt), 1009.0);
  // Expanding, or far below the ceiling, it does not bind.
  P.dndt[i] = -1e6 * P.n[i];
  EXPECT_DOUBLE_EQ(choose_timestep(P, f, prm).dt, 0.3 / 1e6);
  P.dndt[i] = 1e6 * P.n[i];
  P.rho[i] = 100.0;
  P.n[i] = 100.0 / 2e-3;
  P.dndt[i] = 1e6 * P.n[i];
  EXPECT_DOUBLE_EQ(choose_timestep(P, f, prm).dt, 0.3 / 1e6);
}

}  // namespace
}  // namespace bsph
