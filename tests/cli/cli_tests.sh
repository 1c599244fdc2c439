#!/usr/bin/env bash
# cli_tests.sh TEST SAMUEL RESOURCES: one command-line test; exit 0 when it passes.
set -uo pipefail
test="$1" samuel="$2" res="$3"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
has() { grep -q -- "$2" "$1" || fail "$1 lacks '$2': $(head -c 400 "$1")"; }

# A small experiment for the learner tests (same seeds as the paper's).
small() {
  cat > "$tmp/small.experiment.json" <<JSON
{ "name": "small", "master_seed": ${1:-3},
  "ga": { "population_size": 10, "trials_per_evaluation": 5, "generations": ${2:-8} },
  "protocol": { "every": 2, "candidates": 2, "screen_trials": 10, "final_trials": 20 },
  "seeds": ["$res/seeds/dodge-and-seek.rules", "$res/seeds/goal-seeker.rules"] }
JSON
}

# kill_and_resume EXPERIMENT "DELAYS" FILES...: runs EXPERIMENT into $tmp/cut (with the extra
# options in $LEARN_ARGS), kills it with SIGKILL after each delay, resumes, and compares FILES
# with the uninterrupted run in $tmp/whole. At least one kill must land before the run ends.
kill_and_resume() {
  local experiment=$1 delays=$2 landed=0; shift 2
  for delay in $delays; do
    rm -rf "$tmp/cut"
    # shellcheck disable=SC2086
    "$samuel" learn --experiment "$experiment" --out "$tmp/cut" -q ${LEARN_ARGS:-} > /dev/null 2>&1 &
    local pid=$!
    sleep "$delay"; kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
    [[ -f "$tmp/cut/summary.json" ]] || landed=$((landed + 1))
    if [[ -f "$tmp/cut/checkpoint.json" ]]; then
      "$samuel" learn --out "$tmp/cut" --resume -q > /dev/null || fail "resume failed after $delay s"
    else
      "$samuel" learn --experiment "$experiment" --out "$tmp/cut" -q > /dev/null || fail "rerun failed"
    fi
    for f in "$@"; do
      cmp -s "$tmp/whole/$f" "$tmp/cut/$f" || fail "$f differs after kill at $delay s"
    done
  done
  [[ $landed -gt 0 ]] || fail "every kill came after the run had finished: make the run longer"
}

