#pragma once
// The HLLC approximate Riemann solver of Toro, Spruce & Speares (1994), as in Toro, "Riemann
// Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., Sec. 10.4, for the 1D Euler
// equations with any equation of state. Nothing below depends on the EOS: the star states
// follow from the Rankine-Hugoniot conditions across the three waves alone, so the caller
// supplies each side's internal energy and sound speed (its own EOS evaluated), and the flux
// stays a small header function that the finite-volume scheme inlines at every face.
#include <algorithm>

namespace bsph::fv {

struct Primitive {
  double rho, u, p;
};

struct Flux {  // per unit area and time
  double mass, momentum, energy;
};

// A side of a face: the primitive state together with what the EOS says about it.
struct FaceState {
  double rho, u, p;
  double e;  // specific internal energy
  double c;  // sound speed
};

namespace hllc_detail {

inline double total_energy(const FaceState& s) { return s.rho * (s.e + 0.5 * s.u * s.u); }

inline Flux physical_flux(const FaceState& s) {
  const double m = s.rho * s.u;
  return {m, m * s.u + s.p, s.u * (total_energy(s) + s.p)};
}

// F*_K = F_K + S_K (U*_K - U_K), Toro (10.38), with U*_K from Toro (10.39). The energy of (10.39)
// comes from the jump conditions, not the EOS, so it holds for any material.
inline Flux star_flux(const FaceState& s, double s_k, double s_star) {
  const double flux_mass = s.rho * (s_k - s.u);  // the mass flux through the K wave
  const double rho_star = flux_mass / (s_k - s_star);
  const double energy_star =
      rho_star * (total_energy(s) / s.rho + (s_star - s.u) * (s_star + s.p / flux_mass));
  const Flux f = physical_flux(s);
  return {f.mass + s_k * (rho_star - s.rho), f.momentum + s_k * (rho_star * s_star - s.rho * s.u),
          f.energy + s_k * (energy_star - total_energy(s))};
}

}  // namespace hllc_detail

// The HLLC flux, Toro (10.26), through a face with state l on its left and r on its right.
//
// Wave speeds: the direct estimate of Davis, Toro Sec. 10.5.1,
//   S_L = min(u_L - c_L, u_R - c_R),   S_R = max(u_L + c_L, u_R + c_R),
// not the pressure-based ones of Sec. 10.5.2: those need the EOS inside the solver (a star
// pressure estimate and a shock Hugoniot), and this one needs only the two sound speeds the
// caller already has. It also keeps the solver symmetric, so that a wall's mirrored pair
// (rho, u, p | rho, -u, p) gives S_L = -S_R and S* = 0 exactly.
inline Flux hllc_flux(const FaceState& l, const FaceState& r) {
  using namespace hllc_detail;
  const double s_l = std::min(l.u - l.c, r.u - r.c);
  const double s_r = std::max(l.u + l.c, r.u + r.c);
  if (0.0 <= s_l) return physical_flux(l);
  if (s_r <= 0.0) return physical_flux(r);
  // Toro (10.37)
  const double s_star = (r.p - l.p + l.rho * l.u * (s_l - l.u) - r.rho * r.u * (s_r - r.u)) /
                        (l.rho * (s_l - l.u) - r.rho * (s_r - r.u));
  return 0.0 <= s_star ? star_flux(l, s_l, s_star) : star_flux(r, s_r, s_star);
}

}  // namespace bsph::fv
