#pragma once
// Reads a wall-particle file (docs/wall-file-format.md) written by blastsph-geometry.
#include <filesystem>
#include <stdexcept>

#include "boundaries/wall_geometry.hpp"

namespace bsph {

// A malformed file: the message names the file, the line and what was expected there.
class WallFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

WallGeometry read_wall_file(const std::filesystem::path& path);

}  // namespace bsph
