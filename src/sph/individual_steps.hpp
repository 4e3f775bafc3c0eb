#pragma once
// Individual time steps for the kick-drift-kick leapfrog (sph/leapfrog.hpp): each particle
// steps with dt = Delta / 2^b, its bin b, inside a macro step Delta at whose end all are in
// step again (a power-of-two hierarchy, as in Gadget-2, Springel 2005 Sec. 5, and SWIFT).
// Time inside the macro step is counted in integer ticks (2^40 of them), so which particles
// end a step together is exact.
//
// Between evaluations every particle drifts: x moves with its half-kicked velocity
// v_half = v_pred - a (t - t_mid) (t_mid: the middle of its step), and the predicted v and u
// advance with the rates of its last evaluation, so that an evaluation sees every neighbour
// at the present time. Only the particles whose step ends then (the active set) are
// evaluated (density, h and forces); the others keep their rates, and their density follows
// their predicted h (sim/evaluator.cpp). An active particle then gets its closing kick,
// v = v_pred + dt/2 (a_new - a_old) as in the global leapfrog, and a new bin: the largest
// step its own limits allow (sph/timestep.hpp), which the present tick must divide.
//
// The limiter (Saitoh & Makino 2009, ApJ 697, L99; Durier & Dalla Vecchia 2012, MNRAS 419,
// 465): no particle steps more than 4x longer than a neighbour (within its support), and
// none longer than Eq. (35) at a neighbour allows, so that a cold particle does not step
// past a hot neighbour's sound (docs/decisions.md says why both): an active particle takes
// at least the bin of its finest neighbour minus 2, and wakes a neighbour in a coarser bin
// than its own minus 2, whose step then ends at the next tick of the finer bin. The woken particle keeps its predicted v and u; its
// half kick becomes the one of the shorter step (v_half follows from the new t_mid), and the
// positions it drifted so far keep the old v_half (a difference of O(a dt^2), as in SWIFT).
//
// Every loop writes only its own particle's entries or takes an order-free maximum, so the
// result does not depend on the thread count. Not conservative to round-off: a pair's two
// particles see each other at different times (docs/decisions.md, "Individual time steps").
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "sph/active_set.hpp"
#include "sph/cell_grid.hpp"
#include "sph/particle_fault.hpp"
#include "sph/particles.hpp"
#include "sph/predictor_corrector.hpp"
#include "sph/timestep.hpp"

namespace bsph {

struct IndividualStepsParams {
  int levels = 8;  // a macro step is at most 2^levels times the smallest particle step
  // The neighbours' CFL limit, the bin limiter and the wake-ups; off only to show what they
  // prevent (tests/integration/individual_steps_test.cpp).
  bool limiter = true;
};

// The neighbours the limiter looks at: the cells of the last evaluation, whose entries past
// the reals are ghosts; origin[k] is the entry that ghost n_real + k is an image of (itself,
// for a ghost with a state of its own).
template <int D>
struct NeighbourCells {
  const CellGrid<D>& grid;
  const std::vector<std::uint32_t>& origin;
};

// Particle-updates per bin over a run, and the evaluations that made them.
struct TimeBinStats {
  static constexpr int max_bin = 40;
  std::array<std::uint64_t, max_bin + 1> updates{};  // updates[b]: steps of Delta / 2^b
  std::uint64_t evaluations = 0;
  std::uint64_t wakeups = 0;
};

template <int D>
class IndividualSteps {
 public:
  using Tick = std::int64_t;
  static constexpr int tick_bits = TimeBinStats::max_bin;
  static constexpr Tick ticks = Tick{1} << tick_bits;

  IndividualSteps(IndividualStepsParams prm, TimestepParams limits, double support)
      : prm_(prm), limits_(limits), support_(support) {}

  // The macro step from a state where all particles are in step: dt_min (the global step,
  // the shortest, less a margin) times the largest power of two up to 2^levels that no
  // particle's own limit falls short of.
  double macro_step(const Particles<D>& P, const Derivatives<D>& f, double dt_min) const {
    double longest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : longest)
    for (std::size_t i = 0; i < P.n_real; ++i) longest = std::max(longest, particle_timestep(P, f, limits_, i));
    // dt_min * 2^k, so that the shortest steps fill their bin (not up to half of it).
    // The shortest step is taken 5 % below its limit, so that the limit falling a little
    // during the macro step does not halve it for the rest of it (what that saves:
    // docs/performance.md, "Individual time steps").
    const double margin = 0.95;
    int k = 0;
    while (k < prm_.levels && std::ldexp(dt_min, k + 1) <= longest) ++k;
    return std::ldexp(margin * dt_min, k);
  }

