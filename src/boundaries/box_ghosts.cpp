#include "boundaries/box_ghosts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bsph {

template <int D>
typename BoxGhosts<D>::ConfineReport BoxGhosts<D>::confine_reals(Particles<D>& P) const {
  ConfineReport rep;
  for (int d = 0; d < D; ++d) {
    const double lo = box_.lo[d], hi = box_.hi[d], L = hi - lo;
    for (std::size_t i = 0; i < P.n_real; ++i) {
      double& x = P.x[d][i];
      if (x >= lo && x < hi) continue;
      if (box_.periodic(d)) {
        x = lo + (x - lo) - L * std::floor((x - lo) / L);
        if (x >= hi) x = lo;  // round-off at the upper face
        ++rep.wrapped;
      } else if (box_.open(d, x < lo ? 0 : 1)) {
        continue;  // the open boundary's buffer takes it at the next full step
      } else {
        // Specular reflection keeps the particle's energy; the wall takes the momentum.
        if (x < lo) x = 2.0 * lo - x;
        if (x >= hi) x = 2.0 * hi - x;
        if (x < lo || x >= hi) x = std::clamp(x, lo, std::nextafter(hi, lo));
        P.v[d][i] = -P.v[d][i];
        ++rep.reflected;
      }
    }
  }
  return rep;
}

template <int D>
void BoxGhosts<D>::add_image(Particles<D>& P, GhostTable& ghosts, std::size_t from, int axis, double xnew, bool flip,
                             std::int8_t face) {
  const std::size_t g = P.size();
  P.resize(g + 1);
  for (int d = 0; d < D; ++d) {
    P.x[d][g] = P.x[d][from];
    P.v[d][g] = P.v[d][from];
  }
  P.x[axis][g] = xnew;
  if (flip) P.v[axis][g] = -P.v[axis][from];
  P.m[g] = P.m[from];
  P.u[g] = P.u[from];
  P.h[g] = P.h[from];
  P.material[g] = P.material[from];
  P.id[g] = P.id[from];
  ghosts.add_copy(from, face);  // a periodic copy of a wall image is still pushed by that wall
  const std::uint8_t inherited = from < P.n_real ? 0 : flips_[from - P.n_real];
  flips_.push_back(static_cast<std::uint8_t>(inherited ^ (flip ? 1u << axis : 0u)));
}

template <int D>
void BoxGhosts<D>::add_ghosts(Particles<D>& P, GhostTable& ghosts, const GhostRequest& req, EvalReport&) {
  const double width = req.width;
  first_ = P.size();
  flips_.assign(P.size() - P.n_real, 0);  // the ghosts of the boundaries before: not reflected
  for (int d = 0; d < D; ++d) {
    const double lo = box_.lo[d], hi = box_.hi[d], L = hi - lo;
    const std::size_t existing = P.size();  // reals and the ghosts made so far
    if (box_.periodic(d)) {
      const int images = static_cast<int>(std::ceil(width / L));
      for (std::size_t i = 0; i < existing; ++i) {
        const double x = P.x[d][i];
        for (int k = 1; k <= images; ++k) {
          if (x + k * L < hi + width) add_image(P, ghosts, i, d, x + k * L, false);
          if (x - k * L >= lo - width) add_image(P, ghosts, i, d, x - k * L, false);
        }
      }
      continue;
    }
    if (width > L)
      throw std::runtime_error("domain is " + std::to_string(L) + " m wide along axis " + std::to_string(d) +
                               ", narrower than one kernel support (" + std::to_string(width) +
                               " m): mirror walls need at least that");
    for (std::size_t i = 0; i < existing; ++i) {
      const double x = P.x[d][i];
      if (box_.face[d][0] == FaceKind::Mirror && x - lo < width)
        add_image(P, ghosts, i, d, 2.0 * lo - x, true, static_cast<std::int8_t>(2 * d));
      if (box_.face[d][1] == FaceKind::Mirror && hi - x < width)
        add_image(P, ghosts, i, d, 2.0 * hi - x, true, static_cast<std::int8_t>(2 * d + 1));
    }
  }
}

template <int D>
void BoxGhosts<D>::refresh_images(Particles<D>& P, GhostTable& ghosts) const {
  const std::size_t n0 = P.n_real, k0 = first_ - n0, k1 = flips_.size();
  double* weight = ghosts.weight.empty() ? nullptr : ghosts.weight.data();
#pragma omp parallel for schedule(static)
  for (std::size_t k = k0; k < k1; ++k) {
    const std::size_t g = n0 + k, s = ghosts.origin[k];
    P.copy_solved(g, s);
    if (weight) weight[g] = weight[s];
    // A real's image took its velocity when it was made; a ghost with a state of its own (an
    // obstacle's wall particle) gets its velocity only after the density stage, reflected
    // along every axis its image is (both at a corner of two mirror faces).
    if (s >= n0)
      for (int d = 0; d < D; ++d) P.v[d][g] = (flips_[k] & (1u << d)) ? -P.v[d][s] : P.v[d][s];
  }
}

template class BoxGhosts<1>;
template class BoxGhosts<2>;

}  // namespace bsph
