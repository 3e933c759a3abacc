#!/usr/bin/env python3
"""The house's altitude against the balloon count on both backends beside the seed's closed
form y = 10 ln(n/4) (the house weighs four balloons' lift at the ground; lift falls as
e^(-y/10)). Writes a PNG (docs/images/python_equilibrium.png in the docs) and prints the table.

    PYTHONPATH=build/release/python python3 python/examples/equilibrium.py --out equilibrium.png
"""
import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import lahaut


def altitude(backend, n, seconds):
    scene = lahaut.Scene("seed")
    scene["balloons.count"] = n
    sim = lahaut.Simulation(scene, backend=backend)
    sim.step(round(seconds / sim.dt))
    return float(sim.house.position[1])


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--counts", default="3,4,5,6,8,10,12,16,20")
    p.add_argument("--seconds", type=float, default=60.0, help="flight before reading (the tests fly 60 s)")
    p.add_argument("--out", default="equilibrium.png")
    args = p.parse_args()
    counts = [int(c) for c in args.counts.split(",")]
    print("n  " + "  ".join(f"{b:>8}" for b in lahaut.backend_names()) + "  10 ln(n/4)")
    results = {b: [] for b in lahaut.backend_names()}
    for n in counts:
        for b in results:
            results[b].append(altitude(b, n, args.seconds))
        closed = max(0.0, 10 * math.log(n / 4))
        print(f"{n:<3}" + "  ".join(f"{results[b][-1]:8.3f}" for b in results) + f"  {closed:10.3f}")
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    fine = [4 + i * (max(counts) - 4) / 200 for i in range(201)]
    ax.plot(fine, [10 * math.log(n / 4) for n in fine], "k-", lw=1, label="10 ln(n/4)")
    for b, marker in zip(results, "os^"):
        ax.plot(counts, results[b], marker, mfc="none", label=f"{b} ({args.seconds:g} s)")
    ax.set_xlabel("balloons n")
    ax.set_ylabel("house altitude y")
    ax.set_title("seed: equilibrium altitude")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
