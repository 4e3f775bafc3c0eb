#pragma once
// One step of the predictor-corrector (Eqs. 32-34) or of the leapfrog as the driver, the tests
// and the benchmark all take it: each evaluation told its stage, the time of the state it
// evaluates and the time since the previous one. The predictor-corrector's evaluation at the
// full step may re-sort the particles (no integrator state is live then); the leapfrog's
// single evaluation may not (its last kick follows), so the open faces' exchanges and the
// re-sorting come before the step, with the derivatives carried along.
#include <cstdint>
#include <type_traits>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "sim/evaluator.hpp"
#include "sph/individual_steps.hpp"
#include "sph/leapfrog.hpp"
#include "sph/predictor_corrector.hpp"

namespace bsph {

// The evaluation at the start of a run (time t), before any step.
template <int D>
EvalReport first_evaluation(Evaluator<D>& eval, Particles<D>& P, Derivatives<D>& f, double t) {
  return eval.evaluate(P, f,
                       EvalContext{.stage = Stage::Full,
                                   .elapsed = 0.0,
                                   .time = t,
                                   .may_reorder = false,
                                   .first = true,
                                   .step_end = true,
                                   .active = {},
                                   .since = nullptr});
}

// Advances P from time t by dt; f holds the derivatives at the current state on entry and at
// the new one on exit. on_evaluation(EvalReport&&) receives each evaluation's report as it
// comes (the driver stops at a fault there, before the step goes on).
template <int D, class OnEvaluation>
void step_once(Evaluator<D>& eval, PredictorCorrector<D>& integrator, Particles<D>& P, Derivatives<D>& f, double t,
               double dt, OnEvaluation&& on_evaluation) {
  integrator.step(P, f, dt, [&](Stage stage, double elapsed) {
    on_evaluation(eval.evaluate(P, f,
                                EvalContext{.stage = stage,
                                            .elapsed = elapsed,
                                            .time = t + (stage == Stage::Full ? dt : 0.5 * dt),
                                            .may_reorder = stage == Stage::Full,
                                            .first = false,
                                            .step_end = stage == Stage::Full,
                                            .active = {},
                                            .since = nullptr}));
  });
}

template <int D, class OnEvaluation>
void step_once(Evaluator<D>& eval, Leapfrog<D>& integrator, Particles<D>& P, Derivatives<D>& f, double t, double dt,
               OnEvaluation&& on_evaluation) {
  eval.between_steps(P, f, t, 0.5 * dt);  // the first kick's rates act for half the step
  integrator.step(P, f, dt, [&](Stage stage, double elapsed) {
    on_evaluation(eval.evaluate(P, f,
                                EvalContext{.stage = stage,
                                            .elapsed = elapsed,
                                            .time = t + dt,
                                            .may_reorder = false,
                                            .first = false,
                                            .step_end = true,
                                            .active = {},
                                            .since = nullptr}));
  });
}

// A macro step of individual time steps (sph/individual_steps.hpp): the exchanges and the
// re-sorting before it, as for the leapfrog, then one evaluation for every set of particles
// whose steps end together. A step that cannot be taken reaches on_evaluation as a fault.
template <int D, class OnEvaluation>
std::uint64_t step_once(Evaluator<D>& eval, IndividualSteps<D>& integrator, Particles<D>& P, Derivatives<D>& f,
                        double t, double dt, OnEvaluation&& on_evaluation) {
  eval.between_steps(P, f, t, 0.0);  // no mass trades: the parser refuses multimass here
  bool ok = true;
  return integrator.step(
      P, f, t, dt,
      [&](const ActiveSet& active, const double* since, double elapsed, double time) {
        EvalReport report = eval.evaluate(P, f,
                                          EvalContext{.stage = Stage::Single,
                                                      .elapsed = elapsed,
                                                      .time = time,
                                                      .may_reorder = false,
                                                      .first = false,
                                                      .active = active,
                                                      .since = since});
        ok = !report.fault;
        // The run's failure report gives the macro step's start; the evaluation's own time:
        if (report.fault) report.fault->detail += fmt::format(" (at t = {:.6g} s, inside the step)", time);
        on_evaluation(std::move(report));
        return ok;
      },
      [&] { return NeighbourCells<D>{eval.cells(), eval.ghosts().origin}; },
      [&](ParticleFault fault) {
        EvalReport report;
        report.fault = std::move(fault);
        on_evaluation(std::move(report));
      });
}

// The scene's integrator as the driver, the tests and the benchmark hold it.
template <int D>
using Integrator = std::variant<PredictorCorrector<D>, Leapfrog<D>, IndividualSteps<D>>;

struct IntegratorChoice {
  bool leapfrog = true;  // false: the paper's predictor-corrector
  bool individual_steps = false;  // with the leapfrog only
  IndividualStepsParams individual;
};

template <int D>
Integrator<D> make_integrator(const IntegratorChoice& c, const TimestepParams& limits, double support) {
  if (c.individual_steps) return Integrator<D>{IndividualSteps<D>{c.individual, limits, support}};
  return c.leapfrog ? Integrator<D>{Leapfrog<D>{}} : Integrator<D>{PredictorCorrector<D>{}};
}

// The longest step the integrator can take from here, given the global step dt (the
// shortest every particle allows): dt itself, or individual steps' macro step.
template <int D>
double longest_step(Integrator<D>& integrator, const Particles<D>& P, const Derivatives<D>& f, double dt) {
  if (auto* its = std::get_if<IndividualSteps<D>>(&integrator)) return its->macro_step(P, f, dt);
  return dt;
}

// Returns the particle-updates made (all reals for a global step).
template <int D, class OnEvaluation>
std::uint64_t step_once(Evaluator<D>& eval, Integrator<D>& integrator, Particles<D>& P, Derivatives<D>& f, double t,
                        double dt, OnEvaluation&& on_evaluation) {
  return std::visit(
      [&](auto& in) -> std::uint64_t {
        if constexpr (std::is_same_v<std::decay_t<decltype(in)>, IndividualSteps<D>>) {
          return step_once(eval, in, P, f, t, dt, on_evaluation);
        } else {
          step_once(eval, in, P, f, t, dt, on_evaluation);
          return P.n_real;
        }
      },
      integrator);
}

}  // namespace bsph
