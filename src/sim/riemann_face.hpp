#pragma once
// The inflow face's state as a Godunov scheme sees it (docs/decisions.md, "The inflow face"):
// the exact Riemann problem between the prescribed state outside the face (left) and the
// fluid's mean state inside it (right), sampled at x/t = 0 (Toro, "Riemann Solvers and
// Numerical Methods for Fluid Dynamics", Sec. 4.5). Both sides are the inflow's ideal gas.
#include <optional>
#include <stdexcept>

#include "boundaries/inflow_profile.hpp"
#include "diagnostics/riemann_exact.hpp"

namespace bsph {

inline auto riemann_face(double gamma) {
  return [gas = riemann::Gas{gamma, 0.0, 0.0}](const InflowState& out, const InflowState& in) -> std::optional<InflowState> {
    try {
      const riemann::ExactSolver rs({out.rho, out.v, out.p}, gas, {in.rho, in.v, in.p}, gas);
      // A vacuum at the face (the fluid leaves faster than its sound speed can follow)
      // has no state a buffer particle could carry.
      const riemann::State w = rs.sample(0.0);
      if (!(w.rho > 0.0) || !(w.p > 0.0)) return std::nullopt;
      return InflowState{w.rho, w.p, w.u};
    } catch (const std::exception&) {  // an inadmissible mean state, or no convergence
      return std::nullopt;
    }
  };
}

}  // namespace bsph
