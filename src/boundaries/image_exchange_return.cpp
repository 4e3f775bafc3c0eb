#include "boundaries/image_exchange_return.hpp"

#include <algorithm>

#include <omp.h>

#include "boundaries/obstacle_mirrors.hpp"

namespace bsph {

void ImageExchangeReturn::apply(const Particles<2>& P, const CellGrid<2>& grid, const WideNeighbours& reach,
                                const PairCache& cache, const ObstacleMirrors& mirrors, const GhostTable& ghosts,
                                const MassTrades<2>& trades, std::array<std::vector<double>, 2>& a,
                                std::vector<double>& dudt, std::vector<double>& dmdt) {
  const std::size_t n = P.n_real, total = P.size(), m0 = mirrors.first(), m1 = m0 + mirrors.count();
  // Each image looks out to the largest h of the reals that can reach it: its local reach,
  // or, when some particle is wider than the reach's cap, the largest h of all.
  double hmax = 0.0;
  if (reach.any_wide())
    for (std::size_t i = 0; i < n; ++i) hmax = std::max(hmax, P.h[i]);
  const int threads = omp_get_max_threads();
  parts_.resize(threads);
#pragma omp parallel
  {
    std::vector<ImageShare<2>>& out = parts_[omp_get_thread_num()];
    out.clear();
    // Static chunks in thread order: concatenated, the shares come in entry order.
#pragma omp for schedule(static)
    for (std::size_t e = n; e < total; ++e) {
      const std::size_t via = ghosts.origin_of(e);  // a box copy: the image it copies
      if (via < m0 || via >= m1) continue;          // not an obstacle image
      const std::size_t k = via - m0;
      trades.image_shares(P, grid, cache, e, mirrors.source(k), mirrors.reflection(k),
                          reach.any_wide() ? hmax : reach.sweep_h(e), out);
    }
  }
  for (const auto& part : parts_)
    for (const ImageShare<2>& s : part) {
      for (int d = 0; d < 2; ++d) {
        a[d][s.i] += s.ai[d];
        a[d][s.j] += s.aj[d];
      }
      dudt[s.i] += s.dudti;
      dudt[s.j] += s.dudtj;
      dmdt[s.i] += s.dmdti;
      dmdt[s.j] += s.dmdtj;
    }
}

}  // namespace bsph
