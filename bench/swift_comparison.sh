#!/usr/bin/env bash
# The side-by-side problems of SWIFT's examples (bench/swift/*.toml: SodShock_1D, SodShock_2D,
# SedovBlast_2D set-ups), each at 4 resolutions with the paper's predictor-corrector, the
# leapfrog, and the leapfrog with individual time steps: L1(rho) per particle (summary.json) and binned (bench/swift_binned.py),
# steps, wall and CPU seconds (median of REPEATS), as one CSV per problem and one PNG of
# error against wall time with SWIFT's measured points beside (docs/performance.md,
# "Against SWIFT"). Not run by ctest; takes about an hour on 2 cores with REPEATS=3.
#   bench/swift_comparison.sh [REPEATS] [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
out=${2:-out/swift_comparison}
bin=build/src/blastsph
mkdir -p "$out"
variants=(--variant pc:time.integrator=predictor_corrector --variant leapfrog:time.integrator=leapfrog
          --variant leapfrog_switches:time.integrator=leapfrog,viscosity.switch=cullen_dehnen,conductivity.switch=gradient_rate
          --variant individual:time.integrator=leapfrog,time.individual_steps=true
          --variant individual_switches:time.integrator=leapfrog,time.individual_steps=true,viscosity.switch=cullen_dehnen,conductivity.switch=gradient_rate)
study() {  # name scene resolutions
  "$bin" study "$2" --resolutions "$3" "${variants[@]}" --repeats "$repeats" --out "$out/$1" --overwrite --quiet
  pvpython bench/swift_binned.py "$out/$1" > "$out/$1/binned.csv"
}
study sod_1d bench/swift/sod_1d.toml 0.0022222,0.0011111,0.00055556,0.00027778   # N = 900 ... 7,200
study sod_2d bench/swift/sod_2d.toml 0.0104,0.0073,0.0051726,0.0037              # N = 9k ... 73k (37,376 as SWIFT)
study sedov_2d bench/swift/sedov_2d.toml 0.015625,0.0110485,0.0078125,0.0055243  # N = 4k ... 33k
/usr/bin/python3 bench/swift_plot.py "$out"
