#pragma once
// Mass a real particle trades with an obstacle's mirror image goes back to the real the image
// reflects, so the multimass correction (Eqs. 23-27) conserves mass next to obstacles too.
//
// Why: the pair sums let a real i trade mass with the image k of a real j, and no image gives
// its share back. On a flat face this balances by symmetry (j trades the opposite amount with
// i's image), as at the box's mirror walls; on a polygon it does not (nearest-point images,
// images dropped beyond thin tips, the two faces of a wedge overlapping), and the foam + trap
// runs lost ~12 % of their mass in 2 ms (docs/decisions.md, "Mass at obstacle images").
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
#include <cstdint>
#include <vector>

#include <omp.h>

#include "boundaries/obstacle_mirrors.hpp"
#include "sph/cell_grid.hpp"
#include "sph/kernel.hpp"
#include "sph/pair_loop.hpp"

namespace bsph {

class ImageExchangeReturn {
 public:
  // f.a, dudt, dmdt hold the pair sums of the reals; `box_sources` are the box ghosts' sources
  // (a periodic copy of an image counts as that image). `term` is the mass-exchanging term.
  template <class K, class Term>
  void apply(const Particles<2>& P, const CellGrid<2>& grid, const PairCache& cache, const ObstacleMirrors& mirrors,
             const std::vector<std::uint32_t>& box_sources, const Term& term, std::array<std::vector<double>, 2>& a,
             std::vector<double>& dudt, std::vector<double>& dmdt) {
    const std::size_t n = P.n_real, total = P.size(), m0 = mirrors.first(), m1 = m0 + mirrors.count();
    double hmax = 0.0;
    for (std::size_t i = 0; i < n; ++i) hmax = std::max(hmax, P.h[i]);
    const FieldView<2> view = field_view(P, cache);
    const double* gn = cache.gn.data();
    const double* ih = cache.ih.data();
    const int threads = omp_get_max_threads();
    parts_.resize(threads);
#pragma omp parallel
    {
      std::vector<Share>& out = parts_[omp_get_thread_num()];
      out.clear();
      // Static chunks in thread order: concatenated, the shares come in entry order.
#pragma omp for schedule(static)
      for (std::size_t e = n; e < total; ++e) {
        const std::size_t via = e < m0 || e >= m1 ? box_sources[e - n] : e;  // a box copy: its source
        if (via < m0 || via >= m1) continue;                                   // not an obstacle image
        const std::size_t k = via - m0;
        const std::uint32_t j = mirrors.source(k);
        const SelfData<2> sj = self_data(P, cache, j);
        const Vec<2> xe(P.x[0][e], P.x[1][e]);
        grid.for_each_within(xe, K::support * std::max(P.h[e], hmax), [&](std::uint32_t i, const Vec<2>& d_ei, double r2) {
          if (i >= n || r2 == 0.0) return;
          const double reach = K::support * std::max(P.h[i], P.h[e]);
          if (r2 >= reach * reach) return;
          // The pair as i's sum saw it.
          const SelfData<2> si = self_data(P, cache, i);
          const PairData<2> pr = pair_data<K>(si, gn[i], static_cast<std::uint32_t>(e), Vec<2>(-d_ei), r2, view, gn, ih);
          Accum<2> own;
          term.pair(si, pr, view, own);
          if (own.dmdt == 0.0) return;
          // j's side: -phi/2 from i seen across the face.
          Accum<2> back;
          const Vec<2> vi = mirrors.image_velocity(k, si.v);
          term.receive(sj, -0.5 * own.dmdt, vi, si.u, back);
          out.push_back({static_cast<std::uint32_t>(i), j, -0.5 * own.a, -0.5 * own.dudt, -0.5 * own.dmdt, back.a,
                         back.dudt, back.dmdt});
        });
      }
    }
    for (const auto& part : parts_)
      for (const Share& s : part) {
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

 private:
  struct Share {
    std::uint32_t i, j;
    Vec<2> ai;
    double dudti, dmdti;
    Vec<2> aj;
    double dudtj, dmdtj;
  };
  std::vector<std::vector<Share>> parts_;  // per thread, kept between evaluations
};

}  // namespace bsph
