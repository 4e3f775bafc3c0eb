#pragma once
// Mass a real particle trades with an obstacle's mirror image goes back to the real the image
// reflects, so the multimass correction (Eqs. 23-27) conserves mass next to obstacles too.
//
// Why: the pair sums let a real i trade mass with the image k of a real j, and no image gives
// its share back. On a flat face this balances by symmetry (j trades the opposite amount with
// i's image), as at the box's mirror walls; on a polygon it does not (nearest-point images,
// images dropped beyond thin tips, the two faces of a wedge overlapping), and the foam + trap
// runs lost mass (docs/validation.md, "Obstacles: geometry tool, mirror-image surfaces,
// skew-gradient walls").
//
// What: each real-image pair (i, k of j) is made antisymmetric. i keeps half of what the pair
// sum gave it (phi into i, and what that brings along), and j receives -phi/2 from a partner
// with i's state seen across the face (velocity reflected as the image's is, the same map,
// so the same speed: total energy is exchanged exactly). On a flat face i's own half plus the
// half handed back from j's pair with i's image add up to what the pair sum gave before; in
// general mass is conserved to round-off. The momentum that crosses is not (it is the wall's).
//
// Cost: one neighbour sweep per image, only in scenes with the multimass correction and mirror
// obstacles. Results are applied in image order, so they do not depend on the thread count.
#include <array>
#include <vector>

#include "boundaries/ghost_table.hpp"
#include "sph/cell_grid.hpp"
#include "sph/mass_trades.hpp"
#include "sph/pair_data.hpp"
#include "sph/particles.hpp"
#include "sph/wide_neighbours.hpp"

namespace bsph {

class ObstacleMirrors;

class ImageExchangeReturn {
 public:
  // a, dudt, dmdt hold the pair sums of the reals; `reach` how far each image's sweep must
  // look; `ghosts` says which entry each ghost carries (a periodic copy of an image counts as
  // that image); `trades` is the scene's mass-exchanging term.
  void apply(const Particles<2>& P, const CellGrid<2>& grid, const WideNeighbours& reach, const PairCache& cache,
             const ObstacleMirrors& mirrors, const GhostTable& ghosts, const MassTrades<2>& trades,
             std::array<std::vector<double>, 2>& a, std::vector<double>& dudt, std::vector<double>& dmdt);

 private:
  std::vector<std::vector<ImageShare<2>>> parts_;  // per thread, kept between evaluations
};

}  // namespace bsph
