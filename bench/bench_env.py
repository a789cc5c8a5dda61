"""bench_env: a trial driven step by step through ooe.Env against the same trial in C++.

The same 15-minute `ours` trial on the paper maze (seed 1), three times each, alternating: once
as `ooe run` does it (ooe.run_trial: the C++ loop), once through ooe.Env, each step the planner's
own (planner_step, then step), checkpoints written alike. Prints the median wall times, their
ratio and the per-step cost of the Python path; then the per-step cost of a planner written in
Python that only turns in place (its planning stage per step: the call into Python, the step's
dict and map wrapper, the conversion of its viewpoints). Writes bench_env.json. Run it on one
core (scripts/bench does: taskset -c 0).
"""

import json
import math
import os
import pathlib
import statistics
import sys
import tempfile
import time

import ooe

SRC = pathlib.Path(__file__).resolve().parents[1]
SCENARIO = SRC / "scenarios" / "paper_maze.yaml"
MINUTES = float(os.environ.get("OOE_BENCH_ENV_MINUTES", "15"))
REPEATS = int(os.environ.get("OOE_BENCH_ENV_REPEATS", "3"))


class TurnInPlace:
    def __init__(self, context):
        pass

    def plan(self, step):
        x, y, z, yaw = step["pose"]
        return [x, y, z, yaw + math.pi / 2]


def cpp_trial(tmp):
    t = ooe.run_trial(SCENARIO, "ours", seed=1, out=tmp, minutes=MINUTES)
    return t["timing"]["wall_s"], t["planner_stats"]["steps"], t["path_length_m"]


def env_trial(tmp):
    t0 = time.perf_counter()
    env = ooe.Env(SCENARIO, seed=1, minutes=MINUTES, rgb=False, out=tmp)
    env.reset()
    steps = 0
    while True:
        _, _, terminated, truncated, info = env.step(env.planner_step())
        steps += 1
        if terminated or truncated:
            break
    return time.perf_counter() - t0, steps, info["trial"]["path_length_m"]


def main():
    cpp, env = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(REPEATS):
            cpp.append(cpp_trial(os.path.join(tmp, f"c{i}")))
            env.append(env_trial(os.path.join(tmp, f"e{i}")))
        assert all(c[2] == e[2] for c, e in zip(cpp, env)), "the two paths flew different trials"
        c_s = statistics.median(c[0] for c in cpp)
        e_s = statistics.median(e[0] for e in env)
        steps = env[0][1]
        ooe.register_planner("bench_turn", TurnInPlace)
        t = ooe.run_trial(SCENARIO, "bench_turn", seed=1, out=os.path.join(tmp, "py"),
                          minutes=min(MINUTES, 2.0))
        py_steps = t["planner_stats"]["steps"]
        py_plan_us = 1e6 * t["timing"]["stages_s"]["plan"] / max(1, py_steps)
    print(f"bench_env: paper maze, ours, seed 1, {MINUTES:g} simulated minutes, "
          f"median of {REPEATS}")
    print(f"  C++ trial (ooe.run_trial)        {c_s:8.2f} s")
    print(f"  through ooe.Env, {steps:4d} steps     {e_s:8.2f} s   ratio {e_s / c_s:.3f} "
          f"({100 * (e_s / c_s - 1):+.1f} %), {1e3 * (e_s - c_s) / steps:+.2f} ms per step")
    print(f"  a Python planner's step (turn in place, {py_steps} steps): "
          f"{py_plan_us:.1f} us per planning step")
    out = {"cpp_wall_s": c_s, "env_wall_s": e_s, "ratio": e_s / c_s, "env_steps": steps,
           "python_planner_step_us": py_plan_us, "minutes": MINUTES, "repeats": REPEATS,
           "version": ooe.__version__, "git_hash": ooe.git_hash}
    with open("bench_env.json", "w") as f:
        json.dump(out, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
