#pragma once
// The scene's mass-exchanging pair term (the multimass correction, Eqs. 23-27) as a boundary
// sees it: what it traded between the reals and one ghost that images a real across a
// surface, so that the boundary can hand the ghost's share back to the real it images
// (boundaries/image_exchange_return.hpp). Boundaries are compiled once, not per kernel and
// term, so they reach the term through this interface (physics/image_trades.hpp implements
// it), one call per ghost.
#include <cstdint>
#include <vector>

#include "sph/cell_grid.hpp"
#include "sph/pair_data.hpp"
#include "sph/particles.hpp"
#include "sph/vec.hpp"

namespace bsph {

// How an image's velocity follows from its source's across the surface that makes it: free
// slip reverses the component along the unit normal n, no slip the whole vector. The map is
// its own inverse and keeps the speed.
template <int D>
struct Reflection {
  Vec<D> n;
  bool no_slip = false;
  Vec<D> operator()(const Vec<D>& v) const {
    if (no_slip) return -v;
    return v - 2.0 * v.dot(n) * n;
  }
};

// One real i's pair with an image of the real j: i gives back half of what the pair gave it
// (ai, dudti, dmdti), and j receives what -phi/2 of mass from i seen across the surface
// brings (aj, dudtj, dmdtj).
template <int D>
struct ImageShare {
  std::uint32_t i, j;
  Vec<D> ai;
  double dudti, dmdti;
  Vec<D> aj;
  double dudtj, dmdtj;
};

template <int D>
class MassTrades {
 public:
  virtual ~MassTrades() = default;
  // Appends the shares of ghost e, an image of the real j through `across`, with every real
  // within reach of it (reach_h: at least the h of every real that reaches e, as
  // WideNeighbours::sweep_h), in the grid's order.
  virtual void image_shares(const Particles<D>& P, const CellGrid<D>& grid, const PairCache& cache, std::size_t e,
                            std::uint32_t j, const Reflection<D>& across, double reach_h,
                            std::vector<ImageShare<D>>& out) const = 0;
};

}  // namespace bsph
