#pragma once
// The artificial-conductivity switch of the paper, Eqs. (13)-(15), implemented as written:
//   kappa_loc = kappa_max h^2 A / (h^2 A + eps_kappa v_sig^2),
//   A = max(-R |grad u|^. / sqrt(u), 0),  |grad u|^. = (|grad u|^n - |grad u|^(n-1)) / dt,
// with v_sig,e read as the signal speed v_sig of Eq. (11) (the paper does not define it). kappa jumps up to kappa_loc and otherwise
// relaxes towards it with tau = h / (decay v_sig), integrated exactly over the step.
// R is Cullen & Dehnen's sign-weighted neighbour sum (see the switch probe): -R > 0 where
// most neighbours are being compressed.
#include <algorithm>
#include <cmath>

namespace bsph {

struct ConductivitySwitchParams {
  double kappa_max = 1.0;  // Price (2008) uses 1
  double kappa_min = 0.0;
  double eps = 1.0;        // eps_kappa
  double decay = 0.05;
  bool viscous_limiter = false;
};

// The limiter of SPHENIX's artificial conduction (Borrow et al. 2022, MNRAS 511, 2367): no
// more conductivity than kappa_max (1 - alpha_ngb / alpha_max), alpha_ngb the largest
// viscosity coefficient within the support, so that a shock, where the viscosity switch is
// on, is not also smeared by the conductivity (docs/decisions.md, "The conductivity's viscous
// limiter").
inline double viscous_kappa_limit(double alpha_ngb, double alpha_max, const ConductivitySwitchParams& prm) {
  return prm.kappa_max * std::max(0.0, 1.0 - alpha_ngb / alpha_max);
}

inline double gradient_rate_kappa(double kappa, double h, double gradu_old, double gradu_new, double R, double u,
                                  double vsig, double dt, const ConductivitySwitchParams& prm) {
  const double rate = (gradu_new - gradu_old) / dt;  // Eq. (14), second part
  const double A = u > 0.0 ? std::max(-R * rate / std::sqrt(u), 0.0) : 0.0;  // Eq. (14)
  const double hA = h * h * A, v2 = prm.eps * vsig * vsig;
  const double loc = hA > 0.0 ? prm.kappa_max * hA / (hA + v2) : 0.0;  // Eq. (13)
  double next;
  if (loc >= kappa) {
    next = loc;
  } else {
    const double tau = vsig > 0.0 ? h / (prm.decay * vsig) : INFINITY;  // Eq. (15)
    next = loc + (kappa - loc) * std::exp(-dt / tau);
  }
  return std::clamp(next, prm.kappa_min, prm.kappa_max);
}

}  // namespace bsph
