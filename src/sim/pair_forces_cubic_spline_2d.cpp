// The pair terms for 2D with the cubic spline kernel: every reachable combination (sim/pair_forces_of.hpp).
#include "sim/pair_forces_of.hpp"

namespace bsph {
template std::unique_ptr<PairForces<2, CubicSpline<2>>> make_pair_forces<2, CubicSpline<2>>(const PairTermsConfig&);
}  // namespace bsph
