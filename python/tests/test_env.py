"""ooe.Env: shapes and dtypes, determinism, collisions, bad actions, zero-copy images, and the
planner's own steps flying the trial `ooe run` flies."""

import math
import os
import pathlib

import numpy as np
import pytest

import ooe

SRC = pathlib.Path(os.environ.get("OOE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
SMALL_MAZE = SRC / "scenarios" / "small_maze.yaml"


def test_reset_gives_the_camera_images_pose_and_map():
    env = ooe.Env(SMALL_MAZE, seed=2, minutes=0.5)
    obs, info = env.reset()
    h, w = env.observation_space["depth"]["shape"]
    assert obs["depth"].shape == (h, w) and obs["depth"].dtype == np.float32
    assert obs["rgb"].shape == (h, w, 3) and obs["rgb"].dtype == np.uint8
    assert obs["instance_ids"].shape == (h, w) and obs["instance_ids"].dtype == np.uint16
    assert obs["pose"].shape == (4,) and obs["time_s"] == 0.0
    # Depth within the camera's range; the first frame sees the start cell's walls.
    d = obs["depth"]
    assert np.all((d == 0) | ((d > 0) & (d <= env.observation_space["depth"]["high"] + 1e-6)))
    assert np.count_nonzero(d) > 0.2 * d.size
    assert np.any(obs["instance_ids"] == 1)
    # The start is where the scenario puts it, and the live map saw it free.
    start = obs["pose"][:3]
    assert obs["map"].occupancy(start[None, :])[0] == 1
    assert info["coverage"] > 0 and not info["collided"]
    assert [f["time_s"] for f in info["found"]] == [None] * env.objects


def test_images_are_views_of_ooe_buffers_not_copies():
    env = ooe.Env(SMALL_MAZE, seed=2, minutes=0.5)
    obs, _ = env.reset()
    first = obs["depth"]
    assert not first.flags.owndata
    obs2, *_ = env.step([1.25, 1.25, 1.2, math.pi / 2])
    # The next frame was written into the same buffer.
    assert np.shares_memory(first, obs2["depth"])
    assert first.__array_interface__["data"][0] == obs2["depth"].__array_interface__["data"][0]
    assert np.shares_memory(obs["rgb"], obs2["rgb"])


def run_actions(seed):
    env = ooe.Env(SMALL_MAZE, seed=seed, minutes=0.5)
    obs, _ = env.reset()
    out = []
    for a in ([1.25, 1.25, 1.2, 1.5], [[1.25, 1.25, 1.0, 3.0], [1.25, 1.25, 1.4, -1.0]]):
        obs, reward, term, trunc, info = env.step(a)
        out.append((obs["depth"].tobytes(), obs["rgb"].tobytes(), obs["pose"].tobytes(),
                    obs["time_s"], reward, info["coverage"]))
    return out


def test_the_same_seed_and_actions_give_byte_identical_observations():
    a, b = run_actions(4), run_actions(4)
    assert a == b
    # Turning in place gains view: positive reward, time goes on.
    assert a[0][4] > 0 and a[1][3] > a[0][3]


def test_a_collision_ends_the_episode():
    env = ooe.Env(SMALL_MAZE, seed=1, minutes=1.0)
    obs, _ = env.reset()
    # Straight across the maze, through its walls.
    obs, reward, term, trunc, info = env.step([6.25, 6.25, 1.2, 0.0])
    assert term and not trunc
    assert info["collided"] and info["status"] == "collided"
    assert info["trial"]["collision"] is not None
    with pytest.raises(RuntimeError):
        env.step([1.25, 1.25, 1.2, 0.0])
    env.reset()  # A new episode after the end.


def test_bad_actions_raise_value_error():
    env = ooe.Env(SMALL_MAZE, seed=1, minutes=0.5)
    env.reset()
    for bad in ([math.nan, 1.0, 1.2, 0.0], [1.0, 1.0, 1.2, math.inf], [100.0, 1.0, 1.2, 0.0],
                [1.0, 1.0, -3.0, 0.0], [1.0, 2.0, 3.0], np.zeros((2, 3)), np.zeros((0, 4))):
        with pytest.raises(ValueError):
            env.step(bad)
    # Nothing was flown: the episode goes on from the start.
    obs, *_ = env.step([1.25, 1.25, 1.2, 0.5])
    assert obs["pose"][3] == pytest.approx(0.5)


def test_the_planner_steps_fly_the_trial_ooe_run_flies(tmp_path):
    env = ooe.Env(SMALL_MAZE, seed=5, minutes=1.0, out=tmp_path / "env", rgb=False)
    env.reset()
    steps = 0
    while True:
        _, _, term, trunc, info = env.step(env.planner_step())
        steps += 1
        if term or trunc:
            break
    assert steps > 5 and trunc
    ref = ooe.run_trial(SMALL_MAZE, "ours", seed=5, out=tmp_path / "run", minutes=1.0)
    env_dir = tmp_path / "env"
    run_dir = pathlib.Path(ref["dir"])
    assert (env_dir / "trajectory.csv").read_bytes() == (run_dir / "trajectory.csv").read_bytes()
    maps = sorted(p.name for p in (run_dir / "checkpoints").glob("*.map"))
    assert maps == sorted(p.name for p in (env_dir / "checkpoints").glob("*.map"))
    for name in maps:
        assert (env_dir / "checkpoints" / name).read_bytes() == \
            (run_dir / "checkpoints" / name).read_bytes()
    assert info["trial"]["path_length_m"] == ref["path_length_m"]


def test_register_gymnasium_needs_gymnasium():
    try:
        import gymnasium  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError):
            ooe.register_gymnasium()
    else:
        assert ooe.register_gymnasium() == "ooe/Env-v0"


def test_bad_input_and_an_early_close(tmp_path):
    with pytest.raises(ooe.InputError):
        ooe.Env(tmp_path / "missing.yaml")
    with pytest.raises(ooe.InputError):
        ooe.Env(SMALL_MAZE, planner="no_such_planner")
    with pytest.raises(ooe.InputError) as e:
        ooe.Env(SMALL_MAZE, vehicle__v_max_m_s=-1.0)
    assert e.value.key == "vehicle.v_max_m_s"
    env = ooe.Env(SMALL_MAZE, seed=1, minutes=0.5, out=tmp_path / "early")
    with pytest.raises(RuntimeError):
        env.step([1.25, 1.25, 1.2, 0.0])  # before reset()
    env.reset()
    env.step([1.25, 1.25, 1.2, 1.0])
    env.close()  # Ends the episode where it is: its folder as ooe run writes one.
    trial = __import__("json").loads((tmp_path / "early" / "trial.json").read_text())
    assert trial["status"] == "completed" and 0 < trial["sim_time_s"] < 30
    assert trial["message"].startswith("ended by its caller at t = ")
    assert (tmp_path / "early" / "trajectory.csv").exists()
