"""Python and `lahaut step` run the same core: for the same scene, seed and steps they give the
same state hash and the same summary (its wall-clock figures aside)."""
import pytest

import lahaut
from conftest import step_json

WALL_KEYS = {"wall_ms_per_step", "wall_ms_p95"}  # timings: never equal between two runs


@pytest.mark.parametrize("scene,seed,seconds", [("seed", 7, 3.0), ("balloon", 3, 1.0)])
def test_same_hash_and_summary_as_lahaut_step(backend, scene, seed, seconds):
    cli = step_json("--scene", scene, "--backend", backend, "--seed", seed, "--seconds", seconds)
    sim = lahaut.Simulation(lahaut.Scene(scene), backend=backend, seed=seed)
    sim.step(round(seconds / sim.dt))
    assert sim.state_hash == cli["state_hash"]
    ours = sim.summary()
    assert ours.keys() == cli.keys()
    assert {k: v for k, v in ours.items() if k not in WALL_KEYS} == {
        k: v for k, v in cli.items() if k not in WALL_KEYS
    }


def test_birds_override_as_the_cli_does(backend):
    cli = step_json("--scene", "seed", "--backend", backend, "--birds", 12, "--seconds", 1)
    sim = lahaut.Simulation(lahaut.Scene("seed"), backend=backend, birds=12)
    sim.step(60)
    assert sim.state_hash == cli["state_hash"]
    assert sim.summary()["birds"] == cli["birds"] == 12 == len(sim.birds)


def test_a_different_seed_gives_a_different_hash(backend):
    a = lahaut.Simulation(lahaut.Scene("balloon"), backend=backend, seed=1)
    b = lahaut.Simulation(lahaut.Scene("balloon"), backend=backend, seed=2)
    a.step(30)
    b.step(30)
    assert a.state_hash != b.state_hash


def test_scene_names_are_the_registry(tmp_path):
    names = lahaut.scene_names()
    assert "seed" in names and "film" in names
    # The CLI knows the same names: an unknown one lists them.
    from conftest import run_cli

    code, _, err = run_cli("step", "--scene", "no-such-scene", "--seconds", 0)
    assert code == 2
    for n in names:
        assert n in err
