#pragma once
// The force loop: for every real particle i, the sum over all j with r_ij < 2 max(h_i, h_j) of
// the terms a scene has assembled (physics/). Terms are template arguments, so a term the
// scene does not use is not compiled into its loop at all. Each i gathers its own sums (no
// scattered writes), so the loop needs no locks and gives the same bits on any thread count.
//
// A term is a struct with
//   void pair(const SelfData&, const PairData&, const FieldView&, Accum&) const;
// and, when it gathers more than a and du/dt (a gradient estimate, say), a `Local` type with
//   void pair(const SelfData&, const PairData&, const FieldView&, Accum&, Local&) const;
//   void finish(const SelfData&, const Local&) const;   // once per i, after its sums
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

#include "sph/cell_grid.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"
#include "sph/vec.hpp"
#include "sph/wide_neighbours.hpp"

namespace bsph {

// What a term may read of particle i, loaded once per i.
template <int D>
struct SelfData {
  std::uint32_t i;
  Vec<D> v;
  double h, m, inv_m, rho, u, p, c, n;
  double pv2o;  // p V^2 / Omega, the Eq. (3) coefficient
  double ih;    // 1/h
  double wn;    // sigma h^-D: W(r, h) = wn f(r/h)
};

// One interacting pair (i, j), geometry and kernel gradients computed once for all terms.
template <int D>
struct PairData {
  std::uint32_t j;
  Vec<D> dx;    // x_i - x_j
  double r;     // |dx|
  double inv_r;
  Vec<D> vij;   // v_i - v_j
  double vdx;   // v_ij . dx
  double gi;    // grad_i W(r, h_i) = gi dx
  double gj;    // grad_i W(r, h_j) = gj dx
  double gbar;  // mean of the two: grad-bar W = gbar dx (Eqs. 6, 8)
};

// Sums a term adds into for particle i.
template <int D>
struct Accum {
  Vec<D> a = Vec<D>::Zero();  // dv_i/dt
  double dudt = 0.0;          // du_i/dt
  double vgradw = 0.0;        // sum_j v_ij . grad_i W(h_i): Omega_i dn_i/dt
  double dmdt = 0.0;          // dm_i/dt, for terms that exchange mass (multimass correction)
};

// Per-particle values precomputed once per evaluation for the pair loop (ghosts included),
// so that no pair pays a division for them.
struct PairCache {
  std::vector<double> pv2o;  // p V^2 / Omega, the Eq. (3) coefficient
  std::vector<double> ih;    // 1/h
  std::vector<double> gn;    // sigma h^-(D+2): grad W(h) = gn f'(q)/q dx
  std::vector<double> wn;    // sigma h^-D
};

// Read-only views of the fields a pair may need of j, as plain pointers: loads through them
// stay cheap in the hot loop (no reloading of vector internals). Optional fields are null
// when the scene does not allocate them.
template <int D>
struct FieldView {
  std::array<const double*, D> v;
  const double *m, *rho, *u, *p, *c, *n, *pv2o;
  const double *alpha, *kappa, *divv;
  // Entries that trade no mass (null when there are none): obstacles' wall and virtual
  // particles carry an extrapolated state, open faces' buffer particles a prescribed one;
  // terms that exchange mass skip them.
  const std::uint8_t* solid = nullptr;
};

// How much each neighbour counts in the sums: nu[j] fluid particles (null: 1 for all). The
// wall particles of obstacles stand for the fluid they mirror (boundaries/skew_gradient_walls.hpp).
struct NeighbourWeights {
  const double* nu = nullptr;
  const std::uint8_t* solid = nullptr;
};

template <class K, int D>
void fill_pair_cache(const Particles<D>& P, PairCache& c) {
  const std::size_t n = P.size();
  c.pv2o.resize(n);
  c.ih.resize(n);
  c.gn.resize(n);
  c.wn.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const KernelAt<K, D> k(P.h[i]);
    c.pv2o[i] = P.p[i] / (P.n[i] * P.n[i] * P.omega[i]);
    c.ih[i] = k.ih;
    c.gn[i] = k.gn;
    c.wn[i] = k.wn;
  }
}

