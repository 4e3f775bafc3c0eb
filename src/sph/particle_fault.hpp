#pragma once
// What went wrong at one particle, for the stability report.
#include <cstddef>
#include <string>
#include <vector>

namespace bsph {

// For a fault of the run as a whole (a step budget exhausted), not of one particle.
inline constexpr std::size_t no_particle = static_cast<std::size_t>(-1);

struct ParticleFault {
  std::size_t index;     // into the particle arrays at the time of the fault
  std::string quantity;  // "h solve", "equation of state", "density", ...
  std::string detail;
  std::vector<std::size_t> others;  // further particles with the same kind of fault
};

}  // namespace bsph
