#pragma once
// A 1D finite-volume reference solver for the Euler equations with any equation of state: the
// primitive-variable MUSCL-Hancock scheme of Toro, "Riemann Solvers and Numerical Methods for
// Fluid Dynamics", 3rd ed., Sec. 14.4, with the HLLC flux (hllc_flux.hpp). It is second order
// in smooth flow and conserves mass, momentum and energy to round-off (the boundary fluxes are
// accounted for), so the SPH code's 1D runs have a grid solution to be compared with where no
// exact solution exists (wall reflections, inflow, arbitrary materials).
//
// Primitive and Flux are defined in hllc_flux.hpp, included here.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "finite_volume/hllc_flux.hpp"
#include "materials/eos.hpp"

namespace bsph::fv {

struct Face {  // a boundary of the 1D domain
  enum class Kind { Wall, Transmissive, Prescribed } kind = Kind::Transmissive;
  std::function<Primitive(double t)> state;  // Prescribed: the ghost cells' state at time t
  // Prescribed, optional: the state on the face from the prescribed one outside and the
  // grid's inside, for a face whose outside lies on the left (the right face's are passed
  // mirrored); its flux is the face's flux. HLLC's wave-speed estimates are far off across
  // the large, lasting jump between a prescribed state and the grid's (an ambient at rest
  // against gas that flows out at Mach 0.73: p* 28 % high, a compression where the exact
  // solution has a rarefaction), and at a boundary that error does not shrink with the
  // cells; the exact Riemann solution does not have it. Empty, or
  // nothing returned: HLLC, and the step is counted in boundary_fallbacks().
  std::function<std::optional<Primitive>(const Primitive& outside, const Primitive& inside)> face_state;
};

struct Config {
  double x_min = 0.0, x_max = 1.0;
  std::size_t cells = 100;
  const Eos* eos = nullptr;  // one material; not owned, must outlive the solver
  Face left, right;
  double cfl = 0.8;
};

class MusclHancock {
 public:
  // initial: the primitive state at a cell centre x. Throws std::invalid_argument, naming the
  // field, for a bad config (cells < 4, x_max <= x_min, no eos, cfl not in (0, 1], Prescribed
  // without state, no initial function) or an inadmissible initial or prescribed (t = 0) state.
  MusclHancock(const Config& cfg, const std::function<Primitive(double x)>& initial);

  // One step, dt = min(cfl dx / max(|u| + c), t_end - time()), returns dt; the maximum runs over
  // the cells and any prescribed ghost state at the step start (an inflow may be faster than
  // the gas it enters). Returns 0 when time() == t_end; std::invalid_argument if t_end <
  // time(). Throws std::runtime_error naming the cell, x, time and quantity if a cell state
  // becomes non-finite or inadmissible, or naming the face if a prescribed state is; the solver
  // then keeps the state it had before the step.
  double step(double t_end);
  void advance_to(double t_end);  // steps until time() == t_end (exactly: the last step is cut)

  double time() const { return time_; }
  std::size_t steps() const { return steps_; }
  double dx() const { return dx_; }
  std::size_t cells() const { return cells_.size(); }
  double centre(std::size_t i) const;

  Primitive primitive(std::size_t i) const;  // cell average converted to primitive
  double internal_energy(std::size_t i) const;  // specific

  // Piecewise-linear interpolation of the primitive state between cell centres, constant in the
  // half cells next to the faces. Throws std::out_of_range outside [x_min, x_max].
  Primitive at(double x) const;

  double mass() const { return total(&Conserved::rho); }         // sum over cells of rho dx (per unit area)
  double energy() const { return total(&Conserved::energy); }    // sum of rho (e + u^2/2) dx
  double momentum() const { return total(&Conserved::mom); }     // sum of rho u dx

  // The time integral of the flux through each boundary face since t = 0 (positive = in the +x
  // direction), so that mass() - mass(0) == left_total().mass - right_total().mass to round-off.
  const Flux& left_total() const { return left_total_; }
  const Flux& right_total() const { return right_total_; }
  // The flux through the boundary face in the last step (the Godunov flux of the Hancock
  // half-step states): at a wall its momentum component is the wall pressure p*, the others 0.
  const Flux& left_flux() const { return left_flux_; }
  const Flux& right_flux() const { return right_flux_; }
  // Steps at which a face's face_state gave no state and HLLC stood in.
  std::size_t boundary_fallbacks() const { return boundary_fallbacks_; }

 private:
  struct Conserved {
    double rho, mom, energy;
  };

  double total(double Conserved::*q) const;
  double max_signal_speed() const;
  void fill_ghosts(double t_mid);
  void evolve_half_step(double dt);
  void compute_fluxes();
  Flux exact_face_flux(const Face& face, const FaceState& outside, const FaceState& inside);
  void commit(double dt);

  Config cfg_;
  double dx_;
  double time_ = 0.0;
  std::size_t steps_ = 0;

  std::vector<Conserved> u_;      // cell averages, the scheme's unknowns
  std::vector<FaceState> cells_;  // u_ converted, with e and c: the state at time()

  // Per-step scratch, kept to avoid reallocating: the cells with two ghosts each side, the
  // Hancock-evolved face values of cells 1 .. n+2 of that array, the face fluxes and the update.
  std::vector<FaceState> ext_, evolved_left_, evolved_right_;
  std::vector<Flux> fluxes_;
  std::vector<Conserved> next_u_;
  std::vector<FaceState> next_cells_;

  Flux left_total_{0.0, 0.0, 0.0}, right_total_{0.0, 0.0, 0.0};
  Flux left_flux_{0.0, 0.0, 0.0}, right_flux_{0.0, 0.0, 0.0};
  std::size_t boundary_fallbacks_ = 0;
};

}  // namespace bsph::fv
