#!/bin/sh
# One command for the WCET profile (docs/timing.md): records the SIL scenarios, replays them
# through cocarry-wcet (warm and cold caches, SCHED_FIFO when permitted) and draws the plots.
#   toolchain/wcet/run_wcet.sh [BUILD_DIR] [OUT_DIR]     (defaults: build/host, build/host/wcet)
# Exit status: cocarry-wcet's (0 ok, 1 a replay was not exact, 2 bad input, 3 output), or the
# failing recording's cocarry-sil status.
set -eu
build=${1:-build/host}
out=${2:-$build/wcet}
here=$(dirname "$0")
scenarios="stand_push fig8 follow_partner carry_table"
mkdir -p "$out/recordings"
recs=""
for s in $scenarios; do
  echo "run_wcet: recording $s" >&2
  "$build/sim/cocarry-sil" run "$here/../../sim/scenarios/$s.yaml" --out "$out/recordings/$s" --quiet \
    --record "$out/recordings/$s.rec" > /dev/null
  recs="$recs $out/recordings/$s.rec"
done
# shellcheck disable=SC2086
"$build/toolchain/wcet/cocarry-wcet" measure $recs --out "$out" --fifo
/usr/bin/python3 "$here/plot_wcet.py" "$out"
echo "run_wcet: report in $out/wcet.md" >&2
