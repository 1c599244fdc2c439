#!/usr/bin/env bash
# learn_mpi_tests.sh TEST SAMUEL RESOURCES: one test of samuel learn --mpi; exit 0 when it passes.
set -uo pipefail
test="$1" samuel="$2" res="$3"
# shellcheck source=mpi_env.sh
source "$(dirname "$0")/mpi_env.sh"
files="curve.csv champion.rules checkpoint.json summary.json baselines.json experiment.json operators.csv lineage.csv strengths.csv"

# A short SAMUEL run with screening, paired parents, a ranged profile and polish (a pick, mirror
# links): every distributed loop of a generation plays in it.
cat > "$tmp/small.experiment.json" <<JSON
{ "name": "small-mpi", "master_seed": 31,
  "training_profile": "general",
  "ga": { "generations": 8, "population_size": 12, "trials_per_evaluation": 6, "screen_trials": 3,
          "paired_parents": true },
  "polish": { "every": 4, "from": 4, "top": 1, "pick": 3, "pick_trials": 10, "episodes": 300,
              "validation_trials": 30, "final_trials": 40, "link": "mirror" },
  "protocol": { "every": 2, "candidates": 3, "screen_trials": 10, "final_trials": 60 },
  "seeds": ["$res/seeds/dodge-and-seek.rules", "$res/seeds/goal-seeker.rules"] }
JSON

# same A B FILES...: B's files are A's, byte for byte.
same() {
  local a=$1 b=$2; shift 2
  for f in "$@"; do
    [[ -f "$a/$f" ]] || fail "$a has no $f"
    cmp -s "$a/$f" "$b/$f" || fail "$f differs between $(basename "$a") and $(basename "$b")"
  done
}

case "$test" in
same)
  "$samuel" check "$tmp/small.experiment.json" > /dev/null || fail "the experiment is not valid"
  "$samuel" learn --experiment "$tmp/small.experiment.json" --out "$tmp/threads" --threads 2 -q > /dev/null ||
    fail "threaded run"
  for n in 1 2 3; do
    timeout 300 mpirun -np $n "$samuel" learn --mpi --experiment "$tmp/small.experiment.json" \
      --out "$tmp/ranks$n" --threads 1 -q > "$tmp/out$n" 2> "$tmp/err$n" ||
      fail "$n ranks: $(tail -5 "$tmp/err$n")"
    same "$tmp/threads" "$tmp/ranks$n" $files
    # One champion line, from rank 0 only.
    [[ $(grep -c '^champion from generation' "$tmp/out$n") -eq 1 ]] || fail "$n ranks printed: $(cat "$tmp/out$n")"
  done
  # SAMUEL-97's four phases (experience phases with their own trials) on 3 ranks.
  sed 's/"paired_parents": true/"paired_parents": true, "generation_mode": "four_phase"/' \
    "$tmp/small.experiment.json" > "$tmp/four.experiment.json"
  "$samuel" learn --experiment "$tmp/four.experiment.json" --out "$tmp/four" --threads 2 -q > /dev/null ||
    fail "four-phase run"
  timeout 300 mpirun -np 3 "$samuel" learn --mpi --experiment "$tmp/four.experiment.json" --out "$tmp/four3" \
    --threads 1 -q > /dev/null 2> "$tmp/fourerr" || fail "four phases on 3 ranks: $(tail -5 "$tmp/fourerr")"
  same "$tmp/four" "$tmp/four3" $files
  # The reference learner: a generation's candidates x trials over the ranks.
  cat > "$tmp/ref.experiment.json" <<JSON
{ "name": "ref-mpi", "master_seed": 2, "learner": "cmaes-mlp",
  "reference": { "hidden": 4, "population": 6, "trials": 8, "redraw_every": 3, "generations": 5 },
  "protocol": { "every": 2, "candidates": 2, "final_trials": 40 } }
