"""samples/python/barn_sweep.py on a LocalCluster of 2 worker processes gives, setting by
setting, the rows `apfm evaluate --benchmark barn` writes."""

import json
import os
import shutil
import sys

from conftest import SAMPLES, run_cli
from test_evaluate import csv_rows, without_timings

sys.path.insert(0, str(SAMPLES / "python"))
import barn_sweep  # noqa: E402

WORLDS = ["world_0", "world_100", "world_200"]



def test_sweep_on_a_local_cluster_equals_apfm_evaluate(tmp_path):
    from dask.distributed import Client, LocalCluster

    folder = tmp_path / "barn"
    folder.mkdir()
    for name in WORLDS:
        shutil.copy(SAMPLES / "benchmarks" / "barn" / f"{name}.world", folder)
    shutil.copy(SAMPLES / "benchmarks" / "barn" / "optimal_paths.csv", folder)
    worlds = [folder / f"{name}.world" for name in WORLDS]

    # The workers import barn_sweep (the tasks' function) as this process does.
    os.environ["PYTHONPATH"] = os.pathsep.join([str(SAMPLES / "python"), os.environ["PYTHONPATH"]])
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        rows = barn_sweep.sweep(client, worlds, [0.8, 1.0], [4.0, 6.36], worlds_per_task=2)
    by_setting = {}
    for row in rows:
        by_setting.setdefault((row.pop("threshold"), row.pop("gamma")), []).append(row)

    for threshold, gamma in [(0.8, 4.0), (1.0, 6.36)]:
        params = tmp_path / f"p_{threshold}_{gamma}.json"
        params.write_text(json.dumps({"threshold": threshold, "gamma": gamma}))
        out = tmp_path / f"r_{threshold}_{gamma}.csv"
        run_cli("evaluate", "--rooms", folder, "--benchmark", "barn", "--params", params,
                "--out", out)
        assert without_timings(by_setting[(threshold, gamma)]) == without_timings(csv_rows(out))
    assert len(by_setting) == 4 and all(len(r) == 3 for r in by_setting.values())
    best = barn_sweep.best_settings([dict(r, threshold=t, gamma=g)
                                     for (t, g), rs in by_setting.items() for r in rs])
    assert len(best) == 4 and best[0][2] >= best[-1][2]
