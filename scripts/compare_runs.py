#!/usr/bin/env python3
"""Two analysed results folders of the same sweep, run two ways (another integrator, another
commit), side by side: per scenario and planner, trials, all-found count, collisions, final
coverage, and per k the median time to find k objects in each with the two-sided Mann-Whitney p
between them (normal approximation with tie correction; censored times count at the mission
length, as `ooe analyze` ranks them). Prints a Markdown table; exit 1 when some k differs at
p < --alpha (0.05).

  scripts/compare_runs.py A_DIR B_DIR [--names A B] [--alpha 0.05]

Both folders need `ooe analyze` run on them (time_to_k.csv, summary.csv)."""
import argparse
import csv
import math
import os
import sys
from collections import defaultdict


def mann_whitney_p(a, b):
    """Two-sided p of the Mann-Whitney U test, normal approximation, tie-corrected."""
    n1, n2 = len(a), len(b)
    if n1 == 0 or n2 == 0:
        return float("nan")
    values = sorted([(v, 0) for v in a] + [(v, 1) for v in b])
    ranks = [0.0] * len(values)
    ties = 0.0
    i = 0
    while i < len(values):
        j = i
        while j < len(values) and values[j][0] == values[i][0]:
            j += 1
        for k in range(i, j):
            ranks[k] = 0.5 * (i + j - 1) + 1
        t = j - i
        ties += t ** 3 - t
        i = j
    r1 = sum(r for r, (_, g) in zip(ranks, values) if g == 0)
    u = r1 - n1 * (n1 + 1) / 2
    n = n1 + n2
    var = n1 * n2 / 12.0 * ((n + 1) - ties / (n * (n - 1)))
    if var <= 0:
        return 1.0
    z = (abs(u - n1 * n2 / 2.0) - 0.5) / math.sqrt(var)
    return max(0.0, min(1.0, math.erfc(max(z, 0.0) / math.sqrt(2))))


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    if n == 0:
        return float("nan")
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def load(folder):
    times = defaultdict(lambda: defaultdict(list))  # (scenario, variant, planner) -> k -> [t]
    with open(os.path.join(folder, "time_to_k.csv")) as f:
        for row in csv.DictReader(f):
            key = (row["scenario"], row["variant"], row["planner"])
            times[key][int(row["k"])].append(float(row["time_s"]))
    trials = defaultdict(dict)  # key -> seed -> (status, found, objects, coverage)
    with open(os.path.join(folder, "summary.csv")) as f:
        for row in csv.DictReader(f):
            key = (row["scenario"], row["variant"], row["planner"])
            t = trials[key].setdefault(row["seed"], [row["status"], 0, 0, row["coverage_final"]])
            t[1] += row["found"] == "true"
            t[2] += 1
    return times, trials


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--names", nargs=2, default=["A", "B"])
    ap.add_argument("--alpha", type=float, default=0.05)
    args = ap.parse_args()
    ta, sa = load(args.a)
    tb, sb = load(args.b)
    na, nb = args.names
    print(f"| scenario | planner | trials | all found {na} / {nb} | collided {na} / {nb} | "
          f"coverage {na} / {nb} | median time to k [s], {na} → {nb} | Mann-Whitney p per k |")
    print("|---|---|---|---|---|---|---|---|")
    worst = 1.0
    for key in sorted(set(ta) | set(tb)):
        scenario, variant, planner = key
        name = scenario + (f"/{variant}" if variant else "")
        ks = sorted(set(ta.get(key, {})) | set(tb.get(key, {})))
        meds, ps = [], []
        for k in ks:
            a, b = ta.get(key, {}).get(k, []), tb.get(key, {}).get(k, [])
            p = mann_whitney_p(a, b)
            worst = min(worst, p)
            meds.append(f"{median(a):.0f} → {median(b):.0f}")
            ps.append(f"{p:.2f}" + (" *" if p < args.alpha else ""))

        def counts(s):
            runs = s.get(key, {}).values()
            return (len(runs), sum(r[1] == r[2] for r in runs),
                    sum(r[0] == "collided" for r in runs),
                    median([float(r[3]) for r in runs if r[3]]))

        n_a, all_a, col_a, cov_a = counts(sa)
        n_b, all_b, col_b, cov_b = counts(sb)
        print(f"| {name} | {planner} | {n_a} / {n_b} | {all_a} / {all_b} | {col_a} / {col_b} | "
              f"{cov_a:.3f} / {cov_b:.3f} | {', '.join(meds)} | {', '.join(ps)} |")
    print(f"\nsmallest p: {worst:.3f} (* : p < {args.alpha})")
    return 1 if worst < args.alpha else 0


if __name__ == "__main__":
    sys.exit(main())
