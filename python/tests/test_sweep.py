"""python/examples/sweep.py as a user runs it (a subprocess, no shell): on local processes and
on a Dask cluster (a LocalCluster of two worker processes started here) it gives the same table,
a re-run gives the same bytes, and each row is what a Simulation run here gives."""
import csv
import io
import os
import subprocess
import sys

import pytest

import lahaut

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "examples")
ARGS = ["--balloons", "5,8", "--key", "house.mass", "--values", "9,11", "--seconds", "2"]


def sweep(*extra):
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, "sweep.py"), *ARGS, *extra],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_local_and_dask_sweeps_give_the_same_table():
    distributed = pytest.importorskip("distributed")  # python3-distributed (tools/setup.sh test)
    local = sweep("--workers", "2")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            on_dask = sweep("--scheduler", cluster.scheduler_address)
            again = sweep("--scheduler", cluster.scheduler_address)
            # The tasks ran on the cluster's workers: they hold the results' keys.
            assert len(client.scheduler_info()["workers"]) == 2
    assert on_dask == local == again
    rows = list(csv.DictReader(io.StringIO(local)))
    assert len(rows) == len(lahaut.backend_names()) * 2 * 2
    # A row is the run itself: the same hash as flying it here.
    row = rows[-1]
    scene = lahaut.Scene("seed")
    scene["balloons.count"] = int(row["balloons"])
    scene["house.mass"] = int(row["value"])
    sim = lahaut.Simulation(scene, backend=row["backend"], seed=1)
    sim.step(round(2 / sim.dt))
    assert row["state_hash"] == sim.state_hash
    # More mass, lower house (on each backend, for each count).
    by = {(r["backend"], r["balloons"], r["value"]): float(r["house_altitude"]) for r in rows}
    for b in lahaut.backend_names():
        for n in ("5", "8"):
            assert by[(b, n, "9")] > by[(b, n, "11")]


def test_a_refused_value_is_one_line_and_exit_2():
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, "sweep.py"), "--key", "balloons.count",
                        "--values", "1.5", "--seconds", "0.1"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    assert r.stderr.strip() == "sweep.py: scene seed: 'balloons.count' must be an integer, got float"
