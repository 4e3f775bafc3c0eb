#!/usr/bin/env bash
# Cost of the paper's planar cases against resolution, and a projection to the paper's
# dx = 4e-4 m (docs/performance.md, "The paper's resolution"). Runs cases/planar/unprotected.toml
# (2D) with the leapfrog to the full 2 ms at 8e-3 and 4e-3 m (steps to the end against dx),
# and to SHORT_END at 2e-3 and 1e-3 m (particle-updates per second at that size), then
# prints each dx's particles, steps, wall and CPU s and particle-updates/s, and the projected
# wall time to 2 ms at 2e-3, 1e-3 and 4e-4 m: particles x steps / rate, the steps scaled as
# 1/dx from the 4e-3 run and the rate taken from the finest measured size.
#   bench/planar_scaling.sh [SCENE] [SHORT_END]
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-cases/planar/unprotected.toml}
short=${2:-5e-5}
bin=build/src/blastsph
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {  # dx end_time
  "$bin" run "$scene" --out "$work/r" --overwrite --quiet --threads 2 --set resolution.spacing="$1" \
    --set time.integrator='"leapfrog"' --set output.interval=0 --set scene.end_time="$2" >/dev/null 2>&1
  /usr/bin/python3 -c "
import json; s = json.load(open('$work/r/summary.json'))
print('$1', '$2', s['particles'], s['steps'], s['wall_s'], s['cpu_s'], s['particle_updates_per_s'], s['peak_memory_mib'])"
}
{
  run 8e-3 2e-3
  run 4e-3 2e-3
  run 2e-3 "$short"
  run 1e-3 "$short"
} | tee "$work/rows"
/usr/bin/python3 - "$work/rows" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1])]
print("| dx m | end s | particles | steps | wall s | CPU s | particle-updates/s | peak MiB |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {float(r[4]):.1f} | {float(r[5]):.1f} | {float(r[6]):.3g} | {float(r[7]):.0f} |")
full = [r for r in rows if float(r[1]) == 2e-3]
dx4, steps4 = float(full[-1][0]), int(full[-1][3])
rate = float(rows[-1][6])
print()
print("| dx m | particles (from 1.0 x 0.12 m) | steps to 2 ms (1/dx from the 4e-3 run) | projected wall h at the 1e-3 rate |")
print("|---|---|---|---|")
for dx in (2e-3, 1e-3, 4e-4):
    n = round(1.0 / dx) * round(0.12 / dx)
    steps = steps4 * dx4 / dx
    print(f"| {dx:g} | {n} | {steps:.0f} | {n * steps / rate / 3600:.2f} |")
PY
