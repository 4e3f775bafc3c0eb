// The time-step limits (sph/timestep.hpp): in an axisymmetric scene the density-change limit
// also bounds the step by the ring's radius, C r/|v_r|, so that no step carries a ring across
// most of its distance to the axis; a planar scene, where x is no radius, has no such limit.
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

}  // namespace
}  // namespace bsph
