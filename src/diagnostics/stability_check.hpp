#pragma once
// A scan of the evolved fields for states no later stage can recover from: a NaN or Inf in
// position, velocity or internal energy, or a non-positive density.
#include <cmath>
#include <optional>
#include <string>

#include "sph/particle_fault.hpp"
#include "sph/particles.hpp"

namespace bsph {

template <int D>
std::optional<ParticleFault> scan_for_faults(const Particles<D>& P) {
  auto bad = [&](std::size_t i) -> const char* {
    for (int d = 0; d < D; ++d) {
      if (!std::isfinite(P.x[d][i])) return "position";
      if (!std::isfinite(P.v[d][i])) return "velocity";
    }
    if (!std::isfinite(P.u[i])) return "internal energy";
    if (!(P.rho[i] > 0.0) || !std::isfinite(P.rho[i])) return "density";
    return nullptr;
  };
  std::optional<ParticleFault> fault;
  for (std::size_t i = 0; i < P.n_real; ++i) {
    const char* what = bad(i);
    if (!what) continue;
    if (!fault) {
      const bool not_finite = std::string(what) != "density" || !std::isfinite(P.rho[i]);
      fault = ParticleFault{i, what, not_finite ? "not finite" : "not positive", {}};
    } else {
      fault->others.push_back(i);
    }
  }
  return fault;
}

}  // namespace bsph
