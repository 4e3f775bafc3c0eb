#pragma once
// One step of the predictor-corrector (Eqs. 32-34) or of the leapfrog as the driver, the tests
// and the benchmark all take it: each evaluation told its stage, the time of the state it
// evaluates and the time since the previous one. The predictor-corrector's evaluation at the
// full step may re-sort the particles (no integrator state is live then); the leapfrog's
// single evaluation may not (its last kick follows), so the open faces' exchanges and the
// re-sorting come before the step, with the derivatives carried along.
#include <utility>
#include <variant>

#include "sim/evaluator.hpp"
#include "sph/leapfrog.hpp"
#include "sph/predictor_corrector.hpp"

namespace bsph {

// The evaluation at the start of a run (time t), before any step.
template <int D>
EvalReport first_evaluation(Evaluator<D>& eval, Particles<D>& P, Derivatives<D>& f, double t) {
  return eval.evaluate(P, f, EvalContext{.stage = Stage::Full, .elapsed = 0.0, .time = t, .may_reorder = false, .first = true});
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
                                            .first = false}));
  });
}

template <int D, class OnEvaluation>
void step_once(Evaluator<D>& eval, Leapfrog<D>& integrator, Particles<D>& P, Derivatives<D>& f, double t, double dt,
               OnEvaluation&& on_evaluation) {
  eval.between_steps(P, f, t);
  integrator.step(P, f, dt, [&](Stage stage, double elapsed) {
    on_evaluation(eval.evaluate(
        P, f, EvalContext{.stage = stage, .elapsed = elapsed, .time = t + dt, .may_reorder = false, .first = false}));
  });
}

// The scene's integrator, one of the two, as the driver, the tests and the benchmark hold it.
template <int D>
using Integrator = std::variant<PredictorCorrector<D>, Leapfrog<D>>;

template <int D>
Integrator<D> make_integrator(bool leapfrog) {
  return leapfrog ? Integrator<D>{Leapfrog<D>{}} : Integrator<D>{PredictorCorrector<D>{}};
}

template <int D, class OnEvaluation>
void step_once(Evaluator<D>& eval, Integrator<D>& integrator, Particles<D>& P, Derivatives<D>& f, double t, double dt,
               OnEvaluation&& on_evaluation) {
  std::visit([&](auto& in) { step_once(eval, in, P, f, t, dt, on_evaluation); }, integrator);
}

}  // namespace bsph
