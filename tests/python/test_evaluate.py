"""apfm.evaluate gives the rows of `apfm evaluate`'s results.csv."""

import csv
import shutil

import pytest

import apfm
from conftest import SAMPLES, run_cli

TIMINGS = {"mean_compute_us", "max_compute_us"}  # differ from run to run


def csv_rows(path):
    """results.csv as dicts typed as apfm.evaluate types them."""
    rows = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            typed = {}
            for key, value in row.items():
                if key in ("room", "difficulty", "method", "status"):
                    typed[key] = value
                elif key == "steps":
                    typed[key] = int(value)
                elif key == "score":
                    typed[key] = float(value) if value else None
                else:
                    typed[key] = float(value)
            rows.append(typed)
    return rows


def without_timings(rows):
    return [{k: v for k, v in r.items() if k not in TIMINGS} for r in rows]


def test_rooms_folder_equals_apfm_evaluate(tmp_path):
    rooms = SAMPLES / "rooms"
    run_cli("evaluate", "--rooms", rooms, "--kernels", "laplace,apf", "--out", tmp_path / "r.csv")
    rows = apfm.evaluate(rooms, methods=["laplace", "apf"], jobs=2)
    expected = csv_rows(tmp_path / "r.csv")
    assert list(rows[0].keys()) == list(expected[0].keys())
    assert without_timings(rows) == without_timings(expected)
    assert len(rows) == 2 * 6


def barn_worlds(tmp_path, names):
    """A folder with some of BARN's worlds and its reference file, as --rooms wants it."""
    barn = SAMPLES / "benchmarks" / "barn"
    folder = tmp_path / "barn"
    folder.mkdir()
    for name in names:
        shutil.copy(barn / f"{name}.world", folder)
    shutil.copy(barn / "optimal_paths.csv", folder)
    return folder


def test_barn_list_of_worlds_equals_apfm_evaluate(tmp_path):
    folder = barn_worlds(tmp_path, ["world_0", "world_100"])
    params = tmp_path / "p.json"
    params.write_text('{"threshold": 0.8, "gamma": 4.0}')
    run_cli("evaluate", "--rooms", folder, "--benchmark", "barn", "--params", params,
            "--out", tmp_path / "r.csv")
    rows = apfm.evaluate(sorted(folder.glob("*.world")), benchmark="barn",
                         params={"threshold": 0.8, "gamma": 4.0}, jobs=1)
    assert without_timings(rows) == without_timings(csv_rows(tmp_path / "r.csv"))
    assert all(r["score"] is not None for r in rows)


def test_methods_as_a_comma_separated_str():
    rooms = [SAMPLES / "rooms" / "corridor.json"]
    rows = apfm.evaluate(rooms, methods="laplace, gaussian")
    assert [r["method"] for r in rows] == ["laplace", "gaussian"]
    assert rows[0]["room"] == "corridor" and rows[0]["score"] is None
