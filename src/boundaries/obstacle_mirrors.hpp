#pragma once
// Rigid obstacles by local mirror images: every fluid particle within one kernel support of
// an obstacle gets an image across the nearest point of that obstacle's boundary, with the
// particle's state and its velocity reflected (free slip: the normal component; no slip:
// both). It is the box's mirror wall (boundaries/box_ghosts.hpp, Monaghan's ghost-particle
// wall) applied face by face to a polygon, so a flat face behaves exactly as a mirror face at
// any compression, which the fixed wall-particle lattice of Eqs. (28)-(31) cannot do
// (docs/decisions.md, "Obstacle walls").
//
// The image of x across its nearest boundary point q is 2q - x: the reflection in the face's
// line when q lies inside an edge, the point reflection in a vertex otherwise. Images that
// would land outside the obstacle (beyond a thin wedge tip) are dropped, so no image sits
// among the fluid. Inside a wedge thinner than two supports the images of its two faces'
// fluid overlap, and near its base the fluid sees both: the quiescent trap's noise
// (docs/validation.md). Concave corners of merged obstacles get one image per particle,
// across the nearer face (docs/decisions.md).
//
// As a boundary: the images are its ghosts; after the density stage they take their sources'
// state; after the pair forces, what the multimass correction traded with them goes back to
// their sources (boundaries/image_exchange_return.hpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "boundaries/boundary.hpp"
#include "boundaries/image_exchange_return.hpp"
#include "boundaries/obstacle_shapes.hpp"
#include "boundaries/wall_geometry.hpp"
#include "sph/particles.hpp"
#include "sph/vec.hpp"

namespace bsph {

class ObstacleMirrors final : public Boundary<2> {
 public:
  ObstacleMirrors(const WallGeometry& geometry, bool no_slip);

  void add_ghosts(Particles<2>& P, GhostTable&, const GhostRequest& req, EvalReport&) override { inject(P, req.width); }
  bool after_density(Particles<2>& P, GhostTable&, const CellGrid<2>&) override {
    refresh(P);
    return true;
  }
  void after_forces(const Particles<2>& P, Derivatives<2>& f, const ForceStage<2>& stage) override {
    if (stage.trades) image_return_.apply(P, stage.grid, stage.reach, stage.cache, *this, stage.ghosts, *stage.trades, f.a,
                                        f.dudt, f.dmdt);
  }
  void summarize(nlohmann::json& summary, std::vector<std::string>& report) const override;
  // The last evaluation's images (the cells between steps still list them).
  void persist(StateArchive& ar) override {
    ar.section("obstacle mirrors");
    ar(first_image_, source_, normal_, count_, offset_);
  }

  // Appends the images of the reals within `width` of an obstacle at the end of P. Their
  // state is set by refresh() once the reals' density and pressure are solved.
  void inject(Particles<2>& P, double width);
  void refresh(Particles<2>& P) const;

  std::size_t count() const { return source_.size(); }
  // Image k sits at entry first() + k of P and reflects the real source(k).
  std::size_t first() const { return first_image_; }
  std::uint32_t source(std::size_t k) const { return source_[k]; }
  // How image k's velocity follows from its source's (sph/mass_trades.hpp).
  Reflection<2> reflection(std::size_t k) const { return {Vec<2>(normal_[0][k], normal_[1][k]), no_slip_}; }

 private:
  // The images of (x, y) within `width` of each shape, appended through emit(q, n).
  template <class Emit>
  void images_of(double x, double y, double width, Emit&& emit) const;

  ObstacleShapes shapes_;
  bool no_slip_;
  std::size_t first_image_ = 0;
  std::vector<std::uint32_t> source_;               // real particle each image reflects
  std::array<std::vector<double>, 2> normal_;       // unit normal of the reflection, per image
  std::vector<std::uint32_t> count_, offset_;       // per real, images made and where
  ImageExchangeReturn image_return_;                // with the multimass correction only
};

}  // namespace bsph
