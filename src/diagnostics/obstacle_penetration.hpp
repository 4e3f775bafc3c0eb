#pragma once
// Counts, after every step, the fluid particles left inside an obstacle. By then the
// put-back (boundaries/obstacle_put_back.hpp) has moved out every particle the step's final
// positions put inside, and counted them (summary.json `particles_inside_max`); what this
// sees is what the put-back could not mend: a particle it put into another obstacle, or all
// of them when `obstacles.put_back = false`. It watches and never moves a particle.
#include <algorithm>
#include <array>
#include <cstdint>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "boundaries/wall_geometry.hpp"
#include "diagnostics/run_observer.hpp"

namespace bsph {

template <int D>
class ObstaclePenetration final : public RunObserver<D> {
 public:
  explicit ObstaclePenetration(const WallGeometry& g) : g_(g) {}

  void on_step(const Particles<D>& P, const StepInfo& info) override {
    if constexpr (D == 2) {
      std::size_t count = 0, first = P.n_real;
#pragma omp parallel for schedule(static) reduction(+ : count) reduction(min : first)
      for (std::size_t i = 0; i < P.n_real; ++i)
        if (g_.inside(P.x[0][i], P.x[1][i])) {
          ++count;
          first = std::min(first, i);
        }
      if (count == 0) return;
      particle_steps += count;
      if (count > most) most = count;
      if (!seen) {
        seen = true;
        first_time = info.time;
        first_id = P.id[first];
        first_x = {P.x[0][first], P.x[1][first]};
      }
    }
  }

  // Its keys of summary.json "obstacles", and the console line with what the surfaces and
  // the put-back wrote there (the boundaries summarize first, io/run_directory.cpp): slips at
  // tips and corners that a holding surface survives, or a leak (docs/validation.md, "Obstacles:
  // geometry tool, mirror-image surfaces, skew-gradient walls", has both kinds of run).
  void summarize(nlohmann::json& summary, std::vector<std::string>& report) const override {
    auto& o = summary["obstacles"];
    o["obstacles"] = g_.obstacles.size();
    o["geometry"] = "geometry/walls.vtp";
    o["left_inside_max"] = most;
    o["particle_steps_left_inside"] = particle_steps;
    if (seen) o["first_left_inside"] = {{"time", first_time}, {"particle_id", first_id}, {"x", {first_x[0], first_x[1]}}};
    if (o.contains("treatment") && o.contains("bounced"))
      report.push_back(fmt::format("  obstacles ({}): {} particles inside at a step's end at most, {} found inside at "
                                   "any stage and put back (deepest {:.2g} m), {} left inside after a step at most",
                                   o["treatment"].get<std::string>(), o["particles_inside_max"].get<long>(),
                                   o["bounced"].get<long>(), o["bounced_deepest_m"].get<double>(), most));
  }

  void persist(StateArchive& ar) override {
    ar.section("obstacle penetration");
    ar(seen, most, particle_steps, first_time, first_id, first_x);
  }

  bool seen = false;
  std::size_t most = 0;                 // the largest count after any one step
  std::uint64_t particle_steps = 0;     // sum over steps of the count
  double first_time = 0.0;              // when the first was seen
  std::int64_t first_id = -1;           // and which particle, where
  std::array<double, 2> first_x{};

 private:
  const WallGeometry& g_;
};

}  // namespace bsph
