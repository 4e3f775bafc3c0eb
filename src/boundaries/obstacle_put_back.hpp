#pragma once
// Rigid obstacles' last line of defence: a real particle found inside an obstacle is put
// back outside, reflected in the nearest boundary point with its normal velocity reversed,
// and counted. Every scene with obstacles has one, whichever the treatment: the mirror images
// (boundaries/obstacle_mirrors.hpp) leave particles just inside at acute corners and tips,
// and the skew-gradient wall particles (boundaries/skew_gradient_walls.hpp) let the fluid
// drift into the wedges' tips while at rest (docs/validation.md, "Obstacles"). A working
// surface keeps the count small; summary.json and the run's log report it.
#include <array>
#include <cstddef>
#include <cstdint>

#include "boundaries/boundary.hpp"
#include "boundaries/obstacle_shapes.hpp"
#include "boundaries/wall_geometry.hpp"
#include "sph/particles.hpp"

namespace bsph {

class ObstaclePutBack final : public Boundary<2> {
 public:
  explicit ObstaclePutBack(const WallGeometry& geometry);

  void confine(Particles<2>& P, const EvalContext& ctx, EvalReport&) override { confine(P, ctx.time); }
  void summarize(nlohmann::json& summary, std::vector<std::string>& report) const override;

  struct Bounce {
    std::int64_t id = -1;
    double time = 0.0;
    std::array<double, 2> x{};  // where it was found inside
    int obstacle = -1;
  };

  // Puts back every real particle found inside an obstacle; returns how many.
  std::size_t confine(Particles<2>& P, double time);

  std::uint64_t bounced() const { return bounced_; }
  double deepest() const { return deepest_; }  // the largest depth inside at which one was found (m)
  const Bounce& first_bounce() const { return first_; }

 private:
  ObstacleShapes shapes_;
  std::uint64_t bounced_ = 0;
  double deepest_ = 0.0;
  Bounce first_;
};

}  // namespace bsph
