#!/usr/bin/env bash
# The benchmark of one run across ranks (issue #28): an experiment (default the robot one) on
# one rank with one thread, on two ranks with one thread each (samuel learn --mpi), and on one
# process with two threads, taking turns REPEAT times (default 3); prints each time, the
# medians and the speed-ups against one rank, and checks that the three runs' curve.csv and
# champion agree.
#   scripts/bench-learn-mpi.sh [EXPERIMENT] [REPEAT]
# LEARN_ARGS adds options to every run (docs/results.md's robot figures: "--generations 50").
set -euo pipefail
cd "$(dirname "$0")/.."
samuel="${SAMUEL:-build/dev/app/samuel}"
experiment="${1:-resources/experiments/robot.experiment.json}"
repeat="${2:-3}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader \
  OMPI_MCA_rmaps_base_oversubscribe=1
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
seconds() {  # seconds OUT COMMAND...: runs it into $tmp/OUT, prints its wall time
  local out=$1; shift
  rm -rf "${tmp:?}/$out"
  local t0; t0=$(date +%s.%N)
  # shellcheck disable=SC2086
  "$@" --experiment "$experiment" --out "$tmp/$out" -q ${LEARN_ARGS:-} > /dev/null
  python3 -c 'import sys; print(float(sys.argv[2]) - float(sys.argv[1]))' "$t0" "$(date +%s.%N)"
}
one="" two="" threads=""
for _ in $(seq 1 "$repeat"); do
  one+=" $(seconds one "$samuel" learn --threads 1)"
  two+=" $(seconds two mpirun -np 2 "$samuel" learn --mpi --threads 1)"
  threads+=" $(seconds threads "$samuel" learn --threads 2)"
done
for f in curve.csv champion.rules checkpoint.json summary.json; do
  cmp -s "$tmp/one/$f" "$tmp/two/$f" && cmp -s "$tmp/one/$f" "$tmp/threads/$f" ||
    { echo "$f differs between the runs" >&2; exit 1; }
done
python3 - "$experiment" "$one" "$two" "$threads" <<'PY'
import statistics, sys
name = sys.argv[1]
one, two, threads = ([float(x) for x in a.split()] for a in sys.argv[2:])
m = [statistics.median(x) for x in (one, two, threads)]
for label, x, med in (("1 rank x 1 thread ", one, m[0]), ("2 ranks x 1 thread", two, m[1]),
                      ("1 rank x 2 threads", threads, m[2])):
    print(f"{name}: {label}: {' '.join(f'{t:.2f}' for t in x)} s (median {med:.2f}, "
          f"speed-up {m[0] / med:.2f}x)")
print("curve.csv, champion.rules, checkpoint.json and summary.json: the same in all three")
PY
