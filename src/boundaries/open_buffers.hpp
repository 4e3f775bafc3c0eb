#pragma once
// Open faces on the x axis: an inflow buffer at x_min and an outflow buffer at x_max.
//
// Inflow (paper Sec. II D 1): columns of buffer particles across the face fill a layer
// `depth` deep outside it. They carry the state of the face and move with its velocity; the
// fluid sees them as neighbours (they are injected with the ghosts, never solved). A column
// that crosses the face becomes fluid, and a new column is started upstream whenever the last
// one has moved one spacing in; while the face state flows out, fluid that crosses the face
// leaves the run and new columns are started at the face as the buffer moves out. Particles
// keep the ambient lattice's mass m = rho0 dx^d; in 2D a column has H / sqrt(m / rho) rows, so
// the buffer's particles are about equally far apart along and across the face, and its
// spacing along x carries the rest.
//
// The face state. The paper gives the buffer the prescribed state of
// boundaries/inflow_profile.hpp (Eqs. 38-40) at all times (`face_state` empty). That holds
// the gas at the face to the prescribed velocity even where the flow inside has turned: once
// the blast has passed, the gas that flows back out through the face meets buffer particles
// at rest at p0 and is held back, and a compression runs into the domain. With `face_state`
// (the default assembly, docs/decisions.md "The inflow face") the buffer takes the state a
// Godunov scheme sees at the face: the exact Riemann problem between the prescribed state
// outside and the fluid's mean state within one support of the face, sampled at x/t = 0. It
// is the prescribed state while that flows in supersonically, and otherwise lets the waves
// that reach the face from inside leave: a characteristic condition in its nonlinear form,
// which a finite-volume solver with the prescribed state in its ghost cells has too
// (`blastsph reference`).
//
// Outflow: a fluid particle that crosses x_max becomes an outflow buffer particle: it stops
// being evolved, still stands as a neighbour of the fluid behind it, and is dropped a depth
// past the face. The whole buffer moves with the fluid at the face (the mean v_x of the
// fluid within one support of it, updated every step), so it never blocks the stream: a
// buffer that kept each particle's own exit velocity would stand still ahead of a wave that
// arrives in fluid at rest and reflect it like a wall. Its pressure is set so that no
// wave comes back in (a characteristic, non-reflecting outflow, after Thompson 1987 in
// linearised form): the incoming Riemann invariant p - rho c v_x keeps its value of the
// initial state at the face (p_ref, v_ref), the outgoing one leaves with the particle:
//   p_b = p_ref + rho c (v_x - v_ref).
// A right-running acoustic wave (dp = rho c dv) passes unchanged; a pressure that drifts
// without a matching velocity is pulled back. Extrapolating p as well (zeroth order, as in
// Lastiwka, Basa & Quinlan 2009's outflow zones) leaves the subsonic outflow without its
// incoming condition: a steady stream then drifts (docs/validation.md, "Open boundaries and
// the planar base case").
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "boundaries/boundary.hpp"
#include "boundaries/inflow_profile.hpp"
#include "materials/eos.hpp"
#include "materials/material_table.hpp"
#include "sph/particles.hpp"

namespace bsph {

struct OpenBufferCounts {
  std::size_t entered = 0, absorbed = 0, left = 0;  // particles
  double mass_in = 0.0, mass_out = 0.0;             // into the fluid; out of it (either face)
  std::size_t face_fallbacks = 0;                   // full steps the face state had no solution
};

template <int D>
class OpenBuffers final : public Boundary<D> {
 public:
  struct Config {
    bool inflow = false, outflow = false;  // at x_min, at x_max
    std::array<double, D> lo{}, hi{};      // the domain
    double spacing = 0.0;                  // the lattice's dx
    double depth = 0.0;                    // buffer depth, m
    double eta = 2.0;                      // h = eta V^(1/d)
    InflowSpec inflow_spec;
    // The state at the face from the prescribed one outside and the fluid's inside (empty:
    // the prescribed state itself, the paper's buffer). It returns nothing where the face
    // has no state (a vacuum there): the buffer then keeps the prescribed state, and the
    // run counts it.
    std::function<std::optional<InflowState>(const InflowState& outside, const InflowState& inside)> face_state;
    int material = 0;                      // of the inflow
    const Eos* eos = nullptr;              // of the inflow's material
    const MaterialTable* materials = nullptr;
    double alpha0 = 0.0, kappa0 = 0.0;     // switch values of particles that enter
  };

