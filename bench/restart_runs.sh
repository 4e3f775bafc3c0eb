#!/usr/bin/env bash
# Checkpoint and restart on the small scenes of bench/small_scenes.sh (every kind of
# boundary, pair term, integrator and diagnostic): each runs once to its end with
# checkpoint.interval = FRACTION of its end time; a copy of its directory is then continued
# from the last checkpoint that run left, and every file the two hold must be the same byte
# for byte (summary.json but for the run's own cost and restarted_from: bench/run_dirs.sh).
#
#   bench/restart_runs.sh build/src/blastsph [OUT] [FRACTION ...]    (default fractions 0.55 0.29)
#   ONLY="sod2 unprot1" bench/restart_runs.sh build/src/blastsph      (those scenes alone)
#
# With 0.55 the one checkpoint is at 55 % of the run (most of it is run again); with 0.29
# the last is at 87 %. Prints "same NAME@FRACTION" or "DIFF NAME@FRACTION: files" (or "skip"
# for a scene that fails before its first checkpoint, as the multimass paper form does); exit
# 1 when any differs. About 10 minutes on 2 cores (the skew-gradient trap, trap_sg, is most of it).
set -u
[ $# -ge 1 ] || { echo "usage: $0 BINARY [OUT] [FRACTION ...]" >&2; exit 2; }
BIN=$(realpath "$1"); OUT=${2:-out/restart_runs}
shift; [ $# -ge 1 ] && shift
fractions=("$@"); [ ${#fractions[@]} -gt 0 ] || fractions=(0.55 0.29)
cd "$(dirname "$0")/.."
mkdir -p "$OUT"
source bench/small_scenes.sh
source bench/run_dirs.sh
# Both fractions of one scene: the whole run, then a copy continued from its checkpoint.
restart_one() {
  local name=$1 end frac run interval
  shift
  end=$("$BIN" check "$@" | sed -n 's/.*end time \([^ ]*\) s$/\1/p')
  for frac in "${fractions[@]}"; do
    run=$OUT/$name@$frac
    interval=$(/usr/bin/python3 -c "print(repr($frac * $end))")
    rm -rf "$run.restarted"
    run_into "$BIN" "$run.full" "$@" --set checkpoint.interval="$interval"
    if [ ! -f "$run.full/checkpoint/state.bin" ]; then
      echo "skip $name@$frac: the run ended with exit $(cat "$run.full.rc") before any checkpoint"
      continue
    fi
    cp -a "$run.full" "$run.restarted"
    "$BIN" run --restart "$run.restarted" --quiet --threads 2 > "$run.restarted.log" 2>&1
    echo $? > "$run.restarted.rc"
    verdict "$name@$frac" "$run.full" "$run.restarted"
  done
}
status=0
for_each_scene restart_one
exit $status
