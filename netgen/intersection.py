"""The map model: an intersection as exit goals and virtual lanes, independent of any map source.

Every map source (SUMO networks, Lanelet2, Argoverse 2) fills these dataclasses; nothing here knows
about sumolib. Coordinates are in the source's metric map frame (x east, y north, metres);
headings are radians counter-clockwise from +x.
"""

from __future__ import annotations

import json
import math
from dataclasses import MISSING, dataclass, field, fields, replace
from enum import Enum
from pathlib import Path

import numpy as np

from netgen.io import atomic_write_text

MAP_SCHEMA_VERSION = 1
# The rule that makes several map junctions one intersection, in every map source: junctions joined
# by a road (a lane, in lane graphs) shorter than this are one intersection, as are the nodes of a
# roundabout. Its exits are then only the roads that leave the cluster.
CLUSTER_JOIN_M = 20.0


class ControlType(str, Enum):
    """How right of way is decided at the junction."""

    PRIORITY = "priority"
    TRAFFIC_LIGHT = "traffic_light"
    RIGHT_BEFORE_LEFT = "right_before_left"
    ALLWAY_STOP = "allway_stop"
    UNREGULATED = "unregulated"
    OTHER = "other"


class DrivingSide(str, Enum):
    RIGHT = "right"
    LEFT = "left"


@dataclass(frozen=True, eq=False)
class ExitGoal:
    """A road a vehicle can leave the junction by (paper Fig. 4: the goal frame).

    `line_xy_m` (2, 2) spans the exit's drivable width where it leaves the junction, from the road
    boundary (row 0) to the direction separator (row 1). The goal frame has its origin at the line's
    midpoint and its x axis along the exit's travel direction `heading_rad`.
    """

    goal_id: str
    road_id: str
    line_xy_m: np.ndarray
    heading_rad: float
    lane_count: int

    @property
    def origin_xy_m(self) -> np.ndarray:
        return self.line_xy_m.mean(axis=0)

    @property
    def width_m(self) -> float:
        return float(np.linalg.norm(self.line_xy_m[1] - self.line_xy_m[0]))


@dataclass(frozen=True, eq=False)
class Entrance:
    """A road vehicles enter the junction by; `line_xy_m` (2, 2) spans its lanes at the junction.

    `lane_ids` lists its lanes in order across the road (SUMO by lane index, lane graphs right to left):
    lanes next to each other in it are lane-change neighbours (netgen.reachability)."""

    entrance_id: str
    road_id: str
    line_xy_m: np.ndarray
    heading_rad: float
    lane_ids: tuple[str, ...]


@dataclass(frozen=True, eq=False)
class VirtualLane:
    """One drivable connection through the junction, from an entrance lane to an exit lane.

    `centerline_xy_m` (P, 2) is resampled by arc length and extended upstream along the incoming
    lane and downstream into the exit; the connector itself lies between arc lengths `entry_s_m`
    (where the vehicle enters the junction) and `exit_s_m` (where it crosses the goal line).
    `via_ids` are the source's ids of the connector pieces (SUMO internal lanes, in driving order).
    `from_lane_id` names the approach lane (the SUMO incoming lane, the lane graph's entrance lane), one
    of its entrance's `lane_ids`: virtual lanes with the same one share its centerline up to the entry.
    """

    lane_id: str
    goal_id: str
    entrance_id: str
    from_lane_id: str
    to_lane_id: str
    via_ids: tuple[str, ...]
    centerline_xy_m: np.ndarray
    entry_s_m: float
    exit_s_m: float
    is_uturn: bool = False

    @property
    def connector_m(self) -> float:
        """The connector's length along the centerline, entry line to goal line."""
        return self.exit_s_m - self.entry_s_m

    @property
    def length_m(self) -> float:
        return float(np.sum(np.linalg.norm(np.diff(self.centerline_xy_m, axis=0), axis=1)))


