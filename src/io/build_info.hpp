#pragma once
// What made this binary, for --version and for every output's provenance: the version, the
// git commit of the source tree at build time ("unknown" when it was not a git checkout,
// "<sha>-dirty" when tracked files had changes), the build type and the compiler. The
// definition is generated at every build (cmake/build_info.cmake).
#include <string>

namespace bsph {

struct BuildInfo {
  std::string version;
  std::string commit;
  std::string build_type;
  std::string compiler;
};

const BuildInfo& build_info();

// "<program> 0.x.y (commit <12 hex digits>[-dirty], <build type>, <compiler>)", what --version
// prints.
inline std::string version_line(const std::string& program) {
  const BuildInfo& b = build_info();
  const std::string commit =
      b.commit == "unknown" ? b.commit : b.commit.substr(0, 12) + (b.commit.ends_with("-dirty") ? "-dirty" : "");
  return program + " " + b.version + " (commit " + commit + ", " + b.build_type + ", " + b.compiler + ")";
}

}  // namespace bsph
