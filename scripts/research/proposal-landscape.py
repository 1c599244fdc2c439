#!/usr/bin/env python3
"""How much can one rule change do? Probes of the landscape the rule operators search.

  scan N      N random exceptions of the base rule set (a rule's conditions plus one more,
              with a new action) are each added to it, and the gain in success over the base is
              measured on the same 300 trials. The base's rules are written DEFAULT so that the
              exception decides wherever it matches, as a new rule that outbids its parent would.
  climb N     a plain first-improvement local search over the same kind of proposals (an
              exception, 50 %; a creep of one number by 1-3 grid steps, 40 %; deleting a rule,
              10 %): each candidate and the current rule set play the same TRIALS fresh layouts,
              and the candidate is kept when it wins by more than MARGIN successes. Every 50
              steps the current rule set is tested on 1000 fresh trials (samuel test --seed 1).
  mirror N    each rule's mirror image (left and right swapped, bearing and turn negated) is
              added on its own, and again narrowed to one side of the goal (bearing > 0, > 30,
              < 0), as an operator that makes a rule's mirrored twin would; gains over the base
              on N trials (the base's rules DEFAULT, as in scan).

  alternatives N
              every rule of the base gets siblings with the same conditions and other actions
              (turn -10, 0, +10 degrees/s from its own and the mirrored turn, speed 0 or -2 in/s
              from its own), all at one strength, and `samuel test --learn` plays N trials with
              Thompson sampling (explore 1, credit_prior 10): can profit sharing alone pick the
              better action among siblings? Success (%) in each block of 250 trials.

  python3 scripts/research/proposal-landscape.py scan 2000
  python3 scripts/research/proposal-landscape.py climb 800
  python3 scripts/research/proposal-landscape.py mirror 1000
  python3 scripts/research/proposal-landscape.py alternatives 3000

BASE names the base rule file (default the best seed, dodge-and-seek); SAMUEL the program
(default build/dev/app/samuel); TRIALS (300), MARGIN (0) and SEED (1) the climb's settings.
"""
import concurrent.futures as cf, json, os, random, re, statistics, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SAM = os.environ.get("SAMUEL", os.path.join(ROOT, "build/dev/app/samuel"))
BASE = os.environ.get("BASE", os.path.join(ROOT, "resources/seeds/dodge-and-seek.rules"))
TRIALS = int(os.environ.get("TRIALS", "300"))
MARGIN = int(os.environ.get("MARGIN", "0"))
# Condition attributes an exception may add: name -> (min, max, grid step), as the table has.
ATTRS = {"forward_sonar": (0, 240, 6), "left_sonar": (0, 240, 6), "right_sonar": (0, 240, 6),
         "rear_sonar": (0, 240, 6), "forward_ir": (0, 24, 1), "left_ir": (0, 24, 1),
         "right_ir": (0, 24, 1), "bearing": (-180, 180, 10), "range": (0, 480, 12)}
NUMBERS = dict(ATTRS, speed=(-1, 5, 1), turn=(-40, 40, 5))


def successes(text, seed, trials):
    """Successes of a rule set's text on `trials` layouts of `samuel test --seed seed`."""
    with tempfile.NamedTemporaryFile("w", suffix=".rules", delete=False) as f:
        f.write(text)
    try:
        out = subprocess.run([SAM, "test", "--rules", f.name, "--trials", str(trials), "--seed",
                              str(seed), "--json", "--threads", "1"], capture_output=True, text=True)
    finally:
        os.remove(f.name)
    return json.loads(out.stdout)["successes"] if out.returncode == 0 else None


