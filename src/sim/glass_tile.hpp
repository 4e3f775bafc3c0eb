#pragma once
// A glass: particles in a periodic rectangle placed so that every one has the same kernel
// density, with no lattice direction. A square lattice is exact for the kernel sums only
// while it stays square; once a flow stretches it along one axis, the sums are biased
// (docs/decisions.md, "Lattice start and few neighbours"). A glass carries no such axis.
// SWIFT's and Gadget's 2D test problems start from glass files made the same way.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bsph {

struct GlassTile {
  std::array<double, 2> size{};             // periodic rectangle, m
  std::array<int, 2> cells{};               // the lattice it was relaxed from: its mean spacing
  std::vector<std::array<double, 2>> x;     // positions in [0, size)
  int iterations = 0;                       // relaxation sweeps taken
  double density_spread = 0.0;              // max |n_i / mean(n) - 1| at the end
};

// cells[0] x cells[1] particles in a `size` rectangle (the mean spacing of that lattice),
// placed at random (splitmix64 from `seed`: the same tile on every platform and thread
// count), relaxed by particle shifting (Lind et al. 2012, J. Comput. Phys. 231: dx_i = -D h^2 grad C_i,
// C_i = V sum_j W_ij) with the Wendland C6 kernel at h = eta sqrt(V), V = area / count, until
// the kernel density varies by less than `spread_target` or `max_iterations` pass.
GlassTile make_glass_tile(std::array<double, 2> size, std::array<int, 2> cells, double eta, std::uint64_t seed,
                          double spread_target = 3e-3, int max_iterations = 400);

}  // namespace bsph
