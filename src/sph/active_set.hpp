#pragma once
// The real particles an evaluation brings up to date: all of them, or, with individual time
// steps (sph/individual_steps.hpp), the sorted list of those whose step ends now. Loops run
// k = 0 .. size(n_real) over i = at(k), so the all-particles case costs nothing extra.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bsph {

struct ActiveSet {
  const std::vector<std::uint32_t>* list = nullptr;  // null: every real particle
  bool all() const { return list == nullptr; }
  std::size_t size(std::size_t n_real) const { return list ? list->size() : n_real; }
  std::size_t at(std::size_t k) const { return list ? (*list)[k] : k; }
};

}  // namespace bsph
