#pragma once
// One evaluation of the time derivatives at the particles' current state, in the order of
// docs/architecture.md ("One evaluation"): the boundaries move and add ghosts -> neighbour
// cells -> density and h -> EOS -> the boundaries set their ghosts' state -> pair forces ->
// the boundaries correct the rates. The pieces (kernel, pair terms, boundaries) are chosen
// at assembly (sim/simulation.cpp) and fixed for the run.
#include <memory>
#include <vector>

#include "boundaries/boundary.hpp"
#include "diagnostics/wall_force_probe.hpp"
#include "materials/material_table.hpp"
#include "physics/programmed_burn.hpp"
#include "sim/pair_forces.hpp"
#include "sph/cell_grid.hpp"
#include "sph/density_h.hpp"
#include "sph/eval_context.hpp"
#include "sph/kernel.hpp"
#include "sph/predictor_corrector.hpp"

namespace bsph {

template <int D>
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Recomputes f (and the solved fields of P) at the current state. ctx.elapsed (time since
  // the last evaluation) predicts h; ctx.may_reorder allows re-sorting the particles by cell
  // (only when no integrator state is live); switches update at half steps.
  virtual EvalReport evaluate(Particles<D>& P, Derivatives<D>& f, const EvalContext& ctx) = 0;
  // Between two steps of an integrator whose evaluations may not change the particles (the
  // leapfrog), at the state's time t: the boundaries' exchanges of particles (open faces)
  // and, every reorder_interval calls, the re-sorting by the last evaluation's cells, with f
  // (the derivatives at this state) following every particle. `rates_act` is how long f's
  // rates still act on the particles that stay (the leapfrog's first half kick uses them):
  // what the mass trades of those that left would have brought them over it goes to the
  // boundaries (departed_trades), so that the open faces' mass balance holds.
  virtual void between_steps(Particles<D>& P, Derivatives<D>& f, double t, double rates_act) = 0;
  // The neighbour cells of the last evaluation (reals and ghosts at the state it saw; kept
  // valid across the re-sorting between steps) and what its ghosts are images of.
  virtual const CellGrid<D>& cells() const = 0;
  virtual const GhostTable& ghosts() const = 0;
  // The kernel's support in units of h (pairs interact within support max(h_i, h_j)).
  virtual double support() const = 0;
  // For a checkpoint, both ways (sph/state_archive.hpp): the last evaluation's cells and
  // ghosts (read between steps), its counters, the terms', the measured wall's and every
  // boundary's state, in list order.
  virtual void persist(StateArchive& ar) = 0;
};

struct EvaluatorConfig {
  KernelType kernel = KernelType::WendlandC6;
  DensityHParams density;
  PairTermsConfig terms;
  int reorder_interval = 20;
  // How often the ghost layer is rebuilt wider when the h solve grows h past it; beyond that
  // the evaluation stops with a fault rather than go on with neighbours missing.
  int ghost_attempts = 5;
  // The scene's explosive charges, if any (physics/programmed_burn.hpp): F scales the
  // pressure and sound speed after the EOS stage. Owned by the caller.
  const ProgrammedBurn* burn = nullptr;
  // 2D only: the meridional plane of an axisymmetric scene (physics/axisymmetry.hpp).
  bool axisymmetric = false;
};

// `boundaries`: the scene's, in evaluation order (boundaries/boundary.hpp), owned by the
// caller; `wall_probe`: the wall whose load is measured (diagnostics/wall_force_probe.hpp),
// if any: only scenes with a [wall_load] pay for the split of the pair sums it needs.
template <int D>
std::unique_ptr<Evaluator<D>> make_evaluator(const EvaluatorConfig& cfg, const MaterialTable& materials,
                                             std::vector<Boundary<D>*> boundaries, WallForceProbe* wall_probe = nullptr);

extern template std::unique_ptr<Evaluator<1>> make_evaluator<1>(const EvaluatorConfig&, const MaterialTable&,
                                                                std::vector<Boundary<1>*>, WallForceProbe*);
extern template std::unique_ptr<Evaluator<2>> make_evaluator<2>(const EvaluatorConfig&, const MaterialTable&,
                                                                std::vector<Boundary<2>*>, WallForceProbe*);

}  // namespace bsph