// Optionally, the part of each real particle's dv/dt along `axis` that comes from the
// entries j with mask[j] = 1 (a wall's mirror images: the force that wall exerts,
// diagnostics/wall_force_probe.hpp), and what the pressure term of Eq. (3) alone would give
// there at unit pressure (the wall's area as the particles see it). Off (mask null) in
// scenes that do not measure it.
struct PairSplit {
  const std::uint8_t* mask = nullptr;
  int axis = 0;
  double* a = nullptr;         // per real particle
  double* unit_p_a = nullptr;  // per real particle
};

template <class T>
concept TermWithLocal = requires { typename T::Local; };

// Whether any term of a loop changes particle masses (then the loop stores dm/dt).
template <class T>
constexpr bool exchanges_mass() {
  if constexpr (requires { T::exchanges_mass; })
    return T::exchanges_mass;
  else
    return false;
}

namespace detail {
template <class T>
struct LocalOf {
  struct type {};
};
template <TermWithLocal T>
struct LocalOf<T> {
  using type = typename T::Local;
};

template <int D, class T, class L>
inline void term_pair(const T& t, const SelfData<D>& s, const PairData<D>& p, const FieldView<D>& f, Accum<D>& a,
                      L& local) {
  if constexpr (TermWithLocal<T>)
    t.pair(s, p, f, a, local);
  else
    t.pair(s, p, f, a);
}

template <int D, class T, class L>
inline void term_finish(const T& t, const SelfData<D>& s, const L& local) {
  if constexpr (TermWithLocal<T>) t.finish(s, local);
}
}  // namespace detail

template <int D>
FieldView<D> field_view(const Particles<D>& P, const PairCache& cache, const std::uint8_t* solid = nullptr) {
  auto opt = [](const std::vector<double>& f) { return f.empty() ? nullptr : f.data(); };
  FieldView<D> view{{}, P.m.data(), P.rho.data(), P.u.data(), P.p.data(), P.c.data(), P.n.data(),
                    cache.pv2o.data(), opt(P.alpha), opt(P.kappa), opt(P.divv), solid};
  for (int d = 0; d < D; ++d) view.v[d] = P.v[d].data();
  return view;
}

// Particle i as the pair terms read it.
template <int D>
inline SelfData<D> self_data(const Particles<D>& P, const PairCache& cache, std::size_t i) {
  SelfData<D> s;
  s.i = static_cast<std::uint32_t>(i);
  for (int d = 0; d < D; ++d) s.v[d] = P.v[d][i];
  s.h = P.h[i];
  s.m = P.m[i];
  s.inv_m = 1.0 / s.m;
  s.rho = P.rho[i];
  s.u = P.u[i];
  s.p = P.p[i];
  s.c = P.c[i];
  s.n = P.n[i];
  s.pv2o = cache.pv2o[i];
  s.ih = cache.ih[i];
  s.wn = cache.wn[i];
  return s;
}

// The pair (i, j) at separation dx = x_i - x_j (r2 = |dx|^2 > 0), j's velocity from the view.
template <class K, int D>
inline PairData<D> pair_data(const SelfData<D>& s, double gn_i, std::uint32_t j, const Vec<D>& dx, double r2,
                             const FieldView<D>& view, const double* gn, const double* ih) {
  PairData<D> pr;
  pr.j = j;
  pr.dx = dx;
  pr.r = std::sqrt(r2);
  pr.inv_r = 1.0 / pr.r;
  for (int d = 0; d < D; ++d) pr.vij[d] = s.v[d] - view.v[d][j];
  pr.vdx = pr.vij.dot(dx);
  // df_over_q vanishes beyond the support, so no range test is needed here.
  pr.gi = gn_i * K::df_over_q(pr.r * s.ih);
  pr.gj = gn[j] * K::df_over_q(pr.r * ih[j]);
  pr.gbar = 0.5 * (pr.gi + pr.gj);
  return pr;
}

template <int D, class K, class... Terms>
struct PairLoop {
  // Evaluates dv/dt and du/dt of the real particles into a, dudt; stores dn/dt into P.dndt.
  // Each i sweeps the grid out to support max(h_i, h_cap); the wide neighbours (h_j > h_cap)
  // that reach i from further away come from `wide`.
  static constexpr bool with_mass = (exchanges_mass<Terms>() || ...);

  static void run(Particles<D>& P, const CellGrid<D>& grid, const PairCache& cache, const WideNeighbours& wide,
                  std::array<std::vector<double>, D>& a, std::vector<double>& dudt, std::vector<double>& dmdt,
                  const std::tuple<Terms...>& terms, const PairSplit& split = {}, const NeighbourWeights& weights = {}) {
    // Weighted neighbours (obstacles) get their own loop: scenes without them pay nothing per pair.
    if (weights.nu)
      run_impl<true>(P, grid, cache, wide, a, dudt, dmdt, terms, split, weights);
    else
      run_impl<false>(P, grid, cache, wide, a, dudt, dmdt, terms, split, weights);
  }