case "$test" in
  layout)
    "$samuel" --version | grep -Eq '^samuel [0-9]+\.[0-9]+\.[0-9]+$' || fail "--version: $("$samuel" --version)"
    "$samuel" layout --seed 12345 --json > "$tmp/a.json" || fail "layout failed"
    for k in '"room"' '"width": 360' '"height": 288' '"start"' '"goal"' '"goal_radius": 18' '"boxes"' '"side"'; do
      has "$tmp/a.json" "$k"; done
    "$samuel" layout --seed 12345 --json > "$tmp/b.json"
    cmp -s "$tmp/a.json" "$tmp/b.json" || fail "layout is not a pure function of the seed"
    "$samuel" layout --seed 12346 --json > "$tmp/c.json"
    cmp -s "$tmp/a.json" "$tmp/c.json" && fail "different seeds gave the same layout"
    "$samuel" layout --seed nope > /dev/null 2>&1 && fail "bad seed accepted"
    exit 0 ;;
  check_ok)
    "$samuel" check "$res"/seeds/*.rules > "$tmp/out" 2>&1 || fail "seeds do not check: $(cat "$tmp/out")"
    exit 0 ;;
  check_errors)
    printf 'IF foo < 3 THEN turn = 5\nIF range < 12 THEN turn = 5\nIF range < THEN turn = 5\n' > "$tmp/bad.rules"
    "$samuel" check "$tmp/bad.rules" > /dev/null 2> "$tmp/err"
    [[ $? -eq 1 ]] || fail "exit code is not 1"
    has "$tmp/err" "$tmp/bad.rules:1:4: unknown sensor 'foo'"
    has "$tmp/err" "$tmp/bad.rules:3:12: expected a number"
    "$samuel" check "$res/seeds/wanderer.rules" "$tmp/bad.rules" > /dev/null 2>&1
    [[ $? -eq 1 ]] || fail "one bad file among good ones must fail"
    "$samuel" check "$tmp/missing.rules" 2> "$tmp/err2"; [[ $? -eq 1 ]] || fail "missing file"
    has "$tmp/err2" "cannot open"
    exit 0 ;;
  check_malformed)
    # Random bytes and truncated rules: errors, never a crash.
    head -c 4096 /dev/urandom > "$tmp/noise.rules"
    printf 'IF range in [0, 12' > "$tmp/trunc.rules"
    printf 'IF\0 range < 1e999999 THEN turn = nan WITH speed(mu=' > "$tmp/odd.rules"
    for f in noise trunc odd; do
      "$samuel" check "$tmp/$f.rules" > /dev/null 2>&1; rc=$?
      [[ $rc -eq 1 ]] || fail "$f.rules: exit $rc"
    done
    exit 0 ;;
  test_json)
    "$samuel" test --rules "$res/seeds/dodge-and-seek.rules" --trials 20 --seed 4 --json > "$tmp/t.json" || fail "test failed"
    for k in '"trials": 20' '"successes"' '"collisions"' '"timeouts"' '"success_rate"' '"mean_payoff"' '"mean_steps"' '"per_trial"' '"layout_seed"' '"outcome"'; do
      has "$tmp/t.json" "$k"; done
    "$samuel" test --rules "$res/seeds/dodge-and-seek.rules" --trials 20 --seed 4 --json --threads 1 > "$tmp/t1.json"
    cmp -s "$tmp/t.json" "$tmp/t1.json" || fail "thread count changed the result"
    "$samuel" test --rules "$res/seeds/dodge-and-seek.rules" --trials 5 --profile nowhere 2> "$tmp/e"; [[ $? -ne 0 ]] || fail "bad profile accepted"
    has "$tmp/e" "nowhere"
    exit 0 ;;
  test_paired)
    # Several profiles: the same layouts and random streams under each, and the paired figures.
    "$samuel" test --controller side-aware --trials 40 --seed 5 --profile paper --profile reality --profile general --json > "$tmp/p.json" || fail "paired test failed"
    for k in '"profiles"' '"paired"' '"wilson95"' '"newcombe95"' '"mcnemar_p"' '"discordant"' '"versus": "paper"' '"difference"'; do
      has "$tmp/p.json" "$k"; done
    "$samuel" test --controller side-aware --trials 40 --seed 5 --profile reality --json > "$tmp/r.json" || fail "reality test failed"
    "$samuel" test --controller side-aware --trials 40 --seed 5 --json > "$tmp/d.json" || fail "default test failed"
    jq -e '.profiles | length == 1 and .[0].profile == "paper"' "$tmp/d.json" > /dev/null || fail "single profile lacks its entry"
    jq -e '.paired == []' "$tmp/d.json" > /dev/null || fail "single profile has pairs"
    # Each profile's trials are those of a run under it alone (so the layouts are shared).
    jq -e --slurpfile r "$tmp/r.json" --slurpfile d "$tmp/d.json" \
      '.profiles[0].per_trial == $d[0].per_trial and .profiles[1].per_trial == $r[0].per_trial and .per_trial == $d[0].per_trial' "$tmp/p.json" > /dev/null || fail "profiles are not paired trial by trial"
    jq -e '[.profiles[].per_trial | map(.layout_seed)] | unique | length == 1' "$tmp/p.json" > /dev/null || fail "layouts differ between profiles"
    # The discordant pairs are counted from the trials, and the difference follows from them.
    jq -e '. as $root | .profiles[0].per_trial as $f | [range(1; 3)] | all(. as $i |
        $root.profiles[$i].per_trial as $t | $root.paired[$i - 1] as $q |
        ([range(0; 40) | select($f[.].outcome == "success" and $t[.].outcome != "success")] | length) as $b |
        ([range(0; 40) | select($f[.].outcome != "success" and $t[.].outcome == "success")] | length) as $c |
        $q.discordant == [$b, $c] and (($q.difference - ($c - $b) / 40) | fabs) < 1e-12 and
        $q.newcombe95[0] <= $q.difference and $q.difference <= $q.newcombe95[1] and
        $q.mcnemar_p > 0 and $q.mcnemar_p <= 1)' "$tmp/p.json" > /dev/null || fail "paired figures do not follow from the trials"
    # Thread count changes nothing, with a ranged profile too.
    "$samuel" test --controller side-aware --trials 40 --seed 5 --profile paper --profile reality --profile general --json --threads 1 > "$tmp/p1.json"
    cmp -s "$tmp/p.json" "$tmp/p1.json" || fail "thread count changed the paired result"
    # Rules and policies pair too; the text output shows the pairs.
    "$samuel" test --rules "$res/seeds/dodge-and-seek.rules" --trials 10 --profile paper --profile general > "$tmp/t.txt" || fail "paired rules failed"
    has "$tmp/t.txt" "paired against paper"
    has "$tmp/t.txt" "(Newcombe), McNemar exact p"
    has "$tmp/t.txt" "(Wilson)"
    "$samuel" test --policy "$res/policies/reference-virtual.policy.json" --trials 10 --profile paper --profile reality --json > "$tmp/pol.json" || fail "paired policy failed"
    jq -e '.paired | length == 1' "$tmp/pol.json" > /dev/null || fail "policy lacks its pair"
    "$samuel" replay --controller gap --layout-seed 1 --profile paper --profile reality 2> "$tmp/e"; [[ $? -ne 0 ]] || fail "replay took two profiles"
    has "$tmp/e" "give --profile once"
    exit 0 ;;
  check_profile)
    "$samuel" check "$res/profiles/general.json" "$res/profiles/reality.json" "$res/experiments/paper.experiment.json" > "$tmp/out" 2>&1 || fail "shipped files do not check: $(cat "$tmp/out")"
    has "$tmp/out" "profile 'general'"
    echo '{"name": "bad", "sonar": {"noise_sd_in": [3, 1]}, "link": {"loss": [0, 0.9]}, "tactile": {"force_threshold_n": "x"}}' > "$tmp/bad.json"
    "$samuel" check "$tmp/bad.json" 2> "$tmp/e"; [[ $? -eq 1 ]] || fail "bad profile accepted"
    has "$tmp/e" "'sonar.noise_sd_in': an interval's lo must not exceed its hi"
    has "$tmp/e" "'link.loss': an interval must lie in \[0, 0.5\]"
    has "$tmp/e" "'tactile.force_threshold_n': expected a number"
    echo '{"name": "x", "training_profile": {"name": "r", "drive": {"slip_max": [0.1]}}}' > "$tmp/x.experiment.json"
    "$samuel" check "$tmp/x.experiment.json" 2> "$tmp/e2"; [[ $? -eq 1 ]] || fail "bad experiment accepted"
    has "$tmp/e2" "training_profile.key 'drive.slip_max': an interval must be \[lo, hi\]"
    "$samuel" learn --experiment "$tmp/x.experiment.json" --out "$tmp/run" 2> "$tmp/e3"; [[ $? -ne 0 ]] || fail "learn accepted a bad profile"
    has "$tmp/e3" "drive.slip_max"
    exit 0 ;;
  test_controller)
    "$samuel" test --controller side-aware --experiment "$res/experiments/paper.experiment.json" --trials 20 --json > "$tmp/c.json" || fail "baseline test failed"
    has "$tmp/c.json" '"controller": "side-aware"'
    has "$tmp/c.json" '"profile": "paper"'
    # The experiment's task and test profile both reach the trials.
    echo '{"name": "short", "test_profile": "reality", "task": {"max_steps": 30}}' > "$tmp/short.experiment.json"
    "$samuel" test --controller gap --experiment "$tmp/short.experiment.json" --trials 10 --json > "$tmp/s.json" || fail "test --experiment failed"
    has "$tmp/s.json" '"profile": "reality"'
    ! grep -Eq '"steps": (3[1-9]|[4-9][0-9])' "$tmp/s.json" || fail "max_steps of the experiment ignored"
    "$samuel" test --controller nosuch --trials 5 2> "$tmp/e"; [[ $? -eq 1 ]] || fail "unknown controller accepted"
    has "$tmp/e" "unknown controller 'nosuch'"
    "$samuel" test --trials 5 2> "$tmp/e"; [[ $? -eq 1 ]] || fail "neither --rules nor --controller accepted"
    has "$tmp/e" "give --rules FILE, --policy FILE or --controller NAME"
    "$samuel" test --controller gap --learn --trials 5 2> "$tmp/e"; [[ $? -eq 1 ]] || fail "--learn accepted for a baseline"
    has "$tmp/e" "--learn needs --rules"
    exit 0 ;;
  replay)
    "$samuel" replay --rules "$res/seeds/dodge-and-seek.rules" --layout-seed 4544504273300784341 > "$tmp/r" || fail "replay failed"
    has "$tmp/r" "fwd_ir="
    has "$tmp/r" " rules "
    tail -1 "$tmp/r" | grep -Eq "^(success|collision|timeout) after [0-9]+ steps" || fail "no outcome line: $(tail -1 "$tmp/r")"
    "$samuel" replay --controller gap --layout-seed 4544504273300784341 --json > "$tmp/r.json" || fail "baseline replay failed"
    has "$tmp/r.json" '"trace"'
    "$samuel" replay --layout-seed 1 2> "$tmp/e"; [[ $? -eq 1 ]] || fail "replay without rules accepted"
    has "$tmp/e" "give --rules FILE, --policy FILE or --controller NAME"
    exit 0 ;;
  learn_run)
    small 3 4
    "$samuel" learn --experiment "$tmp/small.experiment.json" --out "$tmp/run" > "$tmp/out" 2> "$tmp/progress" || fail "learn failed: $(cat "$tmp/progress")"
    has "$tmp/progress" "baselines on the Figure-2 test trials:  gap"
    has "$tmp/run/baselines.json" '"name": "side-aware"'
    has "$tmp/out" "% on 1000 fresh trials"
    has "$tmp/run/summary.json" '"fresh_success_rate"'
    for f in experiment.json curve.csv champion.rules checkpoint.json run.log baselines.json summary.json; do [[ -s "$tmp/run/$f" ]] || fail "missing $f"; done
    has "$tmp/run/curve.csv" "generation,best_fitness,mean_fitness,worst_fitness,mean_rules"
    [[ $(wc -l < "$tmp/run/curve.csv") -eq 6 ]] || fail "curve.csv should have a header and 5 rows"
    has "$tmp/progress" "gen   4/4"
    "$samuel" check "$tmp/run/champion.rules" > /dev/null 2>&1 || fail "champion.rules does not check"
    "$samuel" test --rules "$tmp/run/champion.rules" --trials 5 > /dev/null || fail "champion not testable"
    # Refuses to overwrite a finished run.
    "$samuel" learn --experiment "$tmp/small.experiment.json" --out "$tmp/run" 2> "$tmp/e"; [[ $? -ne 0 ]] || fail "overwrote a run"
    has "$tmp/e" "already holds a run"
    exit 0 ;;
  learn_kill_resume)
    small 5 300
    "$samuel" learn --experiment "$tmp/small.experiment.json" --out "$tmp/whole" -q > /dev/null || fail "reference run failed"
    kill_and_resume "$tmp/small.experiment.json" "0.3 0.7 1.1" curve.csv champion.rules summary.json
    LEARN_ARGS="--save-every 0" kill_and_resume "$tmp/small.experiment.json" "0.5 0.9" curve.csv champion.rules summary.json
    exit 0 ;;
  learn_interrupt)
    # Ctrl-C: the run stops, saves the generations it has done, says how to go on (exit 130);
    # the resumed run ends exactly as an uninterrupted one.
    small 5 300
    "$samuel" learn --experiment "$tmp/small.experiment.json" --out "$tmp/whole" -q > /dev/null || fail "reference run failed"
    "$samuel" learn --experiment "$tmp/small.experiment.json" --out "$tmp/cut" -q --save-every 60 > /dev/null 2> "$tmp/err" &
    pid=$!
    sleep 0.8; kill -INT "$pid"; wait "$pid"; rc=$?
    [[ $rc -eq 130 ]] || fail "exit code $rc after SIGINT, not 130: $(cat "$tmp/err")"
    has "$tmp/err" "interrupted: generations up to"
    has "$tmp/err" "--resume"
    stopped=$(grep -o 'interrupted before generation [0-9]*' "$tmp/cut/run.log" | grep -o '[0-9]*$')
    [[ -n "$stopped" && "$stopped" -gt 0 ]] || fail "run.log does not say where it stopped: $(cat "$tmp/cut/run.log")"
    # Saved although the save interval (60 s) had not passed: the curve reaches the stop.
    [[ $(wc -l < "$tmp/cut/curve.csv") -eq $((stopped + 1)) ]] || fail "curve.csv has $(wc -l < "$tmp/cut/curve.csv") lines, stopped before generation $stopped"
    [[ -f "$tmp/cut/summary.json" ]] && fail "an interrupted run wrote its summary"
    "$samuel" learn --out "$tmp/cut" --resume -q > /dev/null || fail "resume after SIGINT failed"
    for f in curve.csv champion.rules summary.json; do
      cmp -s "$tmp/whole/$f" "$tmp/cut/$f" || fail "$f differs after SIGINT and resume"
    done
    exit 0 ;;
  reference_learn)
    cat > "$tmp/ref.experiment.json" <<JSON
{ "name": "ref", "master_seed": 2, "learner": "cmaes-mlp",
  "reference": { "hidden": 4, "population": 6, "trials": 8, "redraw_every": 3, "generations": 6 },
  "protocol": { "every": 3, "candidates": 3, "screen_trials": 10, "final_trials": 20 } }
JSON
    "$samuel" learn --experiment "$tmp/ref.experiment.json" --out "$tmp/whole" > "$tmp/out" 2> "$tmp/progress" || fail "reference learn failed: $(cat "$tmp/progress")"
    for f in experiment.json curve.csv champion.policy.json checkpoint.json run.log baselines.json summary.json; do [[ -s "$tmp/whole/$f" ]] || fail "missing $f"; done
    has "$tmp/out" "champion.policy.json"
    has "$tmp/whole/curve.csv" "tested_rule_set,episodes"
    has "$tmp/whole/curve.csv" "g0-mean"
    [[ $(wc -l < "$tmp/whole/curve.csv") -eq 8 ]] || fail "curve.csv should have a header and 7 rows"
    # The episodes column, found by its name in the header.
    awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "episodes") c = i } END { exit $c != 336 }' "$tmp/whole/curve.csv" || fail "7 generations x 6 candidates x 8 trials = 336 episodes: $(tail -1 "$tmp/whole/curve.csv")"
    "$samuel" test --policy "$tmp/whole/champion.policy.json" --trials 5 --json > "$tmp/t.json" || fail "test --policy failed"
    has "$tmp/t.json" '"trials": 5'
    "$samuel" replay --policy "$tmp/whole/champion.policy.json" --layout-seed 4544504273300784341 > "$tmp/r" || fail "replay --policy failed"
    tail -1 "$tmp/r" | grep -Eq "^(success|collision|timeout) after [0-9]+ steps" || fail "no outcome line"
    ! grep -q " rules " "$tmp/r" || fail "a policy has no rules to show"
    # Killed and resumed: the same files (a longer run, so that the kills land mid-run).
    sed 's/"generations": 6/"generations": 150/' "$tmp/ref.experiment.json" > "$tmp/ref-long.experiment.json"
    rm -rf "$tmp/whole"
    "$samuel" learn --experiment "$tmp/ref-long.experiment.json" --out "$tmp/whole" -q > /dev/null || fail "long reference run failed"
    kill_and_resume "$tmp/ref-long.experiment.json" "0.4 0.9" curve.csv champion.policy.json summary.json
    # Malformed policies: the file and the problem are named.
    echo '{"format": "samuel-policy", "version": 1, "inputs": "virtual", "hidden": 2, "layers": []}' > "$tmp/bad.policy.json"
    "$samuel" test --policy "$tmp/bad.policy.json" --trials 5 2> "$tmp/e"; [[ $? -eq 1 ]] || fail "bad policy accepted"
    has "$tmp/e" "bad.policy.json: layers: expected two layers"
    "$samuel" test --policy "$tmp/bad.policy.json" --rules "$res/seeds/wanderer.rules" --trials 5 2> "$tmp/e"; [[ $? -ne 0 ]] || fail "--policy with --rules accepted"
    exit 0 ;;
  bad_experiment)
    echo '{"ga": {"population_sise": 5}}' > "$tmp/x.experiment.json"
    "$samuel" learn --experiment "$tmp/x.experiment.json" --out "$tmp/r" 2> "$tmp/e"; [[ $? -ne 0 ]] || fail "accepted"
    has "$tmp/e" "unknown key 'ga.population_sise'"
    echo '{"ga": ' > "$tmp/y.experiment.json"
    "$samuel" learn --experiment "$tmp/y.experiment.json" --out "$tmp/r2" 2> "$tmp/e2"; [[ $? -ne 0 ]] || fail "accepted broken JSON"
    has "$tmp/e2" "y.experiment.json:"
    exit 0 ;;
  expectations)
    # The shipped measurements (resources/expectations) are what the program computes: master
    # seed 1 of each, run again for ten generations, gives the file's first three points.
    for name in paper learning tuned; do
      "$samuel" learn --experiment "$res/experiments/$name.experiment.json" --out "$tmp/$name" \
        --seed 1 --generations 10 -q > /dev/null 2>&1 || fail "$name: learn failed"
      python3 - "$tmp/$name/curve.csv" "$res/expectations/$name.json" <<'PY' || fail "$name: resources/expectations/$name.json is stale: python3 scripts/expectations.py $name"
import csv, json, sys
got = [(int(r["generation"]), float(r["test200_success_rate"]))
       for r in csv.DictReader(open(sys.argv[1])) if r["test200_success_rate"]]
run = next(r for r in json.load(open(sys.argv[2]))["runs"] if r["master_seed"] == 1)
want = [(p["generation"], p["success_rate"]) for p in run["points"]][:len(got)]
sys.exit(0 if got == want and len(got) == 3 else print(got, want) or 1)
PY
    done
    exit 0 ;;
  bench)
    "$samuel" bench --quick --json > "$tmp/b.json" || fail "bench failed"
    has "$tmp/b.json" '"sim_decision_steps_per_second"'
    has "$tmp/b.json" '"sim_decision_steps_per_second_reality"'
    has "$tmp/b.json" '"sim_decision_steps_per_second_general"'
    exit 0 ;;
  polish)
    # Only numbers change: comments, rule order and protection words stay; `samuel check` passes;
    # the same seed gives the same text for 1 and 2 threads; --json says genes and both scores.
    { echo 'ruleset "p"'; echo '# keep me'; echo 'FIXED IF forward_ir < 8 THEN speed = 0  # and me';
      echo 'IF forward_ir >= 8 THEN speed = 5'; echo 'IF bearing in [-10, 10] THEN turn = 0';
      echo 'IF bearing > 10 THEN turn = 20'; echo 'IF bearing < -10 THEN turn = -20'; } > "$tmp/p.rules"
    for t in 1 2; do
      "$samuel" polish --rules "$tmp/p.rules" --out "$tmp/p$t.rules" --episodes 2000 --trials 10 \
        --fresh 50 --seed 4 --threads $t --json > "$tmp/p$t.json" 2> "$tmp/p$t.err" || fail "polish failed"
    done
    cmp -s "$tmp/p1.rules" "$tmp/p2.rules" || fail "1 and 2 threads differ"
    cmp -s "$tmp/p1.json" "$tmp/p2.json" || fail "1 and 2 threads report differently"
    has "$tmp/p1.json" '"genes": 8'
    has "$tmp/p1.json" '"input_success"'
    has "$tmp/p1.err" "iteration 1/"
    "$samuel" check "$tmp/p1.rules" > /dev/null || fail "the polished text does not check"
    has "$tmp/p1.rules" "# keep me"
    has "$tmp/p1.rules" "  # and me"
    has "$tmp/p1.rules" "FIXED IF forward_ir <"
    [[ "$(grep -c THEN "$tmp/p1.rules")" == 5 ]] || fail "rules lost"
    sed 's/[0-9.-]\+/N/g' "$tmp/p.rules" > "$tmp/shape0"; sed 's/[0-9.-]\+/N/g' "$tmp/p1.rules" > "$tmp/shape1"
    cmp -s "$tmp/shape0" "$tmp/shape1" || fail "more than numbers changed"
    # Mirror links: bearing ±10 as one gene, turn ±20 as one, turn 0 its own mirror image and
    # fixed; a bad choice is named, and so is --unlink beside --link.
    "$samuel" polish --rules "$tmp/p.rules" --out "$tmp/m.rules" --episodes 10 --fresh 20 --link mirror \
      --json > "$tmp/m.json" 2> /dev/null || fail "mirror polish failed"
    has "$tmp/m.json" '"genes": 5'
    if "$samuel" polish --rules "$tmp/p.rules" --out "$tmp/m.rules" --link mirror --unlink > /dev/null 2> "$tmp/m.err"; then
      fail "--unlink beside --link passed"; fi
    has "$tmp/m.err" "--unlink"
    if "$samuel" polish --rules "$tmp/p.rules" --out "$tmp/m.rules" --link sideways > /dev/null 2> "$tmp/m.err"; then
      fail "a bad --link passed"; fi
    has "$tmp/m.err" "--link"
    # A budget that buys no iteration returns the input unchanged.
    "$samuel" polish --rules "$tmp/p.rules" --out "$tmp/same.rules" --episodes 10 --fresh 20 > /dev/null 2>&1 || fail "tiny polish failed"
    cmp -s "$tmp/p.rules" "$tmp/same.rules" || fail "a tiny budget changed the input"
    # Ctrl-C writes the best so far, after the same fresh comparison.
    "$samuel" polish --rules "$tmp/p.rules" --out "$tmp/int.rules" --episodes 100000000 --fresh 50 \
      --threads 1 --json > "$tmp/int.json" 2> /dev/null & pid=$!
    sleep 1; kill -INT "$pid"; wait "$pid" || fail "interrupted polish failed"
    has "$tmp/int.json" '"cancelled": true'
    "$samuel" check "$tmp/int.rules" > /dev/null || fail "the interrupted result does not check"
    exit 0 ;;
  distill)
    # A policy into rules: the same file for 1 and 2 threads, `samuel check` clean, within the
    # rule budget, every episode within the budget; bad input said, nothing written; Ctrl-C
    # writes the set so far.
    pol="$res/policies/reference-virtual.policy.json"
    for t in 1 2; do
      "$samuel" distill --policy "$pol" --out "$tmp/d$t.rules" --rules 20 --rounds 3 --round-trials 20 \
        --validation 20 --episodes 1500 --seed 3 --threads $t --json > "$tmp/d$t.json" 2> "$tmp/d$t.err" ||
        fail "distill failed: $(cat "$tmp/d$t.err")"
    done
    cmp -s "$tmp/d1.rules" "$tmp/d2.rules" || fail "1 and 2 threads differ"
    sed 's/d[12]\.rules/dN.rules/' "$tmp/d1.json" > "$tmp/d1n.json"
    sed 's/d[12]\.rules/dN.rules/' "$tmp/d2.json" > "$tmp/d2n.json"
    cmp -s "$tmp/d1n.json" "$tmp/d2n.json" || fail "1 and 2 threads report differently"
    "$samuel" check "$tmp/d1.rules" > "$tmp/check.txt" || fail "the distilled set does not check"
    has "$tmp/check.txt" "ok"
    [[ "$(grep -c '^IF' "$tmp/d1.rules")" -le 20 ]] || fail "over the rule budget"
    [[ "$(grep -c '% of the states' "$tmp/d1.rules")" == "$(grep -c '^IF' "$tmp/d1.rules")" ]] ||
      fail "a rule without its comment"
    has "$tmp/d1.rules" 'ruleset "distilled-reference-virtual"'
    has "$tmp/d1.err" "round 1/3: the policy"
    has "$tmp/d1.err" "round 3/3: 20 rules"
    python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if 0 < j['episodes'] <= 1500 and len(j['rounds']) == 3 else 1)" \
      "$tmp/d1.json" || fail "episodes or rounds wrong: $(cat "$tmp/d1.json")"
    # Bad input: a clear error, exit 1, no file.
    echo '{"format": "samuel-policy"' > "$tmp/bad.policy.json"
    if "$samuel" distill --policy "$tmp/bad.policy.json" --out "$tmp/bad.rules" 2> "$tmp/bad.err"; then
      fail "a bad policy passed"; fi
    has "$tmp/bad.err" "bad.policy.json:2:1"
    [[ ! -e "$tmp/bad.rules" ]] || fail "a failed distill wrote its file"
    if "$samuel" distill --policy "$pol" --out "$tmp/bad.rules" --episodes 100 2> "$tmp/bud.err"; then
      fail "too small a budget passed"; fi
    has "$tmp/bud.err" "needed"
    # Ctrl-C: the best set so far, said to be cut short.
    "$samuel" distill --policy "$pol" --out "$tmp/int.rules" --rounds 1000 --round-trials 20 \
      --episodes 100000000 --threads 1 --json > "$tmp/int.json" 2> /dev/null & pid=$!
    sleep 3; kill -INT "$pid"; wait "$pid" || fail "interrupted distill failed"
    has "$tmp/int.json" '"cancelled": true'
    "$samuel" check "$tmp/int.rules" > /dev/null || fail "the interrupted result does not check"
    exit 0 ;;
  *) fail "unknown test $test" ;;
esac
