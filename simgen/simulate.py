"""One intersection's libsumo simulation: start SUMO, add the demand, record vehicles by subscription.

libsumo holds one simulation per process, so this module is used inside a worker process (see
`simgen.run`). The recording loop does as little as possible per step (one subscription fetch
kept by reference); turning the fetched dicts into arrays happens once, after the run.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from netgen.intersection import Intersection
from simgen.config import RunConfig
from simgen.demand import LaneInfo, VehiclePlan

# libsumo.constants values, fixed by the TraCI protocol (importing libsumo here would load SUMO).
VAR_POSITION = 0x42
VAR_ANGLE = 0x43
VAR_SPEED = 0x40
VAR_LANE_ID = 0x51
VAR_DEPARTED_VEHICLES_IDS = 0x74
VAR_ARRIVED_VEHICLES_IDS = 0x7A
VAR_COLLIDING_VEHICLES_IDS = 0x81
VAR_TELEPORT_STARTING_VEHICLES_IDS = 0x76
VEHICLE_VARS = (VAR_POSITION, VAR_ANGLE, VAR_SPEED, VAR_LANE_ID)
SIM_VARS = (VAR_DEPARTED_VEHICLES_IDS, VAR_ARRIVED_VEHICLES_IDS, VAR_COLLIDING_VEHICLES_IDS,
            VAR_TELEPORT_STARTING_VEHICLES_IDS)


def sumo_version() -> str:
    import libsumo

    return str(libsumo.getVersion()[1])


def sumo_command(net_path: Path, seed: int, cfg: RunConfig) -> list[str]:
    return [
        "sumo", "-n", str(net_path),
        "--begin", "0",
        "--step-length", f"{cfg.step_length_s}",
        "--lateral-resolution", f"{cfg.traffic.lateral_resolution_m}",
        "--seed", str(seed),
        "--no-step-log", "true",
        "--no-warnings", "true",
        "--duration-log.disable", "true",
        "--collision.action", "warn",  # keep going; the vehicles involved are dropped and counted
        "--collision.check-junctions", "true",
        "--time-to-teleport", "-1",  # no jam teleports; a gridlock ends at the time cap instead
        "--max-depart-delay", "60",  # a vehicle that cannot enter for a minute is skipped
        "--xml-validation", "never",
    ]


@contextmanager
def sumo_session(net_path: Path, seed: int, cfg: RunConfig):
    """A running libsumo simulation of one network; closed whatever happens."""
    import libsumo

    libsumo.start(sumo_command(net_path, seed, cfg))
    try:
        yield libsumo
    finally:
        libsumo.close()


def lane_infos(sumo, lane_ids) -> dict[str, LaneInfo]:
    """Length, speed limit and allowed classes of the given lanes (those the simulation knows)."""
    known = set(sumo.lane.getIDList())
    return {lane: LaneInfo(length_m=float(sumo.lane.getLength(lane)),
                           speed_limit_mps=float(sumo.lane.getMaxSpeed(lane)),
                           allowed=frozenset(sumo.lane.getAllowed(lane)))
            for lane in sorted(set(lane_ids)) if lane in known}


def intersection_lane_ids(intersection: Intersection) -> list[str]:
    out = {lane for e in intersection.entrances for lane in e.lane_ids}
    out |= {v.from_lane_id for v in intersection.lanes} | {v.to_lane_id for v in intersection.lanes}
    return sorted(out)


def add_demand(sumo, plans: list[VehiclePlan]) -> None:
    """Create each vehicle's type and route and schedule its departure."""
    routes: dict[tuple[str, str], str] = {}
    for p in plans:
        key = (p.from_edge, p.to_edge)
        if key not in routes:
            edges = list(sumo.simulation.findRoute(p.from_edge, p.to_edge).edges) or [p.from_edge, p.to_edge]
            routes[key] = f"r{len(routes)}"
            sumo.route.add(routes[key], edges)
        tid = f"t_{p.vehicle_id}"
        vt = sumo.vehicletype
        vt.copy("DEFAULT_VEHTYPE", tid)
        vt.setVehicleClass(tid, p.sumo_vclass)
        vt.setLength(tid, p.length_m)
        vt.setWidth(tid, p.width_m)
        vt.setMinGap(tid, p.min_gap_m)
        vt.setAccel(tid, p.accel_mps2)
        vt.setDecel(tid, p.decel_mps2)
        vt.setEmergencyDecel(tid, max(9.0, p.decel_mps2 + 1.0))
        vt.setMaxSpeed(tid, p.max_speed_mps)
        vt.setSpeedFactor(tid, p.speed_factor)
        vt.setSpeedDeviation(tid, 0.0)  # the speed factor is already drawn per vehicle
        vt.setImperfection(tid, p.sigma)
        vt.setTau(tid, p.tau_s)
        vt.setLateralAlignment(tid, p.lat_alignment)
        vt.setMaxSpeedLat(tid, p.max_speed_lat_mps)
        vt.setImpatience(tid, p.impatience)
        vt.setParameter(tid, "laneChangeModel.lcAssertive", f"{p.lc_assertive:.3f}")
        vt.setParameter(tid, "laneChangeModel.lcSpeedGain", f"{p.lc_speed_gain:.3f}")
        sumo.vehicle.add(p.vehicle_id, routes[key], typeID=tid, depart=f"{p.depart_s:.2f}",
                         departLane=str(p.depart_lane_index), departPos="base",
                         departSpeed=f"{p.depart_speed_mps:.2f}",
                         arrivalLane=str(p.arrival_lane_index), arrivalPos=f"{p.arrival_pos_m:.2f}")


