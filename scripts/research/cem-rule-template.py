#!/usr/bin/env python3
"""How good can a rule set be in this room? A strong search in the rule language itself.

The cross-entropy method over the 14 numbers of a side-aware rule-set template (stop and slow
distances, flank push, blocked-ahead distance and turns, open-side and close-flank distances,
bearing dead band and proportional gains). Each candidate is written out as a rule file and
scored with `samuel test` on common layouts per iteration; the final mean is re-tested on 1000
trials for --seed 1, 2, 3 and written to resources/reference/cem-side-aware.rules.

  python3 scripts/research/cem-rule-template.py [ITERATIONS [TRIALS [CANDIDATES]]]   (defaults 50, 300, 20)

CEM_WORKERS (default 2) sets the parallel `samuel test` runs; CEM_OUT where the result is written
(default resources/reference/cem-side-aware.rules). With 50 iterations, 50 trials and 20
candidates the search spends SAMUEL's own budget (50,000 episodes; docs/results.md).

Not part of the learner: it answers what the rule language can express (docs/results.md).
"""
import concurrent.futures as cf, json, math, os, random, subprocess, sys
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SAM = os.environ.get("SAMUEL", os.path.join(ROOT, "build/dev/app/samuel"))
WORK = os.environ.get("CEM_WORK", "/tmp/cem-rule-template")
# name, lo, hi, grid
P = [("stop_ir", 0, 24, 1), ("slow_sonar", 0, 120, 6), ("slow_speed", -1, 5, 1),
     ("flank_ir", 0, 24, 1), ("push_turn", 0, 40, 5), ("block_sonar", 0, 120, 6),
     ("open_sonar", 0, 120, 6), ("close_ir", 0, 24, 1), ("block_turn", 0, 40, 5),
     ("deadband", 0, 30, 10), ("gain", 0, 2.0, 0), ("open_ir", 0, 24, 1),
     ("away_turn", 0, 40, 5), ("gain_far", 0, 2.0, 0)]
HEADER = """# The best rule set found by scripts/research/cem-rule-template.py: the cross-entropy method over a
# 14-number side-aware template, in the room of spec section 4. A reference for what the rule
# language can express, not a seed of the paper's experiment (docs/results.md).
"""
def snap(v, lo, hi, g):
    v = min(max(v, lo), hi)
    return v if g == 0 else lo + round((v - lo) / g) * g
RANGES = {"forward_sonar": (0, 240), "left_sonar": (0, 240), "right_sonar": (0, 240), "rear_sonar": (0, 240),
          "forward_ir": (0, 24), "left_ir": (0, 24), "right_ir": (0, 24), "bearing": (-180, 180)}
def cond(text):
    """Turns 'a < 3 AND b >= 2 AND c in [x, y]' into one interval per attribute."""
    iv = {}
    for part in text.split(" AND "):
        t = part.split()
        a = t[0]; lo, hi = RANGES[a]; cur = iv.get(a, [lo, False, hi, False])
        if t[1] == "<": cur[2], cur[3] = min(cur[2], float(t[2])), True
        elif t[1] == "<=": cur[2] = min(cur[2], float(t[2]))
        elif t[1] == ">": cur[0], cur[1] = max(cur[0], float(t[2])), True
        elif t[1] == ">=": cur[0] = max(cur[0], float(t[2]))
        elif t[1] == "in":
            a0, b0 = float(t[2].strip("[(,")), float(t[3].strip("])"))
            cur[0] = max(cur[0], a0); cur[2] = min(cur[2], b0)
        iv[a] = cur
    out = []
    for a, (lo, lo_o, hi, hi_o) in iv.items():
        out.append(f"{a} in {'(' if lo_o else '['}{lo:g}, {hi:g}{')' if hi_o else ']'}")
    return " AND ".join(out)
def fix(rule):
    c, act = rule[3:].split(" THEN ")
    return f"IF {cond(c)} THEN {act}"
