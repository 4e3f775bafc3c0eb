// The pair terms for 2D with the wendland c6 kernel: every reachable combination (sim/pair_forces_of.hpp).
#include "sim/pair_forces_of.hpp"

namespace bsph {
template std::unique_ptr<PairForces<2, WendlandC6<2>>> make_pair_forces<2, WendlandC6<2>>(const PairTermsConfig&);
}  // namespace bsph
