#!/usr/bin/env bash
# The foam-thickness sweep of Sec. III A (the paper's Fig. 4a): cases/validation/
# sembian_foam_tube.toml with no foam and with foam of thickness L_f at zero stand-off from
# the end wall (S3), plus L_f = 2 cm at 8 cm stand-off (Fig. 4b). Writes
#   OUT/sweep.csv        L_f, time of arrival and peak pressure at S1, S2, S3
#   OUT/arrival.png      arrival time at S3 against L_f, the no-foam case as a line
#   OUT/gauges.png       pressure histories at S1-S3, no foam and L_f = 2 cm at SOD 8 cm
# and one run directory per case (OUT/lf_<cm>cm, OUT/no_foam, OUT/lf_2cm_sod_8cm).
#
#   scripts/sembian_sweep.sh [--out DIR] [--spacing DX] [--thicknesses "1 2 3"] [--end-time T]
#
# The default spacing is 4x the paper's (1300 particles; about 2 minutes on 2 cores); the
# paper's 5200 particles is --spacing 6.8846153846e-5 (about 16x longer).
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/sembian_sweep
spacing=2.75384615385e-4
thicknesses="1 2 3 4 5"
end_time=6e-4
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --spacing) spacing=$2; shift 2 ;;
    --thicknesses) thicknesses=$2; shift 2 ;;
    --end-time) end_time=$2; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "sembian_sweep.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
bin=build/src/blastsph
[ -x "$bin" ] || { echo "sembian_sweep.sh: $bin not found; build first (scripts/build.sh)" >&2; exit 2; }
scene=cases/validation/sembian_foam_tube.toml
mkdir -p "$out"
run() {  # name, then --set overrides
  local name=$1; shift
  echo "sembian_sweep: $name"
  "$bin" run "$scene" --out "$out/$name" --overwrite --quiet --set resolution.spacing="$spacing" \
    --set scene.end_time="$end_time" --set output.interval="$end_time" "$@" > /dev/null
}
run no_foam --set 'region[2].material=air' --set 'region[2].density=1.17'
for cm in $thicknesses; do
  lo=$(python3 -c "print(0.358 - $cm / 100)")
  run "lf_${cm}cm" --set "region[2].box.min=[$lo]"
done
run lf_2cm_sod_8cm --set 'region[2].box.min=[0.258]' --set 'region[2].box.max=[0.278]'
/usr/bin/python3 scripts/sembian_plot.py "$out" $thicknesses
