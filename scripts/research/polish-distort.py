#!/usr/bin/env python3
"""Distorts a rule set's numbers, for measuring `samuel polish` (issue #27, docs/results.md).

  python3 scripts/research/polish-distort.py IN OUT [--seed S] [--steps K] [--per-token]

Every distinct number of an attribute (every number token with --per-token) moves by a random
whole number of its grid steps in [-K, K] (default 3), clamped to the attribute's range; the
bounds of `in [lo, hi]` are kept in order. Comments and structure stay. Seeded: the same seed
gives the same distortion.
"""
import argparse, random, re
GRID = {"forward_sonar": (0, 240, 6), "left_sonar": (0, 240, 6), "rear_sonar": (0, 240, 6),
        "right_sonar": (0, 240, 6), "forward_ir": (0, 24, 1), "left_ir": (0, 24, 1),
        "rear_ir": (0, 24, 1), "right_ir": (0, 24, 1), "time": (0, 79, 4), "range": (0, 480, 12),
        "bearing": (-180, 180, 10)}
ACT = {"speed": (-1, 5, 1), "turn": (-40, 40, 5)}
NUM = r"-?\d+(?:\.\d+)?"
COND = re.compile(rf"(\w+)(\s*(?:<=|>=|<|>|=)\s*)({NUM})|(\w+)(\s+in\s*[\[(]\s*)({NUM})(\s*,\s*)({NUM})")

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("inp"); ap.add_argument("out")
    ap.add_argument("--seed", type=int, default=1); ap.add_argument("--steps", type=int, default=3)
    ap.add_argument("--per-token", action="store_true")
    a = ap.parse_args()
    rng, moved = random.Random(a.seed), {}
    def move(table, name, text):
        lo, hi, step = table[name]
        key = (id(table), name, float(text)) if not a.per_token else object()
        if key not in moved:
            moved[key] = min(hi, max(lo, float(text) + step * rng.randint(-a.steps, a.steps)))
        return f"{moved[key]:g}"
    def rule(code):
        cond, _, act = code.partition(" THEN ")
        def c(m):
            if m.group(1):
                if m.group(1) not in GRID: return m.group(0)
                return m.group(1) + m.group(2) + move(GRID, m.group(1), m.group(3))
            n = m.group(4)
            if n not in GRID: return m.group(0)
            x, y = sorted([float(move(GRID, n, m.group(6))), float(move(GRID, n, m.group(8)))])
            return f"{n}{m.group(5)}{x:g}{m.group(7)}{y:g}"
        cond = COND.sub(c, cond)
        act = re.sub(rf"(speed|turn)(\s*=\s*)({NUM})", lambda m: m.group(1) + m.group(2) + move(ACT, m.group(1), m.group(3)), act)
        return cond + " THEN " + act
    out = []
    for line in open(a.inp):
        code, hash_, comment = line.rstrip("\n").partition("#")
        if " THEN " in code: code = rule(code)
        out.append(code + hash_ + comment)
    open(a.out, "w").write("\n".join(out) + "\n")

if __name__ == "__main__":
    main()
