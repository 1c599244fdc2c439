#!/usr/bin/env python3
"""Measures what to expect of a shipped experiment: its Figure-2 curve on ten master seeds.

  python3 scripts/expectations.py [NAME ...]     (default: paper learning tuned)

For each resources/experiments/NAME.experiment.json, runs `samuel learn` for master seeds 1-10
and writes resources/expectations/NAME.json: every run's Figure-2 points and champion re-test,
and per checkpoint the median and quartiles over the runs. The Studio draws that band beside a
run of the same experiment (the chart's "measured" band); tests/cli re-runs one master seed and
checks its points against the file, so the file cannot drift from the program.
SAMUEL=path picks the binary (default build/dev/app/samuel); SEEDS=N the number of master seeds.
"""
import csv, json, os, statistics, subprocess, sys, tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
samuel = os.environ.get("SAMUEL", os.path.join(root, "build/dev/app/samuel"))
seeds = list(range(1, int(os.environ.get("SEEDS", "10")) + 1))


def quartiles(values):
    # Linear interpolation between order statistics (numpy's default, R's type 7).
    q = statistics.quantiles(values, n=4, method="inclusive")
    return {"median": statistics.median(values), "q1": q[0], "q3": q[2]}


def measure(name):
    exp = os.path.join(root, "resources/experiments", name + ".experiment.json")
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        for s in seeds:
            out = os.path.join(tmp, f"seed{s}")
            subprocess.run([samuel, "learn", "--experiment", exp, "--out", out, "--seed", str(s),
                            "-q"], check=True, stdout=subprocess.DEVNULL)
            with open(os.path.join(out, "curve.csv")) as f:
                points = [{"generation": int(r["generation"]),
                           "success_rate": float(r["test200_success_rate"])}
                          for r in csv.DictReader(f) if r["test200_success_rate"]]
            with open(os.path.join(out, "summary.json")) as f:
                c = json.load(f)["champion"]
            runs.append({"master_seed": s, "points": points,
                         "champion": {"generation": c["generation"],
                                      "fresh_success_rate": c["fresh_success_rate"],
                                      "fresh_trials": c["fresh_trials"]}})
    gens = [p["generation"] for p in runs[0]["points"]]
    band = []
    for i, g in enumerate(gens):
        band.append({"generation": g, **quartiles([r["points"][i]["success_rate"] for r in runs])})
    return {"format": "samuel-expectation-1",
            "experiment": name + ".experiment.json",
            "command": "python3 scripts/expectations.py " + name,
            "runs": runs,
            "band": band,
            "champion_fresh": quartiles([r["champion"]["fresh_success_rate"] for r in runs])}


for name in sys.argv[1:] or ["paper", "learning", "tuned"]:
    e = measure(name)
    path = os.path.join(root, "resources/expectations", name + ".json")
    with open(path, "w") as f:
        json.dump(e, f, indent=1)
        f.write("\n")
    b = e["band"]
    print(f"{name}: median {100 * b[0]['median']:.1f} -> {100 * b[-1]['median']:.1f} %, "
          f"champions {100 * e['champion_fresh']['median']:.1f} % fresh -> {path}")
