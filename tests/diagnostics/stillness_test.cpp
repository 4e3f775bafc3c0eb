// Tests of the stillness measure (src/diagnostics/stillness.hpp) on states whose rms speed and
// density spread are known by hand, and of its time average after `late_from`.
#include "diagnostics/stillness.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bsph {
namespace {

// Two particles: masses 1 and 3, speeds 2 and 0 (along y), densities 1 and 2.
Particles<2> pair_state() {
  Particles<2> P;
  P.resize(2);
  P.n_real = 2;
  P.m = {1.0, 3.0};
  P.v[0] = {0.0, 0.0};
  P.v[1] = {2.0, 0.0};
  P.rho = {1.0, 2.0};
  return P;
}

TEST(Stillness, MassWeightedRmsSpeedAndDensitySpread) {
  Stillness<2> s(0.0);
  const Particles<2> P = pair_state();
  s.on_start(P, StepInfo{});
  // rms speed sqrt((1 * 4 + 3 * 0) / 4) = 1; mean density (1 + 6) / 4 = 1.75, mean square
  // (1 + 12) / 4 = 3.25, spread sqrt(3.25 - 1.75^2) / 1.75 = sqrt(3) / 7.
  EXPECT_DOUBLE_EQ(s.rms_speed().max, 1.0);
  EXPECT_NEAR(s.density_spread().max, std::sqrt(3.0) / 7.0, 1e-15);
  EXPECT_EQ(s.late_mean(s.rms_speed()), 0.0);  // no step yet
}

TEST(Stillness, LateMeanAveragesOnlyAfterLateFrom) {
  Stillness<2> s(1.0);
  Particles<2> P = pair_state();
  s.on_start(P, StepInfo{});
  StepInfo info;
  // Steps of 0.5 ending at t = 0.5, 1.0, 1.5, 2.0 with rms speed 1, 1, 3, 5: only the last
  // two end after t = 1, so the late mean is (3 + 5) / 2 and the maximum 5 at t = 2.
  const double speeds[] = {1.0, 1.0, 3.0, 5.0};
  for (int k = 0; k < 4; ++k) {
    P.v[1][0] = 2.0 * speeds[k];  // rms = |v_0| / 2
    info.time = 0.5 * (k + 1);
    info.dt = 0.5;
    s.on_step(P, info);
  }
  EXPECT_DOUBLE_EQ(s.late_mean(s.rms_speed()), 4.0);
  EXPECT_DOUBLE_EQ(s.rms_speed().max, 5.0);
  EXPECT_DOUBLE_EQ(s.rms_speed().max_time, 2.0);
  // A step straddling late_from counts only for its part after it.
  Stillness<2> t(0.75);
  Particles<2> Q = pair_state();
  t.on_start(Q, StepInfo{});
  info.time = 1.0;
  info.dt = 1.0;  // covers 0 .. 1, of which 0.75 .. 1 is late
  t.on_step(Q, info);
  Q.v[1][0] = 6.0;  // rms 3
  info.time = 1.25;
  info.dt = 0.25;
  t.on_step(Q, info);
  EXPECT_DOUBLE_EQ(t.late_mean(t.rms_speed()), (0.25 * 1.0 + 0.25 * 3.0) / 0.5);
  EXPECT_EQ(t.csv().substr(0, 39), "time_s,rms_speed_m_per_s,density_spread");
}

}  // namespace
}  // namespace bsph
