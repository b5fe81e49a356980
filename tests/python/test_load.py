"""apfm.load reads every kind of file as the command line does (`apfm inspect`, `apfm resolve`)."""

import json
import math

import numpy as np
import pytest

import apfm
from conftest import NPM_BAGS, SAMPLES, cli_json, run_cli


def recorded_frames(path):
    """time, pose rows and safe angles of a JSON recording, from its own text."""
    doc = json.loads(path.read_text())
    time = [f.get("time", math.nan) for f in doc["forces"]]
    pose = [[f["pose"]["x"], f["pose"]["y"], f["pose"]["yaw_deg"]] if "pose" in f else [math.nan] * 3
            for f in doc["forces"]]
    safe = [f.get("safe_angle_deg", math.nan) for f in doc["forces"]]
    return doc, np.array(time), np.array(pose), np.array(safe)


def test_json_recording_equals_the_file_and_inspect():
    path = SAMPLES / "runs" / "paper_room.json"
    run = apfm.load(path)
    inspect = cli_json("inspect", path)
    doc, time, pose, safe = recorded_frames(path)
    assert len(run) == inspect["frames"] == len(doc["forces"]) == 28
    assert run.status == inspect["status"] == "reached"
    np.testing.assert_allclose(run.time_s, time, rtol=0, atol=1e-12)
    np.testing.assert_allclose(run.pose, pose, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(run.safe_angle_deg, safe)
    assert run.safe_angle_deg[0] == -14.0  # the paper's first scan
    assert run.parameters == doc["meta"]["parameters"]
    scan = run.scan(0)
    lidar = [s["distance"] for s in doc["lidar"][0]["samples"]]
    assert len(scan) == inspect["beams"]["total"] == 360
    np.testing.assert_allclose(np.where(np.isnan(scan.ranges), scan.range_max, scan.ranges), lidar)
    assert scan.angles_deg[0] == doc["lidar"][0]["samples"][0]["angle"]
    assert run.scan(-1).ranges.shape == (360,)


@pytest.mark.parametrize("name", ["paper_node_small.json", "paper_node_0_359.json"])
def test_paper_node_file_equals_inspect(name):
    path = SAMPLES / "paper_node" / name
    run = apfm.load(path)
    inspect = cli_json("inspect", path)
    assert len(run) == inspect["frames"]
    assert run.status is None and run.parameters == {}
    assert (run.scan(0) is not None) == inspect["has_lidar"]
    # The safe direction of a file without one is its smallest total (the spec's rule).
    doc = json.loads(path.read_text())
    for i, frame in enumerate(doc["forces"]):
        total = frame["total"]
        best = min(range(len(total)), key=lambda k: total[k]["magnitude"])
        angle = total[best]["angle"]
        assert run.safe_angle_deg[i] == pytest.approx(angle - 360 if angle > 180 else angle)


def test_simulated_mcap_recording_equals_its_json(tmp_path):
    room = SAMPLES / "rooms" / "paper_room.json"
    params = SAMPLES / "params" / "paper.json"
    run_cli("simulate", "--room", room, "--params", params, "--out", tmp_path / "run.mcap")
    run_cli("simulate", "--room", room, "--params", params, "--out", tmp_path / "run.json")
    mcap = apfm.load(tmp_path / "run.mcap")
    doc, time, pose, safe = recorded_frames(tmp_path / "run.json")
    assert len(mcap) == cli_json("inspect", tmp_path / "run.mcap")["frames"] == len(time)
    assert mcap.status == doc["meta"]["status"]
    np.testing.assert_allclose(mcap.time_s, time, atol=1e-9)
    np.testing.assert_allclose(mcap.pose, pose, atol=1e-9)
    np.testing.assert_allclose(mcap.safe_angle_deg, safe, atol=1e-9)


@pytest.mark.parametrize("name", ["scans_zstd.mcap", "scans_360_unchunked.mcap",
                                  "scans_no_odometry.mcap"])
def test_bag_equals_apfm_resolve(tmp_path, name):
    bag = NPM_BAGS / name
    run = apfm.load(bag)
    run_cli("resolve", bag, "--out", tmp_path / "r.json")
    doc, time, pose, _ = recorded_frames(tmp_path / "r.json")
    assert len(run) == len(doc["forces"]) == len(doc["lidar"])
    np.testing.assert_allclose(run.time_s, time, atol=1e-12)
    np.testing.assert_allclose(run.pose, pose, atol=1e-9)
    assert np.isnan(run.safe_angle_deg).all()  # a bag records none
    assert run.start_time_ns == doc["meta"]["start_time_ns"]
    for i in (0, len(run) - 1):
        scan = run.scan(i)
        lidar = np.array([s["distance"] for s in doc["lidar"][i]["samples"]])
        np.testing.assert_allclose(np.where(np.isnan(scan.ranges), scan.range_max, scan.ranges),
                                   lidar, rtol=0, atol=1e-6)
    # Solved, as `apfm resolve` solves them.
    solved = apfm.resolve(run)
    np.testing.assert_allclose(solved.safe_angle_deg,
                               [f["safe_angle_deg"] for f in doc["forces"]], atol=1e-9)


def test_bag_topics_are_chosen_as_the_command_line_does():
    bag = NPM_BAGS / "two_scan_topics.mcap"
    with pytest.raises(apfm.Error) as e:
        apfm.load(bag)
    assert "/scan_front" in str(e.value)
    assert len(apfm.load(bag, scan_topic="/scan_rear")) == 5
