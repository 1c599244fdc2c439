#!/usr/bin/env bash
# Rewrites tests/data/paper-5 (what test_reference_run compares against) from the current build:
# the paper's experiment cut to generations 0-4 with a Figure-2 point every 2. Run it only when a
# change of results is intended, and say in the commit what changed and why.
set -euo pipefail
cd "$(dirname "$0")/.."
samuel=${SAMUEL:-build/dev/app/samuel}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$tmp/e.json" <<'PY'
import json, os, sys
e = json.load(open("resources/experiments/paper.experiment.json"))
e["ga"]["generations"] = 4
e["protocol"]["every"] = 2
e["seeds"] = [os.path.abspath(os.path.join("resources/experiments", s)) for s in e["seeds"]]
json.dump(e, open(sys.argv[1], "w"))
PY
"$samuel" learn --experiment "$tmp/e.json" --out "$tmp/run" -q > /dev/null
mkdir -p tests/data/paper-5
cp "$tmp/run/curve.csv" "$tmp/run/champion.rules" tests/data/paper-5/
echo "tests/data/paper-5 rewritten"
