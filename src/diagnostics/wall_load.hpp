#pragma once
// The load on a rigid wall face: f_w = integral over the face of (p - p0) (paper Sec. IV,
// Tables II-III), per unit depth in 2D (N/m), per unit area in 1D (Pa).
//
// The pressure on the wall is the Shepard-normalised kernel average of the particles and
// their mirror images at points along the face (point_interpolation.hpp), at the lattice
// spacing, and the integral is the midpoint rule over those points. Why this way: with the
// mirror images the wall sees a state that is symmetric across it, so the average is the
// fluid's own state at the wall (a reflected shock's p_r, not a mean of p_r and something
// else); Shepard normalisation makes a uniform state exact, so a uniform p gives exactly
// (p - p0) H; and the midpoint rule integrates the y-periodic profile spectrally.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "diagnostics/point_interpolation.hpp"
#include "sph/particles.hpp"

namespace bsph {

template <int D>
class WallLoad {
 public:
  // Face `side` (0 lower, 1 upper) of `axis` at coordinate `wall`; the face spans [lo, hi] in
  // the other axis (2D), sampled at about `spacing`.
  WallLoad(KernelType kernel, int axis, double wall, const std::array<double, D>& lo, const std::array<double, D>& hi,
           double spacing)
      : kernel_(kernel), axis_(axis), wall_(wall) {
    if constexpr (D == 1) {
      points_.push_back({wall});
      weight_ = 1.0;
    } else {
      const int other = 1 - axis;
      const double L = hi[other] - lo[other];
      const auto n = std::max<long>(1, std::lround(L / spacing));
      weight_ = L / static_cast<double>(n);
      for (long k = 0; k < n; ++k) {
        std::array<double, D> x{};
        x[axis] = wall;
        x[other] = lo[other] + (static_cast<double>(k) + 0.5) * weight_;
        points_.push_back(x);
      }
    }
  }

  // integral (p - p0): over the face's length in 2D, the value in 1D.
  double force(const Particles<D>& P, double p0) {
    candidates_.clear();
    for (std::size_t j = 0; j < P.size(); ++j)
      if (std::abs(P.x[axis_][j] - wall_) < 2.0 * P.h[j]) candidates_.push_back(static_cast<std::uint32_t>(j));
    double f = 0.0;
    for (const auto& x : points_) f += (interpolate_at<D>(kernel_, P, P.p, x, &candidates_) - p0) * weight_;
    return f;
  }

  double length() const { return weight_ * static_cast<double>(points_.size()); }

 private:
  KernelType kernel_;
  int axis_;
  double wall_;
  double weight_ = 1.0;
  std::vector<std::array<double, D>> points_;
  std::vector<std::uint32_t> candidates_;
};

}  // namespace bsph
