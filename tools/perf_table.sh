#!/usr/bin/env bash
# Regenerates the performance table and plot of docs/performance.md:
#   `lahaut bench` on both backends for the film scene at 10, 100, 1,000, 10,297 and 20,622
#   balloons (each count with its own lift, so that it holds the house at the film's y* = 10:
#   lift = 4 e^(10/20) / n), on the liftoff scene (20,622 balloons lifting the house off), on
#   film_flight (film carried by a steady wind, every string awake) and on stress (Pixar's 125,000
#   balloons; custom only: Bullet takes seconds a step there).
# Writes docs/perf/perf_table.csv (one row per scene and backend), docs/images/performance.png,
# and the table between the perf-table markers of docs/performance.md.
#
# Usage: tools/perf_table.sh            (STEPS=600 WARMUP=60 THREADS=1 BIG_BULLET_STEPS=120
#                                        PLAIN_STEPS=60 STRESS_STEPS=60 by default)
#        LAHAUT=path/to/lahaut STEPS=300 tools/perf_table.sh
# Run it last, on a quiet machine: it takes a few minutes (Bullet's larger runs dominate).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
LAHAUT="${LAHAUT:-$ROOT/build/perf/app/lahaut}"
STEPS="${STEPS:-600}"
WARMUP="${WARMUP:-60}"
THREADS="${THREADS:-1}"
# Bullet takes about half a second a step at 10,000 balloons and plain Bullet as much at 1,000:
# fewer measured steps for those (the medians settle well within them).
BIG_BULLET_STEPS="${BIG_BULLET_STEPS:-120}"
PLAIN_STEPS="${PLAIN_STEPS:-60}"
STRESS_STEPS="${STRESS_STEPS:-60}"
PY=/usr/bin/python3
OUT="$ROOT/docs/perf"
mkdir -p "$OUT" "$ROOT/docs/images"
[ -x "$LAHAUT" ] || { echo "no lahaut at $LAHAUT (build it: cmake --build build/perf --target lahaut)" >&2; exit 1; }

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

run() {  # run NAME SCENE BACKEND STEPS: writes NAME_BACKEND.json
  echo "bench $1 $3 ($4 steps) ..." >&2
  "$LAHAUT" bench --scene "$2" --backend "$3" --steps "$4" --warmup "$WARMUP" \
    --threads "$THREADS" --json > "$tmp/$1_$3.json" || true  # a diverged backend still reports
}

for n in 10 100 1000 10297 20622; do
  lift="$($PY -c "import math; print(repr(4 * math.exp(10 / 20) / $n))")"
  cat > "$tmp/film_$n.toml" <<TOML
extends = "$ROOT/assets/scenes/film.toml"
name = "film_$n"
description = "film with $n balloons, lift 4 e^0.5 / $n: the house held at y = 10"
[balloons]
count = $n
lift = $lift
TOML
  if [ "$n" -gt 10297 ]; then
    # The film's cloud holds about 11,000: twice the balloons fly the lift-off's larger cloud.
    printf '[canopy]\nsize = 29.6\noffset = [0.0, 14.9, 0.0]\n' >> "$tmp/film_$n.toml"
  fi
  if [ "$n" -le 1000 ]; then
    # Both backends in one run (their ratio from the same run), and plain Bullet beside them.
    run "film_$n" "$tmp/film_$n.toml" both "$STEPS"
    run "film_$n" "$tmp/film_$n.toml" bullet-plain "$PLAIN_STEPS"
  else
    run "film_$n" "$tmp/film_$n.toml" custom "$STEPS"
    run "film_$n" "$tmp/film_$n.toml" bullet "$BIG_BULLET_STEPS"
  fi
done
run liftoff liftoff custom "$STEPS"
run liftoff liftoff bullet "$BIG_BULLET_STEPS"
run film_flight film_flight custom "$STEPS"
run film_flight film_flight bullet "$BIG_BULLET_STEPS"
run stress stress custom "$STRESS_STEPS"

uname -a > "$tmp/machine.txt"
grep -m1 "model name" /proc/cpuinfo >> "$tmp/machine.txt" || true
uptime >> "$tmp/machine.txt"

"$PY" - "$tmp" "$OUT/perf_table.csv" "$ROOT/docs/images/performance.png" "$ROOT/docs/performance.md" \
  "$STEPS" "$WARMUP" "$THREADS" <<'PY'
import csv, json, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

tmp, csv_path, png_path, md_path, steps, warmup, threads = sys.argv[1:8]
named = ["liftoff", "film_flight", "stress"]  # registered scenes run as themselves
runs = [f"film_{n}" for n in (10, 100, 1000, 10297, 20622)] + named
rows = []
def runs_of(name):  # every bench of this scene: name_both.json, name_custom.json, ...
    for b in ("both", "custom", "bullet", "bullet-plain"):
        path = os.path.join(tmp, f"{name}_{b}.json")
        if os.path.exists(path) and os.path.getsize(path) > 0:
            yield json.load(open(path))

for name in runs:
    for j in runs_of(name):
        for backend, r in j["backends"].items():
            rows.append({
                "scene": name if name in named else "film",
                "balloons": r["balloons"], "backend": backend, "steps": r["measured_steps"],
                "median_ms": r["median_ms"], "mean_ms": r.get("mean_ms"), "p95_ms": r["p95_ms"], "cpu_median_ms": r["cpu_median_ms"],
                "steps_per_second": r["steps_per_second"],
                "peak_resident_mb": r["peak_resident_mb"], "world_mb": r["world_mb"],
                "max_string_stretch": r["max_string_stretch"],
                "max_penetration_ratio": r["max_penetration_ratio"],
                "diverged": r["diverged"], "state_hash": r["state_hash"],
            })
