#pragma once
// The load a rigid mirror wall carries (paper Sec. IV, Tables II-III): the force the fluid
// exerts on it, measured as the momentum the fluid exchanges with the wall's mirror images,
//   F_wall = -n . sum_i m_i (dv_i/dt)|_images,
// the sum over the pair forces (pressure, Eq. 3, and artificial viscosity, Eq. 6) between
// each real particle and the images across that face (n its outward normal). Per unit depth
// in 2D (N/m), per unit area in 1D (Pa). (The multimass correction's mass exchange with an
// image, which carries the donor's momentum, is not counted: it vanishes between particles
// of one mass, and is left out where two materials touch the wall, as when a foam barrier
// is driven onto it.)
//
// Why this and not the pressure sampled at the wall: behind a reflected shock the few
// particles next to a mirror wall carry a start-up error (the "wall heating" of reflected
// shocks: density low, pressure several per cent high) that does not shrink with dx; a
// kernel average at the wall sees it (the Mach 9.4 reflection's p_wall stayed above
// Rankine-Hugoniot at every spacing: docs/validation.md, "Open boundaries and the planar base
// case"), whereas the momentum exchange is what actually stops
// the fluid, and in a state at rest it balances the bulk pressure. It is also exact in
// time: I_w is the momentum the wall has taken from the fluid.
//
// The ambient's share p0 A is taken off with A the wall's area as the particles see it: the
// same sum with the pressure term alone at unit pressure. So a uniform state at rest loads
// the wall with exactly (p - p0) A; A differs from the face's length by the particles'
// quadrature of the pressure integral (docs/validation.md, "Open boundaries and the planar
// base case").
namespace bsph {

struct WallForceProbe {
  int axis = 0;  // the face: axis and side (0 lower, 1 upper)
  int side = 1;
  struct Load {
    double force = 0.0;  // N/m (2D), Pa (1D)
    double area = 0.0;   // m (2D), 1 (1D), as the particles see it
    double above(double p0) const { return force - p0 * area; }
  };
  Load at_half;  // at the last half-step evaluation, t + dt/2
  Load at_full;  // at the last full-step one, t + dt (also at t = 0)

  // From the split of the pair loop (sph/pair_loop.hpp, PairSplit) of one evaluation.
  template <class Masses, class Split>
  Load load(const Masses& m, const Split& a, const Split& unit_p_a, std::size_t n_real) const {
    Load l;
    for (std::size_t i = 0; i < n_real; ++i) {
      l.force += m[i] * a[i];
      l.area += m[i] * unit_p_a[i];
    }
    if (side == 1) {
      l.force = -l.force;
      l.area = -l.area;
    }
    return l;
  }
};

}  // namespace bsph
