#!/usr/bin/env python3
"""Fairness against the planners on generated worlds (docs/worlds.md, "The check behind it"):
generates mazes with `ooe maze --scenario-out` (default placement) and building floors with
`ooe place`, keeps those `ooe validate` passes without a warning, runs a sweep of the planners
on them, and lists every run that ended `exhausted` with a person unfound (a defect of the
fairness checks or of the planner) and every collision. Exit 1 when there is one.

  scripts/generated_world_check.py OUT_DIR [--ooe build/ooe] [--mazes 50] [--buildings 10]
      [--planners ours,volumetric,frontier] [--jobs N] [--set KEY=VALUE ...]

Mazes are seeds 100.. with 4 + seed % 3 people; building floors seeds 1.. likewise. Same
arguments give the same scenarios and, the trials being deterministic, the same results."""
import argparse
import glob
import json
import os
import subprocess
import sys

BUILDING = """name: building_{seed}
classes: [person]
world: {{type: building, building: {{seed: {seed}}}}}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [20.0, 15.0, 2.5]
start_m: [1.5, 7.5, 1.2]
mission_s: 900.0
"""


def run(cmd):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--ooe", default="build/ooe")
    ap.add_argument("--mazes", type=int, default=50)
    ap.add_argument("--buildings", type=int, default=10)
    ap.add_argument("--planners", default="ours,volumetric,frontier")
    ap.add_argument("--jobs", type=int, default=0)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="passed to ooe sweep: a variant to check (e.g. mapper.integrator=fast)")
    a = ap.parse_args()
    sc_dir = os.path.join(os.path.abspath(a.out), "scenarios")
    os.makedirs(sc_dir, exist_ok=True)
    made = []
    for seed in range(100, 100 + a.mazes):
        path = os.path.join(sc_dir, f"maze_{seed}.yaml")
        r = run([a.ooe, "maze", "--seed", str(seed), "--people", str(4 + seed % 3),
                 "--scenario-out", path, "--name", f"maze_{seed}"])
        if r.returncode != 0:
            sys.exit(f"ooe maze --seed {seed}: {r.stderr.strip()}")
        made.append(path)
    for seed in range(1, 1 + a.buildings):
        src = os.path.join(sc_dir, f"building_{seed}.src.yaml")
        with open(src, "w") as f:
            f.write(BUILDING.format(seed=seed))
        path = os.path.join(sc_dir, f"building_{seed}.yaml")
        r = run([a.ooe, "place", src, "--people", str(4 + seed % 3), "--seed", str(seed),
                 "--out", path])
        os.remove(src)
        if r.returncode != 0:
            print(f"building {seed}: ooe place: {r.stderr.strip()}", file=sys.stderr)
            continue
        made.append(path)
    passed = []
    for path in made:
        r = run([a.ooe, "validate", "--quiet", path])
        if r.returncode == 0 and "warning" not in r.stderr:
            passed.append(path)
        else:
            print(f"{os.path.basename(path)}: not used: {r.stderr.strip()[:300]}", file=sys.stderr)
    sweep = os.path.join(os.path.abspath(a.out), "sweep.yaml")
    with open(sweep, "w") as f:
        f.write("scenarios: [" + ", ".join(passed) + "]\n")
        f.write("planners: [" + a.planners + "]\n")
        f.write("seeds: {from: 1, count: 1}\n")
    results = os.path.join(os.path.abspath(a.out), "results")
    cmd = [a.ooe, "sweep", sweep, "--out", results, "--quiet"]
    if os.path.isdir(results):
        cmd.append("--resume")
    if a.jobs > 0:
        cmd += ["--jobs", str(a.jobs)]
    for kv in a.set:
        cmd += ["--set", kv]
    r = subprocess.run(cmd)
    if r.returncode != 0:
        sys.exit(f"ooe sweep: exit {r.returncode}")
    defects = 0
    trials = sorted(glob.glob(os.path.join(results, "trials", "*", "*", "*", "trial.json")))
    for f in trials:
        with open(f) as fh:
            t = json.load(fh)
        found = sum(1 for x in t["found"] if x.get("time_s") is not None)
        where = f"{t['scenario']} {t['planner']} seed {t['seed']}"
        if t["status"] == "exhausted" and found < len(t["objects"]):
            defects += 1
            print(f"{where}: exhausted with {found} of {len(t['objects'])} found, "
                  f"{100 * t['coverage']['final']:.1f} % observed: {t['message'][:160]}")
        if t.get("collision"):
            defects += 1
            c = t["collision"]
            print(f"{where}: collided at {c['time_s']:.1f} s, "
                  f"({', '.join(f'{v:.2f}' for v in c['position'])})")
    print(f"{len(passed)} of {len(made)} scenarios validated warning-free, {len(trials)} trials, "
          f"{defects} defect(s)")
    return 1 if defects else 0


if __name__ == "__main__":
    sys.exit(main())
