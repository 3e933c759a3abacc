"""The hot swap from Python: Simulation.switch_backend(name) carries the flight over (the house,
the balloons, the strings, the flock, the time and steps), nothing moves by more than 1% of a
balloon's radius at the switch, and the house goes on climbing; a diverged simulation refuses
with lahaut.DivergedError (one line) and an unknown name with ValueError, changing nothing."""
import numpy as np
import pytest

import lahaut


def climbing():
    scene = lahaut.Scene("up")
    # A house as much lighter as the canopy (the tethers lift it): the same climb as up's.
    scene["house.mass"] = scene["house.mass"] * 60 / scene["balloons.count"]
    scene["house.drag"] = scene["house.drag"] * 60 / scene["balloons.count"]
    scene["balloons.count"] = 60
    return scene


def test_the_flight_goes_on_where_it_was(backend):
    sim = lahaut.Simulation(climbing(), backend=backend, birds=5)
    sim.step(90)
    house = sim.house.position.copy()
    balloons = sim.balloons.positions.copy()
    strings = sim.strings.packed.copy()
    birds = sim.birds.positions.copy()
    radius = float(sim.balloons.radii.min())
    time, steps = sim.time, sim.steps
    other = [b for b in lahaut.backend_names() if b != backend][0]
    sim.switch_backend(other)
    assert sim.backend == other and sim.steps == steps and sim.time == time
    assert np.abs(sim.house.position - house).max() <= 0.01 * radius
    assert np.abs(sim.balloons.positions - balloons).max() <= 0.01 * radius
    assert np.array_equal(sim.birds.positions, birds)  # the flock is not started again
    if sim.strings.packed.shape == strings.shape:  # (a sleeping custom string is drawn with 2 points)
        assert np.abs(sim.strings.packed - strings).max() <= 0.01 * radius
    sim.step(60)
    assert sim.steps == steps + 60
    assert sim.house.position[1] > house[1]


def test_a_diverged_simulation_refuses_to_switch(backend):
    scene = lahaut.Scene("seed")
    sim = lahaut.Simulation(scene, backend=backend)
    sim.set("balloons.lift", 1e6)  # every balloon shot off at once
    with pytest.raises(lahaut.DivergedError):
        sim.step(60)
    other = [b for b in lahaut.backend_names() if b != backend][0]
    with pytest.raises(lahaut.DivergedError) as e:
        sim.switch_backend(other)
    assert "\n" not in str(e.value) and "diverged" in str(e.value)
    assert sim.backend == backend and sim.diverged


def test_an_unknown_backend_is_a_value_error():
    sim = lahaut.Simulation(lahaut.Scene("seed"), backend="custom")
    with pytest.raises(ValueError, match="unknown backend 'nope'"):
        sim.switch_backend("nope")
    with pytest.raises(TypeError):
        sim.switch_backend(3)
    assert sim.backend == "custom"