def exception(rule, rng):
    """The rule narrowed by one condition on an attribute it leaves open, with a new action."""
    cond, _ = rule.split(" THEN ")
    free = [a for a in ATTRS if a not in cond]
    if not free:
        return None  # the rule already bounds every attribute
    a = rng.choice(free)
    lo, hi, st = ATTRS[a]
    v = lo + st * rng.randint(1, (hi - lo) // st - 1)
    speed, turn = rng.randint(-1, 5), 5 * rng.randint(-8, 8)
    act = rng.choice([f"speed = {speed} AND turn = {turn}", f"turn = {turn}", f"speed = {speed}"])
    return f"{cond} AND {a} {rng.choice(['<', '>='])} {v} THEN {act}"


def creep(rule, rng):
    """One number of the rule moved by 1-3 grid steps, within its range."""
    names = "|".join(NUMBERS)
    m = rng.choice(list(re.finditer(rf"({names}) (?:<|>=|<=|>|=|in) \[?(-?\d+)(?:, (-?\d+))?", rule)))
    g = 3 if m.group(3) is not None and rng.random() < 0.5 else 2
    lo, hi, st = NUMBERS[m.group(1)]
    v = min(hi, max(lo, int(m.group(g)) + st * rng.choice([-3, -2, -1, 1, 2, 3])))
    return rule[:m.start(g)] + str(v) + rule[m.end(g):]


def text(rules):
    """Rules with explicit strengths (later exceptions stronger, so they win where they match)."""
    out = 'ruleset "probe"\n'
    for rule, s in rules:
        acts = [f"{a}(mu={s}, var=0, strength={s})" for a in ("speed", "turn") if f"{a} =" in rule]
        out += f"{rule}\n    WITH {' '.join(acts)}\n"
    return out


def base_rules():
    return [l.strip() for l in open(BASE) if re.match(r"(IF|FIXED|FROZEN|DEFAULT) ", l)]


def scan(n):
    rng = random.Random(1)
    rules = [re.sub(r"^(FIXED|FROZEN|DEFAULT) ", "", r) for r in base_rules()]
    head = 'ruleset "probe"\n' + "".join(f"DEFAULT {r}\n" for r in rules)
    base = successes(head, 7, TRIALS)
    props = [p for p in (exception(rng.choice(rules), rng) for _ in range(n)) if p]
    with cf.ThreadPoolExecutor(2) as ex:
        res = list(ex.map(lambda p: successes(head + p + "\n", 7, TRIALS), props))
    gains = sorted(((s - base) * 100 / TRIALS, p) for s, p in zip(res, props) if s is not None)
    g = [x for x, _ in gains]
    print(f"base {100 * base / TRIALS:.1f} % on {TRIALS} trials; {len(g)} exceptions: mean "
          f"{statistics.mean(g):+.1f}, median {statistics.median(g):+.1f} points")
    for t in (0, 1, 2, 3, 4, 5):
        print(f"  gain > {t} points: {sum(x > t for x in g)}")
    for x, p in gains[-5:][::-1]:
        print(f"  {x:+.1f}  {p}")


def climb(n):
    rng = random.Random(int(os.environ.get("SEED", "1")))
    rules = [(re.sub(r"^(FIXED|FROZEN|DEFAULT) ", "", r), 0.5) for r in base_rules()]
    episodes = 0
    print(f"start: {successes(text(rules), 1, 1000) / 10:.1f} % on 1000 fresh trials", flush=True)
    with cf.ThreadPoolExecutor(2) as ex:
        for it in range(n):
            top = max(s for _, s in rules)
            cand, x = list(rules), rng.random()
            e = exception(rng.choice(rules)[0], rng) if x < 0.5 else None
            if e is not None:
                cand.append((e, round(top + 0.001, 3)))
            elif x < 0.9:  # a creep (also when the chosen rule had no attribute left open)
                i = rng.randrange(len(cand))
                cand[i] = (creep(cand[i][0], rng), cand[i][1])
            elif len(cand) > 2:
                cand.pop(rng.randrange(len(cand)))
            a, b = ex.map(lambda rs: successes(text(rs), 100000 + it, TRIALS), [rules, cand])
            episodes += 2 * TRIALS
            if a is not None and b is not None and b > a + MARGIN:
                rules = cand
            if (it + 1) % 50 == 0:
                print(f"step {it + 1}: {episodes} episodes, {len(rules)} rules, "
                      f"{successes(text(rules), 1, 1000) / 10:.1f} % on 1000 fresh trials",
                      flush=True)


SIDES = {"left_sonar": "right_sonar", "right_sonar": "left_sonar", "left_ir": "right_ir",
         "right_ir": "left_ir"}
FLIP = {"<": ">", ">": "<", "<=": ">=", ">=": "<="}


def mirrored(rule):
    """The rule with left and right swapped and the bearing and the turn negated."""
    r = re.sub(r"\b(left_sonar|right_sonar|left_ir|right_ir)\b", lambda m: SIDES[m.group(1)], rule)
    r = re.sub(r"bearing in \[(-?\d+), (-?\d+)\]",
               lambda m: f"bearing in [{-int(m.group(2))}, {-int(m.group(1))}]", r)
    r = re.sub(r"bearing (<=|>=|<|>) (-?\d+)",
               lambda m: f"bearing {FLIP[m.group(1)]} {-int(m.group(2))}", r)
    return re.sub(r"turn = (-?\d+)", lambda m: f"turn = {-int(m.group(1))}", r)


def mirror(n):
    rules = [re.sub(r"^(FIXED|FROZEN|DEFAULT) ", "", r) for r in base_rules()]
    head = 'ruleset "probe"\n' + "".join(f"DEFAULT {r}\n" for r in rules)
    base = successes(head, 7, n)
    print(f"base {100 * base / n:.1f} % on {n} trials")
    for r in rules:
        m = mirrored(r)
        if m == r:
            continue
        props = [m] if "bearing" in m else [m] + [
            m.replace(" THEN", f" AND {side} THEN") for side in ("bearing > 0", "bearing > 30",
                                                                 "bearing < 0")]
        for p in props:
            s = successes(head + p + "\n", 7, n)
            print(f"  {(s - base) * 100 / n:+.1f}  {p}", flush=True)


def alternatives(n):
    out = 'ruleset "alternatives"\n'
    for r in (re.sub(r"^(FIXED|FROZEN|DEFAULT) ", "", r) for r in base_rules()):
        m = re.match(r"(IF .* THEN )speed = (-?\d+) AND turn = (-?\d+)$", r)
        if not m:
            out += r + "\n"
            continue
        cond, speed, turn = m.group(1), int(m.group(2)), int(m.group(3))
        acts = {(min(5, max(-1, speed + ds)), min(40, max(-40, turn + dt)))
                for dt in (0, -10, 10) for ds in (0, -2)} | {(speed, -turn)}
        out += "".join(f"{cond}speed = {a} AND turn = {t}\n" for a, t in sorted(acts))
    experiment = {"name": "alternatives", "training_profile": "paper", "test_profile": "paper",
                  "ga": {"explore": 1, "credit_prior": 10},
                  "seeds": [os.path.join(ROOT, "resources/seeds/dodge-and-seek.rules")]}
    with tempfile.TemporaryDirectory() as tmp:
        rules, exp = os.path.join(tmp, "a.rules"), os.path.join(tmp, "a.experiment.json")
        open(rules, "w").write(out)
        json.dump(experiment, open(exp, "w"))
        res = subprocess.run([SAM, "test", "--rules", rules, "--experiment", exp, "--learn",
                              "--trials", str(n), "--json"], capture_output=True, text=True,
                             check=True)
    t = json.loads(res.stdout)["per_trial"]
    print(f"{out.count(chr(10)) - 1} rules; success (%) in each block of 250 trials:",
          " ".join(str(sum(x["outcome"] == "success" for x in t[i:i + 250]) * 100 // 250)
                   for i in range(0, len(t), 250)))


if __name__ == "__main__":
    probes = {"scan": scan, "climb": climb, "mirror": mirror, "alternatives": alternatives}
    probes[sys.argv[1]](int(sys.argv[2]))
