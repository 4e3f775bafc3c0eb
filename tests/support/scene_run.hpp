#pragma once
// Runs a shipped scene (path relative to the source tree) with overrides into a temporary
// directory and returns its summary; reads a text file whole.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/run_directory.hpp"
#include "io/scene_parser.hpp"
#include "support/temp_dir.hpp"

namespace bsph::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline nlohmann::json run_case(const std::string& file, std::vector<std::string> overrides) {
  TempDir dir("case");
  overrides.push_back("output.interval=0");
  return run_scene(parse_scene_file(source_path(file), overrides), {dir / "run", 0, false, false});
}

}  // namespace bsph::test
