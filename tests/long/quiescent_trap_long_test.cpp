// Long study (ctest label "long", not run by CI): the quiescent trap's noise keeps falling
// from dx 2e-3 to 1e-3 (about 6 minutes on two cores). tests/integration/trap_test.cpp has
// 4e-3 against 2e-3; the bounds here are the same (tests/support/quiescent_ratios.hpp).
#include <gtest/gtest.h>

#include "support/quiescent_ratios.hpp"

namespace bsph {
namespace {

// The late means over 1 .. 2 ms and the energy drift at 2e-3 and 1e-3, and their ratios:
// Bounds: docs/validation.md, "Obstacles: geometry tool, mirror-image surfaces, skew-gradient walls (cases/trap/)",
// item "Quiescent air around the trap".
TEST(QuiescentTrapLong, NoiseKeepsFallingToOneMillimetre) {
  test::expect_quiescent_noise_halves("2e-3", "1e-3");
}

}  // namespace
}  // namespace bsph
