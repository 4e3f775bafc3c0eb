#pragma once
// The obstacles of a scene's [obstacles] table: runs blastsph-geometry on the scene's
// geometry input at the scene's spacing and domain (so a resolution study needs no separate
// geometry step), or reads a wall-particle file made beforehand, and checks that what comes
// back was made for this scene's lattice.
#include <filesystem>
#include <string>

#include "boundaries/wall_geometry.hpp"
#include "sim/scene.hpp"

namespace bsph {

// A fresh directory under the system's temporary one, removed with everything in it.
struct ScratchDir {
  std::filesystem::path path;
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
};

// The geometry tool to run: $BLASTSPH_GEOMETRY, else blastsph-geometry beside the running
// executable, else the one this build made.
std::string geometry_tool_path();

// Writes the tool's output (walls.txt, walls.vtp, obstacles.vtp, geometry.log) into `dir`.
// Throws SceneError (file:line of the [obstacles] table, with the tool's own messages, which
// name the geometry file's lines) when the geometry is bad or does not fit the scene.
WallGeometry load_obstacles(const Scene& scene, const std::filesystem::path& dir);

}  // namespace bsph
