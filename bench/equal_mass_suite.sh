#!/usr/bin/env bash
# Equal spacing (the paper's set-up: unequal masses across a density jump) against equal
# mass (the densest region at the spacing, each lighter region k's lattice spaced
# (rho_max / rho_k)^(1/d) times wider, as SWIFT's examples lay out Sod) on the cases of the suite that start with a density jump, each at
# four resolutions, the rest of the scene unchanged. Prints CSV: case, setup, spacing_m,
# particles, steps, wall_s, particle_steps, L1 density, velocity, pressure (wall seconds:
# single runs). Then, on stderr, each equal-mass run's errors over the equal-spacing errors
# at the same cost, interpolated log-log between the two equal-spacing runs around it; the
# cost is particle-steps (the same work per particle-step in both set-ups: same kernel,
# same neighbour count; wall seconds of the short 1D runs are mostly start-up).
#   bench/equal_mass_suite.sh [build/src/blastsph] > out/equal_mass.csv
set -euo pipefail
bin=${1:-build/src/blastsph}
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
csv="$out/suite.csv"
echo "case,setup,spacing_m,particles,steps,wall_s,particle_steps,L1_density,L1_velocity,L1_pressure" > "$csv"
# case file : spacings
runs=("sod_1d:0.005 0.0025 0.00125 0.000625"
      "stability/toro_1:0.005 0.0025 0.00125 0.000625"
      "materials/air_aqueous_foam_tube:0.004 0.002 0.001 0.0005"
      "materials/air_polystyrene_tube:0.004 0.002 0.001 0.0005"
      "sod_2d:0.02 0.01 0.005 0.0025")
for entry in "${runs[@]}"; do
  case=${entry%%:*}
  scene="$root/cases/$case.toml"
  for dx in ${entry#*:}; do
    for setup in equal_spacing equal_mass; do
      sets=(--set resolution.spacing="$dx" --set output.interval=0)
      if [ "$setup" = equal_mass ]; then
        # region k gets dx (rho_max / rho_k)^(1/d); the densest keeps the shared lattice
        while read -r k spacing; do sets+=(--set "region[$k].spacing=$spacing"); done < <(
          python3 - "$scene" "$dx" <<'EOF'
import sys, tomllib
s = tomllib.load(open(sys.argv[1], "rb"))
d = int(s["scene"]["dimension"])
rho_max = max(r["density"] for r in s["region"])
for k, r in enumerate(s["region"]):
    if r["density"] < rho_max:
        print(k, float(sys.argv[2]) * (rho_max / r["density"]) ** (1.0 / d))
EOF
        )
      fi
      "$bin" run "$scene" --out "$out/run" --overwrite --quiet "${sets[@]}" > /dev/null 2>&1
      python3 - "$out/run/summary.json" "$case" "$setup" "$dx" >> "$csv" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
L = s["errors"]["L1"]
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{s['particles']},{s['steps']},{s['wall_s']:.4g},"
      f"{s['particle_updates']},{L['density']:.5g},{L['velocity']:.5g},{L['pressure']:.5g}")
EOF
    done
  done
done
cat "$csv"
python3 - "$csv" >&2 <<'EOF'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
keys = ["L1_density", "L1_velocity", "L1_pressure"]
print("case,spacing_m,particle_steps," + ",".join(k + "_ratio_at_equal_cost" for k in keys))
for case in dict.fromkeys(r["case"] for r in rows):
    ref = sorted((r for r in rows if r["case"] == case and r["setup"] == "equal_spacing"),
                 key=lambda r: float(r["particle_steps"]))
    for r in (r for r in rows if r["case"] == case and r["setup"] == "equal_mass"):
        c = float(r["particle_steps"])
        pair = [(a, b) for a, b in zip(ref, ref[1:]) if float(a["particle_steps"]) <= c <= float(b["particle_steps"])]
        if not pair:
            print(f"{case},{r['spacing_m']},{int(c)}," + ",".join("outside" for _ in keys))
            continue
        a, b = pair[0]
        f = math.log(c / float(a["particle_steps"])) / math.log(float(b["particle_steps"]) / float(a["particle_steps"]))
        at = lambda k: math.exp((1 - f) * math.log(float(a[k])) + f * math.log(float(b[k])))
        print(f"{case},{r['spacing_m']},{int(c)}," + ",".join(f"{float(r[k]) / at(k):.3f}" for k in keys))
EOF
