#include "sim/jump_smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "sph/cell_grid.hpp"

namespace bsph {

template <int D>
void smooth_jumps(JumpState<D>& s, const DomainSpec& domain, double width) {
  const std::size_t n = s.x.size();
  if (width <= 0.0 || n == 0) return;
  std::vector<double> sigma(n);
  double cut = 0.0;  // the widest reach, 3 sigma
  std::array<std::vector<double>, D> xs;
  for (int d = 0; d < D; ++d) xs[d].resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    sigma[i] = width * std::pow(s.volume[i], 1.0 / D);
    cut = std::max(cut, 3.0 * sigma[i]);
    for (int d = 0; d < D; ++d) xs[d][i] = s.x[i][d];
  }
  CellGrid<D> grid;
  grid.build(xs, n, cut);
  std::array<double, D> length;
  std::array<bool, D> periodic;
  for (int d = 0; d < D; ++d) {
    length[d] = domain.max[d] - domain.min[d];
    periodic[d] = domain.faces[d][0] == FaceKind::Periodic;
  }
  // A periodic axis: the particle is also looked for one period either way, and a neighbour
  // counts through the image that is its nearest (in a box shorter than two reaches it would
  // otherwise come in twice).
  constexpr int images = D == 1 ? 3 : 9;
  const bool any_periodic = std::find(periodic.begin(), periodic.end(), true) != periodic.end();
  const double edge = std::exp(-4.5);  // the Gaussian at the cut, 3 sigma

  std::vector<double> rho(s.rho), p(s.p);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (s.group[i] < 0) continue;
    double sw = 0.0, sr = 0.0, sp = 0.0;
    bool differs = false;
    for (int image = 0; image < images; ++image) {
      Vec<D> q;
      bool skip = false;
      for (int d = 0, code = image; d < D; ++d, code /= 3) {
        const int shift = code % 3 == 2 ? -1 : code % 3;  // 0, +1, -1 periods
        skip = skip || (shift != 0 && !periodic[d]);
        q[d] = s.x[i][d] + shift * length[d];
      }
      if (skip) continue;
      grid.for_each_within(q, 3.0 * sigma[i], [&](std::uint32_t j, const Vec<D>&, double r2) {
        if (s.group[j] != s.group[i]) return;
        if (any_periodic) {  // only through the nearest image
          double nearest = 0.0;
          for (int d = 0; d < D; ++d) {
            double e = s.x[j][d] - s.x[i][d];
            if (periodic[d]) e -= length[d] * std::round(e / length[d]);
            nearest += e * e;
          }
          if (nearest < r2 - 1e-12 * (r2 + nearest)) return;
        }
        // Shifted to vanish at the cut: a lattice neighbour exactly 3 sigma away (three
        // spacings at width 1) then weighs nothing on either side of the rounding, and a step
        // blends the same from both sides.
        const double w = std::max(0.0, std::exp(-0.5 * r2 / (sigma[i] * sigma[i])) - edge) * s.volume[j];
        if (w == 0.0) return;
        sw += w;
        sr += w * s.rho[j];
        sp += w * s.p[j];
        differs = differs || s.rho[j] != s.rho[i] || s.p[j] != s.p[i];
      });
    }
    if (!differs) continue;
    rho[i] = sr / sw;
    p[i] = sp / sw;
  }
  s.rho = std::move(rho);
  s.p = std::move(p);
}

template void smooth_jumps<1>(JumpState<1>&, const DomainSpec&, double);
template void smooth_jumps<2>(JumpState<2>&, const DomainSpec&, double);

}  // namespace bsph
