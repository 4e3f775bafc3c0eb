// The initial jumps' blend (sim/jump_smoothing.hpp): a uniform state is left bit for bit, a
// step becomes a monotone profile symmetric about the jump that reaches three standard
// deviations either side and no further, groups never mix, and a periodic axis blends across
// its faces where a mirror one does not.
#include "sim/jump_smoothing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bsph {
namespace {

DomainSpec box_1d(double lo, double hi, FaceKind face) {
  DomainSpec d;
  d.min = {lo};
  d.max = {hi};
  d.faces = {{face, face}};
  return d;
}

// A 1D lattice of n cells over [lo, hi): density a left of `jump`, b right of it, and the
// pressures likewise.
JumpState<1> step_1d(int n, double lo, double hi, double jump, double a, double b) {
  JumpState<1> s;
  const double dx = (hi - lo) / n;
  for (int k = 0; k < n; ++k) {
    const double x = lo + (k + 0.5) * dx;
    s.x.push_back({x});
    s.volume.push_back(dx);
    s.group.push_back(0);
    s.rho.push_back(x < jump ? a : b);
    s.p.push_back(x < jump ? 10.0 * a : 10.0 * b);
  }
  return s;
}

TEST(JumpSmoothing, UniformStateIsLeftBitForBit) {
  JumpState<1> s = step_1d(100, 0.0, 1.0, 2.0, 0.3, 0.3);  // no jump inside
  s.rho[0] = s.rho[99] = 0.1 + 0.2;                        // 0.30000000000000004: not 0.3
  const auto before = s;
  smooth_jumps(s, box_1d(0.0, 1.0, FaceKind::Mirror), 1.0);
  // Only the particles within 3 sigma of the two odd ones move; the rest are untouched.
  for (std::size_t i = 4; i < 96; ++i) {
    EXPECT_EQ(s.rho[i], before.rho[i]) << i;
    EXPECT_EQ(s.p[i], before.p[i]) << i;
  }
}

TEST(JumpSmoothing, StepBecomesAMonotoneSymmetricBlendThreeSigmaWide) {
  const double a = 1.0, b = 0.125;
  JumpState<1> s = step_1d(200, -0.5, 0.5, 0.0, a, b);
  smooth_jumps(s, box_1d(-0.5, 0.5, FaceKind::Mirror), 1.0);
  const std::size_t mid = 100;  // the first particle right of the jump
  // Mirror image about the jump: rho(-x) + rho(x) = a + b on a uniform lattice.
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(s.rho[mid - 1 - k] + s.rho[mid + k], a + b, 1e-14) << k;
    EXPECT_NEAR(s.p[mid - 1 - k] + s.p[mid + k], 10.0 * (a + b), 1e-13) << k;
  }
  for (std::size_t i = 1; i < s.rho.size(); ++i) EXPECT_LE(s.rho[i], s.rho[i - 1]) << i;
  // sigma = 1 spacing: the particle half a spacing off the jump is blended (weights 1 - e,
  // 2 (e^-1/2 - e), 2 (e^-2 - e) on its side and e^-1/2 - e, e^-2 - e on the other, e =
  // e^-4.5: 0.695 of the way to its own side); the other side's nearest particle is 3 spacings
  // from the one 2.5 off, where the weight vanishes, and out of reach of those further off.
  EXPECT_GT(s.rho[mid - 1], b + 0.6 * (a - b));
  EXPECT_LT(s.rho[mid - 1], a - 0.2 * (a - b));
  EXPECT_LT(s.rho[mid - 2], a);
  EXPECT_NEAR(s.rho[mid - 3], a, 1e-15);
  EXPECT_EQ(s.rho[mid - 4], a);
  EXPECT_EQ(s.rho[mid + 3], b);
}

TEST(JumpSmoothing, GroupsDoNotMixAndNegativeGroupsStayOut) {
  JumpState<1> s = step_1d(40, 0.0, 1.0, 0.5, 1.0, 2.0);
  for (std::size_t i = 20; i < 40; ++i) s.group[i] = 1;  // the two sides: two materials
  s.group[5] = -1;
  s.rho[5] = 7.0;  // a charge amid the left side: not blended, and not blended into it
  const auto before = s;
  smooth_jumps(s, box_1d(0.0, 1.0, FaceKind::Mirror), 1.0);
  for (std::size_t i = 0; i < 40; ++i) EXPECT_EQ(s.rho[i], before.rho[i]) << i;
}

TEST(JumpSmoothing, PeriodicAxisBlendsAcrossItsFaces) {
  // A jump at x = 0.5 and, through the periodic face, at x = 0 | 1.
  const auto periodic = [] {
    JumpState<1> s = step_1d(50, 0.0, 1.0, 0.5, 1.0, 2.0);
    smooth_jumps(s, box_1d(0.0, 1.0, FaceKind::Periodic), 1.0);
    return s;
  }();
  JumpState<1> mirror = step_1d(50, 0.0, 1.0, 0.5, 1.0, 2.0);
  smooth_jumps(mirror, box_1d(0.0, 1.0, FaceKind::Mirror), 1.0);
  EXPECT_EQ(mirror.rho[0], 1.0);
  EXPECT_EQ(mirror.rho[49], 2.0);
  EXPECT_GT(periodic.rho[0], 1.1);
  EXPECT_LT(periodic.rho[49], 1.9);
  // The face's blend is the mid jump's seen from the other side.
  EXPECT_NEAR(periodic.rho[0] + periodic.rho[25], 3.0, 1e-14);
}

TEST(JumpSmoothing, TwoDimensionalStepBlendsAlongItsNormalOnly) {
  JumpState<2> s;
  const int n = 30;
  const double dx = 1.0 / n;
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) {
      const double x = (k + 0.5) * dx, y = (j + 0.5) * dx;
      s.x.push_back({x, y});
      s.volume.push_back(dx * dx);
      s.group.push_back(0);
      s.rho.push_back(x < 0.5 ? 1.0 : 0.5);
      s.p.push_back(x < 0.5 ? 1.0 : 0.5);
    }
  DomainSpec d;
  d.min = {0.0, 0.0};
  d.max = {1.0, 1.0};
  d.faces = {{FaceKind::Mirror, FaceKind::Mirror}, {FaceKind::Periodic, FaceKind::Periodic}};
  smooth_jumps(s, d, 1.0);
  // Periodic in y: every row holds the same profile.
  for (int j = 1; j < n; ++j)
    for (int k = 0; k < n; ++k) EXPECT_NEAR(s.rho[j * n + k], s.rho[k], 1e-14) << j << " " << k;
  EXPECT_NEAR(s.rho[14] + s.rho[15], 1.5, 1e-14);
  EXPECT_LT(s.rho[14], 1.0);
  EXPECT_EQ(s.rho[11], 1.0);
}

}  // namespace
}  // namespace bsph
