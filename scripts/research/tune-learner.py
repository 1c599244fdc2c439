#!/usr/bin/env python3
"""Which settings of SAMUEL's own keys learn best at the paper's budget? A search over them.

The cross-entropy method over 17 of the learner's experiment keys (credit rate, elitism,
crossover, how many rules the operators make and which operators, selection, the moving
baseline, conflict resolution's specificity bid, common layouts, the rule-set size limit). Each
candidate is `paper.experiment.json` with those keys set — population 50, fitness on 20 trials,
50 generations, no screening or paired-parent runs, so exactly the paper's 51,000 training
episodes — run for the search's master seeds (each iteration one `samuel sweep`); its score is the mean of its
Figure-2 points at generations 40, 45 and 50 over those seeds. The best mean found is then run
on ten other master seeds (101-110) beside the paper's defaults, and written to
resources/experiments/tuned.experiment.json.

  python3 scripts/research/tune-learner.py [ITERATIONS [CANDIDATES [SEEDS]]]   (defaults 12, 16, 4)

Each iteration's candidates run as one `samuel sweep`, TUNE_WORKERS (default 2) runs at once of
one thread each; TUNE_WORK a scratch folder, where
state.json keeps the search's state after every iteration (a rerun continues from it). SAMUEL
names the program (default build/dev/app/samuel; point it at a copy while rebuilding).

TUNE_EXTENDED=1 adds the keys built since the first search — Thompson sampling (`explore`), the
credit prior, the shift operator, SAMUEL-97's four phases, tie-breaks by episode — and starts the
search from TUNE_BASE's settings (default the paper's) instead of SAMUEL-97's defaults; TUNE_OUT
names the file written (default resources/experiments/tuned.experiment.json).
"""
import csv, json, math, os, random, shutil, statistics, subprocess, sys
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SAM = os.environ.get("SAMUEL", os.path.join(ROOT, "build/dev/app/samuel"))
WORK = os.environ.get("TUNE_WORK", "/tmp/tune-learner")
WORKERS = int(os.environ.get("TUNE_WORKERS", "2"))
PAPER = os.path.join(ROOT, "resources/experiments/paper.experiment.json")
BASE = os.path.abspath(os.environ.get("TUNE_BASE", PAPER))
OUT = os.environ.get("TUNE_OUT", os.path.join(ROOT, "resources/experiments/tuned.experiment.json"))
EXTENDED = os.environ.get("TUNE_EXTENDED") == "1"

# key, kind, lo, hi: "log" and "lin" are numbers, "int" rounds, "bool" is x > 0.5.
P = [("alpha", "log", 0.002, 0.3), ("elitism", "int", 0, 10), ("crossover_rate", "lin", 0, 1),
     ("new_rules_per_generation", "int", 0, 6), ("operator_chance", "lin", 0.05, 1),
     ("mutate", "log", 0.02, 5), ("creep", "log", 0.02, 5), ("specialize", "log", 0.02, 5),
     ("generalize", "log", 0.02, 5), ("cover", "log", 0.02, 5), ("avoid", "log", 0.02, 5),
     ("merge", "log", 0.02, 5), ("baseline_rate", "log", 0.01, 0.5),
     ("ranking_pressure", "lin", 1.0, 2.0), ("specificity_bid", "lin", 0, 8),
     ("common_layouts", "bool", 0, 1), ("max_rules", "int", 16, 256)]
if EXTENDED:  # "lin0": below a tenth of its range the key is off (0)
    P += [("explore", "lin0", 0, 2), ("credit_prior", "lin0", 0, 40),
          ("shift_chance", "lin0", 0, 1), ("four_phase", "bool", 0, 1),
          ("episode_tie_break", "bool", 0, 1)]
OPS = {"mutate", "creep", "specialize", "generalize", "cover", "avoid", "merge"}


