#pragma once
// The box's faces alone (boundaries/box_ghosts.hpp), called as the evaluator calls them:
// the old ghosts dropped, `inject` appends ghosts of its own (as the boundaries before the
// box in the list would), then the box images everything within `width` of a face.
#include "boundaries/box_ghosts.hpp"

namespace bsph::test {

template <int D, class Inject>
GhostTable image_in_box(BoxGhosts<D>& box, Particles<D>& P, double width, Inject&& inject) {
  GhostTable table;
  P.resize(P.n_real);
  table.reset(P.n_real);
  inject(P);
  table.grow(P.size());
  const EvalContext ctx;
  EvalReport rep;
  box.add_ghosts(P, table, GhostRequest{ctx, width, false}, rep);
  return table;
}

template <int D>
GhostTable image_in_box(BoxGhosts<D>& box, Particles<D>& P, double width) {
  return image_in_box(box, P, width, [](Particles<D>&) {});
}

}  // namespace bsph::test
