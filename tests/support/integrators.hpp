#pragma once
// The integrators the parametrised tests run a scene with, as scene overrides: the paper's
// predictor-corrector, the leapfrog, and the leapfrog with individual time steps.
#include <string>
#include <vector>

namespace bsph::test {

inline std::vector<std::string> integrator_overrides(const std::string& name) {
  if (name == "individual_steps") return {"time.integrator=\"leapfrog\"", "time.individual_steps=true"};
  return {"time.integrator=\"" + name + "\""};
}

// The overrides of `name` after `overrides`.
inline std::vector<std::string> with_integrator(std::vector<std::string> overrides, const std::string& name) {
  for (auto& o : integrator_overrides(name)) overrides.push_back(std::move(o));
  return overrides;
}

}  // namespace bsph::test