def value(p, x):
    key, kind, lo, hi = p
    x = min(max(x, 0.0), 1.0)
    if kind == "log":
        return lo * (hi / lo) ** x
    if kind == "int":
        return int(round(lo + (hi - lo) * x))
    if kind == "bool":
        return x > 0.5
    if kind == "lin0" and x < 0.1:
        return 0
    return lo + (hi - lo) * x


def load(path):
    """An experiment file with its seed paths made absolute."""
    e = json.load(open(path))
    e["seeds"] = [os.path.normpath(os.path.join(os.path.dirname(path), s)) for s in e["seeds"]]
    return e


def experiment(xs, name):
    e = load(BASE)
    e["name"] = name
    ga = e.setdefault("ga", {})
    for k in ("selection", "ranking_pressure"):  # the search decides them
        ga.pop(k, None)
    rates = {}
    for p, x in zip(P, xs):
        v = value(p, x)
        if p[0] in OPS:
            rates[p[0]] = round(v, 4)
        elif p[0] == "ranking_pressure":
            if v > 1.05:  # 1.0 would be no pressure: proportional selection instead
                ga["selection"] = "ranking"
                ga["ranking_pressure"] = round(v, 3)
        elif p[0] == "four_phase":
            ga["generation_mode"] = "four_phase" if v else "single"
        elif p[0] == "episode_tie_break":
            ga["tie_break"] = "episode" if v else "step"
        else:
            ga[p[0]] = round(v, 5) if isinstance(v, float) else v
    ga["operator_rates"] = rates
    return e