  // Advances P from t0 by the macro step delta (macro_step's, or shorter to land on an output
  // time); f holds every particle's rates on entry and on exit. evaluate(active, since,
  // elapsed, time) evaluates the active set at the present state; cells() gives the
  // NeighbourCells of the last evaluation (on entry: of the present state); fail(fault)
  // reports a step that cannot be taken (the step then ends). Returns the particle-updates
  // made.
  template <class Evaluate, class Cells, class Fail>
  std::uint64_t step(Particles<D>& P, Derivatives<D>& f, double t0, double delta, Evaluate&& evaluate,
                     Cells&& cells, Fail&& fail) {
    const std::size_t n = P.n_real;
    const double tau = std::ldexp(delta, -tick_bits);
    start_.assign(n, 0);
    end_.assign(n, 0);
    bin_.assign(n, 0);
    since_.resize(n);
    dt_.resize(n);
    for (int d = 0; d < D; ++d) a_old_[d].resize(n);
    du_old_.resize(n);
    active_.resize(n);
    for (std::size_t i = 0; i < n; ++i) active_[i] = static_cast<std::uint32_t>(i);
    std::uint64_t updates = 0;
    // All start at tick 0, which every bin divides.
    if (auto bad = choose_bins(P, f, cells(), 0, delta, t0)) return fail(*bad), updates;
    Tick now = 0;
    while (now < ticks) {
      Tick next = ticks;
#pragma omp parallel for schedule(static) reduction(min : next)
      for (std::size_t i = 0; i < n; ++i) next = std::min(next, end_[i]);
      drift(P, f, now, next, tau);
      active_.clear();
      for (std::size_t i = 0; i < n; ++i)
        if (end_[i] == next) active_.push_back(static_cast<std::uint32_t>(i));
      for (std::uint32_t i : active_) {
        since_[i] = static_cast<double>(end_[i] - start_[i]) * tau;
        for (int d = 0; d < D; ++d) a_old_[d][i] = f.a[d][i];
        du_old_[i] = f.dudt[i];
        ++stats_.updates[static_cast<std::size_t>(bin_[i])];
      }
      const double elapsed = static_cast<double>(next - now) * tau;
      now = next;
      if (!evaluate(ActiveSet{&active_}, since_.data(), elapsed, t0 + static_cast<double>(now) * tau)) return updates;
      ++stats_.evaluations;
      updates += active_.size();
      // The closing kick.
#pragma omp parallel for schedule(static)
      for (std::size_t k = 0; k < active_.size(); ++k) {
        const std::uint32_t i = active_[k];
        const double half = 0.5 * since_[i];
        for (int d = 0; d < D; ++d) P.v[d][i] += half * (f.a[d][i] - a_old_[d][i]);
        P.u[i] += half * (f.dudt[i] - du_old_[i]);
      }
      if (now == ticks) break;
      if (auto bad = choose_bins(P, f, cells(), now, delta, t0 + static_cast<double>(now) * tau)) return fail(*bad), updates;
    }
    return updates;
  }

  const TimeBinStats& stats() const { return stats_; }
  // Every particle's bin, step and rates carry over a checkpoint (a macro step ends with all
  // in step, but the bins are the next one's start).
  void persist(StateArchive& ar) {
    ar.section("individual steps");
    ar(stats_, dt_, since_, du_old_, cfl_, a_old_, start_, end_, bin_, old_bin_, wanted_, in_set_, active_);
  }

 private:
  // The coarsest bin whose step delta / 2^b does not exceed dt (tick_bits + 1: none).
  static int bin_for(double dt, double delta) {
    int b = 0;
    while (b <= tick_bits && std::ldexp(delta, -b) > dt) ++b;
    return b;
  }

  // A step that cannot be taken at time t: a limit that is not positive (the energy-change
  // limit of a negative internal energy) or shorter than a tick.
  ParticleFault collapse(std::size_t i, double dt, double delta, double t) const {
    if (!(dt > 0.0) || !std::isfinite(dt))
      return ParticleFault{i, "time step",
                           fmt::format("the particle's own step limit {:.3e} s at t = {:.6g} s is not positive and finite",
                                       dt, t),
                           {}};
    return ParticleFault{i, "time step",
                         fmt::format("the particle's step {:.3e} s at t = {:.6g} s is below 2^-{} of the macro step "
                                     "{:.3e} s",
                                     dt, t, tick_bits, delta),
                         {}};
  }

