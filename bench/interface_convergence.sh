#!/usr/bin/env bash
# Two-material shock tubes (cases/materials/, cases/stability/water_air_tube.toml) at three
# resolutions, with the multimass correction on (the scenes' default) and off; and the
# density-ratio-100 contact advected through a periodic box (cases/validation/contact_*), five
# noise seeds each, with and without the correction and the conductivity. Writes
# out/interfaces/<case>/study.{csv,png} and out/interfaces/contact.csv; used for
# docs/validation.md and the bounds of tests/integration/interface_test.cpp. About 3 minutes on
# 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/src/blastsph
out=${1:-out/interfaces}
mkdir -p "$out"
variants=(--variant mm_on:multimass.enabled=true --variant mm_off:multimass.enabled=false)
study() {  # scene resolutions
  "$bin" study "cases/$1.toml" --resolutions "$2" "${variants[@]}" --out "$out/$(basename "$1")" --overwrite --quiet
}
study materials/air_aqueous_foam_tube 2e-3,1e-3,5e-4
study materials/air_polystyrene_tube 2e-3,1e-3,5e-4
study stability/water_air_tube 2.5e-3,1e-3,5e-4

csv="$out/contact.csv"
echo "case,multimass,conductivity,seed,max_pressure_deviation,max_velocity_deviation,L1_pressure,L1_velocity,L1_density" > "$csv"
for c in contact_advection contact_advection_2d; do
  for ac in gradient_rate none; do
    for mm in true false; do
      for seed in 1 2 3 4 5; do
        run="$out/contact_run"
        extra=()
        [ "$ac" = none ] && extra=(--set conductivity.switch=none --set conductivity.kappa=0)
        "$bin" run "cases/validation/$c.toml" --out "$run" --overwrite --quiet --set multimass.enabled=$mm \
          --set "region[0].seed=$seed" --set "region[1].seed=$((seed + 10))" "${extra[@]}" > /dev/null
        python3 - "$run/summary.json" "$c,$mm,$ac,$seed" >> "$csv" <<'PY'
import json, sys
e = json.load(open(sys.argv[1]))["errors"]
m, l1 = e["metrics"], e["L1"]
print(sys.argv[2] + "," + ",".join("%.4g" % v for v in (m["max_pressure_deviation_relative"], m["max_velocity_deviation"],
                                                         l1["pressure"], l1["velocity"], l1["density"])))
PY
      done
    done
  done
done
python3 - "$csv" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
keys = ["max_pressure_deviation", "max_velocity_deviation", "L1_pressure", "L1_velocity", "L1_density"]
print("%-22s %-9s %-14s " % ("case", "multimass", "conductivity") + " ".join("%12s" % k[:12] for k in keys))
groups = {}
for r in rows: groups.setdefault((r["case"], r["multimass"], r["conductivity"]), []).append(r)
for (c, mm, ac), rs in groups.items():
    print("%-22s %-9s %-14s " % (c, mm, ac) + " ".join("%12.4g" % statistics.median(float(r[k]) for r in rs) for k in keys))
PY
