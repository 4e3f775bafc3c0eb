#pragma once
// The interacting neighbours of one particle, gathered before any term sees them, with the
// geometry and kernel gradients of every pair computed in one pass over the batch. That
// pass has no branches and reads the batch as plain arrays, so the compiler vectorises its
// square roots, divisions and kernel polynomials; the terms then run pair by pair in the
// order the neighbours were found, giving the same PairData, bit for bit, as pair_data()
// (sph/pair_data.hpp) would for each pair.
#include <cmath>
#include <cstdint>
#include <vector>

#include "sph/kernel.hpp"
#include "sph/pair_data.hpp"
#include "sph/vec.hpp"
#include "sph/vector_isa.hpp"

namespace bsph {

template <int D>
class PairBatch {
 public:
  void clear() { n_ = 0; }
  std::size_t size() const { return n_; }

  // Appends the pair if `keep`: written either way and counted only if kept, so the caller's
  // test is not a branch (which neighbours interact follows the flow, not a pattern the
  // branch predictor learns).
  BSPH_INLINE void push_if(bool keep, std::uint32_t j, const Vec<D>& dx, double r2) {
    if (n_ == j_.size()) grow();
    j_[n_] = j;
    dx_[n_] = dx;
    r2_[n_] = r2;
    n_ += keep;
  }

  // r, 1/r, v_ij, v_ij . dx, both kernel gradients and 1/rhobar of every pair: what
  // pair_data() computes.
  template <class K>
  void geometry(const SelfData<D>& s, double gn_i, const FieldView<D>& view, const double* gn, const double* ih) {
    geometry_of<K>(n_, j_.data(), r2_.data(), s.ih, gn_i, s.rho, gn, ih, view.rho, r_.data(), inv_r_.data(),
                   gi_.data(), gj_.data(), inv_rhobar_.data());
    // v_ij . dx from the components as they are computed (in Eigen's order for D <= 2), not
    // from v_ij read back as a vector just after its components were stored.
    for (std::size_t m = 0; m < n_; ++m) {
      const std::uint32_t jm = j_[m];
      double vdx = 0.0;
      for (int d = 0; d < D; ++d) {
        const double vd = s.v[d] - view.v[d][jm];
        vij_[m][d] = vd;
        vdx = d == 0 ? vd * dx_[m][d] : vdx + vd * dx_[m][d];
      }
      vdx_[m] = vdx;
    }
  }

  // The m-th pair, after geometry().
  PairData<D> pair(std::size_t m) const {
    PairData<D> pr;
    pr.j = j_[m];
    // dx and v_ij were stored as whole vectors and long before: loading them as such does not
    // wait on stores of their components (a store-forwarding stall, docs/performance.md).
    pr.dx = dx_[m];
    pr.r = r_[m];
    pr.inv_r = inv_r_[m];
    pr.vij = vij_[m];
    pr.vdx = vdx_[m];
    pr.gi = gi_[m];
    pr.gj = gj_[m];
    pr.gbar = 0.5 * (pr.gi + pr.gj);
    pr.inv_rhobar = inv_rhobar_[m];
    return pr;
  }

 private:
  // A function of its own: GCC takes __restrict at its word on parameters, not on locals, and
  // without it the loop's indexed loads (gn, ih, rho of j) keep it scalar.
  template <class K>
  static void geometry_of(std::size_t n, const std::uint32_t* __restrict j, const double* __restrict r2, double ih_i,
                          double gn_i, double rho_i, const double* __restrict gn, const double* __restrict ih,
                          const double* __restrict rho, double* __restrict r, double* __restrict inv_r,
                          double* __restrict gi, double* __restrict gj, double* __restrict inv_rhobar) {
    for (std::size_t m = 0; m < n; ++m) {
      const double rm = std::sqrt(r2[m]);
      const std::uint32_t jm = j[m];
      r[m] = rm;
      inv_r[m] = 1.0 / rm;
      gi[m] = gn_i * df_over_q_within<K>(rm * ih_i);
      gj[m] = gn[jm] * df_over_q_within<K>(rm * ih[jm]);
      inv_rhobar[m] = 2.0 / (rho_i + rho[jm]);
    }
  }

  void grow() {
    const std::size_t cap = j_.empty() ? 256 : 2 * j_.size();
    j_.resize(cap);
    dx_.resize(cap);
    vij_.resize(cap);
    for (auto* v : {&r2_, &r_, &inv_r_, &vdx_, &gi_, &gj_, &inv_rhobar_}) v->resize(cap);
  }

  std::size_t n_ = 0;
  std::vector<std::uint32_t> j_;
  std::vector<Vec<D>> dx_, vij_;
  std::vector<double> r2_, r_, inv_r_, vdx_, gi_, gj_, inv_rhobar_;
};

}  // namespace bsph
