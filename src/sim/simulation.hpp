#pragma once
// A scene assembled into the pieces it names: materials, the box and its faces, the
// particles, the evaluator with just the terms the scene uses, and the driver's settings.
#include <memory>
#include <vector>

#include "boundaries/box_domain.hpp"
#include "materials/material_table.hpp"
#include "sim/driver.hpp"
#include "sim/evaluator.hpp"
#include "sim/initial_conditions.hpp"
#include "sim/scene.hpp"

namespace bsph {

template <int D>
struct Simulation {
  MaterialTable materials;
  BoxDomain<D> box;
  Particles<D> particles;
  std::unique_ptr<OpenBuffers<D>> open;  // inflow/outflow buffers, when a face is open
  std::unique_ptr<WallForceProbe> wall;  // the measured wall, when the scene has [wall_load]
  // Rigid obstacles, when the scene has [obstacles] (2D): one of the two treatments.
  std::unique_ptr<SkewGradientWalls<D>> obstacles;
  std::unique_ptr<ObstacleMirrors> mirrors;
  std::unique_ptr<ObstaclePutBack> put_back;  // with either treatment
  std::unique_ptr<Evaluator<D>> evaluator;
  DriverConfig driver;
  std::vector<LatticeNote> lattice;
  std::vector<std::string> notes;  // what the assembly decided, for the log
};

MaterialTable build_materials(const Scene& scene);

// `obstacles`: what the scene's [obstacles] table made (io/obstacle_loader); required then.
template <int D>
std::unique_ptr<Simulation<D>> assemble(const Scene& scene, const WallGeometry* obstacles = nullptr);

extern template std::unique_ptr<Simulation<1>> assemble<1>(const Scene&, const WallGeometry*);
extern template std::unique_ptr<Simulation<2>> assemble<2>(const Scene&, const WallGeometry*);

}  // namespace bsph
