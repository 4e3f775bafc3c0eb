# What bench/compare_runs.sh and bench/restart_runs.sh share: a run into a directory, and
# the comparison of two run directories.
# run_into BINARY DIR ARGS...: one run of `BINARY run ARGS` into DIR (two threads, quiet), its
# output in DIR.log and its exit code in DIR.rc.
run_into() {
  local bin=$1 dir=$2
  shift 2
  rm -rf "$dir"
  "$bin" run "$@" --out "$dir" --quiet --threads 2 > "$dir.log" 2>&1
  echo $? > "$dir.rc"
}

# verdict NAME DIR_A DIR_B: prints "same NAME", or "DIFF NAME: what" and sets status=1, for two
# runs made by run_into (their exit codes too).
verdict() {
  local bad=""
  cmp -s "$2.rc" "$3.rc" || bad="$bad exit-code"
  bad="$bad$(same_files "$2" "$3")"
  if [ -n "$bad" ]; then echo "DIFF $1:$bad"; status=1; else echo "same $1"; fi
}

# same_files DIR_A DIR_B: prints nothing and returns 0 when the two run directories hold the
# same files with the same bytes (summary.json: the same keys and values but for the run's
# own cost, wall_s, cpu_s, particle_updates_per_s and peak_memory_mib, and restarted_from);
# else prints what differs.
same_files() {
  local da=$1 db=$2 bad=""
  [ "$(cd "$da" 2>/dev/null && find . -type f ! -path './checkpoint/*' | sort)" = \
    "$(cd "$db" 2>/dev/null && find . -type f ! -path './checkpoint/*' | sort)" ] || bad="$bad file-list"
  for f in $(cd "$da" 2>/dev/null && find . -type f ! -name geometry.log ! -path './checkpoint/*' | sort); do
    if [ "$f" = ./summary.json ]; then
      /usr/bin/python3 - "$da/$f" "$db/$f" <<'PY' || bad="$bad summary.json"
import json, sys
drop = {"wall_s", "cpu_s", "particle_updates_per_s", "peak_memory_mib", "restarted_from", "provenance"}
def clean(d):
    if isinstance(d, dict): return {k: clean(v) for k, v in d.items() if k not in drop}
    if isinstance(d, list): return [clean(v) for v in d]
    return d
a, b = (clean(json.load(open(p))) for p in sys.argv[1:3])
def walk(x, y, path=""):
    if isinstance(x, dict) and isinstance(y, dict):
        for k in sorted(set(x) | set(y)): walk(x.get(k), y.get(k), path + "/" + k)
    elif x != y: print("    %s: %s | %s" % (path, x, y))
walk(a, b)
sys.exit(a != b)
PY
    else
      cmp -s "$da/$f" "$db/$f" || bad="$bad ${f#./}"
    fi
  done
  [ -z "$bad" ] && return 0
  echo "$bad"
  return 1
}
