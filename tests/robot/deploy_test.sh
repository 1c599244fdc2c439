#!/usr/bin/env bash
# samuel deploy against samuel-robotd: two trials end to end, a JSON tally, a clean refusal
# when no robot listens, a lost link said as such with the partial tally, --secret suggested
# only when authentication was refused, the deploy saved with --out.
#   deploy_test.sh SAMUEL SAMUEL_ROBOTD RESOURCES
set -euo pipefail
samuel="$1" robotd="$2" res="$3"
port=$((9800 + $$ % 150))
"$robotd" --port "$port" --time-scale 20 2> /dev/null &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 50); do (exec 3<>/dev/tcp/127.0.0.1/$port) 2>/dev/null && break; sleep 0.1; done
out="$("$samuel" deploy --rules "$res/seeds/dodge-and-seek.rules" --url "ws://127.0.0.1:$port" --trials 2 --json)"
python3 - "$out" <<'PY'
import json, sys
d = json.loads(sys.argv[1])
assert d["trials"] == 2, d
assert all(t["outcome"] in ("success", "collision", "timeout") for t in d["per_trial"]), d
assert all(t["decisions"] > 0 for t in d["per_trial"]), d
assert 0 <= d["successes"] <= 2 and 0 <= d["simulated_successes"] <= 2
# The robot beside the simulation on the same layouts: Wilson intervals, paired difference.
c = d["compared"]
assert c["trials"] == 2 and c["simulation_profile"] == "reality", c
assert abs(c["robot_success_rate"] - d["successes"] / 2) < 1e-12, c
assert c["robot_wilson95"][0] <= c["robot_success_rate"] <= c["robot_wilson95"][1], c
assert c["simulated_wilson95"][0] <= c["simulated_success_rate"] <= c["simulated_wilson95"][1], c
assert abs(c["difference"] - (c["robot_success_rate"] - c["simulated_success_rate"])) < 1e-12, c
assert c["newcombe95"][0] <= c["difference"] <= c["newcombe95"][1] and 0 < c["mcnemar_p"] <= 1, c
print("deploy: %d / 2 on the robot, %d / 2 simulated" % (d["successes"], d["simulated_successes"]))
PY
kill $pid; wait $pid 2>/dev/null || true
# A robot that wants a secret: deploy with it works, without it is refused.
"$robotd" --port "$port" --time-scale 20 --secret s3cret 2> /dev/null &
pid=$!
for _ in $(seq 50); do (exec 3<>/dev/tcp/127.0.0.1/$port) 2>/dev/null && break; sleep 0.1; done
"$samuel" deploy --rules "$res/seeds/dodge-and-seek.rules" --url "ws://127.0.0.1:$port" --trials 1 --secret s3cret > /dev/null
if "$samuel" deploy --rules "$res/seeds/dodge-and-seek.rules" --url "ws://127.0.0.1:$port" --trials 1 2> err.txt > /dev/null; then
  echo "deploy without the secret should fail"; exit 1
fi
grep -q "refused authentication (does it want --secret?)" err.txt || { cat err.txt; exit 1; }
kill $pid; wait $pid 2>/dev/null || true
# The robot goes away during trial 2: said at once, the partial tally, saved, exit 1, and no
# talk of secrets (nothing refused authentication).
"$robotd" --port "$port" --time-scale 20 2> robotd.txt &
pid=$!
for _ in $(seq 50); do (exec 3<>/dev/tcp/127.0.0.1/$port) 2>/dev/null && break; sleep 0.1; done
grep -q "outside trials /cmd_vel drives on layout 1" robotd.txt || { cat robotd.txt; exit 1; }
grep -q "odometry 10 Hz" robotd.txt || { cat robotd.txt; exit 1; }
outdir="$(mktemp -d)"
"$samuel" deploy --rules "$res/seeds/dodge-and-seek.rules" --url "ws://127.0.0.1:$port" --trials 4 \
  --out "$outdir" > out.txt 2> err.txt &
deploy=$!
for _ in $(seq 300); do [ "$(grep -c 'trial started' robotd.txt)" -ge 2 ] && break; sleep 0.05; done
sleep 0.3
kill $pid; wait $pid 2>/dev/null || true
if wait $deploy; then echo "deploy over a lost link should fail"; exit 1; fi
grep -q "connection lost after trial 1" err.txt || { cat err.txt; exit 1; }
if grep -q -- "--secret" err.txt; then echo "suggested --secret on a lost link"; cat err.txt; exit 1; fi
grep -q "1 interrupted, 2 not run of 4" out.txt || { cat out.txt; exit 1; }
grep -q "robot: [01] / 1 (.*%) trials reached the goal (simulation, reality profile, same layouts: [01] / 1 (" out.txt || { cat out.txt; exit 1; }
python3 - "$outdir" <<'PY'
import glob, json, sys
files = glob.glob(sys.argv[1] + "/deploys/*.json")
assert len(files) == 1, files
d = json.load(open(files[0]))
assert [t["outcome"] for t in d["per_trial"]][1] == "interrupted", d["per_trial"]
assert d["tally"]["interrupted"] == 1 and d["tally"]["not_run"] == 2, d["tally"]
assert d["compared"]["trials"] == 1, d["compared"]  # the completed trial only
assert d["per_trial"][0]["simulated_outcome"] in ("success", "collision", "timeout"), d
assert d["rules"].startswith('ruleset "dodge-and-seek"'), d["rules"][:40]
print("lost link: saved", files[0])
PY
rm -rf "$outdir" out.txt robotd.txt
# A bad odometry rate is refused.
if "$robotd" --port "$port" --odom-rate 0 2> err.txt; then echo "robotd took --odom-rate 0"; exit 1; fi
grep -q -- "--odom-rate" err.txt || { cat err.txt; exit 1; }
# Topics under other names, as on a robot with a namespace: both ends renamed, the trial runs.
"$robotd" --port "$port" --time-scale 20 --topic cmd_vel=/r1/cmd_vel --topic sonar=/r1/sonar \
  --topic odom=/r1/odom 2> /dev/null &
pid=$!
for _ in $(seq 50); do (exec 3<>/dev/tcp/127.0.0.1/$port) 2>/dev/null && break; sleep 0.1; done
out="$("$samuel" deploy --rules "$res/seeds/dodge-and-seek.rules" --url "ws://127.0.0.1:$port" --trials 1 --json \
  --topic cmd_vel=/r1/cmd_vel --topic sonar=/r1/sonar --topic odom=/r1/odom)"
python3 -c 'import json,sys; d=json.loads(sys.argv[1]); assert d["per_trial"][0]["decisions"] > 0, d' "$out"
kill $pid; wait $pid 2>/dev/null || true
# A bad topic name is refused up front, with the reason.
if "$robotd" --port "$port" --topic odom=odom 2> err.txt; then echo "robotd took a bad topic"; exit 1; fi
grep -q "start with '/'" err.txt || { cat err.txt; exit 1; }
if "$samuel" deploy --rules "$res/seeds/dodge-and-seek.rules" --topic lidar=/scan 2> err.txt; then
  echo "deploy took an unknown topic key"; exit 1
fi
grep -q "unknown topic key 'lidar'" err.txt || { cat err.txt; exit 1; }
# Nobody listening: a clear error, exit 1, no hang.
if "$samuel" deploy --rules "$res/seeds/dodge-and-seek.rules" --url "ws://127.0.0.1:$port" --trials 1 2> err.txt; then
  echo "deploy without a robot should fail"; exit 1
fi
grep -q "cannot reach" err.txt || { cat err.txt; exit 1; }
rm -f err.txt
echo "1 passed, 0 failed"
