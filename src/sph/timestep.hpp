#pragma once
// Time-step limits, each reported in summary.json as how often it bound:
//  - CFL, Eq. (35): dt = C min h/(|v| + c);
//  - acceleration (Monaghan 1992): dt = C_a min sqrt(h/|a|), binding where forces are large
//    but velocities still small (the first steps of a shock tube, a wall impact);
//  - energy change: dt = C_u min u/|du/dt| over cooling particles, so that no step can take u
//    through zero (a near-vacuum rarefaction, a strong expansion);
//  - density change: dt = C_n min n/|dn/dt| (and m/|dm/dt| where the multimass correction
//    exchanges mass), so that no step changes a particle's volume or mass by more than the
//    fraction C_n (the h solve starts from the prediction); in an axisymmetric scene also
//    C_n r/|v_r|, the ring's own share of its volume 2 pi r V (a ring driven at the axis
//    would otherwise cross most of its radius in one step, and the hoop work of
//    physics/axisymmetry.hpp take its u below zero);
//  - burn: dt = C t_b over explosive particles not yet burnt (physics/programmed_burn.hpp),
//    so that every particle's burn spans at least 1/C steps (C the CFL number);
//  - dt_max from the scene.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "sph/predictor_corrector.hpp"

namespace bsph {

struct TimestepParams {
  double cfl = 0.25;             // Eq. (35)
  double accel = 0.25;           // acceleration limit factor
  double energy_change = 0.3;    // 0 disables
  double density_change = 0.3;   // 0 disables
  double dt_max = std::numeric_limits<double>::infinity();
  bool rings = false;            // axisymmetric: x is the radius
};

enum class DtLimit { Cfl, Acceleration, EnergyChange, DensityChange, Burn, Maximum };
inline constexpr int dt_limit_count = 6;
inline constexpr const char* dt_limit_names[dt_limit_count] = {"cfl",           "acceleration", "energy_change",
                                                               "density_change", "burn",         "dt_max"};

struct TimestepChoice {
  double dt;
  DtLimit limit;
  std::size_t particle;  // where the binding limit was found
};

// Offers offer(limit, dt) every limit at particle i (dt_max excepted).
template <int D, class Offer>
void timestep_limits(const Particles<D>& P, const Derivatives<D>& f, const TimestepParams& prm, std::size_t i,
                     Offer&& offer) {
  double v2 = 0.0, a2 = 0.0;
  for (int d = 0; d < D; ++d) {
    v2 += P.v[d][i] * P.v[d][i];
    a2 += f.a[d][i] * f.a[d][i];
  }
  offer(DtLimit::Cfl, prm.cfl * P.h[i] / (std::sqrt(v2) + P.c[i]));
  if (a2 > 0.0) offer(DtLimit::Acceleration, prm.accel * std::sqrt(P.h[i] / std::sqrt(a2)));
  if (prm.energy_change > 0.0 && f.dudt[i] < 0.0) offer(DtLimit::EnergyChange, prm.energy_change * P.u[i] / -f.dudt[i]);
  if (prm.density_change > 0.0 && P.dndt[i] != 0.0)
    offer(DtLimit::DensityChange, prm.density_change * P.n[i] / std::abs(P.dndt[i]));
  // rho = m n: an exchange of mass (multimass correction) changes density too.
  if (prm.density_change > 0.0 && !f.dmdt.empty() && f.dmdt[i] != 0.0)
    offer(DtLimit::DensityChange, prm.density_change * P.m[i] / std::abs(f.dmdt[i]));
  if (prm.rings && prm.density_change > 0.0 && P.v[0][i] != 0.0)
    offer(DtLimit::DensityChange, prm.density_change * P.x[0][i] / std::abs(P.v[0][i]));
  // Before it is lit a charge holds no pressure and no sound speed: without this limit the
  // step could jump the first particles' burn from 0 to 1.
  if (!P.burn_fraction.empty() && P.burn_fraction[i] < 1.0) offer(DtLimit::Burn, prm.cfl * P.burn_time[i]);
}

// The one step every particle can take (the global time step).
template <int D>
TimestepChoice choose_timestep(const Particles<D>& P, const Derivatives<D>& f, const TimestepParams& prm) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, dt_limit_count> best;
  best.fill(inf);
  std::array<std::size_t, dt_limit_count> at{};
  auto offer = [&](DtLimit l, double t, std::size_t i) {
    if (t < best[static_cast<int>(l)]) {
      best[static_cast<int>(l)] = t;
      at[static_cast<int>(l)] = i;
    }
  };
  for (std::size_t i = 0; i < P.n_real; ++i)
    timestep_limits(P, f, prm, i, [&](DtLimit l, double t) { offer(l, t, i); });
  offer(DtLimit::Maximum, prm.dt_max, 0);
  const auto k = static_cast<std::size_t>(std::min_element(best.begin(), best.end()) - best.begin());
  return {best[k], static_cast<DtLimit>(k), at[k]};
}

// The step particle i can take by its own limits (individual time steps).
template <int D>
double particle_timestep(const Particles<D>& P, const Derivatives<D>& f, const TimestepParams& prm, std::size_t i) {
  double dt = prm.dt_max;
  timestep_limits(P, f, prm, i, [&](DtLimit, double t) { dt = std::min(dt, t); });
  return dt;
}

}  // namespace bsph
