#!/usr/bin/python3
"""A sweep of APFM's threshold and gamma over BARN's worlds on a dask.distributed cluster.

Each task evaluates one setting on a slice of the worlds with apfm.evaluate (BARN's protocol
and score, as `apfm evaluate --benchmark barn` runs it); the rows come back into one results
table, and the best settings by mean score are printed. On this machine the cluster is a
LocalCluster; the same sweep() runs on Slurm through dask-jobqueue (docs/dask.md).

    PYTHONPATH=build/python /usr/bin/python3 samples/python/barn_sweep.py --workers 2
    ... --thresholds 0.6,0.8,1.0 --gammas 2,4,6.36 --out sweep.csv
    ... --scheduler tcp://head-node:8786     # a cluster that is already running
"""

import argparse
import csv
import itertools
import pathlib
import statistics

import apfm

BARN = pathlib.Path(__file__).resolve().parent.parent / "benchmarks" / "barn"


def evaluate_setting(worlds, threshold, gamma, methods=("laplace",)):
    """The rows of one setting on some worlds (one task): apfm.evaluate's, with the setting."""
    rows = apfm.evaluate([str(w) for w in worlds], benchmark="barn", methods=list(methods),
                         params={"threshold": threshold, "gamma": gamma}, jobs=1)
    for row in rows:
        row["threshold"] = threshold
        row["gamma"] = gamma
    return rows


def sweep(client, worlds, thresholds, gammas, methods=("laplace",), worlds_per_task=10):
    """Every (threshold, gamma) on every world, as tasks on `client`'s cluster.

    Returns one table (a list of row dicts), setting by setting in the order given, each
    setting's rows in the order of `worlds`, whatever the number of workers.
    """
    worlds = [str(w) for w in worlds]
    slices = [worlds[i:i + worlds_per_task] for i in range(0, len(worlds), worlds_per_task)]
    tasks = [(part, t, g) for t, g in itertools.product(thresholds, gammas) for part in slices]
    futures = client.map(evaluate_setting, *zip(*tasks), methods=tuple(methods), pure=False)
    return [row for part in client.gather(futures) for row in part]


def best_settings(rows, top=5):
    """(threshold, gamma, mean score, success rate) of the best settings, best first."""
    by_setting = {}
    for row in rows:
        by_setting.setdefault((row["threshold"], row["gamma"]), []).append(row)
    summary = [(t, g, statistics.fmean(r["score"] or 0.0 for r in runs),
                sum(r["status"] == "reached" for r in runs) / len(runs))
               for (t, g), runs in by_setting.items()]
    summary.sort(key=lambda s: (-s[2], -s[3], s[0], s[1]))
    return summary[:top]


def write_table(rows, path):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["threshold", "gamma", *apfm_columns(rows)])
        writer.writeheader()
        writer.writerows(rows)


def apfm_columns(rows):
    return [k for k in rows[0] if k not in ("threshold", "gamma")]


def numbers(text):
    return [float(x) for x in text.split(",") if x]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--worlds", default=str(BARN), help="folder of BARN's worlds")
    parser.add_argument("--count", type=int, default=0, help="the first N worlds only")
    parser.add_argument("--thresholds", type=numbers, default=[0.6, 0.8, 1.0, 1.2])
    parser.add_argument("--gammas", type=numbers, default=[2.0, 4.0, 6.36, 8.0])
    parser.add_argument("--methods", default="laplace", help="comma-separated")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    parser.add_argument("--scheduler", help="address of a running cluster (instead of a LocalCluster)")
    parser.add_argument("--out", help="results table to write (CSV)")
    args = parser.parse_args()

    from dask.distributed import Client, LocalCluster

    worlds = sorted(pathlib.Path(args.worlds).glob("*.world"),
                    key=lambda p: int(p.stem.split("_")[-1]) if p.stem[-1].isdigit() else 0)
    if args.count:
        worlds = worlds[:args.count]
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
    with client:
        rows = sweep(client, worlds, args.thresholds, args.gammas, args.methods.split(","))
    if args.out:
        write_table(rows, args.out)
    print(f"{len(rows)} runs: {len(worlds)} worlds x {len(args.thresholds) * len(args.gammas)} settings")
    print("threshold  gamma  mean score  success")
    for t, g, score, success in best_settings(rows):
        print(f"{t:9.2f}  {g:5.2f}  {score:10.4f}  {success:7.1%}")


if __name__ == "__main__":
    main()