with open(csv_path, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)

def cell(scene, n, backend, key):
    for r in rows:
        if r["scene"] == scene and r["balloons"] == n and r["backend"] == backend:
            return r[key]
    return None

def num(x, d=2):
    return "-" if x is None else f"{x:,.{d}f}"

def pct(x):
    return "-" if x is None else f"{100 * x:.2f}%"

def ratio(a, b):
    return num(a / b) if (a is not None and b) else "-"

lines = ["| scene | balloons | custom ms (cpu) | custom mean | custom p95 | bullet ms (cpu) | bullet / custom "
         "| plain Bullet ms | plain / bullet | stretch custom, bullet | penetration custom, bullet "
         "| memory custom, bullet MB |",
         "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
for scene, n in [("film", 10), ("film", 100), ("film", 1000), ("film", 10297), ("film", 20622),
                 ("liftoff", 20622), ("film_flight", 10297), ("stress", 125000)]:
    c, b, p = (cell(scene, n, k, "median_ms") for k in ("custom", "bullet", "bullet-plain"))
    if c is None:
        continue
    bd = " (diverged)" if cell(scene, n, "bullet", "diverged") else ""
    lines.append(
        f"| {scene} | {n:,} | {num(c)} ({num(cell(scene, n, 'custom', 'cpu_median_ms'))}) "
        f"| {num(cell(scene, n, 'custom', 'mean_ms'))} | {num(cell(scene, n, 'custom', 'p95_ms'))} "
        f"| {num(b)} ({num(cell(scene, n, 'bullet', 'cpu_median_ms'))}){bd} | {ratio(b, c)} "
        f"| {num(p)} | {ratio(p, b)} "
        f"| {pct(cell(scene, n, 'custom', 'max_string_stretch'))}, {pct(cell(scene, n, 'bullet', 'max_string_stretch'))} "
        f"| {pct(cell(scene, n, 'custom', 'max_penetration_ratio'))}, {pct(cell(scene, n, 'bullet', 'max_penetration_ratio'))} "
        f"| {num(cell(scene, n, 'custom', 'world_mb'), 0)}, {num(cell(scene, n, 'bullet', 'world_mb'), 0)} |")
machine = open(os.path.join(tmp, "machine.txt")).read().strip().splitlines()
lines.append("")
steps_of = lambda backend, big: next((r["steps"] for r in rows if r["backend"] == backend
                                     and (r["balloons"] > 1000) == big), "-")
lines.append(f"Medians of `lahaut bench`, wall time (in brackets: CPU time of the stepping thread, "
             f"which a loaded machine inflates less; custom mean: the mean of the same steps, which counts "
             f"what falls on a few of them, as the rolling string measure does on one in four), "
             f"after {warmup} steps of warm-up; dt = 1/60, "
             f"{threads} thread(s). Measured steps: custom {steps}; Bullet {steps_of('bullet', False)} "
             f"up to 1,000 balloons (in the same run as custom), {steps_of('bullet', True)} above; "
             f"plain Bullet {steps_of('bullet-plain', False)}. Penetration is of the smaller radius; "
             "memory is what the world added to the process's resident set. "
             f"Machine: {machine[1].split(':')[-1].strip() if len(machine) > 1 else 'this one'}, "
             f"load average when it ran: {machine[-1].split('load average:')[-1].strip()}.")
table = "\n".join(lines)
print(table)

md = open(md_path).read()
start, end = "<!-- perf-table:start -->", "<!-- perf-table:end -->"
if start in md and end in md:
    a, b = md.index(start) + len(start), md.index(end)
    md = md[:a] + "\n" + table + "\n" + md[b:]
    open(md_path, "w").write(md)

fig, ax = plt.subplots(figsize=(7, 4.5))
for backend, style in (("custom", "o-"), ("bullet", "s--"), ("bullet-plain", "x:")):
    pts = sorted((r["balloons"], r["median_ms"]) for r in rows if r["scene"] == "film" and r["backend"] == backend)
    if pts:
        ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=f"{backend}, film (median)")
    for scene, marker in (("liftoff", "^"), ("film_flight", ">"), ("stress", "D")):
        lo = [r for r in rows if r["scene"] == scene and r["backend"] == backend]
        if lo:
            ax.plot([lo[0]["balloons"]], [lo[0]["median_ms"]], marker, fillstyle="full" if backend == "custom" else "none",
                    markersize=9, label=f"{backend}, {scene}")
ax.axhline(8.0, color="grey", lw=0.8, ls=":")
ax.text(12, 8.4, "8 ms: the film goal", color="grey", fontsize=8)
ax.axhline(16.7, color="grey", lw=0.8, ls=":")
ax.text(12, 17.5, "16.7 ms: the lift-off goal", color="grey", fontsize=8)
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("balloons")
ax.set_ylabel("ms per step (dt = 1/60)")
ax.set_title("Lahaut: one step of the film scene against balloon count")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(png_path, dpi=120)
PY
echo "wrote $OUT/perf_table.csv, docs/images/performance.png, docs/performance.md's table" >&2