  // Inflow particles carry the mass of the ambient lattice's, rho0 dx dy (dy: the lattice's
  // spacing across the face, as the initial conditions fit it to the height).
  OpenBuffers(const Config& cfg, std::int64_t next_id) : cfg_(cfg), next_id_(next_id) {
    double dy = 1.0;
    if constexpr (D == 2) {
      const double H = cfg.hi[1] - cfg.lo[1];
      dy = H / static_cast<double>(std::max<long long>(1, std::llround(H / cfg.spacing)));
    }
    mass_ = cfg.inflow_spec.rho0 * cfg.spacing * dy;
  }

  // Between steps: the buffers move to the time of the state and trade particles with the
  // fluid. Before the neighbour search: the buffer particles are appended as ghosts; with a
  // mass-exchanging term they trade no mass (their mass is prescribed, docs/decisions.md,
  // "Mass at open faces").
  void after_step(Particles<D>& P, const EvalContext& ctx) override { commit(P, ctx.time); }
  void add_ghosts(Particles<D>& P, GhostTable& ghosts, const GhostRequest& req, EvalReport& rep) override {
    const std::size_t before = P.size();
    inject(P, req.ctx.time);
    rep.buffers = P.size() - before;
    if (req.exchanges_mass && rep.buffers > 0) {
      ghosts.ensure_no_mass(P.size());
      std::fill(ghosts.no_mass.begin() + static_cast<std::ptrdiff_t>(before), ghosts.no_mass.end(), 1);
    }
  }
  // The particles and mass that crossed the faces (summary.json "open_boundaries").
  void summarize(nlohmann::json& summary, std::vector<std::string>& report) const override;

  // At a full step (and at t = 0): moves the buffers to time t and exchanges particles with
  // the fluid. No ghosts may be present.
  void commit(Particles<D>& P, double t) {
    P.resize(P.n_real);  // drop the last evaluation's buffer and ghost entries
    if (!started_) {
      start(P, t);
    } else {
      const double shift = displacement(t_, t);
      for (auto& col : columns_) col.x += shift;
      for (auto& q : out_) q.x[0] += v_face_ * (t - t_);
      t_ = t;
      // The fluid's pressures are evaluated from the first step on; the face starts
      // with the prescribed state.
      if (cfg_.inflow) measure_inside(P);
    }
    if (cfg_.inflow) exchange_inflow(P, t);
    if (cfg_.outflow) exchange_outflow(P);
  }

  // Appends the buffer particles at time t (between commits they move on with the inflow).
  void inject(Particles<D>& P, double t) const {
    std::size_t g = P.size();
    P.resize(g + buffer_particles());  // once: every field grows together
    if (cfg_.inflow && !columns_.empty()) {
      const InflowState s = face_at(t);
      const double shift = displacement(t_, t);
      const double n = s.rho / mass_, u = cfg_.eos->internal_energy(s.rho, s.p);
      const double c = cfg_.eos->evaluate(s.rho, u).c, h = cfg_.eta * std::pow(1.0 / n, 1.0 / D);
      for (const auto& col : columns_)
        for (std::size_t r = 0; r < col.rows; ++r, ++g) {
          P.x[0][g] = col.x + shift;
          P.v[0][g] = s.v;
          if constexpr (D == 2) {
            P.x[1][g] = row_y(r, col.rows);
            P.v[1][g] = 0.0;
          }
          set_state(P, g, mass_, u, h, n, s.rho, s.p, c, cfg_.material);
        }
    }
    for (const auto& q : out_) {
      for (int d = 0; d < D; ++d) {
        P.x[d][g] = q.x[d] + (d == 0 ? v_face_ * (t - t_) : 0.0);
        P.v[d][g] = q.v[d];
      }
      set_state(P, g++, q.m, q.u, q.h, q.n, q.rho, q.p, q.c, q.material);
    }
  }

