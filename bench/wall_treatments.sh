#!/usr/bin/env bash
# The three obstacle wall treatments (mirror, skew_gradient, fixed_ghosts) under strong shocks,
# against exact references: the Mach 9.4 reflection from a flat slab
# (cases/trap/flat_wall_reflection.toml, exact reflection at 0.3 ms) and the Mach 2 shock on a
# 60 degree ramp (cases/trap/oblique_wedge.toml, two-shock theory). One run per treatment and
# spacing; writes out/wall_treatments/table.csv and prints it as the Markdown tables of
# docs/validation.md ("The wall treatments under the blast"). Air at rest around the trap is
# bench/quiescent_convergence.sh --set obstacles.treatment=fixed_ghosts.
#
#   bench/wall_treatments.sh [--flat "8e-3 4e-3 2e-3"] [--ramp "4e-3 2e-3"] [--treatments "..."]
#
# The defaults take about 15 minutes on 2 cores; 1e-3 adds about 30 minutes per treatment on
# the flat wall and 4 on the ramp.
set -euo pipefail
cd "$(dirname "$0")/.."
flat="8e-3 4e-3 2e-3"
ramp="4e-3 2e-3"
treatments="mirror skew_gradient fixed_ghosts"
while [ $# -gt 0 ]; do
  case "$1" in
    --flat) flat=$2; shift 2 ;;
    --ramp) ramp=$2; shift 2 ;;
    --treatments) treatments=$2; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "wall_treatments.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
bin=build/src/blastsph
[ -x "$bin" ] || { echo "wall_treatments.sh: $bin not found; build first (scripts/build.sh)" >&2; exit 2; }
out=out/wall_treatments
mkdir -p "$out"
runs=()
for t in $treatments; do
  for dx in $flat; do
    "$bin" run cases/trap/flat_wall_reflection.toml --out "$out/flat_${t}_$dx" --overwrite --quiet \
      --set "obstacles.treatment=\"$t\"" --set "resolution.spacing=$dx" --set output.interval=0 > /dev/null || true
    runs+=("$out/flat_${t}_$dx")
  done
  for dx in $ramp; do
    "$bin" run cases/trap/oblique_wedge.toml --out "$out/ramp_${t}_$dx" --overwrite --quiet \
      --set "obstacles.treatment=\"$t\"" --set "resolution.spacing=$dx" --set output.interval=0 > /dev/null || true
    runs+=("$out/ramp_${t}_$dx")
  done
done
python3 - "$out/table.csv" "${runs[@]}" <<'EOF'
import csv, json, sys
rows = []
for d in sys.argv[2:]:
    kind, rest = d.rsplit("/", 1)[1].split("_", 1)  # flat_TREATMENT_DX or ramp_TREATMENT_DX
    treatment, dx = rest.rsplit("_", 1)
    try:
        s = json.load(open(d + "/summary.json"))
    except OSError:
        rows.append(dict(case=kind, treatment=treatment, dx=dx, status="no summary"))
        continue
    m, o = s["errors"]["metrics"], s["obstacles"]
    r = dict(case=kind, treatment=treatment, dx=dx, status=s["status"], bounced=o["bounced"],
             deepest_m=o["bounced_deepest_m"], inside_max=o["particles_inside_max"], wall_s=round(s["wall_s"], 1))
    if kind == "flat":
        r.update(L1_rho=s["errors"]["L1"]["density"], p_err=m["reflected_pressure_relative_error"],
                 shock_dx=m["reflected_shock_x_error_in_spacings"])
    else:
        r.update(angle_err_deg=m["reflected_angle_error_deg"], p_err=m["reflected_pressure_relative_error"])
    rows.append(r)
keys = []
for r in rows:
    keys += [k for k in r if k not in keys]
with open(sys.argv[1], "w", newline="") as f:
    w = csv.DictWriter(f, keys)
    w.writeheader()
    w.writerows(rows)
for kind, cols in (("flat", ["treatment", "dx", "status", "L1_rho", "p_err", "shock_dx", "bounced", "deepest_m", "inside_max"]),
                   ("ramp", ["treatment", "dx", "status", "angle_err_deg", "p_err", "bounced", "deepest_m", "inside_max"])):
    sel = [r for r in rows if r["case"] == kind]
    if not sel:
        continue
    print("\n" + ("Mach 9.4 on the flat slab, t = 0.3 ms" if kind == "flat" else "Mach 2 on the 60 degree ramp") + "\n")
    print("| " + " | ".join(cols) + " |\n|" + "---|" * len(cols))
    for r in sel:
        print("| " + " | ".join(f"{r[c]:.4g}" if isinstance(r.get(c), float) else str(r.get(c, "")) for c in cols) + " |")
EOF
