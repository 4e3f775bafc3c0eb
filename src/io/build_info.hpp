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

}  // namespace bsph
