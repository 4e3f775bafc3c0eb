#!/usr/bin/env bash
# pvbatch offscreen: `xvfb-run -a pvbatch ARGS...` with a 24-bit screen, tried once more when
# pvbatch aborts while it opens its X window. Debian 12's ParaView does that now and then
# when the machine is busy ("bad X server connection", SIGABRT: 4 of ~45 starts here, all
# while another job used both cores); a second start has always worked.
#   scripts/pvbatch.sh out/run/state.py --png out/run/png
set -uo pipefail
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for attempt in 1 2; do
  xvfb-run -a -s "-screen 0 1920x1080x24" pvbatch "$@" 2> "$log"
  rc=$?
  if [ $rc -eq 134 ] && [ $attempt -eq 1 ] && grep -q "CreateAWindow\|bad X server" "$log"; then
    echo "pvbatch.sh: pvbatch aborted opening its X window; starting it once more" >&2
    continue
  fi
  grep -v "^ *[0-9]* *0x" "$log" >&2  # stderr without the stack dump's addresses
  exit $rc
done
