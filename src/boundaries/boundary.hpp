#pragma once
// The one interface of every boundary: a fixed set of hooks at the points of an evaluation
// where boundaries act. The scene's boundaries sit in one ordered list; the evaluator calls
// each hook on every boundary of the list, in list order, at its point of the evaluation
// (docs/architecture.md draws the order):
//
//   after_step      the first evaluation and every full step, when no integrator state is
//                   live: particles enter and leave the run (open faces)
//   confine         every evaluation, before the neighbour search: real particles that
//                   crossed a boundary are put back (box faces, obstacles)
//   add_ghosts      before the neighbour search: neighbour-only entries are appended
//                   (buffers, wall particles, mirror images); a boundary sees the ghosts of
//                   those before it in the list, which is how the box's faces image them
//   after_density   after density and EOS: ghosts of a state of their own get it (obstacle
//                   images, skew-gradient walls)
//   refresh_images  after that: ghosts that copy another entry take its new state (the box's
//                   images); also before it, when a boundary's after_density reads images
//                   (reads_images: the skew-gradient walls average the fluid's)
//   after_forces    after the pair forces: corrections to the reals' rates (the mass the
//                   multimass correction traded with obstacle images goes back)
//   departed_trades between the leapfrog's steps, after after_step removed reals: the mass
//                   their last evaluation's trades would still have brought them (the
//                   partners that stay still trade it in the next first kick); the open
//                   faces book it with the mass that left
//   summarize       at the end: its part of summary.json, and lines of the console report
//
// A boundary implements only the hooks where it acts; the rest cost a virtual call per
// evaluation. The order of the list is the assembly's (sim/simulation.cpp): open faces,
// obstacles, the box's faces (which image everything before them, and confine the reals
// before the obstacles' put-back sees them), the put-back.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "boundaries/ghost_table.hpp"
#include "sph/cell_grid.hpp"
#include "sph/eval_context.hpp"
#include "sph/mass_trades.hpp"
#include "sph/pair_data.hpp"
#include "sph/particles.hpp"
#include "sph/predictor_corrector.hpp"
#include "sph/state_archive.hpp"
#include "sph/wide_neighbours.hpp"

namespace bsph {

// What add_ghosts is given: the evaluation, the reach of the neighbour search (one support
// of the largest h, with its skin), and whether the scene's terms exchange mass.
struct GhostRequest {
  const EvalContext& ctx;
  double width;
  bool exchanges_mass;
};

// What after_forces is given: the sums' neighbour grid, how far each entry's sweep reaches
// and per-entry cache, the ghosts, and the scene's mass-exchanging term (null when it has none).
template <int D>
struct ForceStage {
  const CellGrid<D>& grid;
  const WideNeighbours& reach;
  const PairCache& cache;
  const GhostTable& ghosts;
  const MassTrades<D>* trades;
};

template <int D>
class Boundary {
 public:
  virtual ~Boundary() = default;

  virtual void after_step(Particles<D>&, const EvalContext&) {}
  virtual void confine(Particles<D>&, const EvalContext&, EvalReport&) {}
  // Throws std::runtime_error when it cannot image the reach it is given (a smoothing length
  // grown past the box): the evaluation then stops at a fault.
  virtual void add_ghosts(Particles<D>&, GhostTable&, const GhostRequest&, EvalReport&) {}
  // Returns whether it changed the state of its ghosts (the images are refreshed after).
  virtual bool after_density(Particles<D>&, GhostTable&, const CellGrid<D>&) { return false; }
  virtual bool reads_images() const { return false; }
  virtual void refresh_images(Particles<D>&, GhostTable&) const {}
  virtual void after_forces(const Particles<D>&, Derivatives<D>&, const ForceStage<D>&) {}
  virtual void departed_trades(double /*mass*/) {}
  virtual void summarize(nlohmann::json&, std::vector<std::string>& /*report*/) const {}
  // For a checkpoint, both ways (sph/state_archive.hpp): every member its construction does
  // not fix, so that a restarted run goes on as this one would. Stateless boundaries keep
  // the default.
  virtual void persist(StateArchive&) {}
};

}  // namespace bsph
