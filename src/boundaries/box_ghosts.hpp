#pragma once
// Periodic images and mirror-wall reflections for the faces of a box domain.
//
// Before each evaluation the ghosts are rebuilt from the real particles that lie within a
// layer of one kernel support of a face: a periodic face gets shifted copies, a mirror face
// reflected copies with the normal velocity reversed (free-slip rigid wall, as in Monaghan's
// ghost-particle walls). Axes are processed in turn over reals and the ghosts made so far,
// which produces the corner images. After the density/EOS stage, refresh_state() copies the
// solved fields to the ghosts, so they enter the pair sums as exact images of their sources.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "boundaries/box_domain.hpp"
#include "sph/particles.hpp"

namespace bsph {

template <int D>
class BoxGhosts {
 public:
  explicit BoxGhosts(const BoxDomain<D>& box) : box_(box) {}

  struct ConfineReport {
    std::size_t wrapped = 0;    // crossed a periodic face (normal)
    std::size_t reflected = 0;  // crossed a mirror wall (a sign of too large a step)
  };

  // Puts every real particle back into the box.
  ConfineReport confine(Particles<D>& P) const;

  // Drops old ghosts, lets `inject` append neighbour-only particles of prescribed state (the
  // open boundaries' buffers; they are imaged across periodic faces like reals), then appends
  // the images of every particle within `width` of a face.
  template <class Inject>
  void build(Particles<D>& P, double width, Inject&& inject);
  void build(Particles<D>& P, double width) {
    build(P, width, [](Particles<D>&) {});
  }

  // Copies the fields solved on the reals (h, n, rho, omega, p, c, ...) to their ghosts.
  void refresh_state(Particles<D>& P) const;

  std::size_t count() const { return source_.size(); }
  const std::vector<std::uint32_t>& sources() const { return source_; }

  // mask[k] = 1 for the entries k of P that are images across the mirror face (axis, side),
  // their periodic copies included (the pairs through which that wall pushes the fluid).
  void mark_images_across(int axis, int side, const Particles<D>& P, std::vector<std::uint8_t>& mask) const {
    mask.assign(P.size(), 0);
    const auto face = static_cast<std::int8_t>(2 * axis + side);
    for (std::size_t k = 0; k < mirror_face_.size(); ++k)
      if (mirror_face_[k] == face) mask[P.n_real + k] = 1;
  }

 private:
  void add_ghost(Particles<D>& P, std::size_t from, int axis, double xnew, bool flip, std::int8_t face = -1);

  BoxDomain<D> box_;
  std::vector<std::uint32_t> source_;      // real particle each ghost images
  std::vector<std::int8_t> mirror_face_;   // 2 axis + side of the mirror it is an image across, or -1
  std::vector<std::uint8_t> flips_;        // the axes it is reflected along (bit d: axis d)
};

template <int D>
typename BoxGhosts<D>::ConfineReport BoxGhosts<D>::confine(Particles<D>& P) const {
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
void BoxGhosts<D>::add_ghost(Particles<D>& P, std::size_t from, int axis, double xnew, bool flip, std::int8_t face) {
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
  source_.push_back(from < P.n_real ? static_cast<std::uint32_t>(from) : source_[from - P.n_real]);  // a buffer's is itself
  // A periodic copy of a wall image is still pushed by that wall.
  mirror_face_.push_back(face >= 0 || from < P.n_real ? face : mirror_face_[from - P.n_real]);
  const std::uint8_t inherited = from < P.n_real ? 0 : flips_[from - P.n_real];
  flips_.push_back(static_cast<std::uint8_t>(inherited ^ (flip ? 1u << axis : 0u)));
}

template <int D>
template <class Inject>
void BoxGhosts<D>::build(Particles<D>& P, double width, Inject&& inject) {
  P.resize(P.n_real);
  source_.clear();
  mirror_face_.clear();
  flips_.clear();
  inject(P);
  for (std::size_t g = P.n_real; g < P.size(); ++g) {  // buffer particles are their own source
    source_.push_back(static_cast<std::uint32_t>(g));
    mirror_face_.push_back(-1);
    flips_.push_back(0);
  }
  for (int d = 0; d < D; ++d) {
    const double lo = box_.lo[d], hi = box_.hi[d], L = hi - lo;
    const std::size_t existing = P.size();  // reals and the ghosts of earlier axes
    if (box_.periodic(d)) {
      const int images = static_cast<int>(std::ceil(width / L));
      for (std::size_t i = 0; i < existing; ++i) {
        const double x = P.x[d][i];
        for (int k = 1; k <= images; ++k) {
          if (x + k * L < hi + width) add_ghost(P, i, d, x + k * L, false);
          if (x - k * L >= lo - width) add_ghost(P, i, d, x - k * L, false);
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
      if (box_.face[d][0] == FaceKind::Mirror && x - lo < width) add_ghost(P, i, d, 2.0 * lo - x, true, static_cast<std::int8_t>(2 * d));
      if (box_.face[d][1] == FaceKind::Mirror && hi - x < width) add_ghost(P, i, d, 2.0 * hi - x, true, static_cast<std::int8_t>(2 * d + 1));
    }
  }
}

template <int D>
void BoxGhosts<D>::refresh_state(Particles<D>& P) const {
  const std::size_t n0 = P.n_real;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < source_.size(); ++k) {
    const std::size_t g = n0 + k, s = source_[k];
    P.copy_solved(g, s);
    // A real's image took its velocity when it was made; a neighbour-only particle (an
    // obstacle's wall particle) gets its velocity only after the density stage, reflected
    // along every axis its ghost is (both at a corner of two mirror faces).
    if (s >= n0)
      for (int d = 0; d < D; ++d) P.v[d][g] = (flips_[k] & (1u << d)) ? -P.v[d][s] : P.v[d][s];
  }
}

}  // namespace bsph
