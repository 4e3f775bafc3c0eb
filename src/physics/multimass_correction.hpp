#pragma once
// Multimass correction (Prasanna Kumar et al.), Eqs. (23)-(25): particles of different mass
// that approach each other exchange mass,
//   dm_i/dt = sum_j Q_ij m_ij,   Q_ij = psi_ij (mbar/rhobar) v_sig^m xhat . gradbar W,
//   v_sig^m = sqrt(|p_i - p_j| / rhobar) if v_ij . xhat < 0, else 0           (Eq. 24)
//   psi_ij = (v_ij . xhat)^2 / (v_ij^2 + (eps_psi v_sig^m)^2 + (0.001 cbar)^2) (Eq. 25)
// Q is symmetric and m_ij antisymmetric, so mass is conserved pair by pair; x . gradbar W < 0
// makes the heavier particle give mass to the lighter (a diffusion of mass).
//
// The exchanged mass phi_ij = Q_ij m_ij must carry momentum and energy. Form "conservative"
// (the default, docs/decisions.md) lets it carry what the donor has, the donor's velocity and
// specific total energy (donor-cell upwinding): the donor keeps its v and u, the receiver
// (phi_ij > 0 for i) mixes in what it gets,
//   m_i dv_i/dt = sum_{j: phi_ij > 0} phi_ij (v_j - v_i)
//   m_i du_i/dt = sum_{j: phi_ij > 0} phi_ij [ u_j - u_i + |v_i - v_j|^2 / 2 ]
// This conserves mass, momentum and total energy exactly, does not depend on the frame, and
// keeps u positive (a receiver's u moves towards the donor's; the |v_ij|^2/2 is the kinetic
// energy the mixing dissipates). Form "paper" is Eqs. (26)-(27) as printed,
//   m_i dv_i/dt = sum_j phi_ij v_j,   m_i du_i/dt = sum_j phi_ij (v_j^2/2 + u_j),
// which also conserves both sums but is not Galilean invariant (it accelerates a uniformly
// moving interface) and takes the receiver's energy out of a donor (a heavy, cold particle
// next to a light, hot one is driven to u < 0). It is kept for comparison.
#include <cmath>

#include "sph/pair_data.hpp"

namespace bsph {

enum class MultimassForm { Conservative, Paper };

template <MultimassForm Form>
struct MultimassCorrection {
  static constexpr bool exchanges_mass = true;
  double eps_psi = 0.1;

  template <int D>
  void pair(const SelfData<D>& s, const PairData<D>& pr, const FieldView<D>& f, Accum<D>& acc) const {
    if (f.no_mass && f.no_mass[pr.j]) return;  // a wall or buffer particle: its mass is not the fluid's to trade
    const double mj = f.m[pr.j];
    if (!may_trade(s.m, mj, pr.vdx)) return;
    const double dm = s.m - mj;
    const double vsig = std::sqrt(std::abs(s.p - f.p[pr.j]) * pr.inv_rhobar);  // Eq. (24)
    if (vsig == 0.0) return;
    const double w = pr.vdx * pr.inv_r;
    const double cbar = 0.5 * (s.c + f.c[pr.j]);
    const double psi = w * w / (pr.vij.squaredNorm() + (eps_psi * vsig) * (eps_psi * vsig) + 1e-6 * cbar * cbar);  // Eq. (25)
    const double Q = psi * (0.5 * (s.m + mj) * pr.inv_rhobar) * vsig * (pr.gbar * pr.r);  // xhat . gradbar W = gbar r
    const double phi = Q * dm;                                                      // Eq. (23): mass into i
    Vec<D> vj;
    for (int d = 0; d < D; ++d) vj[d] = f.v[d][pr.j];
    receive(s, phi, vj, f.u[pr.j], acc);
  }

  // Equal masses trade nothing, nor do receding pairs (Eq. 24).
  bool may_trade(double m_i, double m_j, double vdx) const { return m_i != m_j && vdx < 0.0; }

  // What `phi` of mass into s (out of it when negative) from a partner of velocity v and
  // specific internal energy u brings along in this form. pair() uses it for its own
  // partner; an obstacle's mirror images use it to hand back to their source what they traded
  // (boundaries/image_exchange_return.hpp).
  template <int D>
  void receive(const SelfData<D>& s, double phi, const Vec<D>& v, double u, Accum<D>& acc) const {
    acc.dmdt += phi;
    const double k = phi * s.inv_m;
    if constexpr (Form == MultimassForm::Conservative) {
      if (phi <= 0.0) return;  // s is the donor: its v and u stay as they are
      const Vec<D> dv = v - s.v;
      acc.a += k * dv;
      acc.dudt += k * (u - s.u + 0.5 * dv.squaredNorm());
    } else {
      acc.a += k * v;                                  // Eq. (26)
      acc.dudt += k * (0.5 * v.squaredNorm() + u);     // Eq. (27)
    }
  }
};

}  // namespace bsph
