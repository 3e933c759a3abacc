"""The files a scene names that shape its physics (a house mesh, a canopy shape) are read by
Python's Simulation as `lahaut step` reads them: the same collider, anchor and flight, the fit's
notices as UserWarnings, a file that does not load a SceneError."""
import warnings

import pytest

import lahaut
from conftest import step_json

# A closed box house, 2 wide, 1 tall, 1.5 deep, with a tower at one corner and no part named
# chimney: the strings go to its highest point (the tower's top), with a notice.
BOX_HOUSE = """\
v -1 0 -0.75
v 1 0 -0.75
v 1 0 0.75
v -1 0 0.75
v -1 1 -0.75
v 1 1 -0.75
v 1 1 0.75
v -1 1 0.75
v 0.5 1 0.25
v 0.9 1 0.25
v 0.9 1 0.65
v 0.5 1 0.65
v 0.5 1.6 0.25
v 0.9 1.6 0.25
v 0.9 1.6 0.65
v 0.5 1.6 0.65
o walls
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
o tower
f 13 14 15
f 13 15 16
f 9 10 14
f 9 14 13
f 10 11 15
f 10 15 14
f 11 12 16
f 11 16 15
f 12 9 13
f 12 13 16
"""


def house_scene(tmp_path):
    mesh = tmp_path / "box_house.obj"
    mesh.write_text(BOX_HOUSE)
    toml = tmp_path / "box_house.toml"
    toml.write_text('extends = "up"\n[balloons]\ncount = 40\n[meshes]\nhouse = "box_house.obj"\n')
    return toml


def test_a_house_mesh_flies_as_the_cli_flies_it(tmp_path, backend):
    toml = house_scene(tmp_path)
    cli = step_json("--scene", toml, "--backend", backend, "--seconds", 1)
    with pytest.warns(UserWarning, match="chimney"):
        sim = lahaut.Simulation(lahaut.Scene.load(toml), backend=backend)
    ours = sim.summary()
    # Fitted: the mesh's 2 x 1.5 footprint scaled uniformly into the scene's house box, so the
    # collider's top and the anchor (the tower's top, 1.6 up in the mesh) are 1.6 scales up.
    width, _, depth = lahaut.Scene.load(toml)["house.size"]
    scale = min(width / 2.0, depth / 1.5)
    lo, hi = ours["house_bounds"]
    assert hi[1] - lo[1] == pytest.approx(1.6 * scale, rel=1e-6)
    assert ours["house_anchor"][1] - lo[1] == pytest.approx(1.6 * scale, rel=1e-6)
    sim.step(60)
    after = sim.summary()
    assert after["house_bounds"] == cli["house_bounds"]
    assert after["house_anchor"] == cli["house_anchor"]
    assert sim.state_hash == cli["state_hash"]


def test_the_fitted_scene_is_not_fitted_twice(tmp_path):
    with pytest.warns(UserWarning):
        first = lahaut.Simulation(lahaut.Scene.load(house_scene(tmp_path)))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # already fitted: no fit, so no notice
        again = lahaut.Simulation(first.scene)
    assert again.summary()["house_anchor"] == first.summary()["house_anchor"]
    first.step(30)
    again.step(30)
    assert again.state_hash == first.state_hash


def test_a_canopy_shape_is_read(tmp_path):
    scene = lahaut.Scene("up")
    scene["balloons.count"] = 60
    scene["canopy.shape"] = "ellipsoid.obj"  # a shipped shape
    scene["canopy.size"] = 8.0
    sim = lahaut.Simulation(scene)
    # The balloons start inside the shape, centred 12 above the anchor: none near the anchor.
    anchor_y = sim.summary()["house_anchor"][1]
    assert sim.balloons.positions[:, 1].min() > anchor_y + 12.0 - 8.0 / 2 - 1.0


def test_a_builtin_canopy_shape_needs_no_file():
    # A name without a file extension is a built-in shape: the physics builds it, no file is read,
    # and it is the shipped OBJ's mesh (the same layout as naming ellipsoid.obj).
    sims = []
    for shape in ("ellipsoid", "ellipsoid.obj"):
        scene = lahaut.Scene("up")
        scene["balloons.count"] = 60
        scene["canopy.shape"] = shape
        scene["canopy.size"] = 8.0
        sims.append(lahaut.Simulation(scene))
    anchor_y = sims[0].summary()["house_anchor"][1]
    assert sims[0].balloons.positions[:, 1].min() > anchor_y + 12.0 - 8.0 / 2 - 1.0
    # The OBJ holds the same corners to 6 decimals: the same canopy, to within a spot or two.
    a, b = sims[0].balloons.positions, sims[1].balloons.positions
    assert abs(a.mean(axis=0) - b.mean(axis=0)).max() < 0.05
    assert abs(a.min(axis=0) - b.min(axis=0)).max() < 0.2 and abs(a.max(axis=0) - b.max(axis=0)).max() < 0.2


def test_a_house_mesh_that_does_not_load_is_a_scene_error(tmp_path):
    scene = lahaut.Scene("up")
    scene["meshes.house"] = str(tmp_path / "missing.obj")
    with pytest.raises(lahaut.SceneError, match="missing.obj"):
        lahaut.Simulation(scene)
