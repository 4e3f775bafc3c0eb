#pragma once
// Rigid obstacles by the skew-gradient wall boundary treatment (sgWBT, Prasanna Kumar et al.;
// the paper's Sec. II D 2, Eqs. 28-31). The geometry tool places two kinds of particle
// inside each obstacle (docs/wall-file-format.md): *wall* particles half a spacing below the
// surface and *virtual* particles in the layers behind them. Before the pair forces of each
// evaluation:
//   wall particle w:     A_w = sum_f A_j W(r_jw, h_w) / sum_f W(r_jw, h_w)          Eq. (28)
//                        grad A_w = sum_f V_j (A_j - A_nf) grad W^s(R')              Eq. (29)
//                        grad W^s = grad W [1 + erf(lambda.R')]
//                                   + 2 lambda W exp(-(lambda.R')^2) / (h sqrt(pi))  Eq. (30)
//                        with R' = (x_w - x_j)/h_w and lambda = -c n_w (c = 10)
//   virtual particle v:  A_v = A_nw + (x_v - x_nw) . grad A_nw                       Eq. (31)
// for A in (rho, n, p, u, c, v); the velocity is then reflected in the local wall (free
// slip: normal component reversed; no slip: the whole vector). Both kinds then enter the
// fluid's sums like any neighbour. Choices the paper leaves open (docs/decisions.md,
// "Obstacle walls"):
//  - h_w is the nearest fluid particle's h, capped at the wall lattice's eta dx and large
//    enough that this particle lies within 0.8 of the support, so the average follows the
//    fluid's own resolution under compression;
//  - Eqs. (28)-(29) are made exact for linear fields (SkewWallConfig::corrected) and Eq. (31)
//    extrapolates along the wall only (SkewWallConfig::tangential);
//  - the extrapolated values stay within the range of the fluid values seen, widened by
//    three times that range, and above half the smallest positive one;
//  - wall and virtual particles keep h = eta dx (their lattice) and each stands for
//    nu = n dx^D fluid particles in every sum, n its extrapolated number density: the lattice
//    is fixed at dx while the fluid it mirrors may be compressed.
// Status: this does not hold the Mach 9.4 blast (decisions.md has the measurements).
//
// The same lattice as fixed ghost particles (SkewWallConfig::mirror_point; the scene's
// treatment = "fixed_ghosts"): each particle instead takes the fluid at its own mirror point
// (boundaries/mirror_points.hpp, Marrone et al. 2011), velocity reflected, and the h of the
// fluid there, no less than the lattice spacing. That holds both air at rest and the blast
// (docs/decisions.md, "Obstacle walls").
//
// As a boundary: the wall and virtual particles are its ghosts, each weighing nu in the sums
// and trading no mass; after the density stage they take Eqs. (28)-(31) from the fluid, its
// images across the box's faces included.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "boundaries/boundary.hpp"
#include "boundaries/mirror_points.hpp"
#include "boundaries/wall_geometry.hpp"
#include "sph/cell_grid.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"
#include "sph/vec.hpp"

