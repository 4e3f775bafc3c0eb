#!/usr/bin/env bash
# The foam-barrier sweep of the paper's Sec. V A: the unprotected base case and a foam layer
# (rear face 0.57 m from the wall) of thickness L_f = 0.02, 0.05, 0.1, 0.15, 0.2 m, for the
# aqueous and the polystyrene foam. Writes
#   OUT/sweep.csv   foam, L_f, t_a, f_max, f_I (first jump), I_w(2 ms), and the paper's
#                   f* = f_max / f_max(base), f** = f_I / f_max(base), I* = I_w / I_w(base)
# and one run directory per case. Forces per unit width (N/m; in 1D times the height 0.12 m).
#
#   scripts/foam_barrier_sweep.sh [--dimension 1|2] [--spacing DX] [--out DIR]
#       [--thicknesses "0.02 0.05 0.1 0.15 0.2"] [--foams "aqueous polystyrene"]
#
# Defaults: 1D at the scenes' spacing (4e-3; about 1 minute on 2 cores); --dimension 2 runs
# cases/planar/*_foam_barrier.toml (8e-3: about 1-2 minutes a run).
set -euo pipefail
cd "$(dirname "$0")/.."
dim=1
spacing=""
out=out/foam_barrier_sweep
thicknesses="0.02 0.05 0.1 0.15 0.2"
foams="aqueous polystyrene"
while [ $# -gt 0 ]; do
  case "$1" in
    --dimension) dim=$2; shift 2 ;;
    --spacing) spacing=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --thicknesses) thicknesses=$2; shift 2 ;;
    --foams) foams=$2; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "foam_barrier_sweep.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$dim" in 1) suffix=_1d ;; 2) suffix="" ;; *) echo "foam_barrier_sweep.sh: --dimension is 1 or 2" >&2; exit 2 ;; esac
bin=build/src/blastsph
[ -x "$bin" ] || { echo "foam_barrier_sweep.sh: $bin not found; build first (scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out"
common=()
[ -n "$spacing" ] && common+=(--set "resolution.spacing=$spacing")
run() {  # name scene overrides...
  local name=$1 scene=$2; shift 2
  echo "foam_barrier_sweep: $name"
  "$bin" run "$scene" --out "$out/$name" --overwrite --quiet "${common[@]}" "$@" > /dev/null
}
run base "cases/planar/unprotected$suffix.toml"
for foam in $foams; do
  for lf in $thicknesses; do
    lo=$(python3 -c "print(round(0.43 - $lf, 6))")
    if [ "$dim" = 1 ]; then box="region[1].box.min=[$lo]"; else box="region[1].box.min=[$lo, 0.0]"; fi
    run "${foam}_lf_$lf" "cases/planar/${foam}_foam_barrier$suffix.toml" --set "$box"
  done
done
python3 - "$out" "$foams" "$thicknesses" <<'PY'
import json, os, sys
out, foams, lfs = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
def load(name):
    return json.load(open(os.path.join(out, name, "summary.json")))["wall_load"]
base = load("base")
rows = [("none", "0", base)] + [(f, lf, load(f"{f}_lf_{lf}")) for f in foams for lf in lfs]
cols = "foam,L_f_m,t_a_ms,f_max_N_per_m,f_I_N_per_m,I_w_2ms_Ns_per_m,f_star,f_star_star,I_star"
lines = [cols]
for foam, lf, w in rows:
    fI = w["f_first_jump_N_per_m"] or 0.0
    I2 = w["impulse_2ms_Ns_per_m"]
    lines.append(",".join([foam, lf, "%.4g" % (w["t_a_s"] * 1e3), "%.4g" % w["f_max_N_per_m"], "%.4g" % fI,
                           "%.5g" % I2, "%.3f" % (w["f_max_N_per_m"] / base["f_max_N_per_m"]),
                           "%.3f" % (fI / base["f_max_N_per_m"]), "%.3f" % (I2 / base["impulse_2ms_Ns_per_m"])]))
open(os.path.join(out, "sweep.csv"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
print("wrote " + os.path.join(out, "sweep.csv"))
PY
