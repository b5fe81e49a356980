"""apfm.solve gives what `apfm fields` prints, with the same parameters from the same places."""

import json
import math

import numpy as np
import pytest

import apfm
from conftest import SAMPLES, cli_json


def scan_from_file(path):
    doc = json.loads(path.read_text())
    ranges = [math.nan if r is None else r for r in doc["ranges"]]
    return apfm.Scan(ranges, doc["angle_min_deg"], doc["angle_increment_deg"], doc["range_max"])


CASES = [
    ([], {}),
    (["--kernel", "gaussian", "--threshold", "0.8", "--goal-deg", "20"],
     {"kernel": "gaussian", "threshold": 0.8, "goal_deg": 20}),
    (["--method", "apf"], {"method": "apf"}),
    (["--kernel", "sech", "--gamma", "3", "--robot-width", "0.3", "--range-max", "5"],
     {"method": "sech", "gamma": 3, "robot_width": 0.3, "range_max": 5}),
]


@pytest.mark.parametrize("scan_name", ["two_obstacles.json", "paper_t1.json"])
@pytest.mark.parametrize("flags,overrides", CASES)
def test_solve_equals_apfm_fields(scan_name, flags, overrides):
    path = SAMPLES / "scans" / scan_name
    printed = cli_json("fields", "--scan", path, *flags)
    solution = apfm.solve(scan_from_file(path), **overrides)
    assert solution.safe_angle_deg == printed["safe_angle_deg"]
    for field in ("repulsive", "attractive", "total"):
        assert len(getattr(solution, field)) == len(printed[field])
        np.testing.assert_array_equal(getattr(solution, field),
                                      [s["magnitude"] for s in printed[field]])
    np.testing.assert_array_equal(solution.angles_deg, [s["angle"] for s in printed["total"]])
    assert solution.obstacles == printed["obstacles"]


def test_parameters_file_and_dict_equal_the_command_line(tmp_path):
    path = SAMPLES / "scans" / "two_obstacles.json"
    params = SAMPLES / "params" / "example.json"
    printed = cli_json("fields", "--scan", path, "--params", params)
    from_file = apfm.solve(scan_from_file(path), params)
    from_dict = apfm.solve(scan_from_file(path), json.loads(params.read_text()))
    assert from_file.safe_angle_deg == from_dict.safe_angle_deg == printed["safe_angle_deg"]
    assert from_file.obstacles == printed["obstacles"]


def test_the_paper_first_scan_is_minus_14_degrees():
    assert apfm.solve(scan_from_file(SAMPLES / "scans" / "paper_t1.json")).safe_angle_deg == -14.0


def test_a_scan_built_from_numpy():
    ranges = np.full(360, 5.0)
    ranges[170:190] = 0.5  # a wall ahead
    scan = apfm.Scan(ranges, -179.0, 1.0, 6.0)
    assert len(scan) == 360 and scan.angles_deg[0] == -179.0 and scan.angles_deg[-1] == 180.0
    solution = apfm.solve(scan)
    assert abs(solution.safe_angle_deg) > 10  # turns away from the wall
    assert len(solution.obstacles) == 1
    # Readings outside [range_min, range_max] are no return, as a LaserScan's.
    odd = apfm.Scan([0.05, 7.0, np.inf, 2.0], 0.0, 90.0, 6.0, range_min=0.1)
    assert np.isnan(odd.ranges[:3]).all() and odd.ranges[3] == 2.0
