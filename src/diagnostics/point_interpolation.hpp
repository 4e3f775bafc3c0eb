#pragma once
// A field at a point that is not a particle: the Shepard-normalised kernel average
//   q(x) = sum_j V_j q_j W(|x - x_j|, h_j) / sum_j V_j W(|x - x_j|, h_j),   V_j = 1/n_j,
// over the real particles and their ghost images (so a point on a mirror wall sees the
// reflected state, as the fluid does). The normalisation makes a uniform field exact, also
// at a wall. The loop visits every particle: a few gauges cost a few particles' worth of
// neighbour sums per step, well below the step's own cost; in one thread, in index order,
// so the same state gives the same bits.
#include <array>
#include <cmath>
#include <vector>

#include "sph/kernel.hpp"
#include "sph/particles.hpp"

namespace bsph {

template <class K, int D>
double interpolate_at(const Particles<D>& P, const std::vector<double>& q, const std::array<double, D>& x) {
  const std::size_t n = std::min(P.size(), q.size());
  double num = 0.0, den = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) r2 += (x[d] - P.x[d][j]) * (x[d] - P.x[d][j]);
    const double h = P.h[j];
    if (!(r2 < 4.0 * h * h)) continue;  // support 2h
    const double w = KernelEval<K, D>::w(std::sqrt(r2), h) / P.n[j];
    num += w * q[j];
    den += w;
  }
  return den > 0.0 ? num / den : NAN;
}

// The same with the kernel chosen at run time (the gauges).
template <int D>
double interpolate_at(KernelType kernel, const Particles<D>& P, const std::vector<double>& q,
                      const std::array<double, D>& x) {
  return kernel == KernelType::CubicSpline ? interpolate_at<CubicSpline<D>, D>(P, q, x)
                                           : interpolate_at<WendlandC6<D>, D>(P, q, x);
}

}  // namespace bsph
