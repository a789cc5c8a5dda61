#!/usr/bin/env python3
"""The README's results table from an analysed sweep (`ooe analyze DIR` writes DIR/stats.json).

    build/ooe sweep experiments/paper_sweep.yaml --out results/paper --jobs 2
    build/ooe analyze results/paper
    scripts/results_table.py results/paper [--against aeos] [--planners ours,volumetric,aeos]

Prints a Markdown table (planner, runs with every object found, median time to find k objects,
collisions), the Mann-Whitney p-values of each planner against --against at every k where the
planner is faster, and the provenance line the table is stamped with (git hash, host, CPU and date
of the results). Nothing is computed here that `ooe analyze` did not: medians marked * are
censored at the mission's end (the median run did not find k objects).
"""
import argparse
import json
import os
import sys


def fmt_p(p):
    return f"{p:.2g}" if p < 0.001 else f"{p:.2g}".rstrip("0").rstrip(".")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("dir", help="a results folder analysed by `ooe analyze`")
    ap.add_argument("--against", default="aeos", help="the baseline the p-values compare with")
    ap.add_argument("--planners", default="", help="planners in table order (default: all)")
    ap.add_argument("--scenario", default="", help="the scenario (default: the only one)")
    a = ap.parse_args()
    path = os.path.join(a.dir, "stats.json")
    try:
        with open(path) as f:
            stats = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"{path}: {e} (run `ooe analyze {a.dir}` first)")
    scenarios = stats.get("scenarios", [])
    if a.scenario:
        scenarios = [s for s in scenarios if s.get("scenario") == a.scenario]
    if len(scenarios) != 1:
        names = ", ".join(s.get("scenario", "?") for s in stats.get("scenarios", []))
        sys.exit(f"{path}: give --scenario, one of: {names}")
    s = scenarios[0]
    n_obj = s["num_objects"]
    groups = {(g.get("variant", ""), g["planner"]): g for g in s["planners"]}
    order = [p for p in a.planners.split(",") if p] or sorted({p for _, p in groups})
    ks = ", ".join(str(k) for k in range(1, n_obj + 1))
    print(f"| planner | all {n_obj} found | median time to find k = {ks} [s] | collided |")
    print("|---|---|---|---|")
    for name in order:
        g = groups.get(("", name))
        if g is None:
            sys.exit(f"{path}: no planner '{name}' (without a variant)")
        runs = g["coverage"]["runs"]
        med = []
        for k in g["k"]:
            m = k["median_s"]
            text = f"{m:.0f}" if m == int(m) else f"{m:.1f}"
            # Censored: the median run never found k (its time is the mission's end).
            censored = k.get("censored", 0) > 0 and m >= s["mission_s"]
            med.append(text + ("*" if censored else ""))
        print(f"| {name} | {g['found_all']} / {runs} | {', '.join(med)} | {g['collided']} / {runs} |")
    print()
    for name in order:
        if name == a.against:
            continue
        faster = []
        for c in s.get("comparisons", []):
            if c.get("variant_a") or c.get("variant_b"):
                continue
            pair = {c["planner_a"], c["planner_b"]}
            if pair != {name, a.against}:
                continue
            # cliffs_delta > 0: planner_a takes longer.
            sign = c["cliffs_delta"] if c["planner_a"] == a.against else -c["cliffs_delta"]
            if sign > 0 and c["p"] < 0.05:
                faster.append(f"k = {c['k']} p = {fmt_p(c['p'])}")
        print(f"{name} faster than {a.against}: " + ("; ".join(faster) if faster else "nowhere"))
    prov = stats.get("provenance", {}).get("results", {})
    print()
    print(f"Results of ooe {prov.get('version', '?')} at {prov.get('git_hash', '?')} on "
          f"{prov.get('host', '?')} ({prov.get('cpu', '?')}), {prov.get('date_utc', '?')}.")


if __name__ == "__main__":
    main()
