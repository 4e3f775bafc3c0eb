#pragma once
// A 1D scene on the finite-volume grid (finite_volume/muscl_hancock.hpp): its regions as the
// initial state, its faces as the grid's ("inflow" to ghost cells that hold the [inflow]
// state of the time, with the inflow face's exact state as the SPH buffer takes it,
// sim/riemann_face.hpp; "mirror" to a reflecting wall; "outflow" to a transmissive face, the
// grid's non-reflecting outflow). Both `blastsph reference` (io/reference_run.hpp) and the
// `finite_volume` reference of a run's [reference] (sim/reference.hpp) solve scenes this way.
//
// What the grid cannot reproduce is refused: more than one material, periodic faces,
// explosives, energy deposits, velocity noise, radial velocities, and space no region fills.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

#include "finite_volume/muscl_hancock.hpp"
#include "materials/material_table.hpp"
#include "sim/scene.hpp"

namespace bsph {

class ReferenceUnsupported : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

inline constexpr std::size_t finite_volume_cells_per_spacing = 16;

// Why the grid cannot solve the scene, or nothing when it can.
std::optional<std::string> finite_volume_unsupported(const Scene& scene);

// The grid's cell count: `cells`, or (0) finite_volume_cells_per_spacing per particle spacing.
std::size_t finite_volume_cells(const Scene& scene, std::size_t cells);

// The scene's grid at t = 0; `materials` (build_materials(scene)) must outlive it. Throws
// ReferenceUnsupported (the scene file and the reason) for a scene the grid cannot solve.
fv::MusclHancock finite_volume_grid(const Scene& scene, const MaterialTable& materials, std::size_t cells);

}  // namespace bsph
