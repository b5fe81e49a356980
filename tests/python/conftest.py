"""Shared helpers of the Python module's tests: the `apfm` command line they compare with."""

import json
import os
import pathlib
import subprocess

import pytest

SAMPLES = pathlib.Path(os.environ["APFM_SAMPLES"])
CLI = os.environ["APFM_CLI"]
NPM_BAGS = pathlib.Path(os.environ.get("APFM_NPM_BAGS", ""))


def run_cli(*args, check=True):
    """Runs `apfm ARGS`; returns the CompletedProcess (text)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=False)
    if check and done.returncode != 0:
        raise AssertionError(f"apfm {' '.join(map(str, args))}: exit {done.returncode}: {done.stderr}")
    return done


def cli_json(*args):
    """The one JSON line `apfm ARGS` prints."""
    return json.loads(run_cli(*args).stdout)


def cli_error(*args):
    """The one-line error `apfm ARGS` prints, without its "apfm: " prefix (exit 2)."""
    done = run_cli(*args, check=False)
    assert done.returncode == 2, done
    lines = [l for l in done.stderr.splitlines() if l]
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith("apfm: ")
    return lines[0][len("apfm: "):]


@pytest.fixture
def samples():
    return SAMPLES
