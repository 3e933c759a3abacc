"""Errors are exceptions with the CLI's one line: a bad key or value (lahaut.SceneError, a
ValueError), a missing or broken file (FileNotFoundError, lahaut.SceneError), a divergence
(lahaut.DivergedError naming the part), bad state bytes (lahaut.StateError). Bad arguments
(wrong types and shapes, negative counts, NaN) and calls after a divergence raise with one line:
never a crash, never a silent coercion."""
import math

import numpy as np
import pytest

import lahaut
from conftest import run_cli, seed_scene


def cli_error(tmp_path, toml_text):
    """The reason `lahaut step` gives for a scene file: its stderr line after 'FILE:LINE: '."""
    f = tmp_path / "bad.toml"
    f.write_text(toml_text)
    code, _, err = run_cli("step", "--scene", f, "--seconds", 0)
    assert code == 2, err
    assert err.count("\n") == 1, err
    return err.strip()


def reason(message):
    """A message without its location ('scene seed: ', 'bad.toml:3: ')."""
    return message.split(": ", 1)[1]


@pytest.mark.parametrize(
    "key,value,toml",
    [
        ("balloons.cuont", 3, "[balloons]\ncuont = 3\n"),
        ("balloons.count", 1.5, "[balloons]\ncount = 1.5\n"),
        ("balloons.count", 3.0, "[balloons]\ncount = 3.0\n"),
        ("balloons.count", "ten", "[balloons]\ncount = \"ten\"\n"),
        ("balloons.count", -1, "[balloons]\ncount = -1\n"),
        ("dt", math.nan, "dt = nan\n"),
        ("dt", 0.0, "dt = 0.0\n"),
        ("house.mass", [1.0, 2.0], "[house]\nmass = [1.0, 2.0]\n"),
        ("air.wind", [1.0, 2.0], "[air]\nwind = [1.0, 2.0]\n"),
        ("air.wind", np.zeros((2, 3)), "[air]\nwind = [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]\n"),
        ("balloons.colors", ["#zzzzzz"], "[balloons]\ncolors = [\"#zzzzzz\"]\n"),
        ("strings.length_profile", "wavy", "[strings]\nlength_profile = \"wavy\"\n"),
        ("seed", -5, "seed = -5\n"),
    ],
)
def test_a_bad_key_or_value_says_what_the_scene_file_says(tmp_path, key, value, toml):
    scene = seed_scene()
    before = scene.to_toml()
    with pytest.raises(ValueError) as e:
        scene[key] = value
    assert isinstance(e.value, lahaut.SceneError)
    message = str(e.value)
    assert "\n" not in message
    assert message.startswith("scene seed: ")
    assert cli_error(tmp_path, "extends = \"seed\"\n" + toml).endswith(reason(message))
    assert scene.to_toml() == before  # refused: the scene is as it was


def test_values_are_not_coerced():
    scene = seed_scene()
    with pytest.raises(lahaut.SceneError):
        scene["strings.sleep_speed"] = True  # a bool is no number
    with pytest.raises(lahaut.SceneError):
        scene["balloons.count"] = None
    scene["balloons.count"] = np.int64(7)  # numpy integers are integers
    assert scene["balloons.count"] == 7
    scene["house.mass"] = np.float32(2.5)
    assert scene["house.mass"] == 2.5
    scene["seed"] = 2**64 - 1  # beyond TOML's integers, as a scene file's decimal string
    assert scene["seed"] == 2**64 - 1
    with pytest.raises(lahaut.SceneError):
        scene["seed"] = 2**64


def test_a_missing_file_is_file_not_found(tmp_path):
    path = tmp_path / "none.toml"
    with pytest.raises(FileNotFoundError) as e:
        lahaut.Scene.load(path)
    _, _, err = run_cli("step", "--scene", path, "--seconds", 0)
    assert err.strip() == "lahaut: " + str(e.value)
    with pytest.raises(FileNotFoundError):
        lahaut.Scene(str(path))