@dataclass(frozen=True, eq=False)
class Recording:
    """Every subscribed vehicle-step of a run, flattened; rows grouped by vehicle, in time order.

    Arrays are (N,) or (N, 2) over vehicle-steps. `finished` lists the vehicles that reached
    their arrival point without a collision or teleport, in arrival order.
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


def record(sumo, step_length_s: float, target: int, time_cap_s: float, planned_lane: dict[str, str]) -> Recording:
    """Step until `target` vehicles (and a few spare, as labelling may still drop some) have finished
    cleanly and every planned virtual lane has one of them, or the demand is exhausted, or the cap."""
    sumo.simulation.subscribe(list(SIM_VARS))
    per_step: list[dict] = []
    arrived: list[str] = []
    collided: set[str] = set()
    teleported: set[str] = set()
    n_steps = int(round(time_cap_s / step_length_s))
    uncovered = set(planned_lane.values())
    k = 0
    for k in range(1, n_steps + 1):
        sumo.simulationStep()
        sim = sumo.simulation.getSubscriptionResults()
        for vid in sim[VAR_DEPARTED_VEHICLES_IDS]:
            sumo.vehicle.subscribe(vid, VEHICLE_VARS)
        per_step.append(sumo.vehicle.getAllSubscriptionResults())
        if sim[VAR_COLLIDING_VEHICLES_IDS]:
            collided.update(sim[VAR_COLLIDING_VEHICLES_IDS])
        if sim[VAR_TELEPORT_STARTING_VEHICLES_IDS]:
            teleported.update(sim[VAR_TELEPORT_STARTING_VEHICLES_IDS])
        if sim[VAR_ARRIVED_VEHICLES_IDS]:
            arrived.extend(sim[VAR_ARRIVED_VEHICLES_IDS])
            bad = collided | teleported
            uncovered -= {planned_lane.get(v) for v in sim[VAR_ARRIVED_VEHICLES_IDS] if v not in bad}
            if not uncovered and sum(1 for v in arrived if v not in bad) >= target + target // 20 + 1:
                break
        if k % 250 == 0 and sumo.simulation.getMinExpectedNumber() == 0:
            break
    bad = collided | teleported
    finished = tuple(v for v in arrived if v not in bad)
    return _flatten(per_step, step_length_s, finished, frozenset(collided), frozenset(teleported), k)


def bare_run(sumo, steps: int) -> None:
    """The same simulation without recording: the benchmark's reference."""
    for _ in range(steps):
        sumo.simulationStep()


def _flatten(per_step: list[dict], step_length_s: float, finished, collided, teleported, steps: int) -> Recording:
    counts = np.fromiter((len(d) for d in per_step), dtype=np.int64, count=len(per_step))
    n = int(counts.sum())
    step_index = np.repeat(np.arange(1, len(per_step) + 1), counts)
    ids = np.array([v for d in per_step for v in d], dtype=object)
    rows = [r for d in per_step for r in d.values()]
    xy = np.array([r[VAR_POSITION] for r in rows], dtype=float).reshape(n, 2)
    angle = np.fromiter((r[VAR_ANGLE] for r in rows), dtype=float, count=n)
    speed = np.fromiter((r[VAR_SPEED] for r in rows), dtype=float, count=n)
    lanes = np.array([r[VAR_LANE_ID] for r in rows], dtype=object)
    # Group rows by vehicle (first appearance order), keeping time order inside each group.
    _, first, inverse = np.unique(ids.astype(str), return_index=True, return_inverse=True)
    order = np.argsort(np.argsort(first))[inverse] if n else inverse
    perm = np.argsort(order, kind="stable")
    return Recording(
        vehicle_ids=ids[perm].astype(str),
        time_s=np.round(step_index[perm] * step_length_s, 6),
        front_xy_m=xy[perm],
        angle_deg=angle[perm],
        speed_mps=speed[perm],
        lane_ids=lanes[perm].astype(str),
        finished=finished,
        collided=collided,
        teleported=teleported,
        sim_time_s=round(steps * step_length_s, 6),
        steps=steps,
    )
