#pragma once
// Fixed ghost particles (Marrone et al. 2011, "delta-SPH model for simulating violent impact
// flows", CMAME 200, Sec. 4): a particle of the wall lattice at depth d inside an obstacle
// takes the fluid's state interpolated at its mirror point, the point at distance d on the
// fluid side, x' = 2 q - x with q the nearest point of the obstacle's boundary; its velocity is
// then reflected in the wall there (free slip) or reversed (no slip). Each ghost so mirrors
// the fluid at its own distance from the wall, as a mirror image does, where the skew-gradient
// state (Eqs. 28-31) extends one wall particle's average, taken over a support of fluid, into
// every layer behind it (docs/decisions.md, "Obstacle walls").
// Marrone et al. interpolate by moving least squares; we take a Shepard-normalised kernel sum,
// as the gauges do (diagnostics/point_interpolation.hpp), but with one h, that of the fluid
// particle nearest the mirror point, so the ghost sees the fluid at the fluid's resolution.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "boundaries/obstacle_shapes.hpp"
#include "boundaries/wall_geometry.hpp"
#include "sph/cell_grid.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"
#include "sph/vec.hpp"

namespace bsph {

class MirrorPoints {
 public:
  // One mirror point per particle of the geometry, through the nearest boundary point of its
  // own obstacle (a face's reflection, or a vertex's point reflection at a corner).
  explicit MirrorPoints(const WallGeometry& g) {
    const ObstacleShapes shapes(g);
    const std::size_t N = g.size();
    for (int d = 0; d < 2; ++d) {
      x_[d].assign(N, 0.0);
      normal_[d].assign(N, 0.0);
    }
    usable_.assign(N, 0);
    for (std::size_t k = 0; k < N; ++k) {
      double best = std::numeric_limits<double>::infinity();
      std::array<double, 2> q{};
      for (const ObstacleShapes::Shape& s : shapes.shapes()) {
        if (s.obstacle->id != g.obstacle[k]) continue;
        const ObstacleShapes::Nearest n = shapes.nearest(s, g.x[0][k], g.x[1][k]);
        if (n.d2 < best) {
          best = n.d2;
          q = n.q;
        }
      }
      const double depth = std::sqrt(best);
      for (int d = 0; d < 2; ++d) {
        x_[d][k] = 2.0 * q[d] - g.x[d][k];
        normal_[d][k] = (q[d] - g.x[d][k]) / depth;
      }
      // A mirror point in another obstacle (or beyond a thin part of this one) or outside the
      // domain's x range has no fluid of its own: that particle keeps its last state.
      usable_[k] = !g.inside(x_[0][k], x_[1][k]) && x_[0][k] > g.domain_lo[0] && x_[0][k] < g.domain_hi[0];
    }
  }

  std::size_t size() const { return usable_.size(); }
  bool usable(std::size_t k) const { return usable_[k] != 0; }
  Vec<2> at(std::size_t k) const { return {x_[0][k], x_[1][k]}; }
  // The unit normal of the reflection (from the particle towards its mirror point).
  Vec<2> normal(std::size_t k) const { return {normal_[0][k], normal_[1][k]}; }

  // The fluid at particle k's mirror point: the Shepard sum of `fluid` entries with the h of
  // the nearest of them (capped at h_cap, and wide enough to hold that one well inside the
  // support). Returns false where no fluid lies within a support of h_cap. `h` gets the h used.
  template <class K, class State>
  bool interpolate(std::size_t k, const Particles<2>& P, const CellGrid<2>& grid, const std::uint8_t* fluid,
                   double h_cap, State& out, double& h) const {
    if (!usable_[k]) return false;
    const Vec<2> xm = at(k);
    std::uint32_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    grid.for_each_within(xm, K::support * h_cap, [&](std::uint32_t j, const Vec<2>&, double r2) {
      if (fluid[j] && r2 < best) {
        best = r2;
        nearest = j;
      }
    });
    if (best == std::numeric_limits<double>::infinity()) return false;
    h = std::max(std::min(P.h[nearest], h_cap), 1.25 * std::sqrt(best) / K::support);
    const KernelAt<K, 2> kw(h);
    double wsum = 0.0, rho = 0.0, n = 0.0, p = 0.0, u = 0.0, c = 0.0;
    Vec<2> v = Vec<2>::Zero();
    grid.for_each_within(xm, K::support * h, [&](std::uint32_t j, const Vec<2>&, double r2) {
      if (!fluid[j]) return;
      const double w = kw.w(std::sqrt(r2)) / P.n[j];  // V_j W
      wsum += w;
      rho += w * P.rho[j];
      n += w * P.n[j];
      p += w * P.p[j];
      u += w * P.u[j];
      c += w * P.c[j];
      v[0] += w * P.v[0][j];
      v[1] += w * P.v[1][j];
    });
    out.rho = rho / wsum;
    out.n = n / wsum;
    out.p = p / wsum;
    out.u = u / wsum;
    out.c = c / wsum;
    out.v = v / wsum;
    out.material = P.material[nearest];
    return true;
  }

 private:
  std::array<std::vector<double>, 2> x_, normal_;
  std::vector<std::uint8_t> usable_;
};

}  // namespace bsph
