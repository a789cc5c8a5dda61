"""ooe from Python: scenarios, trials, sweeps, their analysis and the maps they saved.

The same C++ core as the ``ooe`` command (seeded, byte-reproducible, headless). Results are the
files ``ooe run`` / ``ooe sweep`` / ``ooe analyze`` write (docs/results-format.md); the functions
here return them as dicts. Bad input raises :class:`InputError` (a ``ValueError``) whose ``file``,
``line`` and ``key`` say where, when the message names them.
"""

import json as _json
import os as _os

from ._ooe import (InputError, Map, OutputError, PlannedStep, __version__, git_hash,  # noqa: F401
                   planner_names)
from . import _ooe

__all__ = [
    "InputError",
    "OutputError",
    "Map",
    "__version__",
    "git_hash",
    "planner_names",
    "load_scenario",
    "scenario_yaml",
    "run_trial",
    "sweep",
    "analyze",
    "load_map",
    "Env",
    "PlannedStep",
    "register_gymnasium",
]


def _overrides(set):
    """{"planner.ours.object_gain_factor": 0} as the command line's ``--set key=value`` texts."""
    if set is None:
        return {}
    if not isinstance(set, dict):
        raise TypeError("set: expected a dict of key -> value")
    out = {}
    for key, value in set.items():
        if isinstance(value, bool):
            text = "true" if value else "false"
        elif isinstance(value, (list, tuple)):
            text = "[" + ", ".join(str(v) for v in value) + "]"
        else:
            text = str(value)
        out[str(key)] = text
    return out


def load_scenario(path, set=None):
    """The scenario file at ``path`` read and validated, as trial.json describes a scenario: a
    dict of scenario (its name), scenario_path, mission_s, found_min_voxels, objects (id, class,
    class_id, ground-truth box), world (triangles, extent) and config (every section resolved,
    defaults filled in). ``set`` overrides keys as ``--set`` does."""
    return _json.loads(_ooe._scenario_json(_os.fspath(path), _overrides(set)))


def scenario_yaml(path, set=None):
    """The scenario file at ``path`` read and validated, every default filled in, as YAML text.

    ``set`` overrides keys as ``--set`` does (``{"planner.ours.object_gain_factor": 0}``).
    """
    return _ooe._scenario_yaml(_os.fspath(path), _overrides(set))


def run_trial(scenario, planner, seed=1, out="results/run", minutes=None, set=None):
    """One trial, as ``ooe run``: returns its trial.json as a dict (``"dir"`` added: its folder).

    A trial that fails is a result (``status`` "failed" with its message), as in a sweep.
    """
    if minutes is not None and not (minutes > 0):
        raise InputError("minutes: must be > 0")
    trial_dir = _ooe._run_trial(_os.fspath(scenario), planner, int(seed), _os.fspath(out),
                                minutes, _overrides(set))
    with open(_os.path.join(trial_dir, "trial.json")) as f:
        result = _json.load(f)
    result["dir"] = trial_dir
    return result


def sweep(path, out, jobs=None, resume=False, retry_failed=False, progress=False, set=None,
          shard=None):
    """A sweep file's trials in parallel worker processes, as ``ooe sweep`` (same folders and
    files; its ``python:`` files loaded first). ``shard``: "I/N" or "auto" (Slurm), as
    ``--shard``. Returns counts: trials, ran, skipped, failed, by_status, wall_s, out."""
    if jobs is not None and int(jobs) < 1:
        raise InputError("jobs: must be >= 1")
    return _ooe._sweep(_os.fspath(path), _os.fspath(out), int(jobs or 0), bool(resume),
                       bool(retry_failed), bool(progress), _overrides(set), shard or "")


def analyze(results, from_checkpoints=True, precision_radius_m=None):
    """``ooe analyze``: writes summary.csv, time_to_k.csv and stats.json into ``results`` and
    returns stats.json as a dict (``"warnings"`` added). time_to_k.csv is the table for pandas."""
    warnings = _ooe._analyze(_os.fspath(results), bool(from_checkpoints), precision_radius_m)
    with open(_os.path.join(_os.fspath(results), "stats.json")) as f:
        stats = _json.load(f)
    stats["warnings"] = list(warnings)
    return stats


def load_map(path):
    """A checkpoint map (``checkpoints/*.map`` of a trial), its ESDF rebuilt, for queries at many
    points at once: distance, occupancy, labels; labelled, frontier and occupied voxels."""
    return Map(_os.fspath(path))


from .env import Env, register_gymnasium  # noqa: E402,F401  (env.py imports _overrides from here)


def register_planner(name, factory, params=None):
    """Registers a planner written in Python under ``name``, beside the built-ins: trials, sweeps
    (their forked workers included) and ``Env(planner=name)`` can then run it.

    ``factory(context)`` builds one planner per trial; ``context`` is a dict: name, seed (derived
    from the trial's master seed: seed your generators with it), bounds_min, bounds_max,
    bounds_polygon, start, ceiling_m, floor_m, camera_range_m, collision_radius_m, v_max_m_s and
    params (this planner's section, ``planner.<name>:`` of the scenario). The planner's
    ``plan(step)`` gets a dict (pose: x, y, z, yaw; time_s; map: an ``ooe.Map`` of the trial's
    map) and returns viewpoints to fly, (4,) or (N, 4), or ``{"waypoints": ..., "action": "..."}``
    (the action is recorded in planner_steps.csv), or None when nothing is left (the trial ends
    exhausted). An exception fails the trial with its traceback in trial.json's message.

    ``params``: {"key": (default, comment[, min, max])}; the default's type (bool, int, float,
    str) is the key's. Scenario files, grids and ``--set`` reach them as ``planner.<name>.key``.
    """
    if not callable(factory):
        raise TypeError("register_planner: factory must be callable (a class or a function)")
    _ooe._register_planner(str(name), factory, dict(params or {}))


def load_python(path):
    """Runs a Python file that registers planners, once per process (as a sweep file's
    ``python:`` entries are); trial.json's provenance lists it with its contents' hash."""
    path = _os.path.abspath(_os.fspath(path))
    if not _os.path.isfile(path):
        raise InputError(f"{path}: no such Python file")
    _ooe._load_python(path)


def _run_python(path):
    import runpy

    runpy.run_path(path, run_name="__ooe_python__")


__all__ += ["register_planner", "load_python"]
