// Long study (ctest label "long", not run by CI): the quiescent trap's noise keeps falling
// from dx 2e-3 to 1e-3 (about 6 minutes on two cores). tests/integration/trap_test.cpp has
// 4e-3 against 2e-3 and the measured table; the bounds here are the same.
#include <gtest/gtest.h>

#include "support/quiescent_ratios.hpp"

namespace bsph {
namespace {

// Measured (late means over 1 .. 2 ms): 2e-3: rms speed 13.8 m/s, density spread 0.029,
// energy drift 1.85 % (46 s); 1e-3: 6.9 m/s, 0.018, 0.68 % (307 s). Ratios 0.50, 0.61, 0.37.
TEST(QuiescentTrapLong, NoiseKeepsFallingToOneMillimetre) {
  test::expect_quiescent_noise_halves("2e-3", "1e-3");
}

}  // namespace
}  // namespace bsph
