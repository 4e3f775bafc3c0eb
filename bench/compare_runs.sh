#!/usr/bin/env bash
# Runs 30 small scenes (every kind of boundary, pair term and diagnostic) with two blastsph
# binaries and compares every file they write, byte for byte; summary.json without its
# timings (wall_s, cpu_s, particle_updates_per_s, peak_memory_mib). For a change that must
# not change results: build the old commit elsewhere, then
#
#   bench/compare_runs.sh OLD/build/src/blastsph build/src/blastsph [OUT]
#
# Prints "same NAME" or "DIFF NAME: files" (and the summary keys that differ) per scene;
# exit 1 when any differs. Two threads each, about 6 minutes on 2 cores.
set -u
[ $# -ge 2 ] || { echo "usage: $0 BINARY_A BINARY_B [OUT]" >&2; exit 2; }
A=$(realpath "$1"); B=$(realpath "$2"); OUT=${3:-out/compare_runs}
cd "$(dirname "$0")/.."
mkdir -p "$OUT"
source bench/small_scenes.sh
source bench/run_dirs.sh
compare_one() {
  local name=$1
  shift
  run_into "$A" "$OUT/$name.a" "$@"
  run_into "$B" "$OUT/$name.b" "$@"
  verdict "$name" "$OUT/$name.a" "$OUT/$name.b"
}
status=0
for_each_scene compare_one
exit $status
