#!/usr/bin/env python3
"""Pseudo-realities (Ligot & Birattari 2020): simulators a learner never trained on, built from
resources/profiles/reality.json by giving each key that general.json randomises another value —
drawn uniformly from general's range widened by a margin on each side (default 15 % of its width;
past the range "just past it"), clipped to what the key allows — and judging rule sets on them.

  scripts/research/pseudo-reality.py [--count K] [--seed S] [--margin M] [--trials N] RULES...
  (a RULES file ending in .policy.json is played as a reference learner's policy)

Writes the K profiles to a temporary folder, plays each rule set on N paired trials
(samuel test --profile paper --profile PR1 ... --json, the same layouts under every profile) and
prints, per rule set, its paper success, its reality success and drop, each pseudo-reality's drop
and their median; then the median drop over all rule sets."""
import argparse, json, os, random, statistics, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SAMUEL = os.environ.get("SAMUEL", os.path.join(ROOT, "build/dev/app/samuel"))
PROFILES = os.path.join(ROOT, "resources/profiles")
# Keys that may not go below zero or above one.
UNIT = {"dropout", "loss", "noise_fraction", "slip_max", "turn_slip_max"}


def pseudo(reality, general, rng, margin):
    out = json.loads(json.dumps(reality))
    for section, keys in general.items():
        if not isinstance(keys, dict) or section == "comments":
            continue
        for key, value in keys.items():
            if isinstance(value, list) and len(value) == 2 and all(isinstance(v, (int, float)) for v in value):
                lo, hi = value
                w = hi - lo
                x = rng.uniform(lo - margin * w, hi + margin * w)
                x = max(x, 0.0)
                if key in UNIT:
                    x = min(x, 1.0)
                if key == "reflectance_min":
                    x = max(x, 0.05)
                out.setdefault(section, {})[key] = round(x, 4)
            elif isinstance(value, list) and value and all(isinstance(v, str) for v in value):
                out.setdefault(section, {})[key] = rng.choice(value)
    ir = out.get("ir", {})
    if "reflectance_min" in ir and "reflectance_max" in ir and ir["reflectance_min"] > ir["reflectance_max"]:
        ir["reflectance_min"], ir["reflectance_max"] = ir["reflectance_max"], ir["reflectance_min"]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--count", type=int, default=8)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--margin", type=float, default=0.15)
    ap.add_argument("--trials", type=int, default=1000)
    ap.add_argument("--test-seed", type=int, default=917733)
    ap.add_argument("rules", nargs="+")
    a = ap.parse_args()
    reality = json.load(open(os.path.join(PROFILES, "reality.json")))
    general = json.load(open(os.path.join(PROFILES, "general.json")))
    rng = random.Random(a.seed)
    tmp = tempfile.mkdtemp(prefix="pseudo-reality-")
    paths = []
    for k in range(a.count):
        # Past general's ranges a value may leave what the simulator allows (a delay and jitter
        # beyond a decision period, a cut-off past 90 deg): samuel check says so, draw again.
        for attempt in range(100):
            p = pseudo(reality, general, rng, a.margin)
            p["name"] = "pseudo-%d" % (k + 1)
            path = os.path.join(tmp, p["name"] + ".json")
            json.dump(p, open(path, "w"), indent=1)
            if subprocess.run([SAMUEL, "check", "-q", path], capture_output=True).returncode == 0:
                break
        else:
            sys.exit("no valid pseudo-reality in 100 draws: is the margin too wide?")
        paths.append(path)
    print("pseudo-realities (seed %d, margin %.0f %%): %s" % (a.seed, 100 * a.margin, tmp))
    all_drops, all_success = [], []
    for rules in a.rules:
        kind = "--policy" if rules.endswith(".policy.json") else "--rules"
        cmd = [SAMUEL, "test", kind, rules, "--trials", str(a.trials), "--seed", str(a.test_seed),
               "--json", "--profile", "paper", "--profile", "reality"]
        for p in paths:
            cmd += ["--profile", p]
        d = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        rates = [p["success_rate"] for p in d["profiles"]]
        drops = [100 * (rates[0] - r) for r in rates[2:]]
        all_drops.append(statistics.median(drops))
        all_success.append(100 * statistics.median(rates[2:]))
        print("%s: paper %.1f, reality %.1f (drop %.1f); pseudo-reality drops %s; median %.1f"
              % (rules, 100 * rates[0], 100 * rates[1], 100 * (rates[0] - rates[1]),
                 " ".join("%.1f" % x for x in drops), statistics.median(drops)))
    print("median over the rule sets of their median drop: %.1f points; of their median success "
          "under the pseudo-realities: %.1f %%" % (statistics.median(all_drops), statistics.median(all_success)))


if __name__ == "__main__":
    sys.exit(main())
