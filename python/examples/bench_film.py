#!/usr/bin/env python3
"""Speed from Python against `lahaut bench`, in one run (a benchmark, not a test): `film` stepped
600 steps after 60 of warm-up, by `lahaut bench --json` and by Simulation.step() from here,
alternating, and the median of each; then what reading all of film's balloon positions costs
(sim.balloons.positions, a view). The figures in docs/python.md come from it.

    PYTHONPATH=build/release/python python3 python/examples/bench_film.py --lahaut build/release/app/lahaut
"""
import argparse
import json
import statistics
import subprocess
import time
import timeit

import lahaut


def cli_median(exe, backend, steps, warmup):
    out = subprocess.run([exe, "bench", "--scene", "film", "--backend", backend, "--steps", str(steps),
                          "--warmup", str(warmup), "--json"], capture_output=True, text=True, check=True).stdout
    j = json.loads(out)["backends"][backend]
    return j["median_ms"], j["sim_step_median_ms"], j["state_hash"]


def python_median(backend, steps, warmup):
    sim = lahaut.Simulation(lahaut.Scene("film"), backend=backend)
    sim.step(warmup)
    ms = []
    for _ in range(steps):
        t0 = time.perf_counter()
        sim.step()
        ms.append((time.perf_counter() - t0) * 1e3)
    # The backend's own step time (what `lahaut bench` measures), over the same steps.
    backend_ms = sim.summary()["wall_ms_per_step"]
    return statistics.median(ms), backend_ms, sim


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--lahaut", required=True, help="the built lahaut command")
    p.add_argument("--backend", default=lahaut.backend_names()[0], choices=lahaut.backend_names())
    p.add_argument("--steps", type=int, default=600)
    p.add_argument("--warmup", type=int, default=60)
    p.add_argument("--rounds", type=int, default=3, help="CLI and Python runs, alternating")
    args = p.parse_args()
    cli, cli_whole, py, inner = [], [], [], []
    for _ in range(args.rounds):
        c, w, cli_hash = cli_median(args.lahaut, args.backend, args.steps, args.warmup)
        m, b, sim = python_median(args.backend, args.steps, args.warmup)
        cli.append(c), cli_whole.append(w), py.append(m), inner.append(b)
        assert sim.state_hash == cli_hash, "the same run: the same hash"
    c, w = statistics.median(cli), statistics.median(cli_whole)
    m, b = statistics.median(py), statistics.median(inner)
    print(f"film on {args.backend}, {args.steps} steps after {args.warmup}, median of {args.rounds} rounds each "
          f"(medians per step):")
    print(f"  whole step  lahaut bench (sim_step_median_ms) {w:8.3f} ms   Python sim.step() {m:8.3f} ms"
          f"  ({100 * (m / w - 1):+.1f}%)")
    print(f"  backend     lahaut bench (median_ms)          {c:8.3f} ms   Python run        {b:8.3f} ms"
          f"  ({100 * (b / c - 1):+.1f}%)")
    n = len(sim.balloons)
    reads = timeit.repeat(lambda: sim.balloons.positions, number=1000, repeat=7)
    print(f"  reading {n} balloon positions (sim.balloons.positions, the view): "
          f"{statistics.median(reads) / 1000 * 1e3:.4f} ms (median of 7 x 1000)")
    import numpy as np

    copies = timeit.repeat(lambda: np.ascontiguousarray(sim.balloons.positions), number=100, repeat=7)
    print(f"  and copying them into a contiguous (N, 3) array: {statistics.median(copies) / 100 * 1e3:.4f} ms")


if __name__ == "__main__":
    main()
