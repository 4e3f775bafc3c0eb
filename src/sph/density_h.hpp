#pragma once
// Density and smoothing length solved together per particle, number-density form (Eq. 2):
//   n_i = sum_j W(r_ij, h_i),  V_i = 1/n_i,  rho_i = m_i n_i,  h_i = eta V_i^(1/D).
// The root of F(h) = n(h) h^D - eta^D is unique (n h^D grows monotonically with h), so a
// Newton step safeguarded by a bisection bracket always converges. F'(h) = D n h^(D-1) Omega
// with the grad-h term Omega_i = 1 + h_i/(D n_i) sum_j dW_ij/dh_i (Eq. 5 in the number-density
// form: h = eta n^(-1/D) gives dh/dn = -h/(D n)), so the Newton step costs nothing beyond the sums the solve needs anyway.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sph/active_set.hpp"
#include "sph/cell_grid.hpp"
#include "sph/density_h_stats.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"
#include "sph/vector_isa.hpp"

namespace bsph {

struct DensityHParams {
  double eta = 2.0;          // h = eta V^(1/D)
  double tolerance = 1e-6;   // on the consistency |h - eta n^(-1/D)| / h
  int max_iterations = 50;
  double search_skin = 0.1;  // neighbour candidates gathered out to 2h(1 + skin)
};

template <int D, class K>
class DensityHSolver {
 public:
  explicit DensityHSolver(DensityHParams prm) : prm_(prm) {}
  const DensityHParams& params() const { return prm_; }

  // Solves every real particle, starting from its current h (the caller's prediction), with
  // neighbours taken from `grid` (which must hold reals and ghosts). `nu`, when given, weighs
  // each entry's term of the sums (an obstacle's wall particle stands for nu fluid particles,
  // boundaries/skew_gradient_walls.hpp); without it every entry counts once. Only the
  // particles of `active` are solved (all by default).
  DensityHStats solve(Particles<D>& P, const CellGrid<D>& grid, const double* nu = nullptr,
                      const ActiveSet& active = {}) const {
    return nu ? solve_impl<true>(P, grid, nu, active) : solve_impl<false>(P, grid, nu, active);
  }

 private:
  template <bool Weighted>
  DensityHStats solve_impl(Particles<D>& P, const CellGrid<D>& grid, const double* nu, const ActiveSet& active) const;

