#!/usr/bin/env python3
"""Generates every committed mesh and texture under assets/ from code (no downloads).

    /usr/bin/python3 tools/gen_assets.py [--only house pipe balloon bird textures sky]

Standard library only, fixed seeds: two runs write byte-identical files. The
builders live in tools/assetgen/; docs/assets.md describes each asset and frame.
Previews (not committed): python3 -B tools/assetgen/preview.py --help.
"""
import argparse
import os
import sys
import time

sys.dont_write_bytecode = True  # keep __pycache__ out of the source tree
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from assetgen import house, props, sky, textures  # noqa: E402

ROOT = os.path.dirname(HERE)
MESHES = os.path.join(ROOT, "assets", "meshes")
TEXTURES = os.path.join(ROOT, "assets", "textures")

JOBS = [
    ("house", lambda: house.generate(MESHES)),
    ("pipe", lambda: props.pipe(MESHES)),
    ("balloon", lambda: props.balloon(MESHES)),
    ("bird", lambda: props.bird(MESHES)),
    ("textures", lambda: textures.generate(TEXTURES)),
    ("sky", lambda: sky.generate(TEXTURES)),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="*", choices=[j[0] for j in JOBS], help="run only these builders")
    args = ap.parse_args()
    os.makedirs(MESHES, exist_ok=True)
    os.makedirs(TEXTURES, exist_ok=True)
    for name, job in JOBS:
        if args.only and name not in args.only:
            continue
        t0 = time.time()
        res = job()
        print("%-9s %5.1fs  %s" % (name, time.time() - t0, res))


if __name__ == "__main__":
    main()
