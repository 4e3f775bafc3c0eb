#pragma once
// One evaluation of the time derivatives at the particles' current state, in the order of
// docs/architecture: boundaries refresh ghosts -> neighbour cells -> density and h -> EOS
// -> pair forces. The pieces are chosen at assembly (make_evaluator) and fixed for the run.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "boundaries/box_ghosts.hpp"
#include "boundaries/obstacle_mirrors.hpp"
#include "boundaries/obstacle_put_back.hpp"
#include "boundaries/open_buffers.hpp"
#include "boundaries/skew_gradient_walls.hpp"
#include "diagnostics/particle_fault.hpp"
#include "diagnostics/wall_force_probe.hpp"
#include "materials/material_table.hpp"
#include "physics/conductivity_switch.hpp"
#include "physics/multimass_correction.hpp"
#include "physics/viscosity_switch.hpp"
#include "sph/density_h.hpp"
#include "sph/eval_context.hpp"
#include "sph/predictor_corrector.hpp"

namespace bsph {

struct EvalReport {
  DensityHStats density;
  std::size_t ghosts = 0;
  std::size_t reflected = 0;  // particles that crossed a mirror wall and were bounced back
  std::size_t dry_walls = 0;  // obstacle wall particles with no fluid within reach
  std::size_t buffers = 0;    // open faces' buffer particles, the first entries after the reals
  std::optional<ParticleFault> fault;
};

template <int D>
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Open faces (inflow/outflow buffers), owned by the simulation; only scenes that have them.
  void attach(OpenBuffers<D>* open) { open_ = open; }
  // The wall whose load is measured (diagnostics/wall_force_probe.hpp); only scenes with a
  // [wall_load] pay for the split of the pair sums it needs.
  void attach(WallForceProbe* wall) { wall_ = wall; }
  // Rigid obstacles (sgWBT, Eqs. 28-31), owned by the simulation; planar scenes with an
  // [obstacles] table only.
  void attach(SkewGradientWalls<D>* walls) { walls_ = walls; }
  // Or rigid obstacles by mirror images of the fluid (boundaries/obstacle_mirrors.hpp).
  void attach(ObstacleMirrors* mirrors) { mirrors_ = mirrors; }
  // With either: the put-back of reals found inside an obstacle.
  void attach(ObstaclePutBack* put_back) { put_back_ = put_back; }
  // Recomputes f (and the solved fields of P) at the current state. ctx.elapsed (time since
  // the last evaluation) predicts h; ctx.may_reorder allows re-sorting the particles by cell
  // (only when no integrator state is live); switches update at half steps.
  virtual EvalReport evaluate(Particles<D>& P, Derivatives<D>& f, const EvalContext& ctx) = 0;

 protected:
  OpenBuffers<D>* open_ = nullptr;
  WallForceProbe* wall_ = nullptr;
  SkewGradientWalls<D>* walls_ = nullptr;
  ObstacleMirrors* mirrors_ = nullptr;
  ObstaclePutBack* put_back_ = nullptr;
};

struct EvaluatorConfig {
  KernelType kernel = KernelType::WendlandC6;
  DensityHParams density;
  double alpha = 1.0, beta = 2.0;  // constant alpha; 0 (and no switch): no viscosity term
  double kappa = 1.0;              // constant kappa; 0 (and no switch): no conductivity term
  bool viscosity_switch = false;   // Cullen & Dehnen, Eqs. (9)-(12): alpha per particle
  bool conductivity_switch = false;  // Eqs. (13)-(15): kappa per particle
  ViscositySwitchParams visc_switch;
  ConductivitySwitchParams cond_switch;
  bool multimass = false;  // Eqs. (23)-(27); only where masses differ
  MultimassForm multimass_form = MultimassForm::Conservative;
  double eps_psi = 0.1;
  int reorder_interval = 20;
};

template <int D>
std::unique_ptr<Evaluator<D>> make_evaluator(const EvaluatorConfig& cfg, const BoxDomain<D>& box,
                                             const MaterialTable& materials);

extern template std::unique_ptr<Evaluator<1>> make_evaluator<1>(const EvaluatorConfig&, const BoxDomain<1>&,
                                                                const MaterialTable&);
extern template std::unique_ptr<Evaluator<2>> make_evaluator<2>(const EvaluatorConfig&, const BoxDomain<2>&,
                                                                const MaterialTable&);

}  // namespace bsph
