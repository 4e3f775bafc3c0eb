#pragma once
// Pressure force and work of the number-density grad-h formulation (Hopkins 2013; Saitoh &
// Makino 2013), the paper's Eqs. (3)-(4), with Eq. (4)'s kernel read as W(r_ij, h_i) and its
// Omega as Omega_i:
//   dv_i/dt = -(1/m_i) sum_j [ p_j V_j^2/Omega_j grad_i W(h_j) + p_i V_i^2/Omega_i grad_i W(h_i) ]
//   du_i/dt =  (p_i V_i^2/(m_i Omega_i)) sum_j v_ij . grad_i W(h_i)
// The pair force is antisymmetric, so momentum is conserved to round-off, and the work term
// is exactly the one that makes sum m (u + v^2/2) constant in time.
#include "sph/pair_data.hpp"

namespace bsph {

struct PressureForce {
  template <int D>
  void pair(const SelfData<D>& s, const PairData<D>& pr, const FieldView<D>& f, Accum<D>& acc) const {
    acc.a -= (s.inv_m * (f.pv2o[pr.j] * pr.gj + s.pv2o * pr.gi)) * pr.dx;
    const double vgw = pr.gi * pr.vdx;
    acc.vgradw += vgw;
    acc.dudt += s.pv2o * s.inv_m * vgw;
  }
};

}  // namespace bsph
