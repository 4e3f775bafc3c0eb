// The pair terms for 1D with the cubic spline kernel: every reachable combination (sim/pair_forces_of.hpp).
#include "sim/pair_forces_of.hpp"

namespace bsph {
template std::unique_ptr<PairForces<1, CubicSpline<1>>> make_pair_forces<1, CubicSpline<1>>(const PairTermsConfig&);
}  // namespace bsph
