#!/usr/bin/env bash
# cmake --install into a temporary prefix, then: the installed blastsph checks an installed case
# (which runs the installed geometry tool beside it), study finds its installed plot script,
# and a tiny CMake project finds the package and its imported programs.
#   install_test.sh BUILD_DIR
set -euo pipefail
build=$1
prefix=$(mktemp -d /tmp/blastsph_install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > "$prefix.log" 2>&1 || { cat "$prefix.log"; exit 1; }
rm -f "$prefix.log"
for f in bin/blastsph bin/blastsph-geometry share/blastsph/paraview/study_plot.py \
         share/blastsph/cases/trap/shock_trap.toml lib/cmake/blastsph/blastsphConfig.cmake; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
# From another directory, so that nothing is found through the build tree.
cd "$prefix"
"$prefix/bin/blastsph" --version
"$prefix/bin/blastsph" check "$prefix/share/blastsph/cases/trap/shock_trap.toml"
"$prefix/bin/blastsph" study "$prefix/share/blastsph/cases/sod_1d.toml" --resolutions 0.02 -o "$prefix/study" -q
[ -s "$prefix/study/study.png" ] || { echo "study drew no plot with the installed script"; exit 1; }
mkdir -p "$prefix/user/build"
cat > "$prefix/user/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.25)
project(uses_blastsph NONE)
find_package(blastsph 0.1 REQUIRED)
get_target_property(solver blastsph::blastsph IMPORTED_LOCATION_RELEASE)
if(NOT solver)
  get_target_property(solver blastsph::blastsph LOCATION)
endif()
message(STATUS "blastsph at ${solver}, cases in ${blastsph_CASES_DIR}")
if(NOT EXISTS "${solver}" OR NOT EXISTS "${blastsph_CASES_DIR}/sod_1d.toml")
  message(FATAL_ERROR "the package points at nothing")
endif()
CM
cmake -S "$prefix/user" -B "$prefix/user/build" -DCMAKE_PREFIX_PATH="$prefix" | grep "blastsph at"
echo "install: ok"
