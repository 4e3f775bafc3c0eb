// The state between a step's ends for a snapshot inside it (sph/state_between_steps.hpp):
// fields linear in time, positions back along the mean velocity, particles matched by id
// whatever their order, and the ones that came in during the step (or have no id) as they
// are after it.
#include "sph/state_between_steps.hpp"

#include <gtest/gtest.h>

namespace bsph {
namespace {

// Particles with ids `ids`, each at x = x0 + v t, with u = u0 + 10 t, v and the rest fixed.
Particles<1> state(const std::vector<std::int64_t>& ids, double t) {
  Particles<1> P;
  for (std::int64_t id : ids) {
    const std::size_t i = P.add_real();
    P.id[i] = id;
    P.v[0][i] = 1.0 + static_cast<double>(id);
    P.x[0][i] = static_cast<double>(id) + P.v[0][i] * t;
    P.u[i] = 100.0 * static_cast<double>(id) + 10.0 * t;
    P.rho[i] = 1.0;
  }
  return P;
}

TEST(StateBetweenSteps, InterpolatesByIdAndKeepsNewcomers) {
  const Particles<1> a = state({0, 1, 2}, 1.0);
  Particles<1> b = state({2, 0, 1, 7}, 2.0);  // re-sorted, and particle 7 entered during the step
  b.u[3] = 5.0;
  Particles<1> out;
  state_between_steps(a, 1.0, b, 2.0, 1.25, out);
  ASSERT_EQ(out.n_real, 4u);
  for (std::size_t i = 0; i < 3; ++i) {
    const double id = static_cast<double>(out.id[i]);
    EXPECT_NEAR(out.x[0][i], id + (1.0 + id) * 1.25, 1e-14) << "particle " << id;
    EXPECT_NEAR(out.u[i], 100.0 * id + 12.5, 1e-12) << "particle " << id;
  }
  EXPECT_EQ(out.u[3], 5.0);  // the newcomer as it is after the step
  EXPECT_EQ(out.x[0][3], b.x[0][3]);
  // At the step's end it is the state after the step; the check fires on a state that is
  // not interpolated (the one after the step is off by the quarter step's change).
  state_between_steps(a, 1.0, b, 2.0, 2.0, out);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(out.u[i], b.u[i]);
  state_between_steps(a, 1.0, b, 2.0, 1.25, out);
  EXPECT_GT(std::abs(b.u[0] - out.u[0]), 1.0);
}

}  // namespace
}  // namespace bsph
