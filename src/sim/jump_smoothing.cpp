#include "sim/jump_smoothing.hpp"

#include <algorithm>
#include <cmath>

namespace bsph {

template <int D>
void smooth_jumps(JumpState<D>& s, const DomainSpec& domain, double width) {
  const std::size_t n = s.x.size();
  if (width <= 0.0 || n == 0) return;
  std::vector<double> sigma(n);
  double cut = 0.0;  // the widest reach, 3 sigma
  for (std::size_t i = 0; i < n; ++i) {
    sigma[i] = width * std::pow(s.volume[i], 1.0 / D);
    cut = std::max(cut, 3.0 * sigma[i]);
  }
  // Cells at least `cut` wide: every particle within reach lies in the 3^D cells around.
  std::array<long, D> cells;
  std::array<double, D> length, cell;
  std::array<bool, D> periodic;
  for (int d = 0; d < D; ++d) {
    length[d] = domain.max[d] - domain.min[d];
    cells[d] = std::max(1L, static_cast<long>(std::floor(length[d] / cut)));
    cell[d] = length[d] / static_cast<double>(cells[d]);
    periodic[d] = domain.faces[d][0] == FaceKind::Periodic;
  }
  auto coord = [&](const std::array<double, D>& x, int d) {
    return std::clamp(static_cast<long>(std::floor((x[d] - domain.min[d]) / cell[d])), 0L, cells[d] - 1);
  };
  long total = 1;
  for (int d = 0; d < D; ++d) total *= cells[d];
  std::vector<std::vector<std::uint32_t>> members(static_cast<std::size_t>(total));
  for (std::size_t i = 0; i < n; ++i) {
    long flat = 0;
    for (int d = D - 1; d >= 0; --d) flat = flat * cells[d] + coord(s.x[i], d);
    members[static_cast<std::size_t>(flat)].push_back(static_cast<std::uint32_t>(i));
  }

  const double edge = std::exp(-4.5);  // the Gaussian at the cut, 3 sigma
  std::vector<double> rho(s.rho), p(s.p);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (s.group[i] < 0) continue;
    double sw = 0.0, sr = 0.0, sp = 0.0;
    bool differs = false;
    // The distinct cells within one of the particle's own on each axis (all of them on a
    // periodic axis of fewer than 3 cells, which would otherwise come round twice).
    std::array<std::array<long, 3>, D> near;
    std::array<int, D> count;
    for (int d = 0; d < D; ++d) {
      const long c = coord(s.x[i], d);
      count[d] = 0;
      if (periodic[d] && cells[d] < 3) {
        for (long a = 0; a < cells[d]; ++a) near[d][count[d]++] = a;
      } else {
        for (long a = c - 1; a <= c + 1; ++a)
          if (periodic[d])
            near[d][count[d]++] = (a + cells[d]) % cells[d];
          else if (a >= 0 && a < cells[d])
            near[d][count[d]++] = a;
      }
    }
    std::array<int, D> k{};
    for (;;) {
      long flat = 0;
      for (int d = D - 1; d >= 0; --d) flat = flat * cells[d] + near[d][k[d]];
      for (std::uint32_t j : members[static_cast<std::size_t>(flat)]) {
        if (s.group[j] != s.group[i]) continue;
        double r2 = 0.0;
        for (int d = 0; d < D; ++d) {
          double dx = s.x[j][d] - s.x[i][d];
          if (periodic[d]) dx -= length[d] * std::round(dx / length[d]);
          r2 += dx * dx;
        }
        // Shifted to vanish at the cut: a lattice neighbour exactly 3 sigma away (one spacing
        // apart at width 1) then weighs nothing on either side of the rounding, and a step
        // blends the same from both sides.
        const double w = std::max(0.0, std::exp(-0.5 * r2 / (sigma[i] * sigma[i])) - edge) * s.volume[j];
        if (w == 0.0) continue;
        sw += w;
        sr += w * s.rho[j];
        sp += w * s.p[j];
        differs = differs || s.rho[j] != s.rho[i] || s.p[j] != s.p[i];
      }
      int d = 0;
      while (d < D && ++k[d] == count[d]) k[d++] = 0;
      if (d == D) break;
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
