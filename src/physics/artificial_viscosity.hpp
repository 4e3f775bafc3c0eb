#pragma once
// Artificial viscosity, Eqs. (6)-(7) (Monaghan 1997 signal-velocity form, beta = 2 after
// Price 2008), with its heating, the first term of Eq. (8). Acts on approaching pairs only.
//   dv_i/dt += sum_j (m_j/rhobar) alphabar v_sig (v_ij . xhat) gradbar W
//   du_i/dt += sum_j (m_j/rhobar) (-1/2 alphabar v_sig (v_ij . xhat)^2) xhat . gradbar W
// Both are antisymmetric in (i, j) and together conserve sum m (u + v^2/2) exactly.
#include <cstdint>

#include "physics/dissipation_coefficient.hpp"
#include "sph/pair_data.hpp"

namespace bsph {

template <class Alpha>
struct ArtificialViscosity {
  Alpha alpha;
  double beta = 2.0;

  template <int D>
  void pair(const SelfData<D>& s, const PairData<D>& pr, const FieldView<D>& f, Accum<D>& acc) const {
    if (pr.vdx >= 0.0) return;
    const double w = pr.vdx * pr.inv_r;  // v_ij . xhat < 0
    const double vsig = 0.5 * (s.c + f.c[pr.j] - beta * w);  // Eq. (7)
    const double k = f.m[pr.j] * pr.inv_rhobar * alpha.pair_mean(s.i, pr.j, f) * vsig;
    acc.a += (k * w * pr.gbar) * pr.dx;                  // Eq. (6)
    acc.dudt -= 0.5 * k * w * w * (pr.gbar * pr.r);      // Eq. (8), first term; xhat . dx = r
  }
};

}  // namespace bsph
