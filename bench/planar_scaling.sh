#!/usr/bin/env bash
# Cost of the paper's planar cases against resolution, and a projection to the paper's
# dx = 4e-4 m (docs/performance.md, "The paper's resolution"). Runs SCENE (default
# cases/planar/unprotected.toml, 2D) with the leapfrog to the full 2 ms at 8e-3 and 4e-3 m
# (steps and mean particle count against dx: the inflow feeds particles all run long), and
# to SHORT_END at 4e-3, 2e-3 and 1e-3 m (particle-updates per second at that size), then
# prints each run's particles (first, last, mean over the steps), steps, wall and CPU s,
# particle-updates/s and peak memory, and the projected wall time to 2 ms at 2e-3, 1e-3 and
# 4e-4 m: mean particles x steps / rate, the mean particles scaled as 1/dx^2 and the steps as
# 1/dx from the 4e-3 run, the rate the 1e-3 short run's times the 4e-3 full run's rate over
# its short run's (what the later, busier part of the run costs against the first SHORT_END).
#   bench/planar_scaling.sh [SCENE] [SHORT_END]
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-cases/planar/unprotected.toml}
short=${2:-5e-5}
bin=${BLASTSPH:-build/src/blastsph}  # another build: BLASTSPH=path/to/blastsph
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {  # dx end_time
  "$bin" run "$scene" --out "$work/r" --overwrite --quiet --threads 2 --set resolution.spacing="$1" \
    --set time.integrator='"leapfrog"' --set output.interval=0 --set scene.end_time="$2" >/dev/null 2>&1
  /usr/bin/python3 -c "
import json; s = json.load(open('$work/r/summary.json'))
print('$1', '$2', s['particles'], s['particles_final'], s['particle_updates'], s['steps'], s['wall_s'], s['cpu_s'],
      s['particle_updates_per_s'], s['peak_memory_mib'])"
}
{
  run 8e-3 2e-3
  run 4e-3 2e-3
  run 4e-3 "$short"
  run 2e-3 "$short"
  run 1e-3 "$short"
} | tee "$work/rows"
/usr/bin/python3 - "$work/rows" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1])]
print("| dx m | end s | particles first / last / mean | steps | wall s | CPU s | particle-updates/s | peak MiB |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    mean = int(r[4]) / int(r[5])
    print(f"| {r[0]} | {r[1]} | {r[2]} / {r[3]} / {mean:.0f} | {r[5]} | {float(r[6]):.1f} | {float(r[7]):.1f} "
          f"| {float(r[8]):.3g} | {float(r[9]):.0f} |")
full4, short4, short1 = rows[1], rows[2], rows[4]
dx4, steps4, mean4 = float(full4[0]), int(full4[5]), int(full4[4]) / int(full4[5])
later = float(full4[8]) / float(short4[8])
rate = float(short1[8]) * later
print()
print(f"Rate at 1e-3 for the whole run: {float(short1[8]):.3g} x {later:.3f} = {rate:.3g} particle-updates/s")
print()
print("| dx m | mean particles | steps to 2 ms | projected wall h |")
print("|---|---|---|---|")
for dx in (2e-3, 1e-3, 4e-4):
    mean = mean4 * (dx4 / dx) ** 2
    steps = steps4 * dx4 / dx
    print(f"| {dx:g} | {mean:.3g} | {steps:.0f} | {mean * steps / rate / 3600:.1f} |")
PY
