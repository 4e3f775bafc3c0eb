#pragma once
// The time loop: choose dt, advance with the scene's integrator (the paper's
// predictor-corrector or the leapfrog), check the state, and tell the observers. Output
// times and the end time are hit exactly by shortening the step.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "diagnostics/run_observer.hpp"
#include "diagnostics/stability_check.hpp"
#include "sim/evaluator.hpp"
#include "sim/step.hpp"
#include "sim/stop_request.hpp"
#include "sph/predictor_corrector.hpp"
#include "sph/state_between_steps.hpp"
#include "sph/timestep.hpp"

namespace bsph {

// When a run saves its state (docs/output.md, "Checkpoints and restart"): every `interval`
// of simulated time, every `wall_minutes` of wall-clock time (0: not), and always when a
// signal stops it.
struct CheckpointSchedule {
  double interval = 0.0;
  double wall_minutes = 0.0;
};

struct DriverConfig {
  double end_time = 0.0;
  double output_interval = 0.0;  // 0: snapshots at start and end only
  long max_steps = 100000000;
  double dt_collapse = 1e-5;  // fraction of the first step's dt below which the run stops
  TimestepParams timestep;
  IntegratorChoice integrator;  // Eqs. (32)-(34), or the leapfrog (with individual steps)
  CheckpointSchedule checkpoint;
};

class UnstableRun : public std::runtime_error {
 public:
  explicit UnstableRun(RunFailure f) : std::runtime_error(f.fault.quantity + ": " + f.fault.detail), failure(std::move(f)) {}
  RunFailure failure;
};

template <int D>
class Driver {
 public:
  Driver(DriverConfig cfg, Particles<D>& P, Evaluator<D>& eval)
      : cfg_(cfg), P_(P), eval_(eval), integrator_(make_integrator<D>(cfg.integrator, cfg.timestep, eval.support())) {
    if (auto* its = std::get_if<IndividualSteps<D>>(&integrator_)) info_.bins = &its->stats();
  }

  void add_observer(RunObserver<D>* o) { observers_.push_back(o); }
  const StepInfo& info() const { return info_; }

  // Called after a step when a checkpoint is due (cfg.checkpoint) and when a signal stops
  // the run, before the stop's own snapshot: it saves the run's state (persist) so that a
  // restart continues from the end of that step.
  void on_checkpoint(std::function<void(const StepInfo&)> write) { checkpoint_ = std::move(write); }

  // Runs to the end time, or to the end of the step in which a stop was requested
  // (info().stopped_by); throws UnstableRun (after telling the observers) on a fault.
  void run() {
    last_ = first_evaluation(eval_, P_, f_, info_.time);
    info_.eval = &last_;
    check(last_.fault);
    for (auto* o : observers_) o->on_start(P_, info_);
    for (auto* o : observers_) o->on_snapshot(P_, info_);
    outputs_ = 1;
    checkpoints_ = 1;
    advance();
  }

  // Goes on from the state a checkpoint restored (persist, loading) as run() would have.
  // (A forced restart may have changed the output interval: the next output is then the
  // first of the new series after the time reached; for an unchanged one it already is.)
  void resume() {
    info_.eval = &last_;
    const double eps = 1e-12 * std::max(cfg_.end_time, 1e-300);
    while (output_time(outputs_) < std::min(info_.time + eps, cfg_.end_time)) ++outputs_;
    advance();
  }

  // The whole run's state, both ways (sph/state_archive.hpp): the time loop's, the particles
  // and their rates, the integrator's, the evaluator's with its boundaries', and every
  // observer's. Saving only reads.
  void persist(StateArchive& ar) {
    ar.section("time loop");
    ar.expect(observers_.size(), "the number of observers");
    ar(info_.time, info_.step, info_.dt, info_.dt_limit, info_.limit, info_.particle_updates, dt_first_, outputs_,
       checkpoints_, last_.density, last_.ghosts, last_.reflected, last_.buffers);
    P_.persist(ar);
    ar.section("rates");
    ar(f_);
    if (auto* its = std::get_if<IndividualSteps<D>>(&integrator_)) its->persist(ar);
    eval_.persist(ar);
    for (auto* o : observers_) o->persist(ar);
  }

  const Derivatives<D>& derivatives() const { return f_; }

 private:
  // Output times k * interval, computed afresh each time so they carry no summed round-off;
  // checkpoint times likewise.
  double output_time(long k) const {
    return cfg_.output_interval > 0.0 ? std::min(cfg_.end_time, k * cfg_.output_interval) : cfg_.end_time;
  }

