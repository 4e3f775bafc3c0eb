#pragma once
// Particles from the scene's regions: each region fills its box with a square lattice, at the
// scene's shared spacing (the paper's equal-spacing, unequal-mass set-up) or at its own
// (equal-mass set-ups). Regions are painted in order: where boxes overlap, the later wins.
#include <string>
#include <vector>

#include "boundaries/wall_geometry.hpp"
#include "materials/material_table.hpp"
#include "sim/scene.hpp"
#include "sph/particles.hpp"

namespace bsph {

struct LatticeNote {
  std::size_t region;
  std::vector<double> spacing;  // per axis, after fitting a whole number of cells
  std::size_t particles;
};

// `obstacles` (2D): the lattice cells they cover get no particle.
template <int D>
Particles<D> build_particles(const Scene& scene, const MaterialTable& materials, std::vector<LatticeNote>* notes,
                             const WallGeometry* obstacles = nullptr);

// The state the scene's regions give a point (the last region whose box holds it): what an
// obstacle's wall particles carry before the fluid reaches them.
struct PointState {
  double rho = 0.0, p = 0.0, u = 0.0, c = 0.0;
  std::int32_t material = 0;
  bool found = false;
};
PointState region_state_at(const Scene& scene, const MaterialTable& materials, const std::vector<double>& x);

// Adds an energy deposit's internal energy to the particles within its radius; returns how
// many received some.
template <int D>
std::size_t deposit_energy(Particles<D>& P, const EnergyDepositSpec& dep);

extern template Particles<1> build_particles<1>(const Scene&, const MaterialTable&, std::vector<LatticeNote>*,
                                                const WallGeometry*);
extern template Particles<2> build_particles<2>(const Scene&, const MaterialTable&, std::vector<LatticeNote>*,
                                                const WallGeometry*);

}  // namespace bsph
