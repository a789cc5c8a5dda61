#!/usr/bin/env python3
"""The tables of docs/object-term.md from `ooe analyze` results (stats.json of one results folder,
or of several joined with --join: the trial folders of each linked into one, analysed at once).

  scripts/object_term_table.py RESULTS_DIR [--ooe build/ooe]
  scripts/object_term_table.py --join OUT_DIR DIR1 DIR2 ... [--ooe build/ooe]

Per scenario: per planner and beta variant, all-found count, collisions, median time to find
k = 1..4 (censored at the mission length), median first detection, median object precision; then
beta = 0 against 3000 per planner (paired Wilcoxon signed-rank p at the last k, as `ooe analyze`
computes it) and ours_tracked against ours at beta = 3000 (Mann-Whitney p at the last k)."""
import argparse
import json
import os
import subprocess
import sys


def join(out, dirs):
    os.makedirs(os.path.join(out, "trials"), exist_ok=True)
    for d in dirs:
        for root, _, files in os.walk(os.path.join(d, "trials")):
            rel = os.path.relpath(root, d)
            os.makedirs(os.path.join(out, rel), exist_ok=True)
            for f in files:
                dst = os.path.join(out, rel, f)
                if not os.path.exists(dst):
                    os.link(os.path.join(root, f), dst)


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return None if n == 0 else (xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2]))


def compact(stats):
    print("| world | planner | all found (β 0 / 3000) | collided (β 0 / 3000) | median time to all "
          "[s], β 0 → 3000 | paired p, last k | object precision, β 3000 | detection → found, "
          "β 3000 [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for sc in stats["scenarios"]:
        rows = {}
        for g in sc["planners"]:
            beta = g.get("variant", "").split("=")[-1]
            rows[(g["planner"], beta)] = g
        kmax = max((c["k"] for c in sc.get("comparisons", [])), default=0)
        for planner in ("ours", "ours_tracked"):
            g0, g3 = rows.get((planner, "0")), rows.get((planner, "3000"))
            if not g0 or not g3:
                continue
            p = next((c["paired"]["p"] for c in sc["comparisons"]
                      if c["k"] == kmax and c["planner_a"] == planner and
                      c["planner_b"] == planner and c.get("paired")), None)
            d = next((c["cliffs_delta"] for c in sc["comparisons"]
                      if c["k"] == kmax and c["planner_a"] == planner and
                      c["planner_b"] == planner), 0.0)
            last = lambda g: "%.0f%s" % (g["k"][-1]["median_s"],
                                         "*" if g["k"][-1].get("median_censored") else "")
            os3 = g3.get("object_search", {})
            pr = os3.get("object_precision", {}).get("median")
            lat = os3.get("latency_s", {}).get("median")
            sign = "faster" if d > 0 else "slower" if d < 0 else "same"
            print("| %s | %s | %s / %s | %s / %s | %s → %s | %s (%s) | %s | %s |" % (
                sc["scenario"], planner, g0["found_all"], g3["found_all"], g0["collided"],
                g3["collided"], last(g0), last(g3), "-" if p is None else "%.3g" % p, sign,
                "-" if pr is None else "%.2f" % pr, "-" if lat is None else "%.0f" % lat))
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir", nargs="?")
    ap.add_argument("--join", nargs="+")
    ap.add_argument("--ooe", default="build/ooe")
    ap.add_argument("--compact", action="store_true",
                    help="one row per scenario: beta 0 -> 3000 per planner at the last k")
    a = ap.parse_args()
    out = a.dir
    if a.join:
        out = a.join[0]
        join(out, a.join[1:])
    subprocess.run([a.ooe, "analyze", out], check=True, stdout=subprocess.DEVNULL)
    stats = json.load(open(os.path.join(out, "stats.json")))
    if a.compact:
        return compact(stats)
    for sc in stats["scenarios"]:
        name = sc["scenario"]
        print(f"\n#### {name}\n")
        print("| planner | beta | all found | collided | median time to k = 1..4 [s] | "
              "median first detection [s] | median object precision |")
        print("|---|---|---|---|---|---|---|")
        for g in sc["planners"]:
            var = g.get("variant", "")
            beta = var.split("=")[-1] if "=" in var else "-"
            med = ", ".join("%.0f%s" % (m["median_s"], "*" if m.get("median_censored") else "")
                            for m in g.get("k", []))
            os_ = g.get("object_search", {})
            fd = os_.get("first_detection_s", {}).get("median")
            pr = os_.get("object_precision", {}).get("median")
            print("| %s | %s | %s / %s | %s | %s | %s | %s |" % (
                g["planner"], beta, g.get("found_all"), g.get("trials"), g.get("collided", 0), med,
                "-" if fd is None else "%.0f" % fd, "-" if pr is None else "%.2f" % pr))
        kmax = max((c["k"] for c in sc.get("comparisons", [])), default=0)
        for c in sc.get("comparisons", []):
            if c["k"] != kmax:
                continue
            same = c["planner_a"] == c["planner_b"]
            if same and c.get("paired"):
                print(f"\n{c['planner_a']}: beta 0 vs 3000 at k = {kmax}: paired p = "
                      f"{c['paired']['p']:.3g} (Cliff's delta {c['cliffs_delta']:+.2f})")
            elif (not same and c["variant_a"] == c["variant_b"] and
                  c["variant_a"].endswith("3000")):
                print(f"\n{c['planner_a']} vs {c['planner_b']} at beta 3000, k = {kmax}: "
                      f"p = {c['p']:.3g} (Cliff's delta {c['cliffs_delta']:+.2f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