namespace bsph {

struct SkewWallConfig {
  double skew = 10.0;    // c in lambda = -c n (Eq. 30; the paper's value)
  bool no_slip = false;  // the paper's inviscid runs are free-slip
  double eta = 2.0;      // h = eta V^(1/D) of the wall lattice
  // Linear consistency (docs/decisions.md, "Obstacle walls"): the gradient of Eq. (29)
  // multiplied by the inverse of the same sum taken of x (Bonet & Lok 1999), and the average
  // of Eq. (28) moved from its weights' centroid to x_w along it. Both are then exact for a
  // linear field; as printed, a wall particle half a spacing below the surface gets 0.17 of
  // a normal gradient and 0.53 of a tangential one (tests/boundaries). false: as printed.
  bool corrected = true;
  // Eq. (31) along the wall only: the normal part of grad A is dropped, which is the rigid
  // wall's own condition (Eq. 37: dp/dn = drho/dn = du/dn = 0). As printed (false), the
  // fluid's normal gradient is continued into the wall: ahead of an arriving shock that makes
  // the wall's pressure fall where the fluid's rises, and the Mach 9.4 blast then went through
  // the first array's base (docs/decisions.md, "Obstacle walls").
  bool tangential = true;
  KernelType kernel = KernelType::WendlandC6;  // of the fluid's sums, which the walls' average uses too
  // Fixed ghost particles: each particle's state from the fluid at its mirror point instead of
  // Eqs. (28)-(31), with h = the fluid's h there, kept within [dx, eta dx]: below one lattice
  // spacing the lattice no longer samples the kernel (at h >= 0.5 dx the flat-wall reflection
  // was worse; docs/validation.md, "The wall treatments under the blast").
  bool mirror_point = false;
};

// The state a wall or virtual particle carries into the fluid's sums.
template <int D>
struct WallState {
  double rho = 0.0, n = 0.0, p = 0.0, u = 0.0, c = 0.0;
  Vec<D> v = Vec<D>::Zero();
  std::int32_t material = 0;
  void persist(StateArchive& ar) { ar(rho, n, p, u, c, v, material); }
};

template <int D>
class SkewGradientWalls final : public Boundary<D> {  // made for D = 2 only: obstacles are planar (Sec. IV A)
 public:
  // `initial(x)` gives the state of the scene's regions at a point: what a wall particle
  // carries until fluid first comes within its reach.
  template <class Initial>
  SkewGradientWalls(const WallGeometry& g, SkewWallConfig cfg, Initial&& initial);

  std::size_t size() const { return layer_.size(); }
  std::size_t surface_count() const { return surface_.size(); }
  // Where inject() put the particles in the store this evaluation.
  std::size_t first() const { return first_; }
  const WallGeometry& geometry() const { return geom_; }
  // The weight each particle has in the fluid's sums (see the header comment).
  double weight(std::size_t k) const { return state_[k].n * volume_; }

  void add_ghosts(Particles<D>& P, GhostTable& ghosts, const GhostRequest&, EvalReport&) override;
  bool after_density(Particles<D>& P, GhostTable& ghosts, const CellGrid<D>& grid) override;
  bool reads_images() const override { return true; }  // the fluid's images across the box's faces
  void summarize(nlohmann::json& summary, std::vector<std::string>& report) const override;
  // A dry wall particle keeps the state of its last update, so that state carries over.
  void persist(StateArchive& ar) override {
    ar.section("skew-gradient walls");
    ar.expect(layer_.size(), "the number of wall and virtual particles");
    ar(avg_, lo_, hi_, grad_, material_, state_, first_, dry_count_, fluid_);
    if (mirror_) ar(h_);
  }

  // Appends every wall and virtual particle, with the state of the last update, as
  // neighbour-only entries (the periodic faces image them like any particle).
  void inject(Particles<D>& P);

  // Eqs. (28)-(31) from the fluid of this evaluation: `fluid[k]` marks the entries of P that
  // are fluid (reals and their images). Writes the new state into the injected entries.
  template <class K>
  void update(Particles<D>& P, const CellGrid<D>& grid, const std::uint8_t* fluid);
  // The fixed ghosts' state instead (cfg.mirror_point): the fluid at each mirror point.
  template <class K>
  void update_ghosts(Particles<D>& P, const CellGrid<D>& grid, const std::uint8_t* fluid);
  bool fixed_ghosts() const { return mirror_.has_value(); }

  // Wall particles that found no fluid within reach at the last update (they keep their
  // last state).
  std::size_t dry() const { return dry_count_; }

  // For tests and diagnostics: the state particle k carries, and the skew gradient (Eq. 29)
  // of quantity q (0 rho, 1 n, 2 p, 3 u, 4 c, 5.. v) at wall particle s.
  const WallState<D>& state(std::size_t k) const { return state_[k]; }
  const Vec<D>& gradient(std::size_t s, int q) const { return grad_[s][q]; }
  std::uint32_t wall_of(std::size_t k) const { return nearest_[k]; }

