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


def sweep(path, out, jobs=None, resume=False, retry_failed=False, progress=False, set=None):
    """A sweep file's trials in parallel worker processes, as ``ooe sweep`` (same folders and
    files). Returns counts: trials, ran, skipped, failed, by_status, wall_s, out."""
    if jobs is not None and int(jobs) < 1:
        raise InputError("jobs: must be >= 1")
    return _ooe._sweep(_os.fspath(path), _os.fspath(out), int(jobs or 0), bool(resume),
                       bool(retry_failed), bool(progress), _overrides(set))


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