  const OpenBufferCounts& counts() const { return counts_; }
  // The trades the particles that left would still have made (Boundary::departed_trades).
  void departed_trades(double mass) override { counts_.mass_out += mass; }
  void persist(StateArchive& ar) override {
    ar.section("open faces");
    ar(next_id_, mass_, started_, t_, columns_, out_, p_ref_, v_ref_, v_face_, inside_, has_inside_, counts_);
  }
  std::size_t buffer_particles() const {
    std::size_t count = out_.size();
    for (const auto& col : columns_) count += col.rows;
    return count;
  }

 private:
  struct Frozen {  // an outflow buffer particle
    std::array<double, D> x, v;
    double m, u, h, n, rho, p, c;
    int material;
  };

  struct Column {
    double x;          // at t_
    std::size_t rows;  // particles across the face
  };

  // In 2D a column of density rho has as many rows as keep its particles about as far
  // apart across the face as along it, sqrt(m / rho): a compressed inflow stays isotropic
  // (rows of the ambient spacing would leave the kernel about one row wide).
  std::size_t rows_at(double rho) const {
    if constexpr (D == 1) return 1;
    const double s = std::sqrt(mass_ / rho);
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround((cfg_.hi[D - 1] - cfg_.lo[D - 1]) / s)));
  }
  double row_y(std::size_t r, std::size_t rows) const {
    if constexpr (D == 1) return 0.0;
    return cfg_.lo[D - 1] + (static_cast<double>(r) + 0.5) * (cfg_.hi[D - 1] - cfg_.lo[D - 1]) / static_cast<double>(rows);
  }
  // Spacing along x of a column of `rows` at density rho: its particles hold mass m.
  double column_spacing(double rho, std::size_t rows) const {
    const double dy = D == 1 ? 1.0 : (cfg_.hi[D - 1] - cfg_.lo[D - 1]) / static_cast<double>(rows);
    return mass_ / (rho * dy);
  }

  // The buffer's state at time t: the prescribed state, or the face's between it and the
  // fluid's state inside as last measured (at the last full step).
  // `fell_back`, if given, is set when the face problem had no state.
  InflowState face_at(double t, bool* fell_back = nullptr) const {
    const InflowState outside = inflow_state(cfg_.inflow_spec, t);
    if (!cfg_.face_state || !has_inside_) return outside;
    const auto face = cfg_.face_state(outside, inside_);
    if (fell_back) *fell_back = !face;
    return face.value_or(outside);
  }

  // The mean state of the inflow's material within one support (2h) of the face.
  void measure_inside(const Particles<D>& P) {
    double rho = 0.0, v = 0.0, p = 0.0;
    std::size_t count = 0;
    const double x0 = cfg_.lo[0];
    for (std::size_t i = 0; i < P.n_real; ++i)
      if (P.x[0][i] < x0 + 2.0 * P.h[i] && P.material[i] == cfg_.material) {
        rho += P.rho[i], v += P.v[0][i], p += P.p[i];
        ++count;
      }
    has_inside_ = count > 0;
    if (!has_inside_) return;
    const double k = 1.0 / static_cast<double>(count);
    inside_ = {rho * k, p * k, v * k};
  }

  // Integral of the face velocity over [a, b] (Simpson; steps are short against the
  // profile's time scale).
  double displacement(double a, double b) const {
    if (b <= a) return 0.0;
    const auto v = [&](double t) { return face_at(t).v; };
    return (b - a) / 6.0 * (v(a) + 4.0 * v(0.5 * (a + b)) + v(b));
  }

  void start(const Particles<D>& P, double t) {  // before the first evaluation
    started_ = true;
    t_ = t;
    if (cfg_.outflow) prefill_outflow(P);
    if (!cfg_.inflow) return;
    const double rho = face_at(t).rho;
    const std::size_t rows = rows_at(rho);
    const double s = column_spacing(rho, rows), x0 = cfg_.lo[0];
    for (double x = x0 - 0.5 * s; x > x0 - cfg_.depth; x -= s) columns_.push_back({x, rows});
  }

  void exchange_inflow(Particles<D>& P, double t) {
    const double x0 = cfg_.lo[0];
    // Columns past the face become fluid (columns_ is ordered downstream first).
    bool fell_back = false;
    const InflowState s = face_at(t, &fell_back);
    counts_.face_fallbacks += fell_back;
    const double u = cfg_.eos->internal_energy(s.rho, s.p), n = s.rho / mass_;
    std::size_t k = 0;
    for (; k < columns_.size() && columns_[k].x >= x0; ++k) {
      for (std::size_t r = 0; r < columns_[k].rows; ++r) {
        const std::size_t i = P.add_real();
        P.x[0][i] = columns_[k].x;
        P.v[0][i] = s.v;
        if constexpr (D == 2) {
          P.x[1][i] = row_y(r, columns_[k].rows);
          P.v[1][i] = 0.0;
        }
        set_state(P, i, mass_, u, cfg_.eta * std::pow(1.0 / n, 1.0 / D), n, s.rho, s.p, 0.0, cfg_.material);
        P.id[i] = next_id_++;
        ++counts_.entered;
        counts_.mass_in += mass_;
      }
    }
    columns_.erase(columns_.begin(), columns_.begin() + static_cast<std::ptrdiff_t>(k));
    // New columns where the buffer has room: upstream while it moves in, at the face while
    // it moves out. Columns that left the buffer are dropped.
    const double floor = x0 - cfg_.depth;
    const std::size_t rows = rows_at(s.rho);
    const double spacing = column_spacing(s.rho, rows);
    if (s.v >= 0.0) {
      double last = columns_.empty() ? x0 + 0.5 * spacing : columns_.back().x;
      while (last - spacing > floor) {
        last -= spacing;
        columns_.push_back({last, rows});
      }
    } else {
      double first = columns_.empty() ? x0 - 0.5 * spacing - spacing : columns_.front().x;
      std::vector<Column> fresh;
      while (first + spacing < x0) {
        first += spacing;
        fresh.push_back({first, rows});
      }
      columns_.insert(columns_.begin(), fresh.rbegin(), fresh.rend());
    }
    while (!columns_.empty() && columns_.back().x <= floor) columns_.pop_back();
    // Fluid that moved out through the face leaves the run.
    for (std::size_t i = P.n_real; i-- > 0;)
      if (P.x[0][i] < x0) {
        ++counts_.absorbed;
        counts_.mass_out += P.m[i];
        P.remove_real(i);
      }
  }

  void exchange_outflow(Particles<D>& P) {
    const double x1 = cfg_.hi[0];
    // The fluid's velocity at the face moves the buffer, and sets its pressure.
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < P.n_real; ++i)
      if (P.x[0][i] > x1 - 2.0 * P.h[i]) {
        sum += P.v[0][i];
        ++count;
      }
    if (count > 0) v_face_ = sum / static_cast<double>(count);
    for (std::size_t i = P.n_real; i-- > 0;) {
      if (P.x[0][i] < x1) continue;
      Frozen q;
      for (int d = 0; d < D; ++d) {
        q.x[d] = P.x[d][i];
        q.v[d] = P.v[d][i];
      }
      q.m = P.m[i], q.h = P.h[i], q.n = P.n[i], q.rho = P.rho[i], q.c = P.c[i];
      q.material = P.material[i];
      q.p = P.p[i], q.u = P.u[i];  // kept if the characteristic state is inadmissible
      set_characteristic_pressure(q, q.v[0]);
      out_.push_back(q);
      ++counts_.left;
      counts_.mass_out += P.m[i];
      P.remove_real(i);
    }
    std::erase_if(out_, [&](const Frozen& q) { return q.x[0] > x1 + cfg_.depth; });
    for (auto& q : out_) {
      q.v[0] = v_face_;
      set_characteristic_pressure(q, v_face_);
    }
  }

  // p_b = p_ref + rho c (v_x - v_ref), where the EOS admits it (not in a strong expansion:
  // there q keeps its state).
  void set_characteristic_pressure(Frozen& q, double vx) const {
    const Eos& eos = *(*cfg_.materials)[q.material].eos;
    const double pb = p_ref_ + q.rho * q.c * (vx - v_ref_), ub = eos.internal_energy(q.rho, pb);
    if (!eos.inadmissible(q.rho, ub)) q.p = pb, q.u = ub;
  }

  // At t = 0 the outflow buffer continues the lattice: the strip of fluid a whole number of
  // spacings deep before the face, translated past it, in its initial state (on the lattice,
  // n = 1 / dx^d), so the last fluid particles start with a full kernel support.
  void prefill_outflow(const Particles<D>& P) {
    const double dx = cfg_.spacing, shift = dx * std::ceil(cfg_.depth / dx), x1 = cfg_.hi[0];
    const double n = 1.0 / std::pow(dx, D);
    for (std::size_t i = 0; i < P.n_real; ++i) {
      if (P.x[0][i] < x1 - shift) continue;
      Frozen q;
      for (int d = 0; d < D; ++d) {
        q.x[d] = P.x[d][i];
        q.v[d] = P.v[d][i];
      }
      q.x[0] += shift;
      q.m = P.m[i], q.u = P.u[i], q.h = P.h[i], q.n = n, q.rho = P.m[i] * n;
      const PressureSound ps = (*cfg_.materials)[P.material[i]].eos->evaluate(q.rho, q.u);
      q.p = ps.p, q.c = ps.c;
      q.material = P.material[i];
      out_.push_back(q);
      p_ref_ += q.p;
      v_ref_ += q.v[0];
    }
    if (!out_.empty()) {
      p_ref_ /= static_cast<double>(out_.size());
      v_ref_ /= static_cast<double>(out_.size());
    }
    v_face_ = v_ref_;
  }

  void set_state(Particles<D>& P, std::size_t g, double m, double u, double h, double n, double rho, double p, double c,
                 int material) const {
    P.m[g] = m;
    P.u[g] = u;
    P.h[g] = h;
    P.n[g] = n;
    P.rho[g] = rho;
    P.omega[g] = 1.0;
    P.p[g] = p;
    P.c[g] = c;
    P.dndt[g] = 0.0;
    P.material[g] = material;
    P.id[g] = -1;
    if (!P.alpha.empty()) P.alpha[g] = cfg_.alpha0;
    if (!P.kappa.empty()) P.kappa[g] = cfg_.kappa0;
    if (!P.divv.empty()) P.divv[g] = 0.0;
    if (!P.gradu.empty()) P.gradu[g] = 0.0;
  }

  Config cfg_;
  std::int64_t next_id_;
  double mass_ = 0.0;
  bool started_ = false;
  double t_ = 0.0;
  std::vector<Column> columns_;  // downstream first
  std::vector<Frozen> out_;
  double p_ref_ = 0.0, v_ref_ = 0.0;  // the outflow's reference state (initial, at the face)
  double v_face_ = 0.0;               // the fluid's mean v_x at the outflow face
  InflowState inside_{};              // the fluid's mean state at the inflow face
  bool has_inside_ = false;
  OpenBufferCounts counts_;
};

extern template class OpenBuffers<1>;
extern template class OpenBuffers<2>;

}  // namespace bsph
