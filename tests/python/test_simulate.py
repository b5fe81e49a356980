"""apfm.simulate runs as `apfm simulate` does: the same frames, status and end."""

import json

import numpy as np
import pytest

import apfm
from conftest import SAMPLES, run_cli


def assert_same_run(run, path):
    doc = json.loads(path.read_text())
    assert len(run) == len(doc["forces"])
    assert run.status == doc["meta"]["status"]
    assert run.parameters == doc["meta"]["parameters"]
    np.testing.assert_allclose(run.time_s, [f["time"] for f in doc["forces"]], atol=1e-12)
    np.testing.assert_allclose(
        run.pose, [[f["pose"]["x"], f["pose"]["y"], f["pose"]["yaw_deg"]] for f in doc["forces"]],
        atol=1e-9)
    np.testing.assert_allclose(run.safe_angle_deg, [f["safe_angle_deg"] for f in doc["forces"]],
                               atol=1e-9)


def test_the_paper_run(tmp_path):
    room = SAMPLES / "rooms" / "paper_room.json"
    params = SAMPLES / "params" / "paper.json"
    run_cli("simulate", "--room", room, "--params", params, "--out", tmp_path / "cli.json")
    run = apfm.simulate(room, params)
    assert_same_run(run, tmp_path / "cli.json")
    assert run.status == "reached_wall_ahead" and len(run) == 28
    assert run.safe_angle_deg[0] == -14.0
    # save writes the recording the command line writes.
    run.save(tmp_path / "py.json")
    assert_same_run(apfm.load(tmp_path / "py.json"), tmp_path / "cli.json")


@pytest.mark.parametrize("flags,kwargs", [
    (["--kernel", "gaussian", "--goal", "3,0", "--start", "0,0,0"],
     {"kernel": "gaussian", "goal": (3, 0), "start": (0, 0, 0)}),
    (["--method", "apf", "--threshold", "0.8"], {"method": "apf", "threshold": 0.8}),
    (["--kernel", "sech"], {"method": "sech"}),
])
def test_options_equal_the_flags(tmp_path, flags, kwargs):
    room = SAMPLES / "rooms" / "corridor.json"
    run_cli("simulate", "--room", room, *flags, "--out", tmp_path / "cli.json")
    assert_same_run(apfm.simulate(room, **kwargs), tmp_path / "cli.json")


def test_a_room_as_a_dict(tmp_path):
    room = SAMPLES / "rooms" / "u_trap.json"
    run_cli("simulate", "--room", room, "--out", tmp_path / "cli.json")
    run = apfm.simulate(json.loads(room.read_text()))
    assert_same_run(run, tmp_path / "cli.json")
    assert run.status == "stuck"


def test_a_gazebo_world(tmp_path):
    world = SAMPLES / "worlds" / "obstacle_avoidance.sdf"
    run_cli("simulate", "--room", world, "--out", tmp_path / "cli.json")
    assert_same_run(apfm.simulate(world), tmp_path / "cli.json")
