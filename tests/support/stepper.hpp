#pragma once
// Steps an assembled scene by hand (no output, no end time), for tests that look at the
// state after a given number of steps.
#include <string>

#include "io/scene_parser.hpp"
#include "sim/simulation.hpp"
#include "sim/step.hpp"

namespace bsph::test {

template <int D>
class Stepper {
 public:
  explicit Stepper(const std::string& scene_text, const std::vector<std::string>& overrides = {})
      : scene_(parse_scene_text(scene_text, "test.toml", overrides)),
        sim_(assemble<D>(scene_)),
        integrator_(make_integrator<D>(sim_->driver.integrator, sim_->driver.timestep, sim_->evaluator->support())) {
    first_evaluation(*sim_->evaluator, P(), f_, 0.0);
  }

  // Advances n steps at the scene's time-step limits, with its integrator; returns the time
  // reached.
  double step(int n) {
    for (int k = 0; k < n; ++k) {
      const double dt = longest_step(integrator_, P(), f_, choose_timestep(P(), f_, sim_->driver.timestep).dt);
      step_once(*sim_->evaluator, integrator_, P(), f_, t_, dt, [](EvalReport&&) {});
      t_ += dt;
    }
    return t_;
  }

  Particles<D>& P() { return sim_->particles; }
  Simulation<D>& sim() { return *sim_; }
  const Derivatives<D>& derivatives() const { return f_; }
  double time() const { return t_; }

 private:
  Scene scene_;
  std::unique_ptr<Simulation<D>> sim_;
  Derivatives<D> f_;
  Integrator<D> integrator_;
  double t_ = 0.0;
};

}  // namespace bsph::test
