"""lahaut.render: the current state drawn as `lahaut render` draws it, an (H, W, 3) uint8 array
where an OpenGL context can be made (here under xvfb-run, Mesa's llvmpipe), and lahaut.Error
with the CLI's one line where none can (no display)."""
import importlib.util
import os
import shutil
import subprocess
import sys

import pytest

from conftest import run_cli

pytestmark = pytest.mark.skipif(importlib.util.find_spec("_lahaut_render") is None,
                                reason="built without the renderer (LAHAUT_GUI=OFF)")

DRAW = """
import sys, numpy as np, lahaut
sim = lahaut.Simulation(lahaut.Scene("seed"))
sim.step(30)
try:
    img = lahaut.render(sim, width=160, height=90)
except lahaut.Error as e:
    print("ERROR", e)
    sys.exit(0)
assert img.shape == (90, 160, 3) and img.dtype == np.uint8, (img.shape, img.dtype)
top, bottom = img[:10].reshape(-1, 3).mean(axis=0), img[-10:].reshape(-1, 3).mean(axis=0)
print("OK", *top.round(1), *bottom.round(1), img.reshape(-1, 3).std(axis=0).max().round(1))
again = lahaut.render(sim, width=160, height=90)
print("SAME", bool((again == img).all()))
small = lahaut.render(sim, width=64, height=48)
print("SMALL", small.shape)
"""


def no_display_env():
    env = dict(os.environ)
    for k in ("DISPLAY", "WAYLAND_DISPLAY"):
        env.pop(k, None)
    return env


def python(args, env=None):
    return subprocess.run(args, capture_output=True, text=True, timeout=180, env=env)


def test_without_a_display_one_line_as_the_cli(tmp_path):
    r = python([sys.executable, "-c", DRAW], env=no_display_env())
    assert r.returncode == 0, r.stderr
    line = r.stdout.strip()
    assert line.startswith("ERROR render: cannot create an OpenGL 3.3 context"), line
    cli = subprocess.run([os.environ["LAHAUT_EXE"].replace("lahaut_headless", "lahaut"), "render", "--scene", "seed",
                          "--seconds", "0.5", "--out", str(tmp_path / "x.png")],
                         capture_output=True, text=True, env=no_display_env(), timeout=120)
    assert cli.returncode == 2
    assert line[len("ERROR render: "):] in cli.stderr


def test_under_xvfb_an_image_of_the_scene(tmp_path):
    if shutil.which("xvfb-run") is None:
        if os.environ.get("CI"):
            pytest.fail("xvfb-run is missing (CI: a skip would hide the test)")
        pytest.skip("xvfb-run is missing")
    r = python(["xvfb-run", "-a", "-f", str(tmp_path / "x.xauth"), sys.executable, "-c", DRAW])
    assert r.returncode == 0, r.stderr
    out = dict((l.split()[0], l.split()[1:]) for l in r.stdout.strip().splitlines())
    assert "OK" in out, r.stdout
    top_r, top_g, top_b, bot_r, bot_g, bot_b, spread = map(float, out["OK"])
    assert top_b > top_r  # a sky above
    assert (top_r, top_g, top_b) != (bot_r, bot_g, bot_b) and spread > 5.0  # not one colour
    assert out["SAME"] == ["True"]  # the same state, the same picture
    assert out["SMALL"] == ["(48,", "64,", "3)"]
