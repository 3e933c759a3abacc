#!/usr/bin/env python3
"""Steps `film` and reads every balloon's position each step, as a script that records or
analyses a flight would: the positions are a numpy view, read without a copy, dropped before the
next step. Prints what stepping and reading cost (medians), and the canopy's centre and spread.

    PYTHONPATH=build/release/python python3 python/examples/film_positions.py --steps 600
"""
import argparse
import statistics
import time

import numpy as np

import lahaut


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=600)
    p.add_argument("--backend", default=lahaut.backend_names()[0], choices=lahaut.backend_names())
    args = p.parse_args()
    sim = lahaut.Simulation(lahaut.Scene("film"), backend=args.backend)
    step_ms, read_ms = [], []
    highest = []
    for _ in range(args.steps):
        t0 = time.perf_counter()
        sim.step()
        t1 = time.perf_counter()
        positions = sim.balloons.positions  # (N, 3) float32, a view: no copy
        t2 = time.perf_counter()
        highest.append(float(positions[:, 1].max()))
        # Dropped before the next step: a view still held then makes the step hand the
        # snapshots over to it and copy them anew (docs/python.md, "View lifetime").
        del positions
        step_ms.append((t1 - t0) * 1e3)
        read_ms.append((t2 - t1) * 1e3)
    positions = sim.balloons.positions
    print(f"film on {args.backend}: {len(positions)} balloons, {sim.steps} steps")
    print(f"  step   median {statistics.median(step_ms):.3f} ms")
    print(f"  read   median {statistics.median(read_ms) * 1e3:.1f} us (sim.balloons.positions)")
    print(f"  canopy centre {np.round(positions.mean(axis=0), 3)}, spread {positions.std(axis=0).round(3)}")
    print(f"  highest balloon {max(highest):.3f} over the run, house at {sim.house.position[1]:.3f}")


if __name__ == "__main__":
    main()