@dataclass(frozen=True, eq=False)
class Intersection:
    """A junction as the open set of its exit goals and virtual lanes (paper Fig. 1)."""

    intersection_id: str
    source: str
    junction_ids: tuple[str, ...]
    control: ControlType
    driving_side: DrivingSide
    center_xy_m: np.ndarray
    outline_xy_m: np.ndarray
    entrances: tuple[Entrance, ...]
    goals: tuple[ExitGoal, ...]
    lanes: tuple[VirtualLane, ...]
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        goal_ids = [g.goal_id for g in self.goals]
        if len(set(goal_ids)) != len(goal_ids):
            raise ValueError(f"{self.intersection_id}: duplicate goal ids")
        lane_ids = [v.lane_id for v in self.lanes]
        if len(set(lane_ids)) != len(lane_ids):
            raise ValueError(f"{self.intersection_id}: duplicate virtual lane ids")
        missing = {v.goal_id for v in self.lanes} - set(goal_ids)
        if missing:
            raise ValueError(f"{self.intersection_id}: virtual lanes point at unknown goals {sorted(missing)}")

    def goal_index(self, goal_id: str) -> int:
        return [g.goal_id for g in self.goals].index(goal_id)

    def lane_index(self, lane_id: str) -> int:
        return [v.lane_id for v in self.lanes].index(lane_id)

    @property
    def lane_goal_index(self) -> np.ndarray:
        """(L,) index into `goals` of each virtual lane's exit."""
        order = {g.goal_id: j for j, g in enumerate(self.goals)}
        return np.array([order[v.goal_id] for v in self.lanes], dtype=np.int64)

    def lanes_of(self, goal_id: str) -> tuple[VirtualLane, ...]:
        return tuple(v for v in self.lanes if v.goal_id == goal_id)

    def without_lane(self, lane_id: str) -> "Intersection":
        """The same junction with one virtual lane missing (a map with a missing centerline)."""
        return replace(self, lanes=tuple(v for v in self.lanes if v.lane_id != lane_id))

    # --- serialisation -------------------------------------------------------------------------

    def to_dict(self) -> dict:
        return {"schema_version": MAP_SCHEMA_VERSION, **_encode(self)}

    @classmethod
    def from_dict(cls, data: dict) -> "Intersection":
        version = data.get("schema_version")
        if version != MAP_SCHEMA_VERSION:
            raise ValueError(f"map schema version {version!r}, expected {MAP_SCHEMA_VERSION}")
        return _decode(cls, data)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=1)

    @classmethod
    def from_json(cls, text: str) -> "Intersection":
        return cls.from_dict(json.loads(text))

    def save(self, path: Path) -> None:
        atomic_write_text(Path(path), self.to_json())

    @classmethod
    def load(cls, path: Path) -> "Intersection":
        return cls.from_json(Path(path).read_text())


_ARRAY_FIELDS = {"line_xy_m", "centerline_xy_m", "center_xy_m", "outline_xy_m"}
_NESTED = {"entrances": Entrance, "goals": ExitGoal, "lanes": VirtualLane}


def _encode(obj) -> dict:
    out = {}
    for f in fields(obj):
        value = getattr(obj, f.name)
        if f.name in _ARRAY_FIELDS:
            value = np.round(np.asarray(value, dtype=float), 4).tolist()
        elif f.name in _NESTED:
            value = [_encode(v) for v in value]
        elif isinstance(value, Enum):
            value = value.value
        elif isinstance(value, tuple):
            value = list(value)
        out[f.name] = value
    return out


def _decode(cls, data: dict):
    kwargs = {}
    for f in fields(cls):
        if f.name not in data:
            if f.default is not MISSING or f.default_factory is not MISSING:
                continue
            raise ValueError(f"map JSON: {cls.__name__} lacks field {f.name!r}")
        value = data[f.name]
        if f.name in _ARRAY_FIELDS:
            value = np.asarray(value, dtype=float)
        elif f.name in _NESTED:
            value = tuple(_decode(_NESTED[f.name], v) for v in value)
        elif f.name == "control":
            value = ControlType(value)
        elif f.name == "driving_side":
            value = DrivingSide(value)
        elif isinstance(value, list):
            value = tuple(value)
        kwargs[f.name] = value
    return cls(**kwargs)


def intersections_equal(a: Intersection, b: Intersection, atol_m: float = 1e-3) -> bool:
    """Structural equality, with coordinates compared to within atol_m."""
    return _equal(a, b, atol_m)


def _equal(a, b, atol: float) -> bool:
    if type(a) is not type(b):
        return False
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and bool(np.allclose(a, b, atol=atol))
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(_equal(x, y, atol) for x, y in zip(a, b))
    if isinstance(a, float):
        return math.isclose(a, b, abs_tol=atol)
    if hasattr(a, "__dataclass_fields__"):
        return all(_equal(getattr(a, f.name), getattr(b, f.name), atol) for f in fields(a))
    return a == b
