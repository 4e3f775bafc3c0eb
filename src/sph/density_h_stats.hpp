#pragma once
// What one density/h solve (sph/density_h.hpp) reports.
#include <cstddef>
#include <cstdint>

namespace bsph {

struct DensityHStats {
  std::uint64_t iterations = 0;   // total kernel-sum passes
  std::uint64_t neighbours = 0;   // total neighbours within 2h (self included)
  std::uint64_t regathers = 0;    // candidate lists rebuilt because h grew past the skin
  std::size_t failures = 0;       // particles that did not converge
  std::int64_t first_failure = -1;  // index of one such particle
  double h_max = 0.0;
};

}  // namespace bsph
