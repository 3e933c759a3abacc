"""Shared helpers of the lahaut module's tests: the built `lahaut` command (LAHAUT_EXE, set by
ctest) run from an argument vector, never a shell, and the scenes the tests fly."""
import json
import os
import subprocess

import pytest

import lahaut


def lahaut_exe():
    exe = os.environ.get("LAHAUT_EXE")
    if not exe:
        pytest.fail("LAHAUT_EXE is not set (ctest sets it to the built lahaut_headless)")
    return exe


def run_cli(*args):
    """`lahaut ARGS...`: (exit code, stdout, stderr)."""
    r = subprocess.run([lahaut_exe(), *map(str, args)], capture_output=True, text=True, timeout=120)
    return r.returncode, r.stdout, r.stderr


def step_json(*args):
    """`lahaut step ARGS... --json` as a dict (the run must succeed)."""
    code, out, err = run_cli("step", *args, "--json")
    assert code == 0, err
    return json.loads(out)


def seed_scene(balloons=None):
    scene = lahaut.Scene("seed")
    if balloons is not None:
        scene["balloons.count"] = balloons
    return scene


@pytest.fixture(params=lahaut.backend_names())
def backend(request):
    """Every offered backend, from the registry."""
    return request.param