def rules(x):
    d = {n: snap(v, lo, hi, g) for (n, lo, hi, g), v in zip(P, x)}
    r = []
    si, ss, sp = d["stop_ir"], d["slow_sonar"], d["slow_speed"]
    r.append(f"IF forward_ir < {si:g} THEN speed = 0")
    r.append(f"IF forward_ir >= {si:g} AND forward_sonar < {ss:g} THEN speed = {sp:g}")
    r.append(f"IF forward_ir >= {si:g} AND forward_sonar >= {ss:g} THEN speed = 5")
    fi, pt = d["flank_ir"], d["push_turn"]
    r.append(f"IF left_ir < {fi:g} THEN turn = {-pt:g}")
    r.append(f"IF left_ir >= {fi:g} AND right_ir < {fi:g} THEN turn = {pt:g}")
    bs, os_, ci, bt = d["block_sonar"], d["open_sonar"], d["close_ir"], d["block_turn"]
    at = d["away_turn"]
    F = f"left_ir >= {fi:g} AND right_ir >= {fi:g}"
    # Blocked ahead: toward the goal's side when open and no close flank there, else the other.
    for side, b in (("left", "bearing >= 0"), ("right", "bearing < 0")):
        other = "right" if side == "left" else "left"
        t = bt if side == "left" else -bt
        r.append(f"IF forward_sonar < {bs:g} AND {b} AND {F} AND {side}_sonar >= {os_:g} AND {side}_ir >= {ci:g} THEN turn = {t:g}")
        ta = at if side == "left" else -at
        r.append(f"IF forward_sonar < {bs:g} AND {b} AND {F} AND {side}_sonar < {os_:g} AND {other}_ir >= {ci:g} THEN turn = {-ta:g}")
        r.append(f"IF forward_sonar < {bs:g} AND {b} AND {F} AND {side}_sonar >= {os_:g} AND {side}_ir < {ci:g} AND {other}_ir >= {ci:g} THEN turn = {-t:g}")
        r.append(f"IF forward_sonar < {bs:g} AND {b} AND {F} AND {side}_sonar < {os_:g} AND {other}_ir < {ci:g} THEN turn = {t:g}")
    db, k, oi, kf = d["deadband"], d["gain"], d["open_ir"], d["gain_far"]
    r.append(f"IF forward_sonar >= {bs:g} AND {F} AND bearing in [{-db:g}, {db:g}] THEN turn = 0")
    edges = list(range(int(db), 180, 10))
    for a, b in zip(edges, edges[1:] + [180]):
        mid = (a + b) / 2
        t = min(40, 5 * round((k * min(mid, 90) + kf * max(mid - 90, 0)) / 5))
        if a == b: continue
        r.append(f"IF forward_sonar >= {bs:g} AND {F} AND left_ir >= {oi:g} AND bearing in [{a}, {b}] THEN turn = {t:g}")
        r.append(f"IF forward_sonar >= {bs:g} AND {F} AND right_ir >= {oi:g} AND bearing in [{-b}, {-a}] THEN turn = {-t:g}")
    r.append(f"IF forward_sonar >= {bs:g} AND {F} AND left_ir < {oi:g} AND bearing > {db:g} THEN turn = 0")
    r.append(f"IF forward_sonar >= {bs:g} AND {F} AND right_ir < {oi:g} AND bearing < {-db:g} THEN turn = 0")
    return 'ruleset "cem"\n' + "\n".join(fix(x) for x in r) + "\n"
def score(x, seed, trials, tag):
    os.makedirs(WORK, exist_ok=True)
    path = f"{WORK}/c{tag}.rules"
    open(path, "w").write(rules(x))
    out = subprocess.run([SAM, "test", "--rules", path, "--trials", str(trials), "--seed", str(seed), "--json", "--threads", "1"],
                         capture_output=True, text=True)
    if out.returncode: return 0.0  # a candidate with an empty condition: not a rule set
    return json.loads(out.stdout)["success_rate"]
if __name__ == "__main__":
    random.seed(1)
    iters = int(sys.argv[1]) if len(sys.argv) > 1 else 50
    trials = int(sys.argv[2]) if len(sys.argv) > 2 else 300
    pop = int(sys.argv[3]) if len(sys.argv) > 3 else 20
    elite = max(2, pop // 4)
    workers = int(os.environ.get("CEM_WORKERS", "2"))
    mu = [8, 24, 5, 6, 20, 24, 18, 12, 40, 10, 0.5, 12, 40, 0.5]  # round hand values
    sd = [(hi - lo) / 4 for _, lo, hi, _ in P]
    best = (0, mu)
    for it in range(iters):
        xs = [[random.gauss(m, s) for m, s in zip(mu, sd)] for _ in range(pop)]
        xs[0] = mu[:]
        seed = 100 + it  # common layouts within an iteration
        with cf.ThreadPoolExecutor(workers) as ex:
            sc = list(ex.map(lambda ix: score(ix[1], seed, trials, ix[0]), enumerate(xs)))
        order = sorted(range(pop), key=lambda i: -sc[i])
        el = [xs[i] for i in order[:elite]]
        mu = [sum(v) / elite for v in zip(*el)]
        sd = [max(math.sqrt(sum((v - m) ** 2 for v in c) / elite), 0.02 * (hi - lo)) for c, m, (_, lo, hi, _) in zip(zip(*el), mu, P)]
        print(f"it {it}: episodes {(it + 1) * pop * trials} best {sc[order[0]]:.3f} mean-elite {sum(sc[i] for i in order[:elite])/elite:.3f} mu-score {sc[0]:.3f}", flush=True)
    out = os.environ.get("CEM_OUT", os.path.join(ROOT, "resources/reference/cem-side-aware.rules"))
    open(out, "w").write(HEADER + rules(mu).replace('ruleset "cem"', 'ruleset "cem-side-aware"'))
    for s in (1, 2, 3):
        print("final mu on 1000 trials seed", s, score(mu, s, 1000, "final"), flush=True)
    print(json.dumps(dict(zip([p[0] for p in P], mu))))
