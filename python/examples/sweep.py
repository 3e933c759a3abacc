#!/usr/bin/env python3
"""A parameter sweep: balloons x a scene key (--key, house.mass by default; strings.stiffness, ...)
x backend on a scene, each run a lahaut Simulation returning its summary() and state hash;
writes a table (CSV) and, with --plot, a plot of the altitude against the balloons.

Runs on this machine's cores by default (one process per task), or on a Dask cluster with
--scheduler tcp://HOST:PORT for sweeps that outgrow one machine (every worker must be able to
`import lahaut`: PYTHONPATH=build/release/python in its environment). The table holds no wall
times, so a re-run, local or on Dask, gives the same bytes.

    PYTHONPATH=build/release/python python3 python/examples/sweep.py --out sweep.csv --plot sweep.png
"""
import argparse
import concurrent.futures
import csv
import io
import itertools
import os
import sys

import lahaut

COLUMNS = ["backend", "balloons", "key", "value", "house_altitude", "balloons_attached",
           "max_string_stretch", "max_penetration_ratio", "within_bounds", "diverged", "state_hash"]


def run_one(task):
    """One run of the sweep: task = (scene, backend, balloons, key, value, seconds, seed)."""
    scene_name, backend, balloons, key, value, seconds, seed = task
    import lahaut as lh  # a Dask worker imports it where the task lands

    scene = lh.Scene(scene_name)
    scene["balloons.count"] = balloons
    scene[key] = value
    sim = lh.Simulation(scene, backend=backend, seed=seed)
    try:
        sim.step(round(seconds / sim.dt))
    except lh.DivergedError:
        pass  # the summary says diverged, and where
    s = sim.summary()
    return {"backend": backend, "balloons": balloons, "key": key, "value": value,
            **{k: s[k] for k in COLUMNS[4:-1]}, "state_hash": sim.state_hash}


def tasks_of(args):
    return [(args.scene, b, n, args.key, v, args.seconds, args.seed)
            for b, n, v in itertools.product(args.backends, args.balloons, args.values)]


def sweep(tasks, scheduler=None, workers=None):
    """The rows of every task, in the order of `tasks` (whatever order they finish in)."""
    if scheduler:
        from distributed import Client

        with Client(scheduler) as client:
            return client.gather(client.map(run_one, tasks, pure=False))
    with concurrent.futures.ProcessPoolExecutor(max_workers=workers or os.cpu_count()) as pool:
        return list(pool.map(run_one, tasks))


def table(rows):
    out = io.StringIO()
    w = csv.DictWriter(out, fieldnames=COLUMNS, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})
    return out.getvalue()


def plot(rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    order = sorted(rows, key=lambda r: (r["backend"], r["value"], r["balloons"]))
    for (backend, value), group in itertools.groupby(order, key=lambda r: (r["backend"], r["value"])):
        g = list(group)
        ax.plot([r["balloons"] for r in g], [r["house_altitude"] for r in g],
                "o-" if backend == lahaut.backend_names()[0] else "s--", mfc="none",
                label=f"{backend}, {g[0]['key']} = {value}")
    ax.set_xlabel("balloons")
    ax.set_ylabel("house altitude")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def numbers(kind):
    return lambda text: [kind(x) for x in text.split(",") if x]


def number(text):
    """An int where the text is one (a count key needs an integer), a float otherwise."""
    return int(text) if text.lstrip("-").isdigit() else float(text)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scene", default="seed")
    p.add_argument("--balloons", type=numbers(int), default=[5, 8, 12, 20])
    p.add_argument("--key", default="house.mass", help="the scene key swept beside the balloons")
    p.add_argument("--values", type=numbers(number), default=[8.0, 10.0, 12.5])
    p.add_argument("--backends", type=lambda t: t.split(","), default=lahaut.backend_names())
    p.add_argument("--seconds", type=float, default=20.0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--workers", type=int, default=None, help="local processes (default: every core)")
    p.add_argument("--scheduler", help="a Dask scheduler, tcp://HOST:PORT (default: local processes)")
    p.add_argument("--out", default="-", help="the table (CSV; - for stdout)")
    p.add_argument("--plot", help="a PNG of altitude against balloons")
    args = p.parse_args(argv)
    for b in args.backends:
        if b not in lahaut.backend_names():
            p.error(f"--backends: unknown backend '{b}' (expected {', '.join(lahaut.backend_names())})")
    try:
        rows = sweep(tasks_of(args), args.scheduler, args.workers)
    except lahaut.Error as e:  # a value the scene refuses: its one line
        print(f"sweep.py: {e}", file=sys.stderr)
        return 2
    text = table(rows)
    if args.out == "-":
        sys.stdout.write(text)
    else:
        with open(args.out, "w") as f:
            f.write(text)
    if args.plot:
        plot(rows, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
