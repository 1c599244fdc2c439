#!/usr/bin/env bash
# sweep_tests.sh TEST SAMUEL RESOURCES: one test of samuel sweep; exit 0 when it passes.
set -uo pipefail
test="$1" samuel="$2" res="$3"
# shellcheck source=mpi_env.sh
source "$(dirname "$0")/mpi_env.sh"

# plan NAME GENERATIONS: two configurations (one with a two-value grid) on two master seeds.
plan() {
  cat > "$tmp/$1.sweep.json" <<JSON
{ "format": "samuel-sweep", "name": "$1",
  "configurations": [
    { "name": "paper", "experiment": "$res/experiments/paper.experiment.json",
      "set": { "ga.generations": [$2], "ga.population_size": [10], "ga.trials_per_evaluation": [5],
               "protocol.every": [2], "protocol.candidates": [2], "protocol.final_trials": [40] } },
    { "name": "tuned", "experiment": "$res/experiments/tuned.experiment.json",
      "set": { "ga.generations": [$2], "ga.population_size": [10], "ga.alpha": [0.002, 0.01],
               "protocol.every": [2], "protocol.candidates": [2], "protocol.final_trials": [40] } } ],
  "master_seeds": [1, 2] }
JSON
}

# same A B: the run directories' result files and sweep.csv (timing columns aside) agree.
same() {
  local a=$1 b=$2 n=0
  for d in "$a"/*/; do
    local run; run=$(basename "$d")
    for f in curve.csv champion.rules summary.json experiment.json checkpoint.json baselines.json; do
      cmp -s "$a/$run/$f" "$b/$run/$f" || fail "$run/$f differs between $a and $b"
    done
    n=$((n + 1))
  done
  [[ $n -eq 6 ]] || fail "$n run directories in $a, not 6"
  python3 - "$a/sweep.csv" "$b/sweep.csv" <<'PY' || fail "sweep.csv differs beyond timing"
import csv, sys
rows = [[{k: v for k, v in r.items() if k not in ("seconds", "host")} for r in csv.DictReader(open(f))]
        for f in sys.argv[1:]]
sys.exit(0 if rows[0] == rows[1] and len(rows[0]) == 6 else 1)
PY
  cmp -s "$a/summary.csv" "$b/summary.csv" || fail "summary.csv differs"
}

case "$test" in
bad_plans)
  bad() {  # bad TEXT EXPECTED: the plan is refused before any run, naming what is wrong
    echo "$1" > "$tmp/bad.sweep.json"
    "$samuel" sweep --plan "$tmp/bad.sweep.json" --out "$tmp/bad" > /dev/null 2> "$tmp/err" &&
      fail "accepted: $1"
    grep -q -- "$2" "$tmp/err" || fail "no '$2' in: $(cat "$tmp/err")"
    [[ ! -e "$tmp/bad" ]] || fail "a run directory was made for a bad plan"
  }
  e="\"experiment\": \"$res/experiments/paper.experiment.json\""
  bad "{\"format\": \"samuel-sweep\", \"master_seeds\": [1], \"configurations\": [{\"name\": \"a\", $e}], \"colour\": 1}" "unknown key 'colour'"
  bad "{\"format\": \"samuel-sweep\", \"master_seeds\": [1], \"configurations\": [{\"name\": \"a\", $e, \"set\": {\"ga.alpha\": []}}]}" "key 'configurations\[0\].set.ga.alpha'"
  bad "{\"format\": \"samuel-sweep\", \"master_seeds\": [1, \"two\"], \"configurations\": [{\"name\": \"a\", $e}]}" "key 'master_seeds\[1\]'"
  bad "{\"format\": \"samuel-sweep\", \"master_seeds\": [1], \"configurations\": [{\"name\": \"a\", \"experiment\": \"nowhere.json\"}]}" "file 'nowhere.json' not found"
  bad "{\"format\": \"samuel-sweep\", \"master_seeds\": [1], \"configurations\": [{\"name\": \"a\", $e, \"set\": {\"ga.alpah\": [1]}}]}" "ga.alpah"
  bad "{\"format\": \"samuel-sweep\", \"master_seeds\": [1], \"configurations\": []}" "key 'configurations'"
  ;;
mpi_same)
  plan p 4
  "$samuel" sweep --plan "$tmp/p.sweep.json" --out "$tmp/local" -q > /dev/null || fail "local sweep"
  timeout 300 mpirun -np 3 "$samuel" sweep --plan "$tmp/p.sweep.json" --out "$tmp/mpi" --threads 1 -q \
    > "$tmp/mpi.out" 2>&1 || fail "mpirun sweep: $(tail -5 "$tmp/mpi.out")"
  same "$tmp/local" "$tmp/mpi"
  ;;
kill_resume)
  plan p 10
  "$samuel" sweep --plan "$tmp/p.sweep.json" --out "$tmp/whole" -q > /dev/null || fail "whole sweep"
  landed=0
  for delay in 0.4 1.2; do
    rm -rf "$tmp/cut"
    "$samuel" sweep --plan "$tmp/p.sweep.json" --out "$tmp/cut" -q > /dev/null 2>&1 &
    pid=$!
    sleep "$delay"; kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
    [[ -f "$tmp/cut/sweep.csv" ]] || landed=$((landed + 1))
    "$samuel" sweep --plan "$tmp/p.sweep.json" --out "$tmp/cut" -q > /dev/null || fail "restart after $delay s"
    same "$tmp/whole" "$tmp/cut"
  done
  [[ $landed -ge 1 ]] || fail "no kill landed before the sweep ended"
  ;;
changed_plan)
  # A plan changed after its sweep ran is refused, naming the runs, and nothing is touched.
  plan p 2
  "$samuel" sweep --plan "$tmp/p.sweep.json" --out "$tmp/s" -q > /dev/null || fail "first sweep"
  cp "$tmp/s/sweep.csv" "$tmp/before.csv"
  sed -i 's/"ga.alpha": \[0.002, 0.01\]/"ga.alpha": [0.002, 0.02]/' "$tmp/p.sweep.json"
  "$samuel" sweep --plan "$tmp/p.sweep.json" --out "$tmp/s" -q > /dev/null 2> "$tmp/err" &&
    fail "a changed plan was run into the old sweep"
  grep -q "tuned-2-s1/experiment.json" "$tmp/err" || fail "the run is not named: $(cat "$tmp/err")"
  grep -q "tuned-1-s1" "$tmp/err" && fail "an unchanged run was named: $(cat "$tmp/err")"
  cmp -s "$tmp/s/sweep.csv" "$tmp/before.csv" || fail "sweep.csv was touched"
  ;;
*) fail "no test '$test'" ;;
esac
