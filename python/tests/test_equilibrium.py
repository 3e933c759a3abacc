"""The seed's equilibria through Python, on every backend: the house settles where the
balloons' lift n e^(-y/10) balances its weight (4 balloons' worth), y = 10 ln(n/4). Flown for
60 s as the C++ equilibrium tests fly (tests/physics/bullet_equilibrium_test.cpp), with their
tolerances: on the ground within 0.02 for n = 4, within 10% of the altitude above."""
import math

import pytest

import lahaut
from conftest import seed_scene

SECONDS = 60.0


def settle(backend, n):
    sim = lahaut.Simulation(seed_scene(n), backend=backend)
    sim.step(round(SECONDS / sim.dt))
    return sim


def test_four_balloons_stay_on_the_ground(backend):
    sim = settle(backend, 4)
    assert sim.house.position[1] == pytest.approx(0.0, abs=0.02)
    assert not sim.diverged


@pytest.mark.parametrize("n", [5, 10])
def test_more_balloons_settle_at_ten_ln_n_over_four(backend, n):
    expected = 10.0 * math.log(n / 4.0)
    sim = settle(backend, n)
    assert sim.house.position[1] == pytest.approx(expected, rel=0.1)
    assert sim.summary()["balloons_attached"] == n
    assert not sim.diverged