 private:
  static constexpr int nq = 5 + D;  // rho, n, p, u, c, v
  using Q = std::array<double, nq>;
  // Particle k's state and h into its entry of the store (where inject() put it).
  void write_state(Particles<D>& P, std::size_t k) const {
    const std::size_t e = first_ + k;
    const WallState<D>& s = state_[k];
    for (int d = 0; d < D; ++d) P.v[d][e] = s.v[d];
    P.n[e] = s.n;
    P.rho[e] = s.rho;
    P.m[e] = s.rho / s.n;
    P.h[e] = h_[k];
    P.p[e] = s.p;
    P.c[e] = s.c;
    P.u[e] = s.u;
    P.material[e] = s.material;
  }
  static Q pack(const WallState<D>& s) {
    Q q{s.rho, s.n, s.p, s.u, s.c};
    for (int d = 0; d < D; ++d) q[5 + d] = s.v[d];
    return q;
  }

  WallGeometry geom_;
  SkewWallConfig cfg_;
  double volume_ = 0.0;  // dx^D: the lattice volume of one particle
  std::array<std::vector<double>, D> x_, n_;
  std::vector<std::int32_t> layer_;
  std::vector<std::uint32_t> surface_;  // the wall (layer 0) particles
  std::vector<std::uint32_t> nearest_;  // per particle: its wall particle (index into surface_)
  std::array<std::vector<double>, D> offset_;  // x - x_nw (minimum image in periodic y)

  // Per wall particle: the average, the skew gradient and the range of the fluid seen.
  std::vector<Q> avg_, lo_, hi_;
  std::vector<std::array<Vec<D>, nq>> grad_;
  std::vector<std::int32_t> material_;
  std::vector<WallState<D>> state_;  // per particle, as injected
  std::vector<double> h_;            // per particle: its h in the fluid's sums
  std::optional<MirrorPoints> mirror_;  // fixed ghosts only
  std::size_t first_ = 0, dry_count_ = 0;
  std::vector<std::uint8_t> fluid_;  // per entry: fluid (a real or an image of one)
};

template <int D>
template <class Initial>
SkewGradientWalls<D>::SkewGradientWalls(const WallGeometry& g, SkewWallConfig cfg, Initial&& initial)
    : geom_(g), cfg_(cfg), volume_(pow_d<D>(g.spacing)) {
  const std::size_t N = g.size();
  for (int d = 0; d < D; ++d) {
    x_[d] = g.x[d];
    n_[d] = g.normal[d];
    offset_[d].assign(N, 0.0);
  }
  layer_ = g.layer;
  for (std::size_t k = 0; k < N; ++k)
    if (layer_[k] == 0) surface_.push_back(static_cast<std::uint32_t>(k));
  // Each particle's wall particle: the nearest one of its own obstacle (brute force once; an
  // obstacle holds a few hundred particles).
  const double period = g.domain_hi[1] - g.domain_lo[1];
  nearest_.assign(N, 0);
  for (std::size_t k = 0; k < N; ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < surface_.size(); ++s) {
      const std::uint32_t w = surface_[s];
      if (g.obstacle[w] != g.obstacle[k]) continue;
      double dx = x_[0][k] - x_[0][w], dy = x_[1][k] - x_[1][w];
      if (g.periodic_y) dy -= period * std::round(dy / period);
      const double r2 = dx * dx + dy * dy;
      if (r2 < best) {
        best = r2;
        nearest_[k] = static_cast<std::uint32_t>(s);
        offset_[0][k] = dx;
        offset_[1][k] = dy;
      }
    }
  }
  if (cfg_.mirror_point) mirror_.emplace(g);
  h_.assign(N, cfg_.eta * g.spacing);
  state_.resize(N);
  for (std::size_t k = 0; k < N; ++k) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = x_[d][k];
    state_[k] = initial(x);
    state_[k].v = Vec<D>::Zero();
  }
  const std::size_t S = surface_.size();
  avg_.resize(S);
  lo_.resize(S);
  hi_.resize(S);
  grad_.assign(S, {});
  material_.resize(S);
  for (std::size_t s = 0; s < S; ++s) {
    avg_[s] = lo_[s] = hi_[s] = pack(state_[surface_[s]]);
    material_[s] = state_[surface_[s]].material;
    for (auto& gq : grad_[s]) gq = Vec<D>::Zero();
  }
}

