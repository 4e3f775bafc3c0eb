#pragma once
// The particles' state at a time t inside a step from ta to tb, for a snapshot at an output
// time that falls within the step (docs/decisions.md, "Snapshots between steps"): the steps
// are not shortened to land on output times, so the output interval does not change the run.
//
// Each particle of the state after the step is matched by its id with the one before it; a
// particle that entered during the step (open faces) or has no id (buffer entries) keeps its
// state after the step. Position moves back from its end along the step's mean velocity,
// x(t) = x_b - (tb - t) (v_a + v_b) / 2, which is the leapfrog's drift with the half-step
// velocity to first order and stays where the particle is when a periodic face wrapped it
// during the step; every other floating-point field is interpolated linearly in time.
#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "sph/particles.hpp"

namespace bsph {

template <int D>
void state_between_steps(const Particles<D>& a, double ta, const Particles<D>& b, double tb, double t,
                         Particles<D>& out) {
  out = b;
  const double w = tb > ta ? (t - ta) / (tb - ta) : 1.0;
  std::int64_t top = -1;
  for (std::size_t i = 0; i < a.n_real; ++i) top = std::max(top, a.id[i]);
  std::vector<std::int64_t> before(static_cast<std::size_t>(top + 1), -1);
  for (std::size_t i = 0; i < a.n_real; ++i)
    if (a.id[i] >= 0) before[static_cast<std::size_t>(a.id[i])] = static_cast<std::int64_t>(i);
  std::vector<std::int64_t> match(out.n_real, -1);
  for (std::size_t i = 0; i < out.n_real; ++i)
    if (out.id[i] >= 0 && out.id[i] <= top) match[i] = before[static_cast<std::size_t>(out.id[i])];

  // The floating-point arrays of `a` in field order (a vector field's components in turn).
  std::vector<const std::vector<double>*> from;
  a.for_each_allocated([&](const FieldInfo&, const auto& f) {
    using T = std::decay_t<decltype(f)>;
    if constexpr (std::is_same_v<T, std::vector<double>>) from.push_back(&f);
    if constexpr (std::is_same_v<T, std::array<std::vector<double>, D>>)
      for (const auto& c : f) from.push_back(&c);
  });
  std::size_t k = 0;
  auto blend = [&](std::vector<double>& g) {
    const std::vector<double>& f = *from[k++];
    for (std::size_t i = 0; i < out.n_real; ++i)
      if (match[i] >= 0) g[i] = f[static_cast<std::size_t>(match[i])] + w * (g[i] - f[static_cast<std::size_t>(match[i])]);
  };
  out.for_each_allocated([&](const FieldInfo&, auto& f) {
    using T = std::decay_t<decltype(f)>;
    if constexpr (std::is_same_v<T, std::vector<double>>) blend(f);
    if constexpr (std::is_same_v<T, std::array<std::vector<double>, D>>)
      for (auto& c : f) blend(c);
  });
  // Positions: back from the end along the mean velocity, not blended (see above).
  for (int d = 0; d < D; ++d)
    for (std::size_t i = 0; i < out.n_real; ++i)
      if (match[i] >= 0) {
        const auto j = static_cast<std::size_t>(match[i]);
        out.x[d][i] = b.x[d][i] - (tb - t) * 0.5 * (a.v[d][j] + b.v[d][i]);
      }
}

}  // namespace bsph
