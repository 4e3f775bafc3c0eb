#pragma once
// The diagnostics a scene can ask for, each registered once (io/diagnostics.cpp): the files
// it may write into a run directory, so that --overwrite knows them, and how it is made from
// the assembled scene when the scene asks for it. A new diagnostic is its own file (a
// RunObserver, diagnostics/run_observer.hpp) plus one entry there.
#include <memory>
#include <string>
#include <vector>

#include "boundaries/wall_geometry.hpp"
#include "diagnostics/run_observer.hpp"
#include "sim/scene.hpp"
#include "sim/simulation.hpp"

namespace bsph {

// What a diagnostic may be made from.
template <int D>
struct DiagnosticSetup {
  const Scene& scene;
  const Simulation<D>& sim;
  const WallGeometry* obstacles;  // when the scene has [obstacles]
};

// The diagnostics this scene asks for, in registration order.
template <int D>
std::vector<std::unique_ptr<RunObserver<D>>> make_diagnostics(const DiagnosticSetup<D>& setup);

// Every file any diagnostic may write (for the run directory's list of its own files).
const std::vector<std::string>& diagnostic_files();

extern template std::vector<std::unique_ptr<RunObserver<1>>> make_diagnostics<1>(const DiagnosticSetup<1>&);
extern template std::vector<std::unique_ptr<RunObserver<2>>> make_diagnostics<2>(const DiagnosticSetup<2>&);

}  // namespace bsph
