#pragma once
// Rigid obstacles' last line of defence: a real particle found inside an obstacle is put
// back outside, reflected in the nearest boundary point with its normal velocity reversed,
// and counted. Every scene with obstacles has one, whichever the treatment: the mirror images
// (boundaries/obstacle_mirrors.hpp) leave particles just inside at acute corners and tips,
// and the skew-gradient wall particles (boundaries/skew_gradient_walls.hpp) let the fluid
// drift into the wedges' tips while at rest (docs/validation.md, "Obstacles"). A working
// surface keeps the count small; summary.json and the run's log report it.
// It also counts the particles inside at each step's final positions, before it puts them
// back (EvalContext::step_end): the measure of how well the surfaces hold, which
// a check after the step could not see, the put-back having run by then. With
// `obstacles.put_back = false` it only counts.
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
  explicit ObstaclePutBack(const WallGeometry& geometry, bool put_back = true);

  void confine(Particles<2>& P, const EvalContext& ctx, EvalReport&) override {
    confine(P, ctx.time, ctx.step_end);
  }
  void summarize(nlohmann::json& summary, std::vector<std::string>& report) const override;

  struct Bounce {
    std::int64_t id = -1;
    double time = 0.0;
    std::array<double, 2> x{};  // where it was found inside
    int obstacle = -1;
  };

  // Puts back every real particle found inside an obstacle (unless put_back is off);
  // returns how many were inside. `step_end`: the positions are a step's final ones.
  std::size_t confine(Particles<2>& P, double time, bool step_end = false);

  std::uint64_t bounced() const { return bounced_; }
  void persist(StateArchive& ar) override {
    ar.section("obstacle put-back");
    ar(bounced_, deepest_, first_, inside_most_, inside_steps_, first_inside_);
  }
  double deepest() const { return deepest_; }  // the largest depth inside at which one was found (m)
  const Bounce& first_bounce() const { return first_; }
  // At the steps' final positions: the most inside at once, their sum over steps, the first.
  std::size_t inside_most() const { return inside_most_; }
  std::uint64_t inside_steps() const { return inside_steps_; }
  const Bounce& first_inside() const { return first_inside_; }

 private:
  ObstacleShapes shapes_;
  bool put_back_;
  std::uint64_t bounced_ = 0;
  double deepest_ = 0.0;
  Bounce first_;
  std::size_t inside_most_ = 0;
  std::uint64_t inside_steps_ = 0;
  Bounce first_inside_;
};

}  // namespace bsph
