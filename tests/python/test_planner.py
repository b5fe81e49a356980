"""apfm.simulate/evaluate with planner=CALLABLE (the exec protocol in-process), and method= taking
every word of the method registry."""

import json
import math
import sys

import numpy as np
import pytest

import apfm
from conftest import SAMPLES, run_cli
from test_simulate import assert_same_run

# An open room: 5 steps of 0.1 m from the middle touch nothing.
OPEN = {"room": {"width": 20.0, "height": 20.0},
        "start": {"x": 0.0, "y": 0.0, "yaw_deg": 10.0},
        "goal": {"x": 8.0, "y": 6.0}, "obstacles": []}


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


class Recording:
    """A planner that answers `answer(request)` and keeps every request."""

    def __init__(self, answer):
        self.answer = answer
        self.requests = []

    def __call__(self, request):
        self.requests.append(request)
        return self.answer(request)


def test_safe_angle_answers_turn_drive_and_turn_back():
    planner = Recording(lambda req: {"safe_angle_deg": 30.0 if req["step"] % 2 else -20.0})
    run = apfm.simulate(OPEN, planner=planner, max_steps=5)
    assert run.status == "max_steps" and len(run) == 5
    speed, step_time = run.parameters["speed"], run.parameters["step_time"]
    goal = OPEN["goal"]
    # The first frame is the start pose; an external planner's heading is its own, not the goal's.
    np.testing.assert_allclose(run.pose[0], [0.0, 0.0, 10.0], atol=1e-12)
    for k in range(4):
        x, y, yaw = run.pose[k]
        h = planner.requests[k]
        assert h["step"] == k
        assert h["time_s"] == pytest.approx(run.time_s[k])
        assert [h["pose"]["x"], h["pose"]["y"], h["pose"]["yaw_deg"]] == pytest.approx(
            list(run.pose[k]), abs=1e-9)
        assert h["goal"] == {"x": 8.0, "y": 6.0}
        turn = 30.0 if k % 2 else -20.0
        assert run.safe_angle_deg[k] == pytest.approx(turn)
        # Turn by H, drive speed * step_time, turn back to the goal heading.
        nx = x + speed * step_time * math.cos(math.radians(yaw + turn))
        ny = y + speed * step_time * math.sin(math.radians(yaw + turn))
        nyaw = math.degrees(math.atan2(goal["y"] - ny, goal["x"] - nx))
        np.testing.assert_allclose(run.pose[k + 1][:2], [nx, ny], atol=1e-9)
        assert wrap_deg(run.pose[k + 1][2] - nyaw) == pytest.approx(0.0, abs=1e-9)
    scan = planner.requests[0]["scan"]
    assert len(scan["ranges"]) == len(run.scan(0).ranges)
    assert all(r is None or r > 0 for r in scan["ranges"])
    assert planner.requests[0]["robot"]["max_speed"] > 0


def test_velocity_answers_drive_an_exact_arc():
    v, w = 0.2, 0.3
    planner = Recording(lambda req: {"v": v, "w": w, "debug": {"k": req["step"]}})
    run = apfm.simulate(OPEN, planner=planner, max_steps=4)
    robot = planner.requests[0]["robot"]
    assert v <= robot["max_speed"] and math.degrees(w) <= robot["max_turn_rate_deg_s"]
    t = run.parameters["step_time"]
    assert len(run) == 4 and run.status == "max_steps"
    for k in range(3):
        x, y, yaw_deg = run.pose[k]
        yaw = math.radians(yaw_deg)
        nx = x + v / w * (math.sin(yaw + w * t) - math.sin(yaw))
        ny = y - v / w * (math.cos(yaw + w * t) - math.cos(yaw))
        np.testing.assert_allclose(run.pose[k + 1][:2], [nx, ny], atol=1e-9)
        assert wrap_deg(run.pose[k + 1][2] - math.degrees(yaw + w * t)) == pytest.approx(
            0.0, abs=1e-9)


