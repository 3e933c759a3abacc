#!/usr/bin/python3
"""Plots a `lahaut compare` CSV: house altitude, max string stretch, max balloon overlap and wall
time per step, one line per backend, the scripted phases shaded.

    /usr/bin/python3 tools/plot_compare.py DIR/compare.csv DIR/compare.png [SCENE]

Needs matplotlib (Debian: python3-matplotlib, for /usr/bin/python3). Exits with 3 when it is
missing, so that `lahaut compare` can say the plot was skipped.
"""
import csv
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_compare.py: matplotlib is missing (Debian: python3-matplotlib)\n")
    sys.exit(3)

COLOURS = {"custom": "#1f77b4", "bullet": "#d62728", "bullet-plain": "#7f7f7f"}
PHASES = {"lift-off": "#e8f4e8", "boost": "#fdeedd", "coast": "#eef0f8"}


def read(path):
    runs = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            r = runs.setdefault(row["backend"], {k: [] for k in ("t", "y", "stretch", "pen", "ms", "phase", "n")})
            r["t"].append(float(row["time"]))
            r["y"].append(float(row["house_y"]))
            r["stretch"].append(100.0 * float(row["max_string_stretch"]))
            r["pen"].append(100.0 * float(row["max_penetration_ratio"]))
            r["ms"].append(float(row["step_ms"]))
            r["phase"].append(row["phase"])
            r["n"].append(int(row["balloons_attached"]))
    return runs


def phase_spans(run):
    """(phase, start, end) in simulated time; each row's time is the end of its step."""
    t, phase = run["t"], run["phase"]
    dt = t[1] - t[0] if len(t) > 1 else 0.0
    spans, start = [], 0
    for i in range(1, len(t) + 1):
        if i == len(t) or phase[i] != phase[start]:
            spans.append((phase[start], t[start] - dt, t[i - 1]))
            start = i
    return spans


def median(values):
    v = sorted(values)
    return v[len(v) // 2] if v else 0.0


def main():
    if len(sys.argv) not in (3, 4):
        sys.stderr.write(__doc__)
        return 2
    runs = read(sys.argv[1])
    if not runs:
        sys.stderr.write("plot_compare.py: no rows in %s\n" % sys.argv[1])
        return 2
    first = next(iter(runs.values()))
    balloons = first["n"][0] if first["n"] else 0
    fig, axes = plt.subplots(2, 2, figsize=(13, 8.5), sharex=True)
    panels = [
        (axes[0][0], "y", "house altitude (scene units)", None),
        (axes[0][1], "stretch", "max string stretch (%)", 2.0),
        (axes[1][0], "pen", "max balloon overlap (% of the smaller radius)", 5.0),
        (axes[1][1], "ms", "wall time per step (ms, log scale)", None),
    ]
    spans = phase_spans(first)
    for ax, key, title, bound in panels:
        for name, start, end in spans:
            ax.axvspan(start, end, color=PHASES.get(name, "#f4f4f4"), zorder=0, lw=0)
        for backend, r in runs.items():
            label = backend
            if key == "ms":
                label = "%s (median %.3g ms)" % (backend, median(r["ms"]))
            ax.plot(r["t"], r[key], color=COLOURS.get(backend), lw=1.3, label=label)
        if bound is not None:
            ax.axhline(bound, color="black", ls="--", lw=0.9, label="bound (%g %%)" % bound)
            top = max(max(max(r[key]) for r in runs.values()), 0.0)
            ax.set_ylim(0.0, max(bound * 1.3, top * 1.1))
        if key == "ms":
            ax.set_yscale("log")
        ax.set_title(title, fontsize=11)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=9, loc="best")
    for ax in axes[1]:
        ax.set_xlabel("simulated time (s)")
    # Balloons still attached (the release at 2T/3), on a second axis of the altitude panel.
    ax = axes[0][0]
    twin = ax.twinx()
    twin.plot(first["t"], first["n"], color="#2ca02c", lw=1.0, ls=":", label="balloons attached")
    twin.set_ylim(0, 1.15 * max(first["n"] + [1]))
    twin.set_ylabel("balloons attached", color="#2ca02c", fontsize=9)
    twin.tick_params(axis="y", colors="#2ca02c", labelsize=8)
    lines, labels = ax.get_legend_handles_labels()
    more, more_labels = twin.get_legend_handles_labels()
    ax.legend(lines + more, labels + more_labels, fontsize=9, loc="lower center")
    # Phase names once, on the altitude panel.
    lo, hi = ax.get_ylim()
    for name, start, end in spans:
        ax.text(0.5 * (start + end), lo + 0.96 * (hi - lo), name, ha="center", va="top", fontsize=9, color="#444444")
    scene = ("scene %s, " % sys.argv[3]) if len(sys.argv) > 3 else ""
    fig.suptitle("lahaut compare: %s%d balloons; lift-off, boost along +x, a third released, coast" % (scene, balloons),
                 fontsize=13)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(sys.argv[2], dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
