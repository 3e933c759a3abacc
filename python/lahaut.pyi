# Type stubs for the `lahaut` extension module (python/src/*.cpp), copied beside the built
# module so editors and type checkers see the API; docs/python.md is the guide.
import os
from typing import Any, Sequence, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, os.PathLike[str]]
_Vec3 = Union[Sequence[float], npt.NDArray[np.floating[Any]]]
_Value = Union[bool, int, float, str, Sequence[Any], npt.NDArray[Any]]
_F32 = npt.NDArray[np.float32]

class Error(Exception):
    """Base of every error lahaut raises."""

class SceneError(Error, ValueError):
    """A scene that does not load, or a key or value it refuses; the CLI's message."""

class StateError(Error, ValueError):
    """Bytes load_state cannot take."""

class DivergedError(Error, RuntimeError):
    """The simulation diverged; the message names the part."""

def scene_names() -> list[str]:
    """The registered scene names, in the registry's order."""

def scene_keys() -> list[str]:
    """Every scene key ("dt", "balloons.count", ...), in the scene table's order."""

def backend_names() -> list[str]:
    """The backends a Simulation takes ("custom", "bullet")."""

def read_state_file(path: _Path) -> bytes:
    """A state `lahaut step --save-state` wrote, as load_state() takes it."""

def write_state_file(path: _Path, data: bytes) -> None:
    """Writes save_state() bytes as `lahaut step --load-state` reads them."""

def render(sim: Simulation, width: int = 640, height: int = 360,
           camera: str = "default") -> npt.NDArray[np.uint8]:
    """(height, width, 3) uint8: the state drawn as `lahaut render` draws it; Error without GL."""

class Scene:
    """Every parameter of a run, keyed as in a scene file."""

    def __init__(self, name: _Path) -> None:
        """A registered scene (scene_names()) or a .toml file, as --scene takes it."""
    @staticmethod
    def load(path: _Path) -> Scene:
        """A scene file: FileNotFoundError if absent, SceneError if it does not load."""
    @staticmethod
    def from_toml(text: str, source: str = "<string>") -> Scene: ...
    @property
    def name(self) -> str: ...
    def __getitem__(self, key: str) -> Any: ...
    def __setitem__(self, key: str, value: _Value) -> None:
        """Sets a key with the scene file's checks; SceneError (a ValueError) if refused."""
    def __contains__(self, key: str) -> bool: ...
    def keys(self) -> list[str]: ...
    def to_toml(self) -> str: ...
    def copy(self) -> Scene: ...
    def __copy__(self) -> Scene: ...
    def __deepcopy__(self, memo: Any) -> Scene: ...

class HouseState:
    @property
    def position(self) -> _F32:
        """(3,) view: the centre of the house's base."""
    @property
    def velocity(self) -> _F32: ...
    @property
    def orientation(self) -> _F32:
        """(4,) (x, y, z, w), always the identity (the house only translates); a new array."""
    @property
    def size(self) -> _F32: ...
    @property
    def thrust(self) -> _F32: ...

class BalloonsState:
    def __len__(self) -> int: ...
    @property
    def positions(self) -> _F32:
        """(N, 3) view."""
    @property
    def orientations(self) -> _F32:
        """(N, 4) view, (x, y, z, w)."""
    @property
    def velocities(self) -> _F32: ...
    @property
    def radii(self) -> _F32: ...
    @property
    def colors(self) -> _F32: ...
    @property
    def attached(self) -> npt.NDArray[np.bool_]: ...

class StringsState:
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> _F32:
        """(P_i, 3) view of string i."""
    @property
    def packed(self) -> _F32:
        """(M, 3) view of every string's points, one after another."""
    @property
    def offsets(self) -> npt.NDArray[np.uint32]:
        """(N + 1,) view: string i is packed[offsets[i]:offsets[i + 1]]."""
    @property
    def points(self) -> _F32:
        """(N, P, 3) view when every string has P points; Error otherwise."""

class BirdsState:
    def __len__(self) -> int: ...
    @property
    def positions(self) -> _F32: ...
    @property
    def velocities(self) -> _F32: ...
    @property
    def orientations(self) -> _F32: ...
    @property
    def flaps(self) -> _F32: ...

class Simulation:
    """One scene on one backend; the state as read-only numpy views of the current step."""

    def __init__(self, scene: Scene, backend: str = "custom", seed: int | None = None,
                 birds: int | None = None) -> None: ...
    @staticmethod
    def from_state(data: bytes) -> Simulation: ...
    def step(self, n: int = 1) -> None:
        """n fixed steps without the GIL; DivergedError when it diverges (and after)."""
    @property
    def time(self) -> float: ...
    @property
    def dt(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def backend(self) -> str: ...
    @property
    def scene(self) -> Scene: ...
    @property
    def diverged(self) -> bool: ...
    @property
    def divergence(self) -> str: ...
    @property
    def house(self) -> HouseState: ...
    @property
    def balloons(self) -> BalloonsState: ...
    @property
    def strings(self) -> StringsState: ...
    @property
    def birds(self) -> BirdsState: ...
    @property
    def curtains(self) -> list[_F32]:
        """One (rows, cols, 3) view per curtain."""
    def add_balloons(self, k: int) -> None: ...
    def release_balloons(self, k: int) -> None: ...
    @property
    def motor(self) -> tuple[float, float, float]: ...
    @motor.setter
    def motor(self, thrust: _Vec3) -> None: ...
    def set(self, key: str, value: _Value) -> None:
        """Sets a live key on the running simulation; SceneError for one that is not live."""
    def summary(self) -> dict[str, Any]:
        """The dict `lahaut step --json` prints."""
    @property
    def state_hash(self) -> str: ...
    def save_state(self) -> bytes: ...
    def load_state(self, data: bytes) -> None: ...
    def switch_backend(self, backend: str) -> None:
        """Hot swap: the flight goes on where it is on `backend`; DivergedError once diverged."""