JSON
  "$samuel" learn --experiment "$tmp/ref.experiment.json" --out "$tmp/ref" --threads 2 -q > /dev/null || fail "reference run"
  timeout 300 mpirun -np 3 "$samuel" learn --mpi --experiment "$tmp/ref.experiment.json" --out "$tmp/ref3" \
    --threads 1 -q > /dev/null 2> "$tmp/referr" || fail "reference on 3 ranks: $(tail -5 "$tmp/referr")"
  same "$tmp/ref" "$tmp/ref3" curve.csv champion.policy.json summary.json baselines.json
  # Its checkpoint holds pagmo's binary archive of CMA-ES, which carries memory addresses (two
  # runs on the same threads differ there too): every other key must be the same.
  python3 - "$tmp/ref/checkpoint.json" "$tmp/ref3/checkpoint.json" <<'PY' || fail "the reference checkpoints differ beyond pagmo's archive"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
a.pop("cmaes"); b.pop("cmaes")
sys.exit(0 if a == b else 1)
PY
  ;;
kill_resume)
  # A job killed mid-way (a rank dies, MPI ends the job) resumes, on another number of ranks,
  # to the uninterrupted run's files.
  sed -i 's/"generations": 8/"generations": 40/' "$tmp/small.experiment.json"
  "$samuel" learn --experiment "$tmp/small.experiment.json" --out "$tmp/whole" --threads 2 -q > /dev/null ||
    fail "whole run"
  landed=0
  for at in 3 15; do
    rm -rf "$tmp/cut"
    mpirun -np 3 "$samuel" learn --mpi --experiment "$tmp/small.experiment.json" --out "$tmp/cut" \
      --threads 1 -q --save-every 0 > /dev/null 2>&1 &
    pid=$!
    # Killed once generation $at is saved (not after a fixed time: machines differ).
    for _ in $(seq 600); do
      [[ -f "$tmp/cut/curve.csv" && $(wc -l < "$tmp/cut/curve.csv") -gt $at ]] && break
      sleep 0.05
    done
    # One rank dies (not mpirun): MPI ends the rest of the job.
    victim=$(pgrep -f "^$samuel learn --mpi --experiment $tmp/small" | tail -1)
    [[ -n "$victim" ]] && kill -KILL "$victim"
    t0=$SECONDS
    wait "$pid" 2>/dev/null
    (( SECONDS - t0 < 60 )) || fail "the job went on $((SECONDS - t0)) s after a rank died"
    pgrep -f "^$samuel learn --mpi --experiment $tmp/small" > /dev/null && fail "ranks outlived the job"
    [[ -f "$tmp/cut/checkpoint.json" ]] || fail "no checkpoint after generation $at"
    [[ -f "$tmp/cut/summary.json" ]] || landed=$((landed + 1))
    timeout 300 mpirun -np 2 "$samuel" learn --mpi --out "$tmp/cut" --resume --threads 1 -q \
      > /dev/null 2> "$tmp/err" || fail "resume after generation $at: $(tail -5 "$tmp/err")"
    same "$tmp/whole" "$tmp/cut" curve.csv champion.rules checkpoint.json summary.json
  done
  [[ $landed -ge 1 ]] || fail "no kill landed before the run ended"
  ;;
error)
  # An error on the writing rank ends the whole job, saying what and where, and touches
  # nothing saved: here --out already holds a run.
  "$samuel" learn --experiment "$tmp/small.experiment.json" --out "$tmp/done" --generations 2 -q > /dev/null ||
    fail "first run"
  cp "$tmp/done/curve.csv" "$tmp/before.csv"
  timeout 120 mpirun -np 3 "$samuel" learn --mpi --experiment "$tmp/small.experiment.json" --out "$tmp/done" \
    --threads 1 -q > /dev/null 2> "$tmp/err"
  rc=$?
  [[ $rc -ne 0 && $rc -ne 124 ]] || fail "exit code $rc (124: the job hung)"
  grep -q "already holds a run" "$tmp/err" || fail "no reason given: $(cat "$tmp/err")"
  cmp -s "$tmp/done/curve.csv" "$tmp/before.csv" || fail "the saved run was touched"
  ;;
*) fail "no test '$test'" ;;
esac
