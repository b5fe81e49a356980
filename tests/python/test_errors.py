"""Bad input raises apfm.Error (a ValueError) with the command line's one-line message."""

import json

import numpy as np
import pytest

import apfm
from conftest import SAMPLES, cli_error


def error_of(call):
    with pytest.raises(apfm.Error) as e:
        call()
    assert isinstance(e.value, ValueError)
    assert "\n" not in str(e.value)
    return str(e.value)


def test_missing_file(tmp_path):
    missing = tmp_path / "nothing.json"
    assert error_of(lambda: apfm.load(missing)) == cli_error("inspect", missing)


def test_truncated_json(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"forces": [{"total": [{"angle": 0, "magnitude": ')
    assert error_of(lambda: apfm.load(bad)) == cli_error("inspect", bad)


def test_not_a_bag(tmp_path):
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(b"\x89MCAP0\r\n" + b"\0" * 40)
    assert error_of(lambda: apfm.load(bad)) == cli_error("inspect", bad)


def test_a_bag_without_scans():
    bag = SAMPLES / "bags" / "rosbag2" / "rosbag2_tests" / "resources" / "mcap" / "cdr_test"
    assert error_of(lambda: apfm.load(bag)) == cli_error("resolve", bag, "--out", "/tmp/never.json")


@pytest.mark.parametrize("flag,kwargs", [
    (["--kernel", "nope"], {"kernel": "nope"}),
    (["--threshold", "-1"], {"threshold": -1}),
    (["--method", "nope"], {"method": "nope"}),
])
def test_bad_parameters(flag, kwargs):
    path = SAMPLES / "scans" / "two_obstacles.json"
    doc = json.loads(path.read_text())
    scan = apfm.Scan([np.nan if r is None else r for r in doc["ranges"]], doc["angle_min_deg"],
                     doc["angle_increment_deg"], doc["range_max"])
    assert error_of(lambda: apfm.solve(scan, **kwargs)) == cli_error("fields", "--scan", path, *flag)


def test_bad_parameters_file(tmp_path):
    params = tmp_path / "p.json"
    params.write_text('{"threshold": 1.0, "bogus": 2}')
    room = SAMPLES / "rooms" / "corridor.json"
    assert error_of(lambda: apfm.simulate(room, params)) == cli_error(
        "simulate", "--room", room, "--params", params, "--out", tmp_path / "o.json")


def test_start_inside_an_obstacle(tmp_path):
    room = SAMPLES / "rooms" / "paper_room.json"
    doc = json.loads(room.read_text())
    c = next(o for o in doc["obstacles"] if o["type"] == "cylinder")
    start = f"{c['x']},{c['y']},0"
    message = cli_error("simulate", "--room", room, "--start", start, "--out", tmp_path / "o.json")
    assert error_of(lambda: apfm.simulate(room, start=(c["x"], c["y"], 0))) == message.replace(
        "--start/--goal", "start/goal")


def test_python_arguments():
    assert "start" in error_of(lambda: apfm.simulate(SAMPLES / "rooms" / "corridor.json",
                                                     start=(1, 2)))
    assert "range_max" in error_of(lambda: apfm.Scan([1.0, 2.0], 0.0, 1.0, -1.0))
    assert "no beams" in error_of(lambda: apfm.Scan([], 0.0, 1.0, 6.0))
    assert "angle_increment" in error_of(lambda: apfm.Scan([1.0], 0.0, 0.0, 6.0))
    assert "unknown parameter" in error_of(lambda: apfm.solve(apfm.Scan([1.0], 0, 1, 6), bogus=1))
    with pytest.raises(IndexError):
        apfm.load(SAMPLES / "runs" / "paper_room.json").scan(28)
