"""Planners written in Python: registered with their parameters, swept beside the built-ins
(forked workers included), a raising one fails its trials with the traceback, the sweep goes on."""

import json
import os
import pathlib
import subprocess
import sys

import pytest

import ooe

SRC = pathlib.Path(os.environ.get("OOE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BUILD = pathlib.Path(os.environ.get("OOE_BUILD_DIR", SRC / "build"))
SMALL_MAZE = SRC / "scenarios" / "small_maze.yaml"
FRONTIER = SRC / "examples" / "python" / "nearest_frontier.py"

RAISES = '''
import ooe

class Raises:
    def __init__(self, context):
        self.steps = 0

    def plan(self, step):
        self.steps += 1
        if self.steps == 3:
            return 1 / 0
        x, y, z, yaw = step["pose"]
        return [x, y, z, yaw + 1.0]

ooe.register_planner("py_raises", Raises)
'''


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    d = tmp_path_factory.mktemp("py")
    (d / "raises.py").write_text(RAISES)
    sweep = d / "sweep.yaml"
    sweep.write_text(f"scenarios: [{SMALL_MAZE}]\n"
                     f"planners: [ours, py_frontier, py_raises]\n"
                     f"python: [{FRONTIER}, raises.py]\n"
                     "seeds: {from: 1, count: 2}\nmission_minutes: 1\n")
    out = d / "out"
    return sweep, out, ooe.sweep(sweep, out, jobs=2)


def trial(out, planner, seed):
    return json.loads((out / "trials" / "small_maze" / planner / str(seed) /
                       "trial.json").read_text())


def test_python_planners_are_swept_beside_the_builtins(swept):
    sweep, out, rep = swept
    assert rep["trials"] == 6 and rep["ran"] == 6
    assert rep["failed"] == 2  # py_raises, both seeds; the sweep went on.
    for seed in (1, 2):
        t = trial(out, "py_frontier", seed)
        assert t["status"] in ("completed", "exhausted"), t["message"]
        assert t["planner_stats"]["actions"].get("frontier", 0) > 0
        assert t["collision"] is None
        files = [p["path"] for p in t["provenance"]["python"]]
        assert str(FRONTIER) in files and str(sweep.parent / "raises.py") in files
        assert t["config"]["planner"]["py_frontier"]["lattice_m"] == 0.4
        bad = trial(out, "py_raises", seed)
        assert bad["status"] == "failed"
        assert "Traceback" in bad["message"] and "ZeroDivisionError" in bad["message"]
        assert "raises.py" in bad["message"]
    stats = ooe.analyze(out)
    planners = {p["planner"] for s in stats["scenarios"] for p in s["planners"]}
    assert {"ours", "py_frontier"} <= planners


def test_a_python_planners_parameters_are_keys_like_any(swept, tmp_path):
    ooe.load_python(FRONTIER)
    assert "py_frontier" in ooe.planner_names()
    t = ooe.run_trial(SMALL_MAZE, "py_frontier", seed=1, out=tmp_path, minutes=0.2,
                      set={"planner.py_frontier.lattice_m": 0.5})
    assert t["config"]["planner"]["py_frontier"]["lattice_m"] == 0.5
    with pytest.raises(ooe.InputError) as e:
        ooe.run_trial(SMALL_MAZE, "py_frontier", seed=1, out=tmp_path, minutes=0.2,
                      set={"planner.py_frontier.lattice_m": 9.0})
    assert e.value.key == "planner.py_frontier.lattice_m"


def test_the_env_runs_a_python_planner():
    ooe.load_python(FRONTIER)
    env = ooe.Env(SMALL_MAZE, seed=1, planner="py_frontier", minutes=0.5)
    env.reset()
    step = env.planner_step()
    assert step.action == "rotate" and len(step.waypoints) == 2


def test_ooe_sweep_hands_python_planners_to_python(swept, tmp_path):
    sweep, _, _ = swept
    one = tmp_path / "one.yaml"
    one.write_text(f"scenarios: [{SMALL_MAZE}]\nplanners: [py_frontier]\npython: [{FRONTIER}]\n"
                   "seeds: {from: 1, count: 1}\nmission_minutes: 0.5\n")
    r = subprocess.run([str(BUILD / "ooe"), "sweep", str(one), "--out", str(tmp_path / "c"),
                        "--quiet"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "ran 1" in r.stdout
    assert trial(tmp_path / "c", "py_frontier", 1)["provenance"]["python"][0]["path"] == \
        str(FRONTIER)
    # Without the package beside it (a copy of the binary elsewhere): refused, saying where.
    lone = tmp_path / "bin" / "ooe"
    lone.parent.mkdir()
    lone.write_bytes((BUILD / "ooe").read_bytes())
    lone.chmod(0o755)
    env = {k: v for k, v in os.environ.items() if k not in ("OOE_PYTHONPATH",)}
    r = subprocess.run([str(lone), "sweep", str(one), "--out", str(tmp_path / "d")],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 2
    assert "python3 -m ooe sweep" in r.stderr


def test_python_m_ooe_sweeps_a_file_with_python_planners(swept, tmp_path):
    sweep, _, _ = swept
    one = tmp_path / "one.yaml"
    one.write_text(sweep.read_text().replace("[ours, py_frontier, py_raises]", "[py_frontier]")
                   .replace("count: 2", "count: 1").replace("raises.py",
                                                            str(sweep.parent / "raises.py")))
    env = dict(os.environ, PYTHONPATH=str(BUILD / "python"))
    r = subprocess.run([sys.executable, "-m", "ooe", "sweep", str(one), "--out",
                        str(tmp_path / "o"), "--quiet"], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert "ran 1" in r.stdout
    assert trial(tmp_path / "o", "py_frontier", 1)["status"] in ("completed", "exhausted")


def test_a_python_planner_returning_no_viewpoints_fails_its_trial_saying_so(tmp_path):
    class BadShape:
        def __init__(self, context):
            pass

        def plan(self, step):
            return [1.0, 2.0, 3.0]

    ooe.register_planner("py_bad_shape", BadShape)
    t = ooe.run_trial(SMALL_MAZE, "py_bad_shape", seed=1, out=tmp_path, minutes=0.2)
    assert t["status"] == "failed"
    assert "python planner 'py_bad_shape': plan(): expected a viewpoint" in t["message"]
    with pytest.raises(ValueError):
        ooe.register_planner("Bad Name!", BadShape, params={"x": (1.0, "x")})
    with pytest.raises(ooe.InputError):
        ooe.register_planner("py_bad_params", BadShape, params={"x": ([1], "a list")})
