"""The GIL is released while C++ works, shown without a clock: a Python thread runs
apfm.simulate / apfm.evaluate with an exec planner that, at its first request, waits for a line
the main Python thread writes into a FIFO. Were the GIL held through the C++ call, the main
thread could never write it, the planner never answer, and the test would hang until ctest's
timeout (60 s) fails it."""

import os
import sys
import threading

import apfm
import pytest

from conftest import SAMPLES

PLANNER = """
import json, sys
with open(sys.argv[1]) as gate:  # blocks until the main Python thread opens it to write
    assert gate.readline() == "go\\n"
for line in sys.stdin:
    print(json.dumps({"v": 0.1, "w": 0.0}), flush=True)
"""

ROOM = SAMPLES / "rooms" / "paper_room.json"
PARAMS = {"max_steps": 3, "planner_timeout": 600}


def _call_in_thread(call):
    """Runs call() on a thread; returns (thread, outcome) where outcome fills in when done."""
    outcome = {}

    def work():
        try:
            outcome["value"] = call()
        except BaseException as error:  # reported by the main thread
            outcome["error"] = error

    thread = threading.Thread(target=work, daemon=True)
    thread.start()
    return thread, outcome


def _open_the_gate(fifo):
    # Python code on the main thread while the other thread is inside apfm's C++ call.
    with open(fifo, "w") as gate:
        gate.write("go\n")


@pytest.mark.parametrize("function", ["simulate", "evaluate"])
def test_another_thread_runs_python_while_apfm_works(tmp_path, function):
    planner = tmp_path / "gated.py"
    planner.write_text(PLANNER)
    fifo = tmp_path / "gate"
    os.mkfifo(fifo)
    method = f"exec:{sys.executable} {planner} {fifo}"
    if function == "simulate":
        thread, outcome = _call_in_thread(lambda: apfm.simulate(ROOM, PARAMS, method=method))
    else:
        thread, outcome = _call_in_thread(
            lambda: apfm.evaluate([ROOM], methods=[method], params=PARAMS, jobs=1))
    _open_the_gate(fifo)
    thread.join()
    assert "error" not in outcome, outcome.get("error")
    if function == "simulate":
        run = outcome["value"]
        assert run.status != "planner_error"
        assert len(run) >= 1
    else:
        rows = outcome["value"]
        assert len(rows) == 1
        assert rows[0]["status"] != "planner_error", rows[0]
