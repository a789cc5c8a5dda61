"""The ooe package: version, scenario errors, a trial, its map, a sweep and its analysis."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

import ooe

SRC = pathlib.Path(os.environ.get("OOE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BUILD = pathlib.Path(os.environ.get("OOE_BUILD_DIR", SRC / "build"))
SMALL_MAZE = SRC / "scenarios" / "small_maze.yaml"


def test_version_is_the_commands():
    out = subprocess.run([str(BUILD / "ooe"), "--version"], capture_output=True, text=True,
                         check=True).stdout.split()
    assert out[0] == "ooe"
    assert ooe.__version__ == out[1]
    assert ooe.git_hash == out[2]
    assert {"ours", "aeos", "volumetric", "ours_tracked", "frontier"} <= set(ooe.planner_names())


def test_a_bad_key_raises_input_error_naming_file_line_and_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: t\nplanner:\n  ours: {bogus_key: 3}\n")
    with pytest.raises(ooe.InputError) as e:
        ooe.scenario_yaml(bad)
    assert isinstance(e.value, ValueError)
    assert e.value.file == str(bad)
    assert e.value.line == 3
    assert e.value.key == "planner.ours.bogus_key"
    assert "unknown key" in str(e.value)
    # An override out of range names it as --set does.
    with pytest.raises(ooe.InputError) as e:
        ooe.scenario_yaml(SMALL_MAZE, set={"planner.ours.object_gain_factor": -1})
    assert e.value.key == "planner.ours.object_gain_factor"
    with pytest.raises(ooe.InputError):
        ooe.scenario_yaml(tmp_path / "missing.yaml")


def test_load_scenario_gives_the_resolved_scenario_as_a_dict():
    sc = ooe.load_scenario(SMALL_MAZE, set={"planner.ours.object_gain_factor": 5})
    assert sc["scenario"] == "small_maze"
    assert sc["config"]["planner"]["ours"]["object_gain_factor"] == 5
    assert [o["class"] for o in sc["objects"]] == ["person", "person"]
    # The paper's ground-truth box: 1.0 x 1.0 x 2.0 m.
    box = np.array(sc["objects"][0]["gt_box_max"]) - np.array(sc["objects"][0]["gt_box_min"])
    assert box == pytest.approx([1.0, 1.0, 2.0])
    assert sc["world"]["triangles"] > 0
    with pytest.raises(ooe.InputError):
        ooe.load_scenario(SMALL_MAZE, set={"vehicle.v_max_m_s": -1})


def test_overrides_reach_the_resolved_scenario():
    text = ooe.scenario_yaml(SMALL_MAZE, set={"planner.ours.object_gain_factor": 7,
                                              "vehicle.brake_on_blocked_path": True})
    assert "object_gain_factor: 7" in text
    assert "brake_on_blocked_path: true" in text


@pytest.fixture(scope="module")
def trial(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    return ooe.run_trial(SMALL_MAZE, "ours", seed=3, out=out, minutes=0.5)


def test_run_trial_writes_what_ooe_run_does(trial):
    d = pathlib.Path(trial["dir"])
    assert trial["status"] in ("completed", "exhausted"), trial["message"]
    assert trial["planner"] == "ours" and trial["seed"] == 3
    assert trial["provenance"]["git_hash"] == ooe.git_hash
    assert (d / "trajectory.csv").stat().st_size > 0
    assert sorted((d / "checkpoints").glob("*.map"))


def test_the_same_seed_gives_the_same_bytes(trial, tmp_path):
    again = ooe.run_trial(SMALL_MAZE, "ours", seed=3, out=tmp_path, minutes=0.5)
    # planner_steps.csv also holds wall times; trajectories and maps are byte for byte.
    names = ["trajectory.csv"] + [
        "checkpoints/" + p.name for p in (pathlib.Path(trial["dir"]) / "checkpoints").glob("*.map")]
    assert len(names) > 1
    for name in names:
        a = (pathlib.Path(trial["dir"]) / name).read_bytes()
        b = (pathlib.Path(again["dir"]) / name).read_bytes()
        assert a == b, name


def test_a_checkpoint_map_answers_many_points_at_once(trial):
    last = sorted((pathlib.Path(trial["dir"]) / "checkpoints").glob("*.map"))[-1]
    m = ooe.load_map(last)
    assert m.voxel_size == pytest.approx(0.2)
    occupied = m.occupied_voxels()
    assert occupied.ndim == 2 and occupied.shape[1] == 3 and len(occupied) > 100
    assert np.all(m.occupancy(occupied) == 2)
    # The ESDF is zero on occupied voxels' centres (within one voxel of the surface).
    d = m.distance(occupied[:200])
    assert np.all(np.isfinite(d)) and np.all(d <= m.voxel_size + 1e-9)
    # The TSDF is within a truncation distance of zero at occupied voxels, observed there.
    tsdf, weight = m.tsdf(occupied[:200])
    assert np.all(weight > 0) and np.all(np.abs(tsdf) <= 3 * m.voxel_size + 1e-9)
    frontier = m.frontier_voxels()
    assert len(frontier) > 0 and np.all(m.occupancy(frontier) == 0)
    # The start (cell (0, 0) at 1.2 m) was seen free, away from the walls.
    start = np.array([[1.0, 1.0, 1.2]])
    assert m.occupancy(start)[0] == 1
    assert m.distance(start)[0] > 0.3
    lab = m.labelled_voxels()
    n = len(lab["class_id"])
    assert lab["center"].shape == (n, 3) and lab["direction"].shape == (n, 3)
    assert lab["origin"].shape == (n, 3)
    if n:
        assert np.all(m.labels(lab["center"]) == lab["class_id"] + 1)
        # The ray of a label never moved starts at c - direction.
        unmoved = np.linalg.norm(lab["center"] - lab["direction"] - lab["origin"], axis=1) < 1e-4
        assert unmoved.any()
    # Out of the map: unknown, no distance; bad shapes are errors.
    far = np.array([[1e3, 1e3, 1e3]])
    assert m.occupancy(far)[0] == 0 and np.isnan(m.distance(far)[0])
    assert np.isnan(m.tsdf(far)[0][0]) and m.tsdf(far)[1][0] == 0
    with pytest.raises(ValueError):
        m.distance(np.zeros((4, 2)))
    with pytest.raises(ooe.InputError):
        ooe.load_map(last.parent / "missing.map")


def test_sweep_and_analyze_as_the_commands(tmp_path):
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(f"scenarios: [{SMALL_MAZE}]\nplanners: [ours, frontier]\n"
                     "seeds: {from: 1, count: 2}\nmission_minutes: 0.5\n")
    out = tmp_path / "out"
    r = ooe.sweep(sweep, out, jobs=2)
    assert r["trials"] == 4 and r["ran"] == 4 and r["failed"] == 0
    assert (out / "manifest.json").exists()
    assert ooe.sweep(sweep, out, jobs=2, resume=True)["skipped"] == 4
    stats = ooe.analyze(out)
    assert {p["planner"] for s in stats["scenarios"] for p in s["planners"]} == {"ours", "frontier"}
    assert (out / "time_to_k.csv").exists() and (out / "summary.csv").exists()
    with pytest.raises(ooe.InputError):
        ooe.sweep(sweep, tmp_path / "o2", jobs=0)
