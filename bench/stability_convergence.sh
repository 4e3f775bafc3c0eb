#!/usr/bin/env bash
# Convergence of every case of cases/stability/ with `blastsph study` at three resolutions
# (the smallest is the one CI runs); writes out/stability/<case>/study.{csv,png} and prints
# the tables. Takes about 15 minutes on 2 cores. Used for docs/validation.md and the bounds of
# tests/integration/stability_test.cpp.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/src/blastsph
out=${1:-out/stability}
study() {  # case resolutions
  "$bin" study "cases/stability/$1.toml" --resolutions "$2" --out "$out/$1" --overwrite --quiet
}
for k in 1 2 3 4 5; do study toro_$k 0.005,0.0025,0.00125; done
study leblanc 0.02,0.01,0.005
study mach9_reflection 4e-3,2e-3,1e-3
study noh_2d 0.02,0.01,0.005
study sedov_2d 0.02,0.01,0.005
study woodward_colella 1e-3,5e-4,2.5e-4