  DensityHParams prm_;
};

template <int D, class K>
template <bool Weighted>
DensityHStats DensityHSolver<D, K>::solve_impl(Particles<D>& P, const CellGrid<D>& grid, const double* nu,
                                               const ActiveSet& active) const {
  const double etaD = pow_d<D>(prm_.eta);
  const double sqrt_tol = std::sqrt(prm_.tolerance);
  std::uint64_t iters = 0, ngb = 0, regathers = 0;
  std::size_t failures = 0;
  std::int64_t first_failure = -1;
  double hmax = 0.0;

  // In the chosen instruction set's copy (sph/vector_isa.hpp).
  parallel_region([&]() BSPH_INLINE {
    std::vector<double> rs;  // candidate distances, reused across the Newton steps
    std::vector<double> ws;  // and their weights, when entries are weighted
    std::vector<double> wk, dk;  // W and dW/dh at each candidate (0 beyond the support)
    for (auto* b : {&rs, &ws, &wk, &dk}) b->reserve(256);  // a few hundred candidates without reallocating
#pragma omp for schedule(dynamic, 128) reduction(+ : iters, ngb, regathers, failures) reduction(max : hmax)
    for (std::size_t k = 0; k < active.size(P.n_real); ++k) {
      const std::size_t i = active.at(k);
      Vec<D> xi;
      for (int d = 0; d < D; ++d) xi[d] = P.x[d][i];
      double h = P.h[i];
      double reach = 0.0;
      double n = 0.0, dndh = 0.0;
      int count = 0;
      // Sums at h over the cached candidates. The kernel is evaluated over all of them first,
      // in a loop without branches the compiler vectorises, and summed after in the
      // candidates' order, so the sums' bits do not depend on the vector width.
      auto sums = [&](double hh) BSPH_INLINE {
        const KernelAt<K, D> kh(hh);
        const double rmax = K::support * hh;
        const std::size_t m = rs.size();
        wk.resize(m);
        dk.resize(m);
        const double* __restrict r = rs.data();
        double* __restrict w = wk.data();
        double* __restrict dwdh = dk.data();
        for (std::size_t c = 0; c < m; ++c) kh.w_dwdh_within(r[c], rmax, w[c], dwdh[c]);
        n = dndh = 0.0;
        count = 0;
        for (std::size_t c = 0; c < m; ++c) {
          double nu_j = 1.0;
          if constexpr (Weighted) nu_j = ws[c];
          n += nu_j * w[c];
          dndh += nu_j * dwdh[c];
          count += r[c] < rmax;
        }
      };
      // Gathers the candidates out to 2h(1 + skin) and sums at h: with a good prediction the
      // first gathering is the only one. In 2D and 3D the sums follow as a pass of their own
      // (vectorised); in 1D, with its ten or so candidates, that pass would start by loading
      // as vectors what the gathering has just stored one by one, and wait for the stores
      // (docs/performance.md, "The neighbours in a batch"), so 1D sums as it gathers.
      auto gather = [&](double hh) BSPH_INLINE {
        reach = K::support * hh * (1.0 + prm_.search_skin);
        rs.clear();
        ws.clear();
        if constexpr (D == 1) {
          n = dndh = 0.0;
          count = 0;
          const KernelAt<K, D> kh(hh);
          const double r2max = (K::support * hh) * (K::support * hh);
          grid.for_each_within(xi, reach, [&](std::uint32_t j, const Vec<D>&, double r2) {
            const double r = std::sqrt(r2);
            rs.push_back(r);
            double nu_j = 1.0;
            if constexpr (Weighted) {
              nu_j = nu[j];
              ws.push_back(nu_j);
            }
            if (r2 >= r2max) return;
            double w, dwdh;
            kh.w_dwdh(r, w, dwdh);
            n += nu_j * w;
            dndh += nu_j * dwdh;
            ++count;
          });
        } else {
          grid.for_each_within(xi, reach, [&](std::uint32_t j, const Vec<D>&, double r2) {
            rs.push_back(std::sqrt(r2));
            if constexpr (Weighted) ws.push_back(nu[j]);
          });
          sums(hh);
        }
      };
      gather(h);

      double lo = 0.0, hi = 0.0;  // bracket: F(lo) < 0 < F(hi); hi = 0 means none yet
      bool converged = false;
      for (int it = 0; it < prm_.max_iterations; ++it) {
        if (it > 0) {
          if (K::support * h > reach) {
            gather(h);
            ++regathers;
          } else {
            sums(h);
          }
        }
        ++iters;
        const double hD = pow_d<D>(h);
        const double F = n * hD - etaD;
        const double dF = (D * n / h + dndh) * hD;
        if (F < 0.0) lo = std::max(lo, h); else hi = (hi == 0.0) ? h : std::min(hi, h);
        const double step = dF > 0.0 ? -F / dF : 0.0;
        if (dF > 0.0 && std::abs(step) <= sqrt_tol * h) {
          // Converged: Newton's error after this step is ~ (F''/2F') step^2 <= step^2/h for
          // d <= 3, so h + step meets the tolerance on |h - eta n^(-1/d)|/h once
          // |step| <= sqrt(tol) h. Take the step, with n moved along its tangent (error
          // O(step^2) as well). Omega keeps its value at the old h, off by O(step): it only
          // weights the grad-h terms, whose conservation does not depend on it.
          n += dndh * step;
          h += step;
          converged = true;
          break;
        }
        // A step outside the bracket (or a useless derivative): bisect, or grow/shrink by 2
        // while only one side of the root is known.
        double hnew = h + step;
        if (!(dF > 0.0 && hnew > lo && (hi == 0.0 || hnew < hi)))
          hnew = (hi == 0.0) ? 2.0 * h : (lo > 0.0 ? 0.5 * (lo + hi) : 0.5 * h);
        h = hnew;
      }
      if (!converged) {
        ++failures;
#pragma omp critical(density_h_failure)
        if (first_failure < 0 || static_cast<std::int64_t>(i) < first_failure) first_failure = static_cast<std::int64_t>(i);
      }
      P.h[i] = h;
      P.n[i] = n;
      P.rho[i] = P.m[i] * n;
      P.omega[i] = 1.0 + h * dndh / (D * n);  // Eq. (5), number-density form
      ngb += count;
      hmax = std::max(hmax, h);
    }
  });
  return DensityHStats{iters, ngb, regathers, failures, first_failure, hmax};
}

}  // namespace bsph
