"""Type stubs of apfm's extension module (see apfm/__init__.py)."""

import os
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, os.PathLike[str]]
Params = Union[None, Mapping[str, Any], PathLike]
FloatArray = npt.NDArray[np.float64]

class Error(ValueError):
    """The one-line message the command line prints ("<file>: <place>: <what is wrong>")."""

class Scan:
    """One LiDAR sweep, robot frame; NaN ranges are no return."""

    def __init__(
        self,
        ranges: npt.ArrayLike,
        angle_min_deg: float,
        angle_increment_deg: float,
        range_max: float,
        range_min: float = 0.0,
    ) -> None: ...
    @property
    def ranges(self) -> FloatArray: ...
    @property
    def angles_deg(self) -> FloatArray: ...
    @property
    def angle_min_deg(self) -> float: ...
    @property
    def angle_increment_deg(self) -> float: ...
    @property
    def range_max(self) -> float: ...
    @property
    def range_min(self) -> float: ...
    def __len__(self) -> int: ...

class Solution:
    """The obstacles, fields and safe direction of one scan, as `apfm fields` prints them."""

    @property
    def safe_angle_deg(self) -> float: ...
    @property
    def safe_index(self) -> int: ...
    @property
    def angles_deg(self) -> FloatArray: ...
    @property
    def repulsive(self) -> FloatArray: ...
    @property
    def attractive(self) -> FloatArray: ...
    @property
    def total(self) -> FloatArray: ...
    @property
    def obstacles(self) -> list[dict[str, Any]]: ...
    def __len__(self) -> int: ...

class Run:
    """The frames of a recording, paper-node file, ROS 2 bag or simulation."""

    def __len__(self) -> int: ...
    @property
    def time_s(self) -> FloatArray:
        """[N]: seconds since frame 0 (NaN where none)."""
    @property
    def pose(self) -> FloatArray:
        """[N, 3]: x (m), y (m), yaw_deg; NaN rows where no pose."""
    @property
    def safe_angle_deg(self) -> FloatArray:
        """[N]: degrees, robot frame; NaN where none."""
    def scan(self, i: int) -> Optional[Scan]: ...
    @property
    def parameters(self) -> dict[str, Any]: ...
    @property
    def status(self) -> Optional[str]: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def start_time_ns(self) -> Optional[int]: ...
    def save(self, path: PathLike) -> None: ...

def load(
    path: PathLike, scan_topic: Optional[str] = None, odom_topic: Optional[str] = None
) -> Run:
    """Reads a recording, a paper-node file or a ROS 2 bag as the programs do."""

def resolve(run: Run, params: Params = None, **overrides: Any) -> Run:
    """Solves every scan of a run again, as `apfm resolve` does."""

def solve(scan: Scan, params: Params = None, **overrides: Any) -> Solution:
    """Solves one scan, as `apfm fields` does."""

Request = dict[str, Any]
"""The exec protocol's request (README, "Your own planner"): step, time_s, pose {x, y, yaw_deg},
goal {x, y} or None, robot {name, footprint, max_speed, max_turn_rate_deg_s, ...}, scan
{angle_min_deg, angle_increment_deg, range_min, range_max, ranges (m, None: no return)}."""
Answer = Mapping[str, Any]
"""{"safe_angle_deg": H} (turn by H, drive speed * step_time, face the goal again) or
{"v": m/s, "w": rad/s} (an exact arc for step_time, clamped to the robot's limits); optionally
"fields" {angle_deg, total, repulsive, attractive} and "debug" {name: number}."""
Planner = Callable[[Request], Answer]

def simulate(
    room: Union[PathLike, Mapping[str, Any]],
    params: Params = None,
    planner: Optional[Planner] = None,
    start: Optional[Sequence[float]] = None,
    goal: Optional[Sequence[float]] = None,
    method: Optional[str] = None,
    model_paths: Sequence[str] = ...,
    **overrides: Any,
) -> Run:
    """Runs the navigation loop in a room or world, as `apfm simulate` does.

    planner: a callable taking the exec protocol's request dict and returning its answer dict,
    called once a step with the GIL held (the loop runs without it). An exception or a bad
    answer ends the run as status planner_error, the frames before kept (a RuntimeWarning
    names the step and why). method: a word of the method registry (laplace, gaussian, sech,
    logistic, apf, dwa, vfh, ftg, exec:COMMAND); not with planner."""

def evaluate(
    rooms: Union[PathLike, Sequence[PathLike]],
    benchmark: Optional[str] = None,
    methods: Union[None, str, Iterable[str]] = None,
    params: Params = None,
    planner: Optional[Planner] = None,
    jobs: Optional[int] = None,
    model_paths: Sequence[str] = ...,
) -> list[dict[str, Any]]:
    """The rows of results.csv, as `apfm evaluate --rooms` writes them.

    methods: words of the method registry (default laplace, or none with a planner). planner:
    as simulate's, evaluated after the methods, its rows' method python:NAME (its
    __qualname__). With jobs > 1 the runs go in parallel but the calls of a Python planner
    take turns on the GIL."""
