#!/usr/bin/env bash
# Runs the paper's experiment for master seeds 1..N (default 5) and prints the Figure-2 points
# (test200_success_rate, %) of each run at generations 0, 5, ..., 50, the champion's re-test on
# 1000 fresh trials (summary.json), and the medians.
#   scripts/paper-curves.sh [N] [extra samuel learn options...]
# EXPERIMENT=path runs another experiment file (default: the paper's).
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-5}"
shift || true
samuel="${SAMUEL:-build/dev/app/samuel}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for s in $(seq 1 "$n"); do
  "$samuel" learn --experiment "${EXPERIMENT:-resources/experiments/paper.experiment.json}" --out "$out/seed$s" \
    --seed "$s" -q "$@" > /dev/null
done
python3 - "$out" "$n" <<'PY'
import csv, json, statistics, sys
out, n = sys.argv[1], int(sys.argv[2])
curves = {}
for s in range(1, n + 1):
    with open(f"{out}/seed{s}/curve.csv") as f:
        curves[s] = {int(r["generation"]): float(r["test200_success_rate"]) * 100
                     for r in csv.DictReader(f) if r["test200_success_rate"]}
fresh = {s: json.load(open(f"{out}/seed{s}/summary.json"))["champion"] for s in curves}
gens = sorted(curves[1])
print("| master seed | " + " | ".join(str(g) for g in gens) + " | champion: gen., fresh |")
print("|---|" + "---|" * (len(gens) + 1))
for s, c in curves.items():
    f = fresh[s]
    print(f"| {s} | " + " | ".join(f"{c[g]:.1f}" for g in gens) +
          f" | {f['generation']}, {100 * f['fresh_success_rate']:.1f} |")
med = statistics.median(100 * f["fresh_success_rate"] for f in fresh.values())
print("| **median** | " + " | ".join(f"**{statistics.median(c[g] for c in curves.values()):.1f}**" for g in gens) + f" | **{med:.1f}** |")
PY
