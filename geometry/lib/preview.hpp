#pragma once
// A picture of the obstacles and their particles, for a quick look without ParaView.
// There is no display and no matplotlib here, and VTK's renderers need an OpenGL context,
// so the picture is rasterised by this file itself and saved with vtkPNGWriter (or written
// as SVG): it works the same on a headless machine.
#include <filesystem>
#include <vector>

#include "geom_types.hpp"

namespace bsph::geom {

// ".png" or ".svg" (checked by is_preview_name); throws std::runtime_error when writing fails.
void write_preview(const std::filesystem::path& file, const std::vector<Obstacle>& obstacles,
                   const WallParticles& particles, const Lattice& lat);
bool is_preview_name(const std::filesystem::path& file);

}  // namespace bsph::geom
