#!/usr/bin/env bash
# Measures what the GUI costs the learner: the wall time of a whole paper run through
# `samuel-studio --run ... --exit-when-done` against `samuel learn`, same experiment and seed,
# alternating, REPS times each (default 3); prints the medians and their ratio.
set -euo pipefail
cd "$(dirname "$0")/.."
reps="${1:-3}"
exp=resources/experiments/paper.experiment.json
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
cli=() gui=()
for r in $(seq 1 "$reps"); do
  t0=$(now); build/dev/app/samuel learn --experiment "$exp" --out "$tmp/cli$r" -q > /dev/null; t1=$(now)
  cli+=("$(awk "BEGIN{print $t1 - $t0}")")
  t0=$(now)
  QT_QPA_PLATFORM=offscreen build/dev/app/samuel-studio --run "$exp" --out "$tmp/gui$r" --exit-when-done 2> /dev/null
  t1=$(now)
  gui+=("$(awk "BEGIN{print $t1 - $t0}")")
  cmp -s "$tmp/cli$r/curve.csv" "$tmp/gui$r/curve.csv" || { echo "curves differ" >&2; exit 1; }
done
med() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
c=$(med "${cli[@]}") g=$(med "${gui[@]}")
echo "samuel learn:   median ${c} s over $reps runs (${cli[*]})"
echo "samuel-studio:  median ${g} s over $reps runs (${gui[*]})"
echo "ratio GUI/CLI:  $(awk "BEGIN{printf \"%.3f\", $g / $c}")  (same curve.csv in every pair)"
