"""One intersection's libsumo simulation: start SUMO, add the demand, record vehicles by subscription.

libsumo holds one simulation per process, so this module is used inside a worker process (see
`simgen.run`). The recording loop does as little as possible per step (one subscription fetch
kept by reference, of a context subscription around the junction, so SUMO itself leaves out the
vehicles too far away to matter); turning the fetched dicts into arrays happens once, after the run.
"""

from __future__ import annotations

import operator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from netgen.intersection import Intersection
from simgen.config import RunConfig
from simgen.demand import Approach, LaneInfo, VehiclePlan

# libsumo.constants values, fixed by the TraCI protocol (importing libsumo here would load SUMO).
VAR_POSITION = 0x42
VAR_ANGLE = 0x43
VAR_SPEED = 0x40
VAR_LANE_ID = 0x51
VAR_ARRIVED_VEHICLES_IDS = 0x7A
VAR_COLLIDING_VEHICLES_IDS = 0x81
VAR_TELEPORT_STARTING_VEHICLES_IDS = 0x76
CMD_GET_VEHICLE_VARIABLE = 0xA4
VEHICLE_VARS = (VAR_POSITION, VAR_ANGLE, VAR_SPEED, VAR_LANE_ID)
SIM_VARS = (VAR_ARRIVED_VEHICLES_IDS, VAR_COLLIDING_VEHICLES_IDS,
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


MAX_PHASE_S = 180.0


def _serves_every_link(logic) -> bool:
    """A cyclic signal program: every link gets green (or no signal) in some phase, no endless phase."""
    phases = logic.phases
    if not phases or max(p.duration for p in phases) > MAX_PHASE_S:
        return False
    n = len(phases[0].state)
    return all(any(p.state[k] in "GgoO" for p in phases if k < len(p.state)) for k in range(n))


def fix_traffic_lights(sumo) -> list[str]:
    """Signals whose program would starve some movement get one that serves all, or are switched off.

    A junction cut out of a city network can keep a program meant to be switched from outside (one
    1000 s phase serving half the links); such a program would stop the vehicles of the other half
    for good. Returns the ids of the signals changed.
    """
    changed = []
    for tls in sorted(sumo.trafficlight.getIDList()):
        current = sumo.trafficlight.getProgram(tls)
        logics = sorted(sumo.trafficlight.getAllProgramLogics(tls), key=lambda l: (l.programID != current, l.programID))
        good = next((l for l in logics if _serves_every_link(l)), None)
        if good is not None and good.programID == current:
            continue
        sumo.trafficlight.setProgram(tls, good.programID if good is not None else "off")
        changed.append(tls)
    return changed


def lane_infos(sumo, lane_ids) -> dict[str, LaneInfo]:
    """Length, speed limit and allowed classes of the given lanes (those the simulation knows)."""
    known = set(sumo.lane.getIDList())
    return {lane: LaneInfo(length_m=float(sumo.lane.getLength(lane)),
                           speed_limit_mps=float(sumo.lane.getMaxSpeed(lane)),
                           allowed=frozenset(sumo.lane.getAllowed(lane)))
            for lane in sorted(set(lane_ids)) if lane in known}


class _LaneGraph:
    """The passenger-car lanes of the loaded network and their links, both ways."""

    def __init__(self, sumo) -> None:
        self.sumo = sumo
        lanes = [l for l in sumo.lane.getIDList() if not l.startswith(":")]
        self.allowed = {l: frozenset(sumo.lane.getAllowed(l)) for l in lanes}
        self.car = {l for l, a in self.allowed.items() if "passenger" in a}  # SUMO lists every allowed class
        self.into: dict[str, list[tuple[int, str]]] = {}
        self.out_of: dict[str, list[tuple[int, str]]] = {}
        for lane in sorted(self.car):
            for link in sumo.lane.getLinks(lane):
                to_lane, direction = link[0], link[6]
                if to_lane in self.car:
                    rank = 0 if direction == "s" else 1  # straight on first
                    self.into.setdefault(to_lane, []).append((rank, lane))
                    self.out_of.setdefault(lane, []).append((rank, to_lane))

    def chain(self, lane: str, min_length_m: float, upstream: bool, avoid_edges: set[str]) -> tuple[list[str], float]:
        """Lanes continuing `lane` (itself first) until `min_length_m` of road or the network's end."""
        lanes, length = [lane], float(self.sumo.lane.getLength(lane))
        edges = {self.sumo.lane.getEdgeID(lane)}
        links = self.into if upstream else self.out_of
        while length < min_length_m:
            options = sorted(c for c in links.get(lanes[-1], [])
                             if self.sumo.lane.getEdgeID(c[1]) not in edges | avoid_edges)
            if not options:
                break
            lanes.append(options[0][1])
            edges.add(self.sumo.lane.getEdgeID(options[0][1]))
            length += float(self.sumo.lane.getLength(options[0][1]))
        return lanes, length

    def common_allowed(self, lanes: list[str]) -> frozenset[str]:
        return frozenset.intersection(*(self.allowed.get(lane, frozenset()) for lane in lanes))


def approaches(sumo, intersection: Intersection, min_approach_m: float, min_exit_m: float
               ) -> tuple[dict[str, Approach], dict[str, tuple[str, ...]]]:
    """Enough road around the junction for every movement.

    Before each entrance lane, upstream lanes are chained (the straight-on one first) until the
    approach is `min_approach_m` long or the network ends; after each exit lane, downstream edges
    until `min_exit_m`, so that a vehicle has crossed the goal line before it leaves the simulation.
    Returns the approaches by entrance lane and the edges after each exit lane.
    """
    graph = _LaneGraph(sumo)
    junction_edges = {g.goal_id for g in intersection.goals} | {e.entrance_id for e in intersection.entrances}
    edge = sumo.lane.getEdgeID
    ways = {}
    for entrance in intersection.entrances:
        for lane in entrance.lane_ids:
            if lane not in graph.car:
                continue
            chain, length = graph.chain(lane, min_approach_m, True, junction_edges)
            first_edge = edge(chain[-1])
            n_first = int(sumo.edge.getLaneNumber(first_edge))
            ways[lane] = Approach(edges=tuple(edge(l) for l in reversed(chain)), depart_lane_id=chain[-1],
                                  first_edge_lane_ids=tuple(f"{first_edge}_{k}" for k in range(n_first)),
                                  length_m=length, allowed=graph.common_allowed(chain))
    after = {}
    for to_lane in sorted({v.to_lane_id for v in intersection.lanes}):
        if to_lane in graph.car:
            chain, _ = graph.chain(to_lane, min_exit_m, False, junction_edges)
            after[to_lane] = tuple(edge(l) for l in chain[1:])
    return ways, after


def intersection_lane_ids(intersection: Intersection, approach: dict[str, Approach] | None = None,
                          after_exit: dict[str, tuple[str, ...]] | None = None) -> list[str]:
    out = {lane for e in intersection.entrances for lane in e.lane_ids}
    for a in (approach or {}).values():
        out |= set(a.first_edge_lane_ids)
    for edges in (after_exit or {}).values():
        out |= {f"{e}_0" for e in edges}
    out |= {v.from_lane_id for v in intersection.lanes} | {v.to_lane_id for v in intersection.lanes}
    return sorted(out)


def add_demand(sumo, plans: list[VehiclePlan]) -> None:
    """Create each vehicle's type and route and schedule its departure."""
    routes: dict[tuple[str, ...], str] = {}
    for p in plans:
        if p.route_edges not in routes:
            routes[p.route_edges] = f"r{len(routes)}"
            sumo.route.add(routes[p.route_edges], list(p.route_edges))
        key = p.route_edges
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
        vt.setParameter(tid, "laneChangeModel.lcKeepRight", f"{p.lc_keep_right:.3f}")
        sumo.vehicle.add(p.vehicle_id, routes[key], typeID=tid, depart=f"{p.depart_s:.2f}",
                         departLane=str(p.depart_lane_index), departPos="base",
                         departSpeed=f"{p.depart_speed_mps:.2f}",
                         arrivalLane=p.arrival_lane, arrivalPos=f"{p.arrival_pos_m:.2f}")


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


def recording_radius_m(intersection: Intersection, lane_info: dict[str, LaneInfo], pre_entry_s: float,
                       pre_entry_m: float, fast_factor: float = 1.2, margin_m: float = 10.0) -> float:
    """How far from the junction vehicles are recorded: enough for the window before entry.

    A vehicle `D` metres (along its road) before an entrance line is at most `D` + the line's distance
    from the junction centre away, so a circle of that radius holds every frame the window needs.
    """
    centre = intersection.center_xy_m
    reach = max(float(np.max(np.linalg.norm(e.line_xy_m - centre, axis=1))) for e in intersection.entrances)
    reach = max([reach] + [float(np.max(np.linalg.norm(g.line_xy_m - centre, axis=1))) for g in intersection.goals])
    lanes = [lane_info[l] for e in intersection.entrances for l in e.lane_ids if l in lane_info]
    v_fast = fast_factor * max((l.speed_limit_mps for l in lanes), default=15.0)
    return reach + max(pre_entry_m, pre_entry_s * v_fast) + margin_m


def record(sumo, junction_id: str, radius_m: float, step_length_s: float, target: int, time_cap_s: float,
           planned_lane: dict[str, str], stall_s: float = 300.0) -> Recording:
    """Step until `target` vehicles (and a few spare, as labelling may still drop some) have finished
    cleanly and every planned virtual lane has one of them, or the demand is exhausted, or the cap,
    or nobody has arrived for `stall_s` (a gridlock).

    One context subscription on the junction reports every vehicle within `radius_m` of it per step.
    """
    sumo.simulation.subscribe(list(SIM_VARS))
    sumo.junction.subscribeContext(junction_id, CMD_GET_VEHICLE_VARIABLE, radius_m, list(VEHICLE_VARS))
    per_step: list[dict] = []
    arrived: list[str] = []
    collided: set[str] = set()
    teleported: set[str] = set()
    n_steps = int(round(time_cap_s / step_length_s))
    uncovered = set(planned_lane.values())
    stall_steps = int(round(stall_s / step_length_s))
    last_arrival = 0
    k = 0
    for k in range(1, n_steps + 1):
        sumo.simulationStep()
        sim = sumo.simulation.getSubscriptionResults()
        per_step.append(sumo.junction.getContextSubscriptionResults(junction_id))
        if sim[VAR_COLLIDING_VEHICLES_IDS]:
            collided.update(sim[VAR_COLLIDING_VEHICLES_IDS])
        if sim[VAR_TELEPORT_STARTING_VEHICLES_IDS]:
            teleported.update(sim[VAR_TELEPORT_STARTING_VEHICLES_IDS])
        if sim[VAR_ARRIVED_VEHICLES_IDS]:
            last_arrival = k
            arrived.extend(sim[VAR_ARRIVED_VEHICLES_IDS])
            bad = collided | teleported
            uncovered -= {planned_lane.get(v) for v in sim[VAR_ARRIVED_VEHICLES_IDS] if v not in bad}
            if not uncovered and sum(1 for v in arrived if v not in bad) >= target + target // 20 + 1:
                break
        if k % 250 == 0 and (k - last_arrival > stall_steps or sumo.simulation.getMinExpectedNumber() == 0):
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
    code_of: dict[str, int] = {}
    codes = np.fromiter((code_of.setdefault(v, len(code_of)) for d in per_step for v in d), dtype=np.int64, count=n)
    pick = operator.itemgetter(*VEHICLE_VARS)
    values = [pick(r) for d in per_step for r in d.values()]
    if n:
        xy, angle, speed, lanes = zip(*values)
    else:
        xy, angle, speed, lanes = (), (), (), ()
    # Group rows by vehicle (first appearance order), keeping time order inside each group.
    perm = np.argsort(codes, kind="stable")
    names = np.array(list(code_of), dtype=object)
    return Recording(
        vehicle_ids=names[codes[perm]].astype(str) if n else np.zeros(0, dtype=str),
        time_s=np.round(step_index[perm] * step_length_s, 6),
        front_xy_m=np.array(xy, dtype=float).reshape(n, 2)[perm],
        angle_deg=np.array(angle, dtype=float)[perm],
        speed_mps=np.array(speed, dtype=float)[perm],
        lane_ids=np.array(lanes, dtype=object)[perm].astype(str) if n else np.zeros(0, dtype=str),
        finished=finished,
        collided=collided,
        teleported=teleported,
        sim_time_s=round(steps * step_length_s, 6),
        steps=steps,
    )