def sweep(experiments, seeds, tag):
    """Every experiment on every seed as one `samuel sweep` (WORKERS runs at once, a thread
    each): per experiment, its runs' Figure-2 points by generation and champions' fresh scores."""
    d = os.path.join(WORK, tag)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    configs = []
    for k, e in enumerate(experiments):
        path = os.path.join(d, f"c{k}.experiment.json")
        json.dump(e, open(path, "w"))
        configs.append({"name": f"c{k}", "experiment": path})
    plan = os.path.join(d, "plan.sweep.json")
    json.dump({"format": "samuel-sweep", "configurations": configs, "master_seeds": seeds},
              open(plan, "w"))
    subprocess.run([SAM, "sweep", "--plan", plan, "--out", os.path.join(d, "out"), "--threads",
                    str(WORKERS), "--jobs", str(WORKERS), "-q"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    res = [[] for _ in experiments]
    for r in csv.DictReader(open(os.path.join(d, "out", "sweep.csv"))):
        pts = {int(c[len("fig2_g"):]): float(v) for c, v in r.items() if c.startswith("fig2_g") and v}
        res[int(r["configuration"][1:])].append((pts, float(r["champion_fresh"])))
    shutil.rmtree(d, ignore_errors=True)
    return res


def late(res):
    """The mean over seeds of each run's mean Figure-2 point at generations 40, 45 and 50."""
    return statistics.mean(statistics.mean(p[g] for g in (40, 45, 50)) for p, _ in res)


def main():
    iters = int(sys.argv[1]) if len(sys.argv) > 1 else 12
    cands = int(sys.argv[2]) if len(sys.argv) > 2 else 16
    nseeds = int(sys.argv[3]) if len(sys.argv) > 3 else 4
    seeds = list(range(1, nseeds + 1))
    rng = random.Random(1)
    os.makedirs(WORK, exist_ok=True)
    # Start around the paper's defaults (SAMUEL-97), or TUNE_BASE's settings, wide.
    defaults = {"alpha": 0.01, "elitism": 0, "crossover_rate": 1, "new_rules_per_generation": 2,
                "operator_chance": 1, "baseline_rate": 0.1, "ranking_pressure": 1.0,
                "specificity_bid": 0, "common_layouts": 0, "max_rules": 256, "explore": 0,
                "credit_prior": 0, "shift_chance": 0, "four_phase": 0, "episode_tie_break": 0}
    ga = json.load(open(BASE)).get("ga", {})
    for key in defaults:
        if key in ga:
            defaults[key] = ga[key]
    defaults.update(ga.get("operator_rates", {}))
    if ga.get("selection") == "ranking":
        defaults["ranking_pressure"] = ga.get("ranking_pressure", 1.5)
    defaults["four_phase"] = ga.get("generation_mode") == "four_phase"
    defaults["episode_tie_break"] = ga.get("tie_break") == "episode"
    mu = []
    for key, kind, lo, hi in P:
        v = defaults.get(key, 1.0)
        if kind == "log":
            mu.append(math.log(v / lo) / math.log(hi / lo))
        elif kind == "bool":
            mu.append(0.25 + 0.5 * float(v))
        elif kind == "lin0" and v == 0:
            mu.append(0.0)
        else:
            mu.append((v - lo) / (hi - lo))
    sd = [0.3] * len(P)
    best = (-1, None)
    first = 0
    state = os.path.join(WORK, "state.json")
    if os.path.exists(state):
        st = json.load(open(state))
        mu, sd, best, first = st["mu"], st["sd"], tuple(st["best"]), st["iteration"] + 1
        rng.seed(first)
    for it in range(first, iters):
        xs = [[min(max(rng.gauss(m, s), 0), 1) for m, s in zip(mu, sd)] for _ in range(cands)]
        if it == 0:
            xs[0] = list(mu)
        # The iteration's candidates on the search's seeds: one sweep.
        results = sweep([experiment(x, f"tune-{it}-{k}") for k, x in enumerate(xs)], seeds,
                        f"i{it}")
        scored = []
        for x, res in zip(xs, results):
            sc = late(res)
            scored.append((sc, x))
            if sc > best[0]:
                best = (sc, x)
        scored.sort(key=lambda t: -t[0])
        elite = [x for _, x in scored[:max(2, cands // 4)]]
        mu = [statistics.mean(x[j] for x in elite) for j in range(len(P))]
        sd = [max(0.05, statistics.pstdev(x[j] for x in elite)) for j in range(len(P))]
        json.dump({"mu": mu, "sd": sd, "best": list(best), "iteration": it}, open(state, "w"))
        print(f"iteration {it}: best {100 * scored[0][0]:.1f} %, elite mean "
              f"{100 * statistics.mean(s for s, _ in scored[:len(elite)]):.1f} %, "
              f"so far {100 * best[0]:.1f} %", flush=True)
    # The search mean and the best single candidate, against the defaults, on new seeds.
    held = list(range(101, 111))
    report = {}
    rows = [("paper defaults", None)] + ([("base", None)] if BASE != PAPER else [])
    for name, x in rows + [("search mean", mu), ("best candidate", best[1])]:
        e = experiment(x, "tuned") if x else load(PAPER if name == "paper defaults" else BASE)
        res = sweep([e], held, "held-" + name.replace(" ", "-"))[0]
        g0 = statistics.median(p[0] for p, _ in res)
        g25 = statistics.median(p[25] for p, _ in res)
        g50 = statistics.median(p[50] for p, _ in res)
        fr = statistics.median(f for _, f in res)
        report[name] = (e, g0, g25, g50, fr)
        print(json.dumps(e["ga"]), flush=True)
        print(f"{name:15s} master seeds 101-110: median Figure-2 point gen 0 {100 * g0:.1f} %, "
              f"gen 25 {100 * g25:.1f} %, gen 50 {100 * g50:.1f} %, champions fresh "
              f"{100 * fr:.1f} %", flush=True)
    name = max(("search mean", "best candidate"), key=lambda n: report[n][3])
    if "base" in report and report["base"][3] >= report[name][3]:
        print(f"the base holds: {BASE} ahead of the search's {name} on master seeds 101-110; "
              "nothing written")
        return
    e = report[name][0]
    e["name"] = "tuned"
    e["seeds"] = [os.path.relpath(s, os.path.dirname(OUT)) for s in e["seeds"]]
    json.dump(e, open(OUT, "w"), indent=2)
    open(OUT, "a").write("\n")
    print(f"wrote {OUT} ({name})")


if __name__ == "__main__":
    main()
