"""netgen: SUMO intersection networks (synthetic and imported) and the open-set map model."""

from netgen.intersection import (
    ControlType,
    DrivingSide,
    Entrance,
    ExitGoal,
    Intersection,
    VirtualLane,
    intersections_equal,
)
from netgen.load import load_intersection

__all__ = [
    "ControlType",
    "DrivingSide",
    "Entrance",
    "ExitGoal",
    "Intersection",
    "VirtualLane",
    "intersections_equal",
    "load_intersection",
]
