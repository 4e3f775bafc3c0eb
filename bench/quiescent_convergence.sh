#!/usr/bin/env bash
# Air at rest around the shock trap (cases/trap/quiescent_trap.toml) at dx 8e-3, 4e-3, 2e-3
# and 1e-3: the late means of [stillness] (rms speed, density spread over 1 .. 2 ms), the
# energy drift, the particles put back and the run time, one CSV row per spacing in
# out/quiescent/convergence.csv, printed as a table; the source of docs/validation.md
# ("Obstacles") and of the bounds of tests/integration/trap_test.cpp. About 6 minutes on 2
# cores (1e-3 takes 5 of them); give other spacings as arguments: bench/quiescent_convergence.sh 4e-3 2e-3
# and scene overrides before them, e.g. the paper's wall particles (docs/validation.md, their table):
#   bench/quiescent_convergence.sh --set obstacles.treatment=skew_gradient 8e-3 4e-3 2e-3 1e-3
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/src/blastsph
out=out/quiescent
sets=()
while [ $# -ge 2 ] && [ "$1" = "--set" ]; do
  sets+=(--set "$2")
  shift 2
done
spacings=("$@")
[ ${#spacings[@]} -eq 0 ] && spacings=(8e-3 4e-3 2e-3 1e-3)
mkdir -p "$out"
csv="$out/convergence.csv"
echo "spacing_m,rms_speed_m_per_s,density_spread,energy_drift,bounced,max_speed_m_per_s,wall_s" > "$csv"
for dx in "${spacings[@]}"; do
  "$bin" run cases/trap/quiescent_trap.toml --out "$out/dx_$dx" --overwrite --quiet "${sets[@]}" --set resolution.spacing="$dx"
  /usr/bin/python3 - "$out/dx_$dx/summary.json" "$dx" >> "$csv" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
st = s["stillness"]
print(",".join(str(v) for v in (sys.argv[2], st["rms_speed"]["late_mean"], st["density_spread"]["late_mean"],
                                s["conservation"]["energy"]["relative_drift"], s["obstacles"]["bounced"],
                                s["extremes"]["max_speed"]["value"], s["wall_s"])))
PY
done
/usr/bin/python3 - "$csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
head, body = rows[0], [[f"{float(c):.4g}" for c in r] for r in rows[1:]]
for r in [head] + body:
    print("  ".join(c.rjust(len(h)) for c, h in zip(r, head)))
PY
echo "written: $csv"
