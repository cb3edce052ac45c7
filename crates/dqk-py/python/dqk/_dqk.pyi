"""Type stubs of the extension module `dqk._dqk` (re-exported by `dqk`)."""

from os import PathLike
from typing import Literal, Mapping, Optional, Sequence, TypedDict, Union, overload

from typing_extensions import Unpack

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Form = Literal["matrix", "ur", "quaternion"]

class DqkError(ValueError):
    """An input dqk refused; the message names the input and what is wrong."""

def built_in_names() -> list[str]:
    """The names `Robot(name)` accepts besides a URDF path."""

class Solutions:
    """IK answers, one row per solution; `pose_index` says which pose a row solves."""

    @property
    def joints(self) -> npt.NDArray[np.float64]:
        """(M, dof) joint vectors."""
    @property
    def pose_index(self) -> npt.NDArray[np.int64]:
        """(M,) the pose each row solves (0 for a single pose)."""
    @property
    def branch(self) -> npt.NDArray[np.int8]:
        """(M, 3) signs [shoulder, wrist, elbow], ±1; 0 without branches (numerical solver)."""
    @property
    def singular(self) -> npt.NDArray[np.bool_]:
        """(M, 3) singularity flags [shoulder, wrist, elbow]."""
    @property
    def residual(self) -> npt.NDArray[np.float64]:
        """(M,) FK residual of each solution."""
    @property
    def count(self) -> npt.NDArray[np.int64]:
        """(N,) solutions per pose."""
    @property
    def reasons(self) -> list[Optional[str]]:
        """Per pose, why it has no solution, or None."""
    @property
    def reason(self) -> Optional[str]:
        """Why the (first) pose has no solution, or None."""
    @property
    def batched(self) -> bool:
        """Whether the call had a batch axis."""
    def __len__(self) -> int: ...

class CollisionReport:
    """The result of `Robot.check`."""

    @property
    def collides(self) -> bool: ...
    @property
    def pairs(self) -> list[tuple[str, str]]: ...
    @property
    def min_distance(self) -> float: ...
    @property
    def closest(self) -> Optional[tuple[str, str]]: ...
    def __bool__(self) -> bool: ...

class RobotOptions(TypedDict, total=False):
    """The keyword arguments of every `Robot` constructor."""

    base: str
    tip: str
    lock: Mapping[str, float]
    tcp: ArrayLike
    mount: ArrayLike

class Robot:
    """A robot arm: chain, IK solver chosen once, collision model on first `check`.

    Poses: (4, 4) matrix, (6,) UR pose [x, y, z, rx, ry, rz] or (7,) [x, y, z, w, qx, qy, qz],
    optionally after one batch axis. Joints: (dof,) or (N, dof).
    """

    def __init__(self, name: str, **options: Unpack[RobotOptions]) -> None: ...
    @staticmethod
    def from_urdf(path: Union[str, PathLike[str]], **options: Unpack[RobotOptions]) -> Robot: ...
    @staticmethod
    def from_urdf_string(urdf: str, **options: Unpack[RobotOptions]) -> Robot: ...
    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def solver(self) -> str: ...
    @property
    def solver_reason(self) -> str: ...
    def fk(self, q: ArrayLike, form: Form = "matrix") -> npt.NDArray[np.float64]:
        """Tool-centre-point pose(s) of joints q, in `form`."""
    def ik(self, pose: ArrayLike) -> Solutions:
        """Every solution of one pose or a batch."""
    def ik_nearest(self, pose: ArrayLike, seed: ArrayLike) -> Solutions:
        """The solution nearest `seed` ((dof,) for all poses or (N, dof)), at most one per pose."""
    @overload
    def check(self, q: Sequence[float]) -> CollisionReport: ...
    @overload
    def check(self, q: ArrayLike) -> Union[CollisionReport, list[CollisionReport]]: ...
    def info(self) -> dict[str, object]:
        """name, dof, base, tip, joints [(name, limits)], held, links, solver, solver_reason."""
