#!/usr/bin/env bash
# The sweep benchmark (issue #28): resources/sweeps/paper-ten.sweep.json (the paper's experiment
# on master seeds 1-10) under mpirun with one worker rank and with two, one thread each, REPEAT
# times (default 3); prints each time, the medians and the speed-up.
#   scripts/bench-sweep.sh [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
samuel="${SAMUEL:-build/dev/app/samuel}"
repeat="${1:-3}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader \
  OMPI_MCA_rmaps_base_oversubscribe=1
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
times() {  # times RANKS: one line of seconds per repeat
  for r in $(seq 1 "$repeat"); do
    rm -rf "$tmp/out"
    local t0; t0=$(date +%s.%N)
    mpirun -np "$1" "$samuel" sweep --plan resources/sweeps/paper-ten.sweep.json --out "$tmp/out" \
      --threads 1 -q > /dev/null
    python3 -c 'import sys; print(float(sys.argv[2]) - float(sys.argv[1]))' "$t0" "$(date +%s.%N)"
  done
}
one=$(times 2)
two=$(times 3)
python3 - "$one" "$two" <<'PY'
import statistics, sys
one, two = ([float(x) for x in a.split()] for a in sys.argv[1:])
m1, m2 = statistics.median(one), statistics.median(two)
print(f"paper-ten sweep, one worker rank:  {' '.join(f'{t:.1f}' for t in one)} s (median {m1:.1f})")
print(f"paper-ten sweep, two worker ranks: {' '.join(f'{t:.1f}' for t in two)} s (median {m2:.1f})")
print(f"speed-up {m1 / m2:.2f}x")
PY
