#!/usr/bin/env bash
# The main job: install what is missing, build Release, run the default scene (aqueous foam
# padding the shock trap, the paper's Table II last row, coarse: dx 8e-3) and print its
# wall-load table next to the paper's and where the output is. Extra arguments go to
# `blastsph run` (e.g. --set resolution.spacing=4e-3 for the scene's own resolution).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
scene=cases/trap/aqueous_foam_trap.toml
out=out/aqueous_foam_trap
build/src/blastsph run "$scene" --out "$out" --overwrite --set resolution.spacing=8e-3 "$@"
python3 - "$out" <<'PY'
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
w, e = s["wall_load"], s.get("escape", {})
def g(v, f):
    return "NA" if v is None else f % v
print()
print("Wall load at x = 1 m (per metre of width)   this run     paper (Table II, dx 4e-4)")
print("  arrival t_a (ms)                          %-12s 0.921" % g(w["t_a_s"] and w["t_a_s"] * 1e3, "%.3f"))
print("  peak force f_max (N/m)                    %-12s 1.4e5" % g(w["f_max_N_per_m"], "%.3g"))
print("  impulse I_w(2 ms) (N s/m)                 %-12s 106.07" % g(w["impulse_2ms_Ns_per_m"], "%.1f"))
if e:
    print("  foam past the trap's exit at the end      %.3f" % e["fraction_end"])
print("status: %s at t = %.3g ms" % (s["status"], s["time_reached"] * 1e3))
PY
# Pictures of the foam in the trap and the pressure, from the run's own ParaView state.
if command -v xvfb-run > /dev/null && command -v pvbatch > /dev/null; then
  scripts/pvbatch.sh "$out/state.py" --png "$out/png" --times 1e-3 2e-3 > /dev/null 2>&1 &&
    echo "pictures at 1 and 2 ms: $out/png/ (material_*.png, pressure_*.png)" ||
    echo "(rendering $out/state.py with pvbatch failed; the run's output is complete)"
fi
echo
echo "Output of $scene is in $out/ (open $out/particles.pvd in ParaView, or run $out/state.py there;"
echo "summary.json, wall_load.csv). Figures from runs: docs/output.md, \"From a run to a figure\"."
echo "Every row of Tables II and III: scripts/trap_tables.sh (about 10 minutes)."