template <int D>
void SkewGradientWalls<D>::inject(Particles<D>& P) {
  first_ = P.size();
  const std::size_t N = size();
  P.resize(first_ + N);
  for (std::size_t k = 0; k < N; ++k) {
    const std::size_t e = first_ + k;
    for (int d = 0; d < D; ++d) P.x[d][e] = x_[d][k];
    write_state(P, k);
    P.omega[e] = 1.0;
    P.id[e] = -1 - static_cast<std::int64_t>(k);
    P.dndt[e] = 0.0;
    if (!P.alpha.empty()) P.alpha[e] = 0.0;
    if (!P.kappa.empty()) P.kappa[e] = 0.0;
    if (!P.divv.empty()) P.divv[e] = 0.0;
  }
}

template <int D>
template <class K>
void SkewGradientWalls<D>::update(Particles<D>& P, const CellGrid<D>& grid, const std::uint8_t* fluid) {
  const double h_cap = cfg_.eta * geom_.spacing;
  const double two_over_sqrt_pi = 2.0 / std::sqrt(M_PI);
  std::size_t dry = 0;
#pragma omp parallel for schedule(dynamic, 32) reduction(+ : dry)
  for (std::size_t s = 0; s < surface_.size(); ++s) {
    const std::uint32_t w = surface_[s];
    Vec<D> xw, nw;
    for (int d = 0; d < D; ++d) {
      xw[d] = x_[d][w];
      nw[d] = n_[d][w];
    }
    // The nearest fluid particle sets h_w and the reference A_nf of Eq. (29).
    std::uint32_t nf = 0;
    double best = std::numeric_limits<double>::infinity();
    grid.for_each_within(xw, K::support * h_cap, [&](std::uint32_t j, const Vec<D>&, double r2) {
      if (fluid[j] && r2 < best) {
        best = r2;
        nf = j;
      }
    });
    if (best == std::numeric_limits<double>::infinity()) {
      ++dry;
      continue;
    }
    // The nearest fluid particle itself lies well inside the support (at 0.8 of it at most).
    const double hw = std::max(std::min(P.h[nf], h_cap), 1.25 * std::sqrt(best) / K::support);
    const KernelAt<K, D> kw(hw);
    auto fluid_q = [&](std::uint32_t j) {
      Q q{P.rho[j], P.n[j], P.p[j], P.u[j], P.c[j]};
      for (int d = 0; d < D; ++d) q[5 + d] = P.v[d][j];
      return q;
    };
    const Q qnf = fluid_q(nf);
    const Vec<D> lambda = -cfg_.skew * nw;
    Q sum{}, lo, hi;
    lo.fill(std::numeric_limits<double>::infinity());
    hi.fill(-std::numeric_limits<double>::infinity());
    std::array<Vec<D>, nq> grad;
    for (auto& gq : grad) gq = Vec<D>::Zero();
    double wsum = 0.0;
    Vec<D> centroid = Vec<D>::Zero();                  // sum of W (x_j - x_w)
    Eigen::Matrix<double, D, D> M = Eigen::Matrix<double, D, D>::Zero();  // Eq. (29) of x itself
    grid.for_each_within(xw, K::support * hw, [&](std::uint32_t j, const Vec<D>& dx, double r2) {
      if (!fluid[j]) return;
      const double r = std::sqrt(r2);
      const double W = kw.w(r);
      const Q q = fluid_q(j);
      const double lr = lambda.dot(dx) * kw.ih;  // lambda . R'
      // Eq. (30); dx = x_w - x_j, so grad W (with respect to x_w) = grad_factor dx.
      const Vec<D> gs = (kw.grad_factor(r) * (1.0 + std::erf(lr))) * dx +
                        (two_over_sqrt_pi * W * kw.ih * std::exp(-lr * lr)) * lambda;
      const double vol = 1.0 / P.n[j];
      wsum += W;
      centroid -= W * dx;
      Vec<D> xj_nf;
      for (int d = 0; d < D; ++d) xj_nf[d] = P.x[d][j] - P.x[d][nf];
      M += (vol * gs) * xj_nf.transpose();
      for (int a = 0; a < nq; ++a) {
        sum[a] += q[a] * W;                       // Eq. (28)
        grad[a] += (vol * (q[a] - qnf[a])) * gs;  // Eq. (29)
        lo[a] = std::min(lo[a], q[a]);
        hi[a] = std::max(hi[a], q[a]);
      }
    });
    for (int a = 0; a < nq; ++a) avg_[s][a] = sum[a] / wsum;
    if (cfg_.corrected) {
      // grad q = M^-1 sum V (q_j - q_nf) grad W^s is exact for linear q; a wall particle
      // whose fluid neighbours all lie on a line (M singular) keeps Eq. (29) as it is.
      const Eigen::FullPivLU<Eigen::Matrix<double, D, D>> lu(M);
      if (lu.isInvertible() && std::abs(M.determinant()) > 1e-6 * std::pow(M.norm(), D))
        for (int a = 0; a < nq; ++a) grad[a] = lu.solve(grad[a]);
      // The average belongs to the weights' centroid; carry it to x_w.
      const Vec<D> to_wall = -centroid / wsum;
      for (int a = 0; a < nq; ++a) avg_[s][a] += to_wall.dot(grad[a]);
    }
    lo_[s] = lo;
    hi_[s] = hi;
    grad_[s] = grad;
    material_[s] = P.material[nf];
  }
  dry_count_ = dry;

  // Eq. (31) for every particle from its wall particle (a wall particle: its own average),
  // limited to the range of the fluid that wall particle saw, then reflected in the wall.
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < size(); ++k) {
    const std::uint32_t s = nearest_[k];
    Vec<D> off, nk, nw;
    for (int d = 0; d < D; ++d) {
      off[d] = offset_[d][k];
      nk[d] = n_[d][k];
      nw[d] = n_[d][surface_[s]];
    }
    if (cfg_.tangential) off -= off.dot(nw) * nw;
    Q q;
    for (int a = 0; a < nq; ++a) {
      // Extrapolation up to three times the spread of the fluid values seen beyond them (a
      // linear field passes into the deepest of four layers, which lies twice that spread
      // beyond), and never below half the smallest positive value the fluid had.
      const double spread = 3.0 * (hi_[s][a] - lo_[s][a]);
      double lo = lo_[s][a] - spread;
      if (lo_[s][a] > 0.0) lo = std::max(lo, 0.5 * lo_[s][a]);
      q[a] = std::clamp(avg_[s][a] + off.dot(grad_[s][a]), lo, hi_[s][a] + spread);
    }
    WallState<D>& st = state_[k];
    st.rho = q[0];
    st.n = q[1];
    st.p = q[2];
    st.u = q[3];
    st.c = q[4];
    for (int d = 0; d < D; ++d) st.v[d] = q[5 + d];
    st.v = cfg_.no_slip ? Vec<D>(-st.v) : Vec<D>(st.v - (2.0 * st.v.dot(nk)) * nk);
    st.material = material_[s];
    write_state(P, k);
  }
}

template <int D>
template <class K>
void SkewGradientWalls<D>::update_ghosts(Particles<D>& P, const CellGrid<D>& grid, const std::uint8_t* fluid) {
  const double h_cap = cfg_.eta * geom_.spacing;
  std::size_t dry = 0;
#pragma omp parallel for schedule(dynamic, 32) reduction(+ : dry)
  for (std::size_t k = 0; k < size(); ++k) {
    WallState<D> st;
    double h = h_cap;
    if (!mirror_->template interpolate<K>(k, P, grid, fluid, h_cap, st, h)) {
      ++dry;  // keeps the state it was injected with
      continue;
    }
    const Vec<D> nm = mirror_->normal(k);
    st.v = cfg_.no_slip ? Vec<D>(-st.v) : Vec<D>(st.v - (2.0 * st.v.dot(nm)) * nm);
    state_[k] = st;
    h_[k] = std::min(std::max(h, geom_.spacing), h_cap);
    write_state(P, k);
  }
  dry_count_ = dry;
}

extern template class SkewGradientWalls<2>;

}  // namespace bsph
