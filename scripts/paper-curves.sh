#!/usr/bin/env bash
# Runs the paper's experiment for master seeds 1..N (default 5) as one `samuel sweep` and prints
# the Figure-2 points (%) of each run, the champion's re-test on 1000 fresh trials and the medians
# (the sweep's summary.csv).
#   scripts/paper-curves.sh [N] [extra samuel sweep options...]
# EXPERIMENT=path runs another experiment file (default: the paper's); OUT=dir keeps the sweep.
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-5}"
shift || true
samuel="${SAMUEL:-build/dev/app/samuel}"
out="${OUT:-$(mktemp -d)}"
[[ -n "${OUT:-}" ]] || trap 'rm -rf "$out"' EXIT
experiment="$(realpath "${EXPERIMENT:-resources/experiments/paper.experiment.json}")"
mkdir -p "$out"
python3 - "$experiment" "$n" > "$out/curves.sweep.json" <<'PY'
import json, os, sys
name = os.path.basename(sys.argv[1]).split(".")[0]
print(json.dumps({"format": "samuel-sweep", "name": name,
                  "configurations": [{"name": name, "experiment": sys.argv[1]}],
                  "master_seeds": list(range(1, int(sys.argv[2]) + 1))}, indent=1))
PY
"$samuel" sweep --plan "$out/curves.sweep.json" --out "$out/runs" -q "$@" > /dev/null
python3 - "$out/runs" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(f"{sys.argv[1]}/sweep.csv")))
summary = next(csv.DictReader(open(f"{sys.argv[1]}/summary.csv")))
gens = [c[len("fig2_g"):] for c in rows[0] if c.startswith("fig2_g")]
pct = lambda v: f"{100 * float(v):.1f}" if v else "-"
print("| master seed | " + " | ".join(gens) + " | champion: gen., fresh |")
print("|---|" + "---|" * (len(gens) + 1))
for r in rows:
    print(f"| {r['master_seed']} | " + " | ".join(pct(r['fig2_g' + g]) for g in gens) +
          f" | {r['champion_generation']}, {pct(r['champion_fresh'])} |")
print("| **median** | " + " | ".join(f"**{pct(summary[f'fig2_g{g}_median'])}**" for g in gens) +
      f" | **{pct(summary['champion_fresh_median'])}** |")
PY
