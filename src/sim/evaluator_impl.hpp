#pragma once
// The evaluator for one combination of dimension, kernel and pair terms.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "boundaries/image_exchange_return.hpp"
#include "sim/evaluator.hpp"
#include "sph/cell_grid.hpp"
#include "sph/pair_loop.hpp"

namespace bsph {

// Optional hooks of a pair term around the loop (the switches use both).
template <class T, int D>
void prepare(T& t, const EvalContext& ctx, Particles<D>& P) {
  if constexpr (requires { t.prepare(ctx, P); }) t.prepare(ctx, P);
}
template <class T, int D>
void complete(T& t, const EvalContext& ctx, Particles<D>& P) {
  if constexpr (requires { t.complete(ctx, P); }) t.complete(ctx, P);
}

template <int D, class K, class... Terms>
class EvaluatorImpl final : public Evaluator<D> {
 public:
  EvaluatorImpl(const EvaluatorConfig& cfg, const BoxDomain<D>& box, const MaterialTable& materials,
                Terms... terms)
      : cfg_(cfg), ghosts_(box), solver_(cfg.density), materials_(materials), terms_(terms...) {}

  EvalReport evaluate(Particles<D>& P, Derivatives<D>& f, const EvalContext& ctx) override {
    EvalReport rep;
    auto* open = this->open_;
    // Particles enter and leave through open faces only between steps.
    if (open && (ctx.may_reorder || ctx.first)) open->commit(P, ctx.time);
    rep.reflected = ghosts_.confine(P).reflected;
    if constexpr (D == 2)
      if (auto* put_back = this->put_back_) put_back->confine(P, ctx.time);  // counted there (summary.json)
    if (ctx.may_reorder && cfg_.reorder_interval > 0 && ++full_evaluations_ % cfg_.reorder_interval == 0) reorder(P);
    predict_h(P, ctx.elapsed);

    // Ghost layer of one support of the largest h, grown and redone if the solve lets h grow
    // past it (rare: strong expansion within one step).
    double hmax = 0.0;
    for (std::size_t i = 0; i < P.n_real; ++i) hmax = std::max(hmax, P.h[i]);
    const double skin = 1.0 + cfg_.density.search_skin;
    double width = K::support * hmax * skin;
    for (int attempt = 0;; ++attempt) {
      try {
        ghosts_.build(P, width, [&](Particles<D>& Q) {
          if (open) {
            const std::size_t before = Q.size();
            open->inject(Q, ctx.time);
            rep.buffers = Q.size() - before;
          }
          if constexpr (D == 2) {
            if (this->walls_) this->walls_->inject(Q);
            if (this->mirrors_) this->mirrors_->inject(Q, width);
          }
        });
      } catch (const std::runtime_error& e) {
        // A smoothing length grown past what the box can image: a particle whose neighbours
        // moved away (a rarefaction leaving a mirror wall in a narrow strip, or a particle
        // that went through an obstacle's layers). Stop cleanly at the widest one.
        P.resize(P.n_real);
        const auto widest = std::max_element(P.h.begin(), P.h.begin() + P.n_real) - P.h.begin();
        rep.fault = ParticleFault{static_cast<std::size_t>(widest), "smoothing length", e.what(), {}};
        return rep;
      }
      classify(P);
      // Cells of a third of the typical sweep (h_cap of the last evaluation): wide particles
      // search more cells, everyone else no more than it needs.
      const double sweep = wide_.h_cap() > 0.0 ? std::min(width, K::support * wide_.h_cap() * skin) : width;
      grid_.build(P.x, P.size(), sweep / 3.0);
      rep.density = solver_.solve(P, grid_, nu_.empty() ? nullptr : nu_.data());
      if (K::support * rep.density.h_max <= width || attempt == 4) break;
      width = K::support * rep.density.h_max * skin;
    }
    rep.ghosts = ghosts_.count();
    if (rep.density.failures > 0)
      rep.fault = ParticleFault{static_cast<std::size_t>(rep.density.first_failure), "h solve",
                                fmt::format("the density/smoothing-length iteration did not converge in {} steps "
                                            "({} particles failed)",
                                            cfg_.density.max_iterations, rep.density.failures),
                                {}};

    if (auto fault = apply_eos(P)) rep.fault = fault;
    if constexpr (D == 2)
      if (auto* walls = this->walls_) {
        ghosts_.refresh_state(P);  // the walls average the fluid's images too
        walls->template update<K>(P, grid_, fluid_.data());
        rep.dry_walls = walls->dry();
        weigh(P);
      }
    if constexpr (D == 2)
      if (auto* mirrors = this->mirrors_) mirrors->refresh(P);  // before the box imaging copies them
    ghosts_.refresh_state(P);

    fill_pair_cache<K, D>(P, cache_);
    constexpr bool with_mass = PairLoop<D, K, Terms...>::with_mass;
    if (f.dudt.size() != P.n_real || (with_mass && f.dmdt.size() != P.n_real)) f.resize(P.n_real, with_mass);
    std::apply([&](auto&... t) { (prepare(t, ctx, P), ...); }, terms_);
    wide_.build(P, grid_, K::support, WideNeighbours::choose_cap(P, rep.density.h_max));
    PairSplit split;
    if (auto* w = this->wall_) {
      ghosts_.mark_images_across(w->axis, w->side, P, wall_mask_);
      wall_a_.resize(P.n_real);
      wall_unit_.resize(P.n_real);
      split = {wall_mask_.data(), w->axis, wall_a_.data(), wall_unit_.data()};
    }
    const std::uint8_t* no_mass = nu_.empty() ? nullptr : solid_.data();
    if constexpr (with_mass)
      if (rep.buffers > 0) no_mass = prescribed_mass(P, rep.buffers, no_mass);
    const NeighbourWeights weights{nu_.empty() ? nullptr : nu_.data(), no_mass};
    PairLoop<D, K, Terms...>::run(P, grid_, cache_, wide_, f.a, f.dudt, f.dmdt, terms_, split, weights);
    if constexpr (D == 2 && with_mass)
      if (auto* mirrors = this->mirrors_)
        std::apply([&](const auto&... t) { (return_image_exchange(t, P, f, *mirrors), ...); }, terms_);
    if (auto* w = this->wall_) (ctx.stage == Stage::Half ? w->at_half : w->at_full) = w->load(P.m, wall_a_, wall_unit_, P.n_real);
    std::apply([&](auto&... t) { (complete(t, ctx, P), ...); }, terms_);
    return rep;
  }