  void advance() {
    const double end = cfg_.end_time;
    const double eps = 1e-12 * std::max(end, 1e-300);
    double next_out = output_time(outputs_);
    auto last_checkpoint = std::chrono::steady_clock::now();
    while (info_.time < end - eps) {
      if (info_.step >= cfg_.max_steps)
        throw_failure({no_particle, "step count", fmt::format("reached time.max_steps = {} before the end time", cfg_.max_steps), {}});
      const TimestepChoice ch = choose_timestep(P_, f_, cfg_.timestep);
      if (!(ch.dt > 0.0) || !std::isfinite(ch.dt))
        throw_failure({ch.particle, "time step", fmt::format("dt = {} set by the {} limit is not positive and finite",
                                                             ch.dt, dt_limit_names[static_cast<int>(ch.limit)]),
                                             {}});
      if (dt_first_ == 0.0) dt_first_ = ch.dt;
      if (ch.dt < cfg_.dt_collapse * dt_first_)
        throw_failure({ch.particle, "time step",
                       fmt::format("dt collapsed to {:.3e} s, below {:g} of the first step's {:.3e} s; the {} limit "
                                   "binds at this particle",
                                   ch.dt, cfg_.dt_collapse, dt_first_, dt_limit_names[static_cast<int>(ch.limit)]),
                       {}});
      // A global step is shortened only by the end time; an output time inside it gets the
      // state between the step's ends (sph/state_between_steps.hpp), so the output interval
      // leaves the run as it is (docs/decisions.md, "Snapshots between steps"). A macro step
      // of individual steps still lands on output times: it is the slowest bin's, which can
      // span much of a run, and the particles that took many small steps inside it are not on
      // a line between its ends.
      const bool lands_on_outputs = std::holds_alternative<IndividualSteps<D>>(integrator_);
      const double dt = std::min({longest_step(integrator_, P_, f_, ch.dt), end - info_.time,
                                  lands_on_outputs ? next_out - info_.time : end - info_.time});
      const double t_before = info_.time;
      double t_after = info_.time + dt;  // snapped to the time the step was cut to land on
      if (end - info_.time <= dt) t_after = end;
      else if (lands_on_outputs && next_out - info_.time <= dt) t_after = next_out;
      if (next_out < t_after - eps) before_ = P_;  // an output time inside the step
      const std::uint64_t updates = step_once(eval_, integrator_, P_, f_, info_.time, dt, [&](EvalReport&& report) {
        last_ = std::move(report);
        check(last_.fault);
      });
      info_.time = t_after;
      ++info_.step;
      info_.dt = dt;
      info_.dt_limit = ch.dt;
      info_.limit = ch.limit;
      info_.particle_updates += updates;
      check(scan_for_faults(P_));
      for (auto* o : observers_) o->on_step(P_, info_);
      bool snapshot = false;
      while (next_out < info_.time - eps) {  // output times inside the step
        StepInfo at = info_;
        at.time = next_out;
        state_between_steps(before_, t_before, P_, info_.time, next_out, between_);
        for (auto* o : observers_) o->on_snapshot(between_, at);
        next_out = output_time(++outputs_);
      }
      if (info_.time >= next_out - eps) {  // one at the step's end
        snapshot = true;
        for (auto* o : observers_) o->on_snapshot(P_, info_);
        next_out = output_time(++outputs_);
      }
      const bool stop = stop_request().load() != 0 && info_.time < end - eps;
      // A checkpoint at the first step's end past each k * interval of simulated time (the
      // steps are not shortened for it, so a run with checkpoints takes the same steps as
      // one without), or after wall_minutes of wall-clock time.
      const auto now = std::chrono::steady_clock::now();
      bool due = cfg_.checkpoint.interval > 0.0 && info_.time >= checkpoints_ * cfg_.checkpoint.interval - eps;
      while (cfg_.checkpoint.interval > 0.0 && info_.time >= checkpoints_ * cfg_.checkpoint.interval - eps) ++checkpoints_;
      due |= cfg_.checkpoint.wall_minutes > 0.0 &&
             std::chrono::duration<double>(now - last_checkpoint).count() >= 60.0 * cfg_.checkpoint.wall_minutes;
      if (checkpoint_ && (due || stop) && info_.time < end - eps) {
        checkpoint_(info_);
        last_checkpoint = std::chrono::steady_clock::now();
      }
      // A signal ends the run here, after a whole step, with the state it reached kept as a
      // snapshot and every observer finished as at the end time.
      if (stop) {
        info_.stopped_by = stop_request().load();
        if (!snapshot)
          for (auto* o : observers_) o->on_snapshot(P_, info_);
        break;
      }
    }
    for (auto* o : observers_) o->on_finish(P_, info_);
  }

  void check(const std::optional<ParticleFault>& fault) {
    if (fault) throw_failure(*fault);
  }
  [[noreturn]] void throw_failure(ParticleFault fault) {
    RunFailure failure{std::move(fault), info_.time, info_.step};
    for (auto* o : observers_) o->on_failure(P_, info_, failure);
    throw UnstableRun(failure);
  }

  DriverConfig cfg_;
  Particles<D>& P_;
  Evaluator<D>& eval_;
  Derivatives<D> f_;
  Integrator<D> integrator_;
  EvalReport last_;
  StepInfo info_;
  double dt_first_ = 0.0;
  long outputs_ = 1;      // snapshots so far: the next is at output_time(outputs_)
  Particles<D> before_;   // the state before a step that spans an output time
  Particles<D> between_;  // the state at that time
  long checkpoints_ = 1;  // the next checkpoint by simulated time is at checkpoints_ * interval
  std::function<void(const StepInfo&)> checkpoint_;
  std::vector<RunObserver<D>*> observers_;
};

}  // namespace bsph
