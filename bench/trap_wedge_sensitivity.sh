#!/usr/bin/env bash
# How much the trap's f* and I* (Table II's "shock trap" row) depend on the wedge sizes, which
# the paper does not give (docs/decisions.md, "Shock-trap layout"): cases/trap/shock_trap.toml
# with both arrays' wedge base, length or column pitch changed one at a time, at one spacing,
# against the unprotected wall at the same spacing. Writes OUT/sensitivity.csv and prints it as
# the Markdown table of docs/validation.md ("Tables II and III at three resolutions").
#
#   bench/trap_wedge_sensitivity.sh [--spacing DX] [--out DIR] [--set KEY=VALUE ...]
#
# Default spacing 8e-3: eight runs, about 12 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
spacing=8e-3
out=out/trap_wedges
sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --spacing) spacing=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "trap_wedge_sensitivity.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
bin=build/src/blastsph
[ -x "$bin" ] || { echo "trap_wedge_sensitivity.sh: $bin not found; build first (scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
run() {  # name scene overrides...
  local name=$1 scene=$2; shift 2
  echo "trap_wedge_sensitivity: $name (spacing $spacing)"
  "$bin" run "$scene" --out "$out/$name" --overwrite --quiet --set "resolution.spacing=$spacing" \
    --set output.interval=0 "${sets[@]}" "$@" > /dev/null || true
}
# A variant of the shipped geometry: KEY = VALUE replaced in both arrays.
variant() {  # name key value
  python3 - "$1" "$2" "$3" "$out" <<'EOF'
import re, sys
name, key, value, out = sys.argv[1:]
text = open("cases/trap/shock_trap.geometry.toml").read()
text, n = re.subn(rf"(?m)^{key}\s*=\s*[0-9.eE+-]+", f"{key} = {value}", text)
assert n == 2, (key, n)
open(f"{out}/{name}.geometry.toml", "w").write(text)
EOF
}
run unprotected cases/planar/unprotected.toml
run trap cases/trap/shock_trap.toml
names=(trap)
for v in "base 0.035" "base 0.045" "length 0.04" "length 0.06" "column_pitch 0.052" "column_pitch 0.065"; do
  set -- $v
  name="${1}_$2"
  variant "$name" "$1" "$2"
  run "$name" cases/trap/shock_trap.toml --set "obstacles.geometry=\"$out/$name.geometry.toml\""
  names+=("$name")
done
python3 - "$out" "${names[@]}" <<'EOF'
import csv, json, sys
out, names = sys.argv[1], sys.argv[2:]
ref = json.load(open(f"{out}/unprotected/summary.json"))["wall_load"]
rows = []
for n in names:
    try:
        s = json.load(open(f"{out}/{n}/summary.json"))
    except OSError:
        rows.append(dict(variant=n, status="no summary"))
        continue
    w = s["wall_load"]
    rows.append(dict(variant=n, status=s["status"], t_a_ms=1e3 * w["t_a_s"], f_max=w["f_max_N_per_m"],
                     I_w=w["impulse_2ms_Ns_per_m"], f_star=w["f_max_N_per_m"] / ref["f_max_N_per_m"],
                     I_star=w["impulse_2ms_Ns_per_m"] / ref["impulse_2ms_Ns_per_m"],
                     bounced=s["obstacles"]["bounced"]))
with open(f"{out}/sensitivity.csv", "w", newline="") as f:
    w = csv.DictWriter(f, list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
cols = ["variant", "status", "t_a_ms", "f_max", "I_w", "f_star", "I_star", "bounced"]
print("| " + " | ".join(cols) + " |\n|" + "---|" * len(cols))
for r in rows:
    print("| " + " | ".join(f"{r[c]:.4g}" if isinstance(r.get(c), float) else str(r.get(c, "")) for c in cols) + " |")
EOF
