#pragma once
// DIR/state.py, the ParaView state a run writes next to its series: a few lines that name
// this run (its domain, spacing, materials, obstacles) followed by paraview/state_template.py,
// embedded in the binary at build time, so the file works wherever the run directory goes.
// Run in ParaView it sets the scene up; `xvfb-run -a pvbatch DIR/state.py --png OUT` renders
// one PNG per snapshot, coloured by material and by pressure (log scale). docs/output.md.
#include <string>

#include "sim/scene.hpp"

namespace bsph {

std::string state_script(const Scene& scene);

}  // namespace bsph