def test_a_broken_file_is_a_scene_error(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text("extends = \"seed\"\n[balloons\ncount = 3\n")
    with pytest.raises(lahaut.SceneError) as e:
        lahaut.Scene.load(path)
    _, _, err = run_cli("step", "--scene", path, "--seconds", 0)
    assert err.strip() == "lahaut: " + str(e.value)


def test_an_unknown_scene_name(tmp_path):
    with pytest.raises(lahaut.SceneError) as e:
        lahaut.Scene("upp")
    _, _, err = run_cli("step", "--scene", "upp", "--seconds", 0)
    assert err.strip() == "lahaut: " + str(e.value)
    assert "did you mean 'up'" in str(e.value)


def diverging_scene():
    scene = seed_scene()
    scene["curtains.stiffness"] = 1e6  # far too stiff for dt: the curtain blows up in a few steps
    scene["curtains.max_substep"] = 0.05
    return scene


def test_divergence_raises_with_the_cli_message(tmp_path):
    sim = lahaut.Simulation(diverging_scene(), backend="custom")
    with pytest.raises(lahaut.DivergedError) as e:
        sim.step(600)
    assert isinstance(e.value, RuntimeError)
    assert "curtain" in str(e.value)
    assert sim.diverged and sim.steps < 600
    path = tmp_path / "diverge.toml"
    path.write_text(diverging_scene().to_toml())
    code, _, err = run_cli("step", "--scene", path, "--backend", "custom", "--seconds", 10)
    assert code == 3
    assert err.strip() == "lahaut step: " + str(e.value)
    # Every call that would act on the diverged world raises the same; reading still works.
    for call in (lambda: sim.step(), lambda: sim.add_balloons(1), lambda: sim.release_balloons(1),
                 lambda: setattr(sim, "motor", (1, 0, 0)), lambda: sim.set("air.wind", (1, 0, 0))):
        with pytest.raises(lahaut.DivergedError, match="curtain"):
            call()
    assert sim.summary()["diverged"]
    assert sim.house.position.shape == (3,)


def test_divergence_goes_back_with_load_state():
    sim = lahaut.Simulation(seed_scene(), backend="custom")
    saved = sim.save_state()
    sim.set("curtains.stiffness", 1e6)
    with pytest.raises(lahaut.DivergedError):
        sim.step(60)
    sim.load_state(saved)
    assert not sim.diverged
    sim.step(5)


@pytest.mark.parametrize(
    "call,kind,text",
    [
        (lambda s: s.step("3"), TypeError, "step: n must be an integer, got str"),
        (lambda s: s.step(2.0), TypeError, "step: n must be an integer, got float"),
        (lambda s: s.step(True), TypeError, "step: n must be an integer, got bool"),
        (lambda s: s.step(-1), ValueError, "step: n must be >= 0, got -1"),
        (lambda s: s.add_balloons(-2), ValueError, "add_balloons: k must be in [0, 100000000], got -2"),
        (lambda s: s.release_balloons(1.5), TypeError, "release_balloons: k must be an integer, got float"),
        (lambda s: setattr(s, "motor", (1.0, 2.0)), ValueError, "motor must be (x, y, z), three finite numbers, got 2 elements"),
        (lambda s: setattr(s, "motor", np.zeros((4, 3))), ValueError, "got 4 elements"),
        (lambda s: setattr(s, "motor", (1.0, math.nan, 0.0)), ValueError, "got nan"),
        (lambda s: setattr(s, "motor", "up"), TypeError, "motor must be (x, y, z), three finite numbers, got str"),
        (lambda s: setattr(s, "motor", ("1", 0, 0)), TypeError, "got a str"),
        (lambda s: s.set("balloons.count", 3), lahaut.SceneError, "'balloons.count' is not a live key"),
        (lambda s: s.set("air.wind", "east"), lahaut.SceneError, "'air.wind' must be an array of 3 numbers, got string"),
        (lambda s: s.load_state(b"not a state"), lahaut.StateError, ""),
        (lambda s: s.load_state("text"), TypeError, "load_state: data must be bytes (from save_state), got str"),
        (lambda s: lahaut.Simulation(lahaut.Scene("seed"), backend="bulet"), ValueError,
         "Simulation: unknown backend 'bulet' (expected one of custom, bullet)"),
        (lambda s: lahaut.Simulation(lahaut.Scene("seed"), seed=-1), lahaut.SceneError, "'seed' must be >= 0, got -1"),
        (lambda s: lahaut.Simulation(lahaut.Scene("seed"), birds=-3), lahaut.SceneError, "'birds.count'"),
        (lambda s: lahaut.Simulation("seed"), TypeError, ""),
    ],
)
def test_bad_arguments_raise_one_line(call, kind, text):
    sim = lahaut.Simulation(seed_scene(), backend="custom")
    hash_before = sim.state_hash
    with pytest.raises(kind) as e:
        call(sim)
    assert text in str(e.value)
    if kind is not TypeError or text:
        assert "\n" not in str(e.value)
    assert sim.state_hash == hash_before and sim.motor == (0.0, 0.0, 0.0)
    sim.step(2)  # still usable


def test_a_live_key_acts_without_a_rebuild():
    sim = lahaut.Simulation(seed_scene(), backend="custom")
    sim.step(10)
    sim.set("air.wind", (2.0, 0.0, 0.0))
    assert sim.scene["air.wind"] == (2.0, 0.0, 0.0)
    assert sim.steps == 10
    sim.step(60)
    assert sim.house.position[0] > 0.0  # blown along +x


def test_motor_is_capped_at_thrust_max():
    sim = lahaut.Simulation(seed_scene(), backend="custom")
    cap = sim.scene["thrust.max"]
    sim.motor = (10 * cap, 0, 0)
    assert sim.motor[0] == pytest.approx(cap)


def test_step_releases_the_gil_and_a_second_caller_is_refused():
    import threading

    sim = lahaut.Simulation(seed_scene(), backend="custom")
    t = threading.Thread(target=sim.step, args=(3600,))
    refused, spins = 0, 0
    t.start()
    while t.is_alive():  # this thread runs while the other steps: the GIL is released
        spins += 1
        try:
            sim.summary()
        except lahaut.Error as e:
            assert str(e) == "summary: the simulation is stepping in another thread"
            refused += 1
    t.join()
    assert spins > 1 and refused > 0
    assert sim.steps == 3600
