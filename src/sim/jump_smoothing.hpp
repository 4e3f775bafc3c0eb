#pragma once
// The regions' jumps blended over a few spacings (`[resolution] jump_width`): before masses and
// energies are assigned, each particle's density and pressure become the Gaussian average (standard deviation `width` of its own spacings, cut at 3 of them) of the states of
// the particles of its material around it. A sharp jump of a 1000:1 density ratio hands its
// first light particles the heavy side's whole pressure in one kernel width, and they leave
// far faster than the contact (LeBlanc's shock tube, docs/validation.md); blended over about
// one spacing the start-up is gentler, and the late solution converges to the sharp problem's
// as dx -> 0. Particles of other materials and charges are left out of each other's averages:
// their states cannot be mixed by averaging. Velocities stay as the regions give them: blended,
// they made Toro's test 2 (two streams leaving each other) worse. docs/decisions.md,
// "Blending the initial jumps".
#include <array>
#include <cstdint>
#include <vector>

#include "boundaries/box_domain.hpp"
#include "sim/scene.hpp"

namespace bsph {

template <int D>
struct JumpState {
  std::vector<std::array<double, D>> x;
  std::vector<double> volume;        // the particle's lattice cell
  std::vector<std::int32_t> group;   // particles blend only within a group; < 0: never blended
  std::vector<double> rho, p;        // kg/m^3, Pa
};

// Overwrites rho and p with their blended values; a particle whose neighbours all carry
// its own state keeps it bit for bit. Periodic axes blend across their faces.
template <int D>
void smooth_jumps(JumpState<D>& s, const DomainSpec& domain, double width);

extern template void smooth_jumps<1>(JumpState<1>&, const DomainSpec&, double);
extern template void smooth_jumps<2>(JumpState<2>&, const DomainSpec&, double);

}  // namespace bsph