 private:
  // h(t + dt) ~ h exp(-dt (dn/dt) / (D n)) from h ~ n^(-1/D): a good start saves Newton steps.
  void predict_h(Particles<D>& P, double elapsed) const {
    if (elapsed <= 0.0) return;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P.n_real; ++i) {
      const double rate = -elapsed * P.dndt[i] / (D * P.n[i]);
      P.h[i] *= std::exp(std::clamp(rate, -0.5, 0.5));
    }
  }

  // The open faces' buffer particles (the first `buffers` entries after the reals) and their
  // periodic copies hold a prescribed mass, so mass-exchanging terms trade none with them, as
  // with the obstacles' wall particles in `solid` (docs/decisions.md, "Mass at open faces").
  const std::uint8_t* prescribed_mass(const Particles<D>& P, std::size_t buffers, const std::uint8_t* solid) {
    const std::size_t n = P.n_real, total = P.size();
    no_mass_.assign(total, 0);
    if (solid) std::copy(solid, solid + total, no_mass_.begin());
    const auto& src = ghosts_.sources();  // an injected entry is its own source
    for (std::size_t k = n; k < total; ++k)
      if (src[k - n] >= n && src[k - n] < n + buffers) no_mass_[k] = 1;
    return no_mass_.data();
  }

  // Mass traded with mirror images goes back to their sources (boundaries/image_exchange_return.hpp).
  template <class T>
  void return_image_exchange(const T& term, const Particles<D>& P, Derivatives<D>& f, const ObstacleMirrors& mirrors) {
    if constexpr (D == 2 && exchanges_mass<T>())
      image_return_.template apply<K>(P, grid_, cache_, mirrors, ghosts_.sources(), term, f.a, f.dudt, f.dmdt);
  }

