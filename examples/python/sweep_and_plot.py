"""Runs a sweep (Python planners included, as its python: key lists them), analyses it and draws
the time to find k people per planner from time_to_k.csv as an SVG box plot (numpy and the
standard library only; with pandas/matplotlib the table reads the same way).

    PYTHONPATH=build/python python3 examples/python/sweep_and_plot.py \\
        experiments/python_frontier_sweep.yaml results/py_frontier
"""

import csv
import os
import sys

import numpy as np

import ooe


def read_times(path):
    """{planner: {k: [time_s, ...]}} of the uncensored finds."""
    out = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            if row["censored"] == "true" or row["time_s"] == "":
                continue
            out.setdefault(row["planner"], {}).setdefault(int(row["k"]), []).append(
                float(row["time_s"]))
    return out


def box_plot_svg(times, path, width=720, height=360):
    planners = sorted(times)
    ks = sorted({k for p in times.values() for k in p})
    top = max(max(v) for p in times.values() for v in p.values()) * 1.05
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"]
    x0, y0, pw, ph = 60, 20, width - 80, height - 60
    sy = lambda t: y0 + ph - ph * t / top  # noqa: E731
    slot = pw / max(1, len(ks))
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             'font-family="sans-serif" font-size="11">',
             f'<rect x="{x0}" y="{y0}" width="{pw}" height="{ph}" fill="none" stroke="#888"/>']
    for t in np.linspace(0, top, 6):
        parts.append(f'<text x="{x0 - 6}" y="{sy(t) + 4:.1f}" text-anchor="end">{t:.0f}</text>')
    parts.append(f'<text x="14" y="{y0 + ph / 2}" transform="rotate(-90 14 {y0 + ph / 2})" '
                 'text-anchor="middle">time to find k [s]</text>')
    for i, k in enumerate(ks):
        parts.append(f'<text x="{x0 + slot * (i + 0.5):.1f}" y="{y0 + ph + 16}" '
                     f'text-anchor="middle">k = {k}</text>')
        for j, p in enumerate(planners):
            v = np.array(times[p].get(k, []))
            if v.size == 0:
                continue
            q1, med, q3 = np.percentile(v, [25, 50, 75])
            bw = slot / (len(planners) + 1)
            cx = x0 + slot * i + bw * (j + 1)
            c = colours[j % len(colours)]
            parts.append(f'<line x1="{cx:.1f}" x2="{cx:.1f}" y1="{sy(v.min()):.1f}" '
                         f'y2="{sy(v.max()):.1f}" stroke="{c}"/>')
            parts.append(f'<rect x="{cx - bw / 3:.1f}" y="{sy(q3):.1f}" width="{2 * bw / 3:.1f}" '
                         f'height="{max(1.0, sy(q1) - sy(q3)):.1f}" fill="white" stroke="{c}"/>')
            parts.append(f'<line x1="{cx - bw / 3:.1f}" x2="{cx + bw / 3:.1f}" '
                         f'y1="{sy(med):.1f}" y2="{sy(med):.1f}" stroke="{c}" stroke-width="2"/>')
    for j, p in enumerate(planners):
        parts.append(f'<text x="{x0 + 8 + 110 * j}" y="{height - 8}" '
                     f'fill="{colours[j % len(colours)]}">{p}</text>')
    parts.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


def main(sweep, out):
    rep = ooe.sweep(sweep, out, resume=os.path.exists(os.path.join(out, "manifest.json")),
                    progress=True)
    print(f"ran {rep['ran']}, skipped {rep['skipped']}, failed {rep['failed']}")
    stats = ooe.analyze(out)
    for s in stats["scenarios"]:
        for p in s["planners"]:
            print(f"{s['scenario']:12s} {p['planner']:12s} found all {p['found_all']}/{p['trials']}")
    times = read_times(os.path.join(out, "time_to_k.csv"))
    box_plot_svg(times, os.path.join(out, "time_to_k.svg"))
    print(f"wrote {os.path.join(out, 'time_to_k.svg')}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
