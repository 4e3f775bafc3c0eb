#pragma once
// The quiescent trap (cases/trap/quiescent_trap.toml) at two spacings, and how much its noise
// fell between them: fine over coarse for the late means of [stillness] and for the energy
// drift. Both runs must complete with no particle inside an obstacle.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "support/scene_run.hpp"

namespace bsph::test {

struct QuiescentRatios {
  double rms_speed = 0.0, density_spread = 0.0, energy_drift = 0.0;
};

inline QuiescentRatios quiescent_ratios(const std::string& coarse_dx, const std::string& fine_dx) {
  auto run = [](const std::string& dx) {
    const auto s = run_case("cases/trap/quiescent_trap.toml", {"resolution.spacing=" + dx});
    EXPECT_EQ(s["status"], "completed") << dx;
    EXPECT_EQ(s["obstacles"]["particles_inside_max"].get<long>(), 0) << dx;
    return s;
  };
  const auto coarse = run(coarse_dx), fine = run(fine_dx);
  auto late = [&](const char* what) {
    return fine["stillness"][what]["late_mean"].get<double>() / coarse["stillness"][what]["late_mean"].get<double>();
  };
  auto drift = [](const nlohmann::json& s) { return std::abs(s["conservation"]["energy"]["relative_drift"].get<double>()); };
  return {late("rms_speed"), late("density_spread"), drift(fine) / drift(coarse)};
}

// Halving the spacing must take the rms speed below 0.65 and the density spread below 0.75 of
// their values (first order gives 0.5, no convergence 1; the margin covers the late means'
// fluctuation) and the energy drift below 0.5 (at least first order). The measured ratios:
// Bounds: docs/validation.md, "Obstacles: geometry tool, mirror-image surfaces, skew-gradient walls (cases/trap/)",
// item "Quiescent air around the trap".
inline void expect_quiescent_noise_halves(const std::string& coarse_dx, const std::string& fine_dx) {
  const QuiescentRatios r = quiescent_ratios(coarse_dx, fine_dx);
  EXPECT_LT(r.rms_speed, 0.65);
  EXPECT_LT(r.density_spread, 0.75);
  EXPECT_LT(r.energy_drift, 0.5);
}

}  // namespace bsph::test