  // With obstacles: which entries are fluid (reals and their images) and which are wall
  // particles (and their images), and the weight of each in the sums (from the walls' last
  // state; weigh() renews it once the walls are updated).
  void classify(const Particles<D>& P) {
    if constexpr (D == 2) {
      if (!this->walls_) return;
      // Every entry past the reals has a source (the injected ones are their own).
      const std::size_t total = P.size(), w0 = this->walls_->first(), w1 = w0 + this->walls_->size();
      const auto& src = ghosts_.sources();
      fluid_.assign(total, 1);
      solid_.assign(total, 0);
      for (std::size_t k = P.n_real; k < total; ++k) {
        const std::uint32_t s = src[k - P.n_real];
        fluid_[k] = s < P.n_real;
        solid_[k] = s >= w0 && s < w1;
      }
      weigh(P);
    }
  }
  void weigh(const Particles<D>& P) {
    if constexpr (D == 2) {
      const std::size_t total = P.size(), w0 = this->walls_->first();
      const auto& src = ghosts_.sources();
      nu_.assign(total, 1.0);
      for (std::size_t k = P.n_real; k < total; ++k)
        if (solid_[k]) nu_[k] = this->walls_->weight(src[k - P.n_real] - w0);
    }
  }

  std::optional<ParticleFault> apply_eos(Particles<D>& P) const {
    bad_.assign(P.n_real, 0);
    std::size_t nbad = 0;
#pragma omp parallel for schedule(static) reduction(+ : nbad)
    for (std::size_t i = 0; i < P.n_real; ++i) {
      const Eos& eos = *materials_[P.material[i]].eos;
      if (eos.inadmissible(P.rho[i], P.u[i])) {
        bad_[i] = 1;
        ++nbad;
        P.p[i] = 0.0;
        P.c[i] = 0.0;
        continue;
      }
      const PressureSound ps = eos.evaluate(P.rho[i], P.u[i]);
      P.p[i] = ps.p;
      P.c[i] = ps.c;
    }
    if (nbad == 0) return std::nullopt;
    std::optional<ParticleFault> fault;
    for (std::size_t i = 0; i < P.n_real; ++i) {
      if (!bad_[i]) continue;
      if (fault) {
        fault->others.push_back(i);
        continue;
      }
      const Material& mat = materials_[P.material[i]];
      fault = ParticleFault{i, "equation of state",
                            std::string(mat.eos->kind()) + " state outside the model: " + *mat.eos->inadmissible(P.rho[i], P.u[i]),
                            {}};
    }
    return fault;
  }

  // Re-sorts the real particles in the cell order of the last grid, so that neighbours sit
  // close in memory. Ghost entries of the order are skipped; they are rebuilt next.
  void reorder(Particles<D>& P) {
    if (grid_.order().empty()) return;
    order_.clear();
    for (std::uint32_t k : grid_.order())
      if (k < P.n_real) order_.push_back(k);
    if (order_.size() != P.n_real) return;  // grid is stale (particle count changed)
    P.permute_real(order_);
  }

  EvaluatorConfig cfg_;
  BoxGhosts<D> ghosts_;
  DensityHSolver<D, K> solver_;
  const MaterialTable& materials_;
  std::tuple<Terms...> terms_;
  CellGrid<D> grid_;
  PairCache cache_;
  WideNeighbours wide_;
  std::vector<std::uint32_t> order_;
  std::vector<std::uint8_t> wall_mask_;
  std::vector<std::uint8_t> fluid_, solid_;  // per entry, with obstacles only
  std::vector<double> nu_;                   // per entry, with obstacles only
  std::vector<std::uint8_t> no_mass_;        // per entry, with mass exchange and open faces only
  std::vector<double> wall_a_, wall_unit_;
  ImageExchangeReturn image_return_;  // with the multimass correction and mirror obstacles only
  mutable std::vector<std::uint8_t> bad_;
  long full_evaluations_ = 0;
};

}  // namespace bsph