 private:
  template <bool Weighted>
  static void run_impl(Particles<D>& P, const CellGrid<D>& grid, const PairCache& cache, const WideNeighbours& wide,
                       std::array<std::vector<double>, D>& a, std::vector<double>& dudt, std::vector<double>& dmdt,
                       const std::tuple<Terms...>& terms, const PairSplit& split, const NeighbourWeights& weights) {
    const double* __restrict ih = cache.ih.data();
    const double* __restrict gn = cache.gn.data();
    const double* __restrict hh = P.h.data();
    const FieldView<D> view = field_view(P, cache, weights.solid);
    const double* __restrict nu = weights.nu;
    const Particles<D>& Q = P;
    constexpr auto all = std::index_sequence_for<Terms...>{};
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < Q.n_real; ++i) {
      const SelfData<D> s = self_data(Q, cache, i);
      Vec<D> xi;
      for (int d = 0; d < D; ++d) xi[d] = Q.x[d][i];
      const double gn_i = gn[i];
      const double reach_i2 = (K::support * s.h) * (K::support * s.h);
      Accum<D> acc;
      double split_a = 0.0, split_unit = 0.0;
      const double unit_i = split.mask ? 1.0 / (s.n * s.n * Q.omega[i]) : 0.0;  // V^2 / Omega at p = 1
      std::tuple<typename detail::LocalOf<Terms>::type...> locals{};
      auto visit = [&](std::uint32_t j, const Vec<D>& dx, double r2) {
        if (j == i || r2 == 0.0) return;
        const double hj = hh[j];
        const double reach_j2 = (K::support * hj) * (K::support * hj);
        if (r2 >= reach_i2 && r2 >= reach_j2) return;
        const PairData<D> pr = pair_data<K>(s, gn_i, j, dx, r2, view, gn, ih);
        const double a_before = acc.a[split.axis];
        bool weighted = false;
        if constexpr (Weighted) weighted = nu[j] != 1.0;
        if (weighted) {
          // A weighted neighbour: its terms count nu_j times (the terms' own locals, gradient
          // estimates of the switches, count it once).
          Accum<D> one;
          [&]<std::size_t... I>(std::index_sequence<I...>) {
            (detail::term_pair(std::get<I>(terms), s, pr, view, one, std::get<I>(locals)), ...);
          }(all);
          acc.a += nu[j] * one.a;
          acc.dudt += nu[j] * one.dudt;
          acc.vgradw += nu[j] * one.vgradw;
          acc.dmdt += nu[j] * one.dmdt;
        } else {
          [&]<std::size_t... I>(std::index_sequence<I...>) {
            (detail::term_pair(std::get<I>(terms), s, pr, view, acc, std::get<I>(locals)), ...);
          }(all);
        }
        if (split.mask && split.mask[j]) {
          split_a += acc.a[split.axis] - a_before;
          const double unit_j = 1.0 / (view.n[j] * view.n[j] * Q.omega[j]);
          split_unit -= s.inv_m * (unit_j * pr.gj + unit_i * pr.gi) * dx[split.axis];
        }
      };
      grid.for_each_within(xi, K::support * std::max(s.h, wide.h_cap()), visit);
      wide.for_each(i, [&](std::uint32_t j) {
        Vec<D> dx;
        double r2 = 0.0;
        for (int d = 0; d < D; ++d) {
          dx[d] = xi[d] - Q.x[d][j];
          r2 += dx[d] * dx[d];
        }
        visit(j, dx, r2);
      });
      [&]<std::size_t... I>(std::index_sequence<I...>) {
        (detail::term_finish(std::get<I>(terms), s, std::get<I>(locals)), ...);
      }(all);
      for (int d = 0; d < D; ++d) a[d][i] = acc.a[d];
      dudt[i] = acc.dudt;
      if constexpr (with_mass) dmdt[i] = acc.dmdt;
      if (split.mask) {
        split.a[i] = split_a;
        split.unit_p_a[i] = split_unit;
      }
      P.dndt[i] = acc.vgradw / Q.omega[i];
    }
  }
};

}  // namespace bsph
