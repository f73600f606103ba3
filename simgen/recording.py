"""What one simulation leaves for labelling: the subscribed vehicle-steps of its finished vehicles.

Written by simgen.simulate (the only libsumo user), read by simgen.label (pure numpy), so that the
labels can be tested without the simulator.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from simgen.demand import VehiclePlan


@dataclass(frozen=True, eq=False)
class Recording:
    """The subscribed vehicle-steps of the finished vehicles, flattened; rows grouped by vehicle, in
    time order.

    Arrays are (N,) or (N, 2) over vehicle-steps. `finished` lists the vehicles that reached
    their arrival point without a collision or teleport, in arrival order; only they are labelled,
    so the rows of the others (still driving at the end, collided, teleported) are left out.
    """

    vehicle_ids: np.ndarray  # (N,) str
    time_s: np.ndarray
    front_xy_m: np.ndarray  # (N, 2) SUMO's position: the middle of the front bumper
    angle_deg: np.ndarray  # SUMO compass angle
    speed_mps: np.ndarray
    lane_ids: np.ndarray  # (N,) str
    finished: tuple[str, ...]
    collided: frozenset[str]
    teleported: frozenset[str]
    sim_time_s: float
    steps: int
    added: tuple[VehiclePlan, ...] = ()  # vehicles the run added to the demand (see `record`)
