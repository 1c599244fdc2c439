#!/usr/bin/env python3
"""Does the room decide how far SAMUEL climbs? One experiment, several rooms.

For each room variant (task keys laid over the base experiment's), prints the best seed's and
the side-aware seed's success on 1000 trials (`samuel test --seed 5`) and, from one `samuel
sweep` of every room on master seeds 1..N (resources/sweeps/rooms.sweep.json is that plan for
all rooms), the medians of the Figure-2 points at generations 0, 25 and 50 and of the champions'
fresh re-test.

  python3 scripts/research/room-sensitivity.py                 # every variant below
  python3 scripts/research/room-sensitivity.py asis,steps120   # some of them

EXPERIMENT names the base experiment (default tuned.experiment.json), N the master seeds (10),
SAMUEL the program (default build/dev/app/samuel).
"""
import csv, json, os, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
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


def flat(task, prefix="task"):
    """Task keys as the sweep plan's key paths: {"obstacles": {"clearance_in": 37}} ->
    {"task.obstacles.clearance_in": [37]}."""
    out = {}
    for k, v in task.items():
        if isinstance(v, dict):
            out.update(flat(v, f"{prefix}.{k}"))
        else:
            out[f"{prefix}.{k}"] = [v]
    return out


def sweep(names, tmp):
    """Every room on master seeds 1..N as one `samuel sweep`: summary.csv's rows by room."""
    plan = os.path.join(tmp, "rooms.sweep.json")
    with open(plan, "w") as f:
        json.dump({"format": "samuel-sweep", "name": "rooms",
                   "configurations": [{"name": n, "experiment": os.path.abspath(BASE),
                                       "set": flat(VARIANTS[n])} for n in names],
                   "master_seeds": list(range(1, int(N) + 1))}, f, indent=1)
    out = os.path.join(tmp, "rooms")
    subprocess.run([SAM, "sweep", "--plan", plan, "--out", out, "-q"], check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.csv")) as f:
        return {r["configuration"]: r for r in csv.DictReader(f)}


def main():
    names = sys.argv[1].split(",") if len(sys.argv) > 1 else list(VARIANTS)
    base = json.load(open(BASE))
    here = os.path.dirname(os.path.abspath(BASE))
    seeds = os.path.join(ROOT, "resources/seeds")
    print("| room | task keys | dodge-and-seek | side-aware | gen. 0 | gen. 25 | gen. 50 | fresh |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        rooms = sweep(names, tmp)
        for name in names:
            e = json.loads(json.dumps(base))
            e["task"] = VARIANTS[name]
            # The temporary file lives elsewhere: its seed paths must not be relative.
            e["seeds"] = [os.path.normpath(os.path.join(here, s)) for s in e["seeds"]]
            path = os.path.join(tmp, f"{name}.experiment.json")
            with open(path, "w") as f:
                json.dump(e, f, indent=1)
            a = success(os.path.join(seeds, "dodge-and-seek.rules"), path)
            b = success(os.path.join(seeds, "side-aware.rules"), path)
            r = rooms[name]
            pct = lambda k: f"{100 * float(r[k]):.1f}" if r.get(k) else "-"
            keys = json.dumps(VARIANTS[name]) if VARIANTS[name] else "(spec §4)"
            print(f"| {name} | `{keys}` | {a:.1f} | {b:.1f} | {pct('fig2_g0_median')} | "
                  f"{pct('fig2_g25_median')} | {pct('fig2_g50_median')} | "
                  f"{pct('champion_fresh_median')} |", flush=True)

if __name__ == "__main__":
    main()