  // From tick `now` to `next`: positions with the half-kicked velocity, the predicted v and u
  // with the last rates.
  void drift(Particles<D>& P, const Derivatives<D>& f, Tick now, Tick next, double tau) const {
    const double dt = static_cast<double>(next - now) * tau;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P.n_real; ++i) {
      const double since_mid =
          (static_cast<double>(now - start_[i]) - 0.5 * static_cast<double>(end_[i] - start_[i])) * tau;
      for (int d = 0; d < D; ++d) {
        P.x[d][i] += dt * (P.v[d][i] - f.a[d][i] * since_mid);
        P.v[d][i] += dt * f.a[d][i];
      }
      P.u[i] += dt * f.dudt[i];
    }
  }

  // New steps for the active particles, which start one at tick `now`, from the state just
  // evaluated. First each takes the longest step its own limits allow and, so that a cold
  // particle does not step past a hot neighbour's sound, the CFL limit of Eq. (35) with its
  // neighbours' |v| + c. Then the limiter: at least its finest neighbour's bin - 2, and the
  // neighbours coarser than its own bin - 2 are woken. Neighbours: the reals (or their
  // images) within i's support, from the cells of the evaluation just made; a neighbour
  // with a larger h that reaches i from further out finds i in its own sweep, and wakes it,
  // when it is active (a search out to 1.5 supports for them costs run time and changes no
  // result measurably: docs/performance.md, "Individual time steps"). Returns the fault of
  // a step shorter than a tick.
  std::optional<ParticleFault> choose_bins(const Particles<D>& P, const Derivatives<D>& f,
                                           const NeighbourCells<D>& cells, Tick now, double delta, double t) {
    const std::size_t n = P.n_real;
    auto neighbours = [&](std::uint32_t i, auto&& fn) {
      Vec<D> xi;
      for (int d = 0; d < D; ++d) xi[d] = P.x[d][i];
      cells.grid.for_each_within(xi, support_ * P.h[i], [&](std::uint32_t j, const Vec<D>&, double) {
        if (j >= n) j = cells.origin[j - n];  // an image: its real (across a periodic face, a mirror wall)
        if (j < n && j != i) fn(j);
      });
    };
    // One neighbour sweep: each thread keeps the lists of its particles for the limiter (the
    // same static share of the loop both times).
    old_bin_ = bin_;
    wanted_.assign(n, -1);
    in_set_.assign(n, 0);
    for (std::uint32_t i : active_) in_set_[i] = 1;
    cfl_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t j = 0; j < n; ++j) {
      double v2 = 0.0;
      for (int d = 0; d < D; ++d) v2 += P.v[d][j] * P.v[d][j];
      cfl_[j] = limits_.cfl * P.h[j] / (std::sqrt(v2) + P.c[j]);  // Eq. (35) at j
    }
    std::size_t bad = n;
    std::uint64_t woken = 0;
#pragma omp parallel reduction(min : bad) reduction(+ : woken)
    {
      std::vector<std::uint32_t> ngb, start;
#pragma omp for schedule(static)
      for (std::size_t k = 0; k < active_.size(); ++k) {
        const std::uint32_t i = active_[k];
        double dt = particle_timestep(P, f, limits_, i);
        start.push_back(static_cast<std::uint32_t>(ngb.size()));
        if (prm_.limiter)
          neighbours(i, [&](std::uint32_t j) {
            ngb.push_back(j);
            dt = std::min(dt, cfl_[j]);
          });
        dt_[i] = dt;
        int b = bin_for(dt, delta);
        while (b <= tick_bits && now % (ticks >> b) != 0) ++b;  // the present tick must start the step
        if (b > tick_bits) bad = std::min<std::size_t>(bad, i);
        old_bin_[i] = std::min(b, tick_bits);
        start_[i] = now;
      }
      start.push_back(static_cast<std::uint32_t>(ngb.size()));
      // (the loop's end is a barrier: every provisional bin is in old_bin_ now)
      std::size_t mine = 0;
#pragma omp for schedule(static)
      for (std::size_t k = 0; k < active_.size(); ++k) {
        const std::uint32_t i = active_[k];
        int finest = 0;
        for (std::uint32_t m = start[mine]; m < start[mine + 1]; ++m) finest = std::max(finest, old_bin_[ngb[m]]);
        int b = old_bin_[i];
        while (b < finest - 2 || now % (ticks >> b) != 0) ++b;
        bin_[i] = b;
        end_[i] = now + (ticks >> b);
        for (std::uint32_t m = start[mine]; m < start[mine + 1]; ++m) {
          const std::uint32_t j = ngb[m];
          if (in_set_[j] || old_bin_[j] >= b - 2) continue;
          std::atomic_ref<int> w(wanted_[j]);
          int seen = w.load(std::memory_order_relaxed);
          while (seen < b - 2 && !w.compare_exchange_weak(seen, b - 2, std::memory_order_relaxed)) {
          }
        }
        ++mine;
      }
#pragma omp for schedule(static)
      for (std::size_t j = 0; j < n; ++j) {
        const int b = wanted_[j];
        if (b < 0) continue;
        // The next tick of the finer bin after now (start_ is a tick of it: coarser bins'
        // ticks are finer bins' ticks).
        const Tick len = ticks >> b;
        const Tick e = (now / len + 1) * len;
        if (e < end_[j]) {
          end_[j] = e;
          bin_[j] = b;
          ++woken;
        }
      }
    }
    if (bad < n) return collapse(bad, dt_[bad], delta, t);
    stats_.wakeups += woken;
    return std::nullopt;
  }

  IndividualStepsParams prm_;
  TimestepParams limits_;
  double support_;
  TimeBinStats stats_;
  std::vector<double> dt_, since_, du_old_, cfl_;
  std::array<std::vector<double>, D> a_old_;
  std::vector<Tick> start_, end_;
  std::vector<int> bin_, old_bin_, wanted_;
  std::vector<std::uint8_t> in_set_;
  std::vector<std::uint32_t> active_;
};

}  // namespace bsph
