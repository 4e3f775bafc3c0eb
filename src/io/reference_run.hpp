#pragma once
// `blastsph reference SCENE`: a 1D scene solved by the finite-volume reference
// (finite_volume/muscl_hancock.hpp) on a grid much finer than the scene's particles, with the
// scene's own faces, inflow and gauges, so that every 1D case has a converged answer to set
// the SPH run against (docs/validation.md). The directory it writes reads like a run's:
// summary.json (the same "conservation", "gauges" and "wall_load" tables), gauges.csv,
// wall_load.csv, scene.resolved.toml, and profiles.csv, the grid's state at the scene's
// output times (docs/output.md).
//
// The scene goes on the grid as sim/finite_volume_scene.hpp says; what the grid cannot
// reproduce is refused before anything is written (ReferenceUnsupported).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/finite_volume_scene.hpp"
#include "sim/scene.hpp"

namespace bsph {

struct ReferenceRunOptions {
  std::filesystem::path out;
  std::size_t cells = 0;  // 0: finite_volume_cells_per_spacing per particle spacing of the scene
  bool overwrite = false;
  std::string command_line = "";  // for summary.json's provenance (io/provenance.hpp)
};

// Throws ReferenceUnsupported naming what the grid cannot reproduce, OutputDirError for an
// unusable directory, std::runtime_error (the cell, place, time and quantity) if the grid's
// state becomes inadmissible; writes nothing but whole files, and those only at the end.
nlohmann::json run_reference(const Scene& scene, const ReferenceRunOptions& opt, std::vector<std::string>* report);

}  // namespace bsph
