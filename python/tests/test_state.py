"""Saved states: a save in Python restored into a new Simulation continues bit for bit (the same
hash after the same further steps), and the files interoperate with `lahaut step --save-state`
and `--load-state`."""
import pytest

import lahaut
from conftest import run_cli, seed_scene, step_json


def flown(backend):
    scene = seed_scene(6)
    sim = lahaut.Simulation(scene, backend=backend, seed=11, birds=4)
    sim.step(40)
    sim.motor = (0.5, 0.0, 0.0)  # queued controls are in the state too
    sim.release_balloons(1)
    return sim


def test_restored_into_a_new_simulation_continues_the_same(backend):
    sim = flown(backend)
    saved = sim.save_state()
    assert isinstance(saved, bytes)
    other = lahaut.Simulation(lahaut.Scene("balloon"), backend=backend)  # a different scene: replaced
    other.load_state(saved)
    again = lahaut.Simulation.from_state(saved)
    for s in (other, again):
        assert s.steps == 40 and s.backend == backend and s.state_hash == sim.state_hash
    sim.step(50)
    other.step(50)
    again.step(50)
    assert other.state_hash == again.state_hash == sim.state_hash
    assert other.summary()["balloons_attached"] == sim.summary()["balloons_attached"] == 5


def test_the_state_carries_the_backend():
    sim = flown("bullet")
    other = lahaut.Simulation(seed_scene(), backend="custom")
    other.load_state(sim.save_state())
    assert other.backend == "bullet"


def test_bad_bytes_leave_the_simulation_as_it_was():
    sim = flown("custom")
    saved = sim.save_state()
    h = sim.state_hash
    for bad in (b"", saved[:-7], b"LHSM" + saved[4:20]):
        with pytest.raises(lahaut.StateError):
            sim.load_state(bad)
        assert sim.state_hash == h
    sim.step(3)


def test_state_files_go_both_ways_with_the_cli(tmp_path, backend):
    # Python saves, `lahaut step --load-state` continues: the same hash as Python continuing.
    sim = flown(backend)
    path = tmp_path / "python.state"
    lahaut.write_state_file(path, sim.save_state())
    cli = step_json("--load-state", path, "--seconds", 0.5)
    sim.step(30)
    assert cli["state_hash"] == sim.state_hash
    # The CLI saves, Python continues.
    cli_path = tmp_path / "cli.state"
    code, _, err = run_cli("step", "--scene", "seed", "--backend", backend, "--seconds", 0.5,
                           "--save-state", cli_path)
    assert code == 0, err
    resumed = lahaut.Simulation.from_state(lahaut.read_state_file(cli_path))
    resumed.step(30)
    assert resumed.state_hash == step_json("--load-state", cli_path, "--seconds", 0.5)["state_hash"]


def test_a_file_that_is_no_state(tmp_path):
    path = tmp_path / "x.state"
    path.write_text("hello")
    with pytest.raises(lahaut.SceneError) as e:
        lahaut.read_state_file(path)
    _, _, err = run_cli("step", "--load-state", path)
    assert err.strip() == "lahaut: " + str(e.value)


def test_a_scene_pickles_whole():
    import pickle

    scene = lahaut.Scene("film")
    scene["balloons.count"] = 40
    scene["air.wind"] = (0.5, 0.0, -0.25)
    back = pickle.loads(pickle.dumps(scene))
    assert back == scene and back.name == "film" and back.to_toml() == scene.to_toml()
    a, b = lahaut.Simulation(scene), lahaut.Simulation(back)
    a.step(5)
    b.step(5)
    assert a.state_hash == b.state_hash
