#!/usr/bin/env python3
"""Does the room decide how far SAMUEL climbs? One experiment, several rooms.

For each room variant (task keys laid over the base experiment's), prints the best seed's and
the side-aware seed's success on 1000 trials (`samuel test --seed 5`) and the medians of
`scripts/paper-curves.sh N` on that room: the Figure-2 points at generations 0, 25 and 50 and
the champions' fresh re-test.

  python3 scripts/room-sensitivity.py                 # every variant below
  python3 scripts/room-sensitivity.py asis,steps120   # some of them

EXPERIMENT names the base experiment (default tuned.experiment.json), N the master seeds (10),
SAMUEL the program (default build/dev/app/samuel).
"""
import json, os, statistics, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SAM = os.environ.get("SAMUEL", os.path.join(ROOT, "build/dev/app/samuel"))
BASE = os.environ.get("EXPERIMENT",
                      os.path.join(ROOT, "resources/experiments/tuned.experiment.json"))
N = os.environ.get("N", "10")
VARIANTS = {
    "asis": {},
    "radius36": {"goal_radius_in": 36},
    "steps120": {"max_steps": 120},
    "steps160": {"max_steps": 160},
    "centre20": {"obstacles": {"centre_fraction": 0.2}},
    "clear37": {"obstacles": {"clearance_in": 37}},
    "combo": {"max_steps": 120, "goal_radius_in": 36, "obstacles": {"centre_fraction": 0.2}},
}


def success(rules, experiment):
    out = subprocess.run([SAM, "test", "--rules", rules, "--experiment", experiment, "--trials",
                          "1000", "--seed", "5", "--json"], capture_output=True, text=True,
                         check=True).stdout
    return json.loads(out)["successes"] / 10


def medians(experiment):
    """Medians of paper-curves.sh's table: generations 0, 25, 50 and the fresh re-test."""
    out = subprocess.run([os.path.join(ROOT, "scripts/paper-curves.sh"), N], capture_output=True,
                         text=True, check=True,
                         env=dict(os.environ, EXPERIMENT=experiment, SAMUEL=SAM)).stdout
    header = next(l for l in out.splitlines() if l.startswith("| master seed"))
    row = next(l for l in out.splitlines() if "median" in l)
    cols = [c.strip() for c in header.split("|")[2:-1]]
    cells = [c.strip().strip("*") for c in row.split("|")[2:-1]]
    return [cells[cols.index(g)] for g in ("0", "25", "50")] + [cells[-1]]


def main():
    names = sys.argv[1].split(",") if len(sys.argv) > 1 else list(VARIANTS)
    base = json.load(open(BASE))
    here = os.path.dirname(os.path.abspath(BASE))
    seeds = os.path.join(ROOT, "resources/seeds")
    print("| room | task keys | dodge-and-seek | side-aware | gen. 0 | gen. 25 | gen. 50 | fresh |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            e = json.loads(json.dumps(base))
            e["name"] = f"room-{name}"
            e["task"] = VARIANTS[name]
            # The temporary file lives elsewhere: its seed paths must not be relative.
            e["seeds"] = [os.path.normpath(os.path.join(here, s)) for s in e["seeds"]]
            path = os.path.join(tmp, f"{name}.experiment.json")
            with open(path, "w") as f:
                json.dump(e, f, indent=1)
            a = success(os.path.join(seeds, "dodge-and-seek.rules"), path)
            b = success(os.path.join(seeds, "side-aware.rules"), path)
            g0, g25, g50, fresh = medians(path)
            keys = json.dumps(VARIANTS[name]) if VARIANTS[name] else "(spec §4)"
            print(f"| {name} | `{keys}` | {a:.1f} | {b:.1f} | {g0} | {g25} | {g50} | {fresh} |",
                  flush=True)


if __name__ == "__main__":
    main()
