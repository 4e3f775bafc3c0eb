#!/usr/bin/env bash
# Tables II and III of the paper (Sec. V B, V C): every mitigation approach for L_f = 0.1 m,
# run at one resolution, written as one table in the paper's columns next to the paper's
# values; optionally the L_f sweep with the trap (Figs. 13a, 17a). Writes
#   OUT/tables.csv  approach, t_a (ms), f_max, f_I (N/m), I_w(2 ms) (N s/m), the ratios
#                   f* = f_max / f_max(unprotected) and I* = I_w / I_w(unprotected), and the
#                   paper's t_a, f_max, f_I, I_w (its "x 10^-7 N" columns read as 10^7 N per
#                   metre of width, docs/validation.md)
#   OUT/tables.md   the same as a Markdown table
#   OUT/sweep.csv   with --sweep: foam, L_f and the same columns for the foam + trap scenes
# and one run directory per case. With --spacings "DX1 DX2 ...", one such table per spacing
# in OUT/dx_DX, and OUT/convergence.csv / convergence.md with every row at every spacing
# (t_a, f_max, I_w, f*, I*, and the run's mass balance) next to the paper's.
#
#   scripts/trap_tables.sh [--spacing DX | --spacings "DX1 DX2 ..."] [--out DIR] [--sweep]
#                          [--thicknesses "0.02 0.05 0.1 0.15 0.2"]
#
# Default spacing 8e-3 (six runs, about 10 minutes on 2 cores); 4e-3 takes about 8 times
# longer. The scenes: cases/planar/{unprotected,aqueous_foam_barrier,polystyrene_foam_barrier}
# and cases/trap/{shock_trap,aqueous_foam_trap,polystyrene_foam_trap}.
set -euo pipefail
cd "$(dirname "$0")/.."
spacing=8e-3
out=out/trap_tables
sweep=0
spacings=""
thicknesses="0.02 0.05 0.1 0.15 0.2"
while [ $# -gt 0 ]; do
  case "$1" in
    --spacing) spacing=$2; shift 2 ;;
    --spacings) spacings=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --sweep) sweep=1; shift ;;
    --thicknesses) thicknesses=$2; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "trap_tables.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [ -n "$spacings" ]; then  # one table per spacing, then the rows side by side
  dirs=()
  extra=()
  [ "$sweep" = 1 ] && extra=(--sweep --thicknesses "$thicknesses")
  for dx in $spacings; do
    "$0" --spacing "$dx" --out "$out/dx_$dx" "${extra[@]}"
    dirs+=("$out/dx_$dx")
  done
  python3 scripts/trap_table.py --convergence "$out" "${dirs[@]}"
  exit 0
fi
bin=build/src/blastsph
[ -x "$bin" ] || { echo "trap_tables.sh: $bin not found; build first (scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out"
run() {  # name scene overrides...
  local name=$1 scene=$2; shift 2
  echo "trap_tables: $name (spacing $spacing)"
  # A run that goes unstable still leaves its summary; the table marks it.
  "$bin" run "$scene" --out "$out/$name" --overwrite --quiet --set "resolution.spacing=$spacing" "$@" > /dev/null || true
}
run unprotected cases/planar/unprotected.toml
run aqueous_foam_barrier cases/planar/aqueous_foam_barrier.toml
run shock_trap cases/trap/shock_trap.toml
run aqueous_foam_trap cases/trap/aqueous_foam_trap.toml
run polystyrene_foam_barrier cases/planar/polystyrene_foam_barrier.toml
run polystyrene_foam_trap cases/trap/polystyrene_foam_trap.toml
names=()
if [ "$sweep" = 1 ]; then
  for foam in aqueous polystyrene; do
    for lf in $thicknesses; do
      lo=$(python3 -c "print(round(0.43 - $lf, 6))")
      run "${foam}_trap_lf_$lf" "cases/trap/${foam}_foam_trap.toml" --set "region[1].box.min=[$lo, 0.0]"
      names+=("${foam}_trap_lf_$lf")
    done
  done
fi
python3 scripts/trap_table.py "$out" "$spacing" "${names[@]}"