def test_too_fast_answers_are_clamped_to_the_robot():
    planner = Recording(lambda req: {"v": 100.0, "w": 0.0})
    run = apfm.simulate(OPEN, planner=planner, max_steps=2)
    top = planner.requests[0]["robot"]["max_speed"]
    driven = np.hypot(*(run.pose[1][:2] - run.pose[0][:2]))
    assert driven == pytest.approx(top * run.parameters["step_time"], abs=1e-9)


def open_space(req):
    """samples/planners/open_space.py, as a callable."""
    pose, goal, scan = req["pose"], req["goal"], req["scan"]
    goal_deg = 0.0
    if goal is not None:
        bearing = math.degrees(math.atan2(goal["y"] - pose["y"], goal["x"] - pose["x"]))
        goal_deg = (bearing - pose["yaw_deg"] + 180.0) % 360.0 - 180.0
    best, best_score = goal_deg, -math.inf
    for i, r in enumerate(scan["ranges"]):
        angle = scan["angle_min_deg"] + i * scan["angle_increment_deg"]
        off = abs((angle - goal_deg + 180.0) % 360.0 - 180.0)
        score = min(scan["range_max"] if r is None else r, 2.0) - 0.01 * off
        if score > best_score:
            best, best_score = angle, score
    return {"safe_angle_deg": best, "debug": {"score": best_score}}


def test_a_callable_drives_as_the_same_exec_planner_does(tmp_path):
    room = SAMPLES / "rooms" / "corridor.json"
    command = f"exec:{sys.executable} {SAMPLES / 'planners' / 'open_space.py'}"
    run_cli("simulate", "--room", room, "--method", command, "--out", tmp_path / "cli.json")
    cli = json.loads((tmp_path / "cli.json").read_text())
    run = apfm.simulate(room, planner=open_space)
    assert run.status == cli["meta"]["status"] and len(run) == len(cli["forces"])
    np.testing.assert_allclose(
        run.pose, [[f["pose"]["x"], f["pose"]["y"], f["pose"]["yaw_deg"]] for f in cli["forces"]],
        atol=1e-9)
    np.testing.assert_allclose(run.safe_angle_deg, [f["safe_angle_deg"] for f in cli["forces"]],
                               atol=1e-9)
    # method= takes the exec word too: the command line's run.
    assert_same_run(apfm.simulate(room, method=command), tmp_path / "cli.json")


def test_a_planner_that_raises_ends_the_run_with_the_frames_before():
    def planner(req):
        if req["step"] == 3:
            raise ValueError("enough")
        return {"safe_angle_deg": 0.0}

    with pytest.warns(RuntimeWarning, match=r"simulate: step 3: raised ValueError: enough"):
        run = apfm.simulate(OPEN, planner=planner, max_steps=10)
    assert run.status == "planner_error"
    assert len(run) == 3
    np.testing.assert_allclose(run.safe_angle_deg, [0.0, 0.0, 0.0])
    assert np.isfinite(run.pose).all()


def test_a_planner_that_raises_at_once_keeps_no_frame():
    def planner(req):
        raise RuntimeError("no")

    with pytest.warns(RuntimeWarning, match="step 0: raised RuntimeError: no"):
        run = apfm.simulate(OPEN, planner=planner)
    assert run.status == "planner_error" and len(run) == 0


@pytest.mark.parametrize("answer,why", [
    ({"nope": 1}, "unknown key \"nope\""),
    ({}, ""),
    ({"safe_angle_deg": "left"}, "safe_angle_deg"),
    ({"v": 0.1}, "w"),
    ([1, 2], ""),
    (None, ""),
    ({"safe_angle_deg": {1, 2}}, "not a JSON value"),
    ({"safe_angle_deg": float("nan")}, ""),
])
def test_a_junk_answer_is_a_planner_error(answer, why):
    def planner(req):
        return {"safe_angle_deg": 5.0} if req["step"] < 2 else answer

    with pytest.warns(RuntimeWarning, match="step 2: ") as caught:
        run = apfm.simulate(OPEN, planner=planner, max_steps=10)
    assert why in str(caught[0].message)
    assert run.status == "planner_error" and len(run) == 2
    np.testing.assert_allclose(run.safe_angle_deg, [5.0, 5.0])


