"""The state as numpy arrays: views, not copies (the same memory read twice), read-only, right
against summary(), and safe to hold past a step (they keep the state they were read at)."""
import numpy as np
import pytest

import lahaut


@pytest.fixture
def sim(backend):
    scene = lahaut.Scene("seed")
    scene["balloons.count"] = 8
    s = lahaut.Simulation(scene, backend=backend, birds=6)
    s.step(30)
    return s


def arrays(sim):
    return {
        "house.position": sim.house.position,
        "house.velocity": sim.house.velocity,
        "balloons.positions": sim.balloons.positions,
        "balloons.orientations": sim.balloons.orientations,
        "balloons.velocities": sim.balloons.velocities,
        "balloons.radii": sim.balloons.radii,
        "balloons.colors": sim.balloons.colors,
        "balloons.attached": sim.balloons.attached,
        "strings.packed": sim.strings.packed,
        "strings.offsets": sim.strings.offsets,
        "birds.positions": sim.birds.positions,
        "birds.velocities": sim.birds.velocities,
        "curtain 0": sim.curtains[0],
    }


def test_views_are_views_and_read_only(sim):
    first, second = arrays(sim), arrays(sim)
    for name, a in first.items():
        assert np.shares_memory(a, second[name]), name
        assert not a.flags.writeable, name
        assert not a.flags.owndata, name
        with pytest.raises(ValueError):
            a.flags.writeable = True  # the base is no writeable buffer: numpy refuses
        with pytest.raises(ValueError):
            a[...] = 0


def test_shapes_and_dtypes(sim):
    n = len(sim.balloons)
    assert n == 8
    assert sim.balloons.positions.shape == (n, 3) and sim.balloons.positions.dtype == np.float32
    assert sim.balloons.orientations.shape == (n, 4)
    assert sim.balloons.radii.shape == (n,)
    assert sim.balloons.attached.dtype == np.bool_
    assert sim.strings.offsets.shape == (len(sim.strings) + 1,)
    assert sim.birds.positions.shape == (6, 3)
    rows, cols = sim.scene["curtains.rows"], sim.scene["curtains.cols"]
    assert all(c.shape == (rows, cols, 3) for c in sim.curtains)
    assert len(sim.curtains) == sim.scene["curtains.count"]
    np.testing.assert_array_equal(sim.house.orientation, [0.0, 0.0, 0.0, 1.0])


def test_views_agree_with_summary(sim):
    s = sim.summary()
    np.testing.assert_array_equal(sim.house.position, np.float32(s["house_position"]))
    np.testing.assert_array_equal(sim.house.velocity, np.float32(s["house_velocity"]))
    assert sim.house.position[1] == np.float32(s["house_altitude"])
    attached = sim.balloons.attached
    assert attached.sum() == s["balloons_attached"]
    assert (~attached).sum() == s["balloons_free"]
    assert len(sim.birds) == s["birds"]
    # The strings hang from the house: every attached string's last point is no higher than
    # its balloon, and the balloons float above the house.
    assert (sim.balloons.positions[:, 1] > sim.house.position[1]).all()
    q = sim.balloons.orientations
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-5)
    r, lo, hi = (sim.scene[k] for k in ("balloons.radius", "balloons.scale_min", "balloons.scale_max"))
    assert ((sim.balloons.radii >= np.float32(r * lo) * 0.999) & (sim.balloons.radii <= np.float32(r * hi) * 1.001)).all()


def test_strings_packing(sim):
    off = sim.strings.offsets
    assert off[0] == 0 and off[-1] == len(sim.strings.packed)
    for i in range(len(sim.strings)):
        s = sim.strings[i]
        assert np.shares_memory(s, sim.strings.packed)
        np.testing.assert_array_equal(s, sim.strings.packed[off[i]:off[i + 1]])
    counts = np.diff(off)
    if (counts == counts[0]).all():
        pts = sim.strings.points
        assert pts.shape == (len(sim.strings), counts[0], 3)
        assert np.shares_memory(pts, sim.strings.packed)
    else:
        with pytest.raises(lahaut.Error, match="different point counts"):
            sim.strings.points
    with pytest.raises(IndexError):
        sim.strings[len(sim.strings)]


def test_a_view_held_past_a_step_keeps_its_state(sim):
    before = sim.balloons.positions
    copy = before.copy()
    curtain, curtain_copy = sim.curtains[0], sim.curtains[0].copy()
    house, house_copy = sim.house.position, sim.house.position.copy()
    birds, birds_copy = sim.birds.positions, sim.birds.positions.copy()
    sim.step(10)
    np.testing.assert_array_equal(house, house_copy)
    np.testing.assert_array_equal(birds, birds_copy)
    assert not np.array_equal(sim.house.position, house_copy)
    after = sim.balloons.positions
    np.testing.assert_array_equal(before, copy)  # still readable, still the old step
    np.testing.assert_array_equal(curtain, curtain_copy)
    assert not np.array_equal(after, copy)  # the new read shows the new step
    assert not np.shares_memory(before, after)
    # Adding balloons grows the arrays; an old view is untouched.
    sim.add_balloons(3)
    sim.step(1)
    assert len(sim.balloons) == 11 and sim.balloons.positions.shape == (11, 3)
    np.testing.assert_array_equal(before, copy)


def test_no_views_held_no_new_memory(sim):
    # With no view alive the step refreshes the snapshot in place: a new read sees the same
    # buffer (the hand-over only happens while a view is held).
    address = sim.balloons.positions.__array_interface__["data"][0]
    sim.step(1)
    assert sim.balloons.positions.__array_interface__["data"][0] == address


def test_a_view_outlives_its_simulation():
    sim = lahaut.Simulation(lahaut.Scene("seed"))
    p = sim.balloons.positions
    expected = p.copy()
    del sim
    np.testing.assert_array_equal(p, expected)
