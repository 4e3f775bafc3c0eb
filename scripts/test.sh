#!/usr/bin/env bash
# Install what is missing, build Release, run every test CI runs (ctest; long studies carry
# the label "long" and are excluded: run them with `ctest --test-dir build -L long`).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
# One test at a time: each test already runs OpenMP on every core, and two OpenMP processes
# sharing 2 cores spin against each other (a CI run measured 16 s -> 464 s for one test).
ctest --test-dir build --output-on-failure -j 1 -LE long
