#!/usr/bin/env python3
"""The balloon-count sweep of docs/robustness.md: every registered scene on both backends at
each count, flown a few seconds with `lahaut step --json`, classed as

  sound      exit 0, within the accuracy bounds (overlap under 5% of a radius, stretch under 2%)
  diverged   exit 3, the backend's report (energy with no source, deep overlaps, ...)
  refused    exit 2, one line (a memory need above the cap, a count that cannot be laid out)
  OUTSIDE    exit 0 but past the bounds: said in the summary, still a failure of the sweep
  FAILED     anything else (a crash, a signal, no JSON)

and, where both backends fly a scene at a count, whether their house altitudes agree within 5%
(of the larger altitude, or of a house height of 1 where both are near the ground).

  tools/count_sweep.py [--lahaut build/release/app/lahaut] [--counts 1,10,100,1000]
                       [--scenes all] [--backends custom,bullet] [--seconds 3] [--jobs 2]
                       [--max-memory 4G] [--markdown FILE] [--json FILE]

It exits 1 when any run is OUTSIDE or FAILED or any pair disagrees, so it doubles as a test
(tests/app/CMakeLists.txt registers the small counts). The lahaut binary is run without a
shell; nothing here is passed through one.
"""
import argparse
import concurrent.futures
import json
import subprocess
import sys

ALTITUDE_AGREEMENT = 0.05
HOUSE_SIZE = 1.0


def registered_scenes(lahaut):
    # The registry's names, as the error for an unknown scene lists them.
    out = subprocess.run([lahaut, "step", "--scene", "?", "--seconds", "0"], capture_output=True, text=True)
    line = out.stderr.strip().splitlines()[-1]
    names = line.split("known:")[-1].split(";")[0] if "known:" in line else ""
    scenes = [n.strip() for n in names.split(",") if n.strip()]
    if not scenes:
        sys.exit(f"count_sweep: could not read the registered scenes from: {line}")
    return scenes


def fly(lahaut, scene, backend, count, seconds, max_memory):
    args = [lahaut, "step", "--scene", scene, "--backend", backend, "--balloons", str(count),
            "--seconds", str(seconds), "--max-memory", max_memory, "--json"]
    out = subprocess.run(args, capture_output=True, text=True)
    row = {"scene": scene, "backend": backend, "balloons": count, "exit": out.returncode}
    err = out.stderr.strip().splitlines()
    row["line"] = err[-1] if err else ""
    try:
        j = json.loads(out.stdout) if out.stdout.strip() else None
    except json.JSONDecodeError:
        j = None
    if j is not None:
        for k in ("house_altitude", "max_penetration_ratio", "max_string_stretch", "kinetic_energy",
                  "within_bounds", "diverged", "divergence", "wall_ms_per_step"):
            row[k] = j.get(k)
    if out.returncode == 0 and j is not None:
        row["class"] = "sound" if j["within_bounds"] else "OUTSIDE"
    elif out.returncode == 3 and j is not None and j.get("diverged"):
        row["class"] = "diverged"
        row["line"] = j.get("divergence", row["line"])
    elif out.returncode == 2 and len(err) == 1:
        row["class"] = "refused"
    else:
        row["class"] = "FAILED"
    return row


def agreement(rows):
    """(scene, count) -> (custom altitude, bullet altitude, agree) where both flew soundly."""
    by = {}
    for r in rows:
        if r["class"] == "sound":
            by.setdefault((r["scene"], r["balloons"]), {})[r["backend"]] = r["house_altitude"]
    out = {}
    for key, alt in by.items():
        if "custom" in alt and "bullet" in alt:
            a, b = alt["custom"], alt["bullet"]
            scale = max(abs(a), abs(b), HOUSE_SIZE)
            out[key] = (a, b, abs(a - b) <= ALTITUDE_AGREEMENT * scale)
    return out


def markdown(rows, agree, seconds):
    lines = [f"| scene | balloons | backend | result | overlap | stretch | house y | kinetic energy | ms/step | agree (5%) |",
             "|---|---:|---|---|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        key = (r["scene"], r["balloons"])
        ag = ""
        if key in agree:
            ag = "yes" if agree[key][2] else "**NO**"
        if r["class"] in ("sound", "OUTSIDE"):
            cells = [f"{100 * r['max_penetration_ratio']:.1f}%", f"{100 * r['max_string_stretch']:.2f}%",
                     f"{r['house_altitude']:.2f}", f"{r['kinetic_energy']:.4g}", f"{r['wall_ms_per_step']:.3g}"]
            result = r["class"] if r["class"] == "sound" else "**outside the bounds**"
        else:
            cells = ["", "", "", "", ""]
            # The report without the parameters' tail (after the ';'): the part, what, when.
            result = f"{r['class']}: {r['line'].split(';')[0]}".replace("|", "/")
        lines.append(f"| {r['scene']} | {r['balloons']:,} | {r['backend']} | {result} | " + " | ".join(cells) + f" | {ag} |")
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description="fly every scene x backend x balloon count and class each run")
    p.add_argument("--lahaut", default="build/release/app/lahaut")
    p.add_argument("--counts", default="1,10,100,1000")
    p.add_argument("--scenes", default="all")
    p.add_argument("--backends", default="custom,bullet")
    p.add_argument("--seconds", type=float, default=3.0)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--max-memory", default="4G")
    p.add_argument("--markdown")
    p.add_argument("--json")
    a = p.parse_args()
    scenes = registered_scenes(a.lahaut) if a.scenes == "all" else a.scenes.split(",")
    counts = [int(c) for c in a.counts.split(",")]
    runs = [(s, b, n) for s in scenes for n in counts for b in a.backends.split(",")]
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        rows = list(pool.map(lambda r: fly(a.lahaut, *r, a.seconds, a.max_memory), runs))
    agree = agreement(rows)
    table = markdown(rows, agree, a.seconds)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(table)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    sys.stdout.write(table)
    bad = [r for r in rows if r["class"] in ("OUTSIDE", "FAILED")]
    disagree = [k for k, v in agree.items() if not v[2]]
    for r in bad:
        print(f"count_sweep: {r['scene']} at {r['balloons']} on {r['backend']}: {r['class']} "
              f"(exit {r['exit']}) {r['line']}", file=sys.stderr)
    for s, n in disagree:
        c, b, _ = agree[(s, n)]
        print(f"count_sweep: {s} at {n}: house altitudes disagree, custom {c:.3f}, bullet {b:.3f}", file=sys.stderr)
    return 1 if bad or disagree else 0


if __name__ == "__main__":
    sys.exit(main())
