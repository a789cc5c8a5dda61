"""ooe.Env: a trial as a Gymnasium-shaped environment on simulated time.

    env = ooe.Env("scenarios/paper_maze.yaml", seed=1)
    obs, info = env.reset()
    while True:
        obs, reward, terminated, truncated, info = env.step([x, y, z, yaw])
        if terminated or truncated:
            break

A step flies the action (one viewpoint, or an array of them flown in turn) from the vehicle's pose
under the scenario's velocity, acceleration and yaw-rate limits, with Bullet collisions, camera
frames, detection, mapping and the found test along the way, and returns where the vehicle wants
its next segment (at the last viewpoint), or where the episode ended.

Observation (a dict):
    depth         float32 (H, W), metres along the optical axis, 0 = no return
    rgb           uint8 (H, W, 3)
    instance_ids  uint16 (H, W): 0 background, 1 world, k + 2 object k
    pose          float64 (4,): x, y, z [m], yaw [rad]
    time_s        simulated time [s]
    detections    list of dicts: x, y, w, h [px], class_id, class_name, confidence
    map           ooe.Map of the live map (distance, occupancy, labels, voxels)
The images are views of ooe's own frame buffers, not copies: the next step overwrites them
(``np.array(obs["depth"])`` keeps one). ``rgb=False`` renders colour only where the detector
reads it (the ground-truth detector does not: ``rgb`` is then not drawn), as ``ooe run`` does;
with ``rgb=True`` (the default) colour and ids cover the whole view, which can change what a
detector reports beyond the depth range.

Reward: the explorable free volume newly observed in the step [m^3] (the coverage of the trial
times the world's explorable volume) plus ``found_reward`` for each person found in it (the
paper's test: >= n_vox labelled voxels in the person's box). ``terminated``: a collision, all
people found or a failed trial; ``truncated``: the mission time is up.

Info: found (id, class, time_s, first_detection_s per object), coverage, collided, time_s,
path_length_m, status, message.

Same seed, same actions: byte-identical observations. ``planner_step()`` gives the step the
scenario's own planner (``planner=``) would take; stepping with it (and ``rgb=False``) flies the
trial ``ooe run`` flies.
"""

import json as _json
import math as _math
import os as _os

import numpy as _np

from . import _ooe


class Env:
    """A trial of ``scenario`` as an environment (see the module's documentation)."""

    metadata = {"render_modes": []}

    def __init__(self, scenario, seed=1, planner="ours", minutes=None, out=None,
                 found_reward=100.0, rgb=True, set=None, **overrides):
        from . import _overrides

        sets = dict(set or {})
        sets.update({k.replace("__", "."): v for k, v in overrides.items()})
        if minutes is not None and not (minutes > 0):
            raise _ooe.InputError("minutes: must be > 0")
        if not (_math.isfinite(found_reward)):
            raise ValueError("found_reward: must be finite")
        self.scenario = _os.fspath(scenario)
        self.found_reward = float(found_reward)
        self._seed = int(seed)
        self._core = _ooe._EnvCore(self.scenario, planner, self._seed, minutes, _overrides(sets),
                                   "" if out is None else _os.fspath(out), bool(rgb))
        s = self._core.spaces()
        h, w = s["height_px"], s["width_px"]
        self.observation_space = {
            "depth": {"shape": (h, w), "dtype": "float32", "low": 0.0,
                      "high": s["depth_range_m"]},
            "rgb": {"shape": (h, w, 3), "dtype": "uint8", "low": 0, "high": 255},
            "instance_ids": {"shape": (h, w), "dtype": "uint16"},
            "pose": {"shape": (4,), "dtype": "float64", "low": s["low"], "high": s["high"]},
            "time_s": {"low": 0.0, "high": s["mission_s"]},
            "detections": "list of dicts: x, y, w, h, class_id, class_name, confidence",
            "map": "ooe.Map",
        }
        self.action_space = {
            "shape": "(4,) or (N, 4): x, y, z [m], yaw [rad]",
            "dtype": "float64",
            "low": s["low"],
            "high": s["high"],
        }
        self.mission_s = s["mission_s"]
        self.objects = s["objects"]
        self._ended = True

    def reset(self, seed=None, options=None):
        """Starts an episode (``seed``: a new master seed; default: the last one)."""
        if seed is not None:
            self._seed = int(seed)
        self._core.reset(self._seed)
        self._ended = self._core.ended()
        return self._core.observation(), self._core.info()

    def step(self, action):
        """Flies ``action`` (a viewpoint, an (N, 4) array, or ``planner_step()``'s result)."""
        if isinstance(action, _ooe.PlannedStep):
            found, coverage = self._core.step_planned(action)
        else:
            found, coverage = self._core.step_waypoints(_np.asarray(action, dtype=_np.float64))
        reward = coverage * self._core.explorable_volume_m3() + self.found_reward * found
        ended = self._core.ended()
        terminated = ended and self._core.terminated()
        truncated = ended and not terminated
        info = self._core.info()
        if ended and not self._ended:
            info["trial"] = _json.loads(self._core.finish())
        self._ended = ended
        return self._core.observation(), reward, terminated, truncated, info

    def planner_step(self):
        """The step the episode's own planner takes now (an ``ooe.PlannedStep`` for ``step``)."""
        return self._core.plan()

    def close(self):
        """Ends the episode; with ``out=``, writes its trial folder as ``ooe run`` does."""
        if not self._ended:
            self._core.finish()
            self._ended = True


def register_gymnasium(env_id="ooe/Env-v0"):
    """Registers ``Env`` with Gymnasium (``gymnasium.make("ooe/Env-v0", scenario=...)``) when the
    ``gymnasium`` package can be imported (it is not a Debian package; ooe does not need it).
    Returns the id; raises ImportError without Gymnasium."""
    try:
        import gymnasium
    except ImportError as e:
        raise ImportError("ooe.register_gymnasium: the gymnasium package is not installed "
                          "(pip install gymnasium); ooe.Env works without it") from e
    gymnasium.register(id=env_id, entry_point="ooe.env:Env")
    return env_id