def test_bad_planner_arguments_raise():
    with pytest.raises(apfm.Error, match="planner: want a callable"):
        apfm.simulate(OPEN, planner=42)
    with pytest.raises(apfm.Error, match="planner or method, not both"):
        apfm.simulate(OPEN, planner=open_space, method="dwa")
    with pytest.raises(apfm.Error, match="unknown method 'dwq'; did you mean 'dwa'"):
        apfm.simulate(OPEN, method="dwq")


@pytest.mark.parametrize("method", ["dwa", "vfh", "ftg", "apf", "gaussian"])
def test_every_registry_word_runs_as_the_command_line(tmp_path, method):
    room = SAMPLES / "rooms" / "corridor.json"
    run_cli("simulate", "--room", room, "--method", method, "--out", tmp_path / "cli.json")
    run = apfm.simulate(room, method=method)
    assert len(run) > 1
    assert_same_run_but_angles(run, tmp_path / "cli.json")


def assert_same_run_but_angles(run, path):
    """assert_same_run, with NaN safe angles where a method drives by v/w (DWA)."""
    doc = json.loads(path.read_text())
    assert len(run) == len(doc["forces"]) and run.status == doc["meta"]["status"]
    assert run.parameters == doc["meta"]["parameters"]
    np.testing.assert_allclose(
        run.pose, [[f["pose"]["x"], f["pose"]["y"], f["pose"]["yaw_deg"]] for f in doc["forces"]],
        atol=1e-9)


def test_evaluate_with_a_planner(tmp_path, capfd):
    rooms = [SAMPLES / "rooms" / "corridor.json", SAMPLES / "rooms" / "u_trap.json"]
    rows = apfm.evaluate(rooms, methods="laplace,dwa", planner=open_space, jobs=2)
    assert [(r["room"], r["method"]) for r in rows] == [
        ("corridor", "laplace"), ("corridor", "dwa"), ("corridor", "python:open_space"),
        ("u_trap", "laplace"), ("u_trap", "dwa"), ("u_trap", "python:open_space")]
    # The callable's rows equal the same planner's as an exec: one.
    command = f"exec:{sys.executable} {SAMPLES / 'planners' / 'open_space.py'}"
    exec_rows = apfm.evaluate(rooms, methods=[command], jobs=1)
    for py_row, exec_row in zip([r for r in rows if r["method"].startswith("python:")],
                                exec_rows):
        for key in ("status", "steps", "path_length_m", "min_clearance_m", "time_s"):
            assert py_row[key] == pytest.approx(exec_row[key]), key

    def fails(req):
        if req["step"] == 1:
            raise KeyError("x")
        return {"v": 0.0, "w": 0.0}

    rows = apfm.evaluate(rooms, planner=fails, jobs=2)
    assert [r["method"] for r in rows] == ["python:test_evaluate_with_a_planner.<locals>.fails"] * 2
    assert [(r["status"], r["steps"]) for r in rows] == [("planner_error", 1)] * 2
    assert "step 1: raised KeyError: 'x'" in capfd.readouterr().err


def test_ctrl_c_in_the_planner_stops_the_call():
    def planner(req):
        if req["step"] == 2:
            raise KeyboardInterrupt
        return {"safe_angle_deg": 0.0}

    with pytest.raises(KeyboardInterrupt):
        apfm.simulate(OPEN, planner=planner, max_steps=10)
    with pytest.raises(KeyboardInterrupt):
        apfm.evaluate([SAMPLES / "rooms" / "corridor.json", SAMPLES / "rooms" / "u_trap.json"],
                      planner=planner, jobs=2)


def test_an_exception_whose_message_raises_too():
    class Odd(Exception):
        def __str__(self):
            raise TypeError("no")

    def planner(req):
        raise Odd()

    with pytest.warns(RuntimeWarning, match="step 0: raised Odd: .its message cannot be shown"):
        run = apfm.simulate(OPEN, planner=planner)
    assert run.status == "planner_error"
