"""One intersection's libsumo simulation: start SUMO, add the demand, record vehicles by subscription.

libsumo holds one simulation per process, so this module is used inside a worker process (see
`simgen.run`). The recording loop does as little as possible per step (one subscription fetch
kept by reference, of a context subscription around the junction, so SUMO itself leaves out the
vehicles too far away to matter); turning the fetched dicts into arrays happens once, after the run.
"""

from __future__ import annotations

import gc
from collections import Counter
from contextlib import contextmanager
from dataclasses import replace
from itertools import chain, compress, islice
from pathlib import Path

import numpy as np

from netgen.intersection import Intersection, VirtualLane
from simgen.config import RunConfig
from simgen.demand import Approach, LaneInfo, VehiclePlan, changes_lanes_inside, edge_of, index_of
from simgen.label import PathMatcher
from simgen.recording import Recording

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


GRIDLOCK_TELEPORT_S = 200.0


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
        # A vehicle standing this long at the head of its lane is in a gridlock (a junction deadlock,
        # an approach that never gets a gap): SUMO teleports it, it is dropped (`teleport`), and
        # the traffic behind it moves again. Above MAX_PHASE_S, the longest phase a signal program
        # keeps (`fix_traffic_lights`), so one long red alone does not count as a gridlock.
        "--time-to-teleport", f"{GRIDLOCK_TELEPORT_S:g}",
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
    junction_edges = {g.goal_id for g in intersection.goals} | {e.entrance_id for e in intersection.entrances} \
        | set(intersection.meta.get("inner_edges", ()))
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


def add_demand(sumo, plans: list[VehiclePlan], route_prefix: str = "r") -> None:
    """Create each vehicle's type and route and schedule its departure (route ids `route_prefix` + n)."""
    routes: dict[tuple[str, ...], str] = {}
    for p in plans:
        if p.route_edges not in routes:
            routes[p.route_edges] = f"{route_prefix}{len(routes)}"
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
        sumo.vehicle.add(p.vehicle_id, routes[key], typeID=tid, depart=f"{p.depart_s:.2f}",
                         departLane=str(p.depart_lane_index), departPos="base",
                         departSpeed=f"{p.depart_speed_mps:.2f}",
                         arrivalLane=p.arrival_lane, arrivalPos=f"{p.arrival_pos_m:.2f}")
        # The lane-change model's parameters reach SUMO only through the vehicle: set on a type by
        # TraCI they are stored as generic parameters and ignored.
        lc = [("lcAssertive", p.lc_assertive), ("lcSpeedGain", p.lc_speed_gain), ("lcKeepRight", p.lc_keep_right)]
        if p.turn_alignment_m > 0:
            lc.append(("lcTurnAlignmentDistance", p.turn_alignment_m))
        for name, value in lc:
            sumo.vehicle.setParameter(p.vehicle_id, f"laneChangeModel.{name}", f"{value:.3f}")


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


def recording_node(sumo, intersection: Intersection) -> tuple[str, float]:
    """The node to record around (of a cluster, the one nearest its centre) and how far it lies
    from the intersection's centre, in metres, which the recording radius must add."""
    if len(intersection.junction_ids) == 1:
        return intersection.junction_ids[0], 0.0
    dist = {n: float(np.linalg.norm(np.asarray(sumo.junction.getPosition(n)) - intersection.center_xy_m))
            for n in intersection.junction_ids}
    node = min(sorted(dist), key=dist.get)
    return node, dist[node]


def record(sumo, junction_id: str, radius_m: float, step_length_s: float, target: int, time_cap_s: float,
           planned_lane: dict[str, str], stall_s: float = 300.0, matcher: PathMatcher | None = None,
           keepers: dict[str, list[VehiclePlan]] | None = None, exit_margin_m: float = 8.0) -> Recording:
    """Step until `target` vehicles (and a few spare, as labelling may still drop some) have finished
    cleanly and every planned virtual lane has one of them, or the demand is exhausted, or the cap,
    or nobody has arrived for `stall_s` (a gridlock).

    With a `matcher` (the map's virtual lanes), a planned lane also needs a finished vehicle that drove it, not
    just one routed along it: SUMO picks the lanes itself, and where several lanes of an entrance
    lead to the same exit it may send every vehicle through one of them. `keepers[lane]` are the
    lane's vehicles not sent to change lanes. Once `HOLD_AFTER_MISSES` of them have finished through
    other lanes while the lane is still not driven, the rest keep their lane (`LANE_HOLD_MODE`) until
    one has driven it. Should the run end (target reached, or demand exhausted) with a lane still not
    driven, copies of its keepers are added, keeping their lane, `RESERVE_BATCH` at a time while
    none of them is on the way and at most `RESERVE_ROUNDS` times; they are `Recording.added`
    (routes adjusted where SUMO would choose the lane: `_Coverage._pinned`).
    Where SUMO drives every planned lane before three of its vehicles have missed it, none of this
    happens and the run is the same as without it. Through a cluster, the vehicles routed along a
    path that changes lanes on an inner road are asked to make that change (`_InnerLaneChanges`).

    One context subscription on the junction (for a cluster, one of its nodes) reports every vehicle
    within `radius_m` of it per step.
    """
    sumo.simulation.subscribe(list(SIM_VARS))
    sumo.junction.subscribeContext(junction_id, CMD_GET_VEHICLE_VARIABLE, radius_m, list(VEHICLE_VARS))
    step, fetch_sim, fetch = sumo.simulationStep, sumo.simulation.getSubscriptionResults, \
        sumo.junction.getContextSubscriptionResults
    per_step: list[dict] = []
    keep = per_step.append
    arrived: list[str] = []
    collided: set[str] = set()
    teleported: set[str] = set()
    n_steps = int(round(time_cap_s / step_length_s))
    uncovered = set(planned_lane.values())
    planned_lane = dict(planned_lane)
    cover = _Coverage(sumo, matcher or PathMatcher(()), keepers or {}, set(uncovered) if matcher else set(),
                      step_length_s, exit_margin_m)
    changes = _InnerLaneChanges(sumo, matcher.lanes) if matcher is not None and matcher.is_cluster else None
    if changes is not None and not changes.targets:  # every path keeps its lane
        changes = None
    stall_steps = int(round(stall_s / step_length_s))
    spare = target + target // 20 + 1
    n_clean = 0  # arrived without a collision or teleport (an arrived vehicle cannot have one later)
    last_arrival = 0
    k = 0
    # The fetched dicts are kept alive until the run ends and hold no cycles: the cyclic garbage
    # collector would only walk them again and again as they pile up.
    with _gc_paused():
        for k in range(1, n_steps + 1):
            step()
            sim = fetch_sim()
            keep(fetch(junction_id))
            if changes is not None:
                changes.step(per_step[-1], planned_lane)
            if sim[VAR_COLLIDING_VEHICLES_IDS]:
                collided.update(sim[VAR_COLLIDING_VEHICLES_IDS])
            if sim[VAR_TELEPORT_STARTING_VEHICLES_IDS]:
                teleported.update(sim[VAR_TELEPORT_STARTING_VEHICLES_IDS])
            if sim[VAR_ARRIVED_VEHICLES_IDS]:
                last_arrival = k
                arrived.extend(sim[VAR_ARRIVED_VEHICLES_IDS])
                bad = collided | teleported
                clean = [v for v in sim[VAR_ARRIVED_VEHICLES_IDS] if v not in bad]
                n_clean += len(clean)
                uncovered -= {planned_lane.get(v) for v in clean}
                cover.arrived(per_step, clean, sim[VAR_ARRIVED_VEHICLES_IDS], planned_lane)
                if not uncovered and n_clean >= spare \
                        and not cover.add_reserves(k, planned_lane):
                    break
            if k % 250 == 0 and (k - last_arrival > stall_steps or (
                    sumo.simulation.getMinExpectedNumber() == 0 and not cover.add_reserves(k, planned_lane))):
                break
        bad = collided | teleported
        finished = tuple(v for v in arrived if v not in bad)
        rec = _flatten(per_step, step_length_s, finished, frozenset(collided), frozenset(teleported), k)
    return replace(rec, added=tuple(cover.added))


def inner_lane_targets(lane: VirtualLane, links) -> dict[str, int]:
    """Per inner road of a path through a cluster that changes lanes on one: the lane index to be on
    (empty for a path that keeps its lane, and for every path through a single node).

    The index is the lane the path leaves that road by, or, where that lane runs on into the lane
    the path leaves a later inner road by, that later one: the change is made as early as the roads
    allow (a driver takes the ring lane for a late exit on entering the ring, not on the few metres
    before the exit). `links(lane_id)` are the lanes a lane's connections lead to, beyond the
    internal ones.
    """
    if not changes_lanes_inside(lane.via_ids):
        return {}
    leave: dict[str, str] = {}  # inner road -> the lane of it the path leaves by
    for piece in lane.via_ids:
        if not piece.startswith(":"):
            leave[edge_of(piece)] = piece
    roads = list(leave)
    targets = {roads[-1]: index_of(leave[roads[-1]])}
    for road, after in zip(roads[-2::-1], roads[:0:-1]):
        early = f"{road}_{targets[after]}"
        runs_on = f"{after}_{targets[after]}" in links(early)
        targets[road] = targets[after] if runs_on else index_of(leave[road])
    return {road: targets[road] for road in roads}


class _InnerLaneChanges:
    """Tells the vehicles routed along a path that changes lanes on an inner road of a cluster to
    make the change (SUMO's drivers change lanes before a junction, and on the short inner roads of
    a ring or a median they rarely did: most such paths went undriven). On each inner road of its
    path a vehicle is asked for the road's target lane (`inner_lane_targets`), respecting the
    others' gaps; the request ends where the vehicle leaves the cluster."""

    REQUEST_S = 60.0  # longer than any drive through a cluster; ended on leaving it

    def __init__(self, sumo, lanes: tuple[VirtualLane, ...]) -> None:
        self.sumo = sumo

        def links(lane_id: str) -> set[str]:
            try:
                return {link[0] for link in sumo.lane.getLinks(lane_id)}
            except sumo.TraCIException:
                return set()

        self.targets = {vl.lane_id: t for vl in lanes if (t := inner_lane_targets(vl, links))}
        self.watched: dict[str, dict[str, int]] = {}  # vehicle -> its path's targets, until it leaves the cluster
        self.planned_seen = 0  # entries of `planned_lane` looked at (reserve copies are appended to it)
        self.asked: dict[str, str] = {}  # vehicle -> the inner road it was last asked on

    def step(self, rows: dict, planned_lane: dict[str, str]) -> None:
        if len(planned_lane) > self.planned_seen:
            for vid in islice(planned_lane, self.planned_seen, None):
                if planned_lane[vid] in self.targets:
                    self.watched[vid] = self.targets[planned_lane[vid]]
            self.planned_seen = len(planned_lane)
        # only the few watched vehicles in view, not every vehicle of the step, reach Python
        for vid in sorted(rows.keys() & self.watched.keys()):
            lane = rows[vid][VAR_LANE_ID]
            if lane.startswith(":"):
                continue
            road = edge_of(lane)
            if road in self.watched[vid]:
                if self.asked.get(vid) != road:
                    self.asked[vid] = road
                    self._ask(vid, self.watched[vid][road], self.REQUEST_S)
            elif vid in self.asked:  # out of the cluster: its own lane choices again
                del self.watched[vid]
                self._ask(vid, index_of(lane), 0.0)

    def _ask(self, vid: str, lane_index: int, duration_s: float) -> None:
        try:
            self.sumo.vehicle.changeLane(vid, lane_index, duration_s)
        except self.sumo.TraCIException:
            pass


# Lane-change mode of a vehicle told to keep its lane: no strategic, cooperative, speed-gain or
# keep-right lane changes (bits 0-7 zero), TraCI requests respecting others (bits 8-9 = 2), sublane
# alignment within the lane as usual (bits 10-11 = 1). SUMO's default is 0b011001010101.
LANE_HOLD_MODE = 0b011000000000
DEFAULT_LANE_CHANGE_MODE = 0b011001010101
HOLD_AFTER_MISSES = 3
RESERVE_BATCH = 3
RESERVE_ROUNDS = 2
RESERVE_HEADWAY_S = 4.0  # between the copies of one batch, which all start on the same lane


class _Coverage:
    """Which planned virtual lanes a finished vehicle has driven yet, and what is done for the rest."""

    def __init__(self, sumo, matcher: PathMatcher, keepers: dict[str, list[VehiclePlan]],
                 undriven: set[str], step_length_s: float, exit_margin_m: float) -> None:
        self.sumo, self.matcher, self.undriven = sumo, matcher, undriven
        self.keepers = {lane: list(plans) for lane, plans in keepers.items()}
        self.by_id = {vl.lane_id: vl for vl in matcher.lanes}
        self.exit_margin_m = exit_margin_m
        self.keeper_ids = {p.vehicle_id for ps in keepers.values() for p in ps}
        self.max_back = int(round(60.0 / step_length_s))
        self.step_length_s = step_length_s
        self.missed: Counter = Counter()
        self.held: set[str] = set()
        self.gone: set[str] = set()
        self.rounds: Counter = Counter()
        self.on_the_way: dict[str, set[str]] = {}
        self.added: list[VehiclePlan] = []

    def arrived(self, per_step: list[dict], clean: list[str], all_arrived, planned_lane: dict[str, str]) -> None:
        self.gone.update(all_arrived)
        for ids in self.on_the_way.values():
            ids.difference_update(all_arrived)
        for v in clean if self.undriven else ():
            vl = _driven_lane(per_step, v, self.matcher, self.max_back)
            drove, meant = (vl.lane_id if vl is not None else None), planned_lane.get(v)
            if drove in self.undriven:
                self.undriven.discard(drove)
                if drove in self.held:  # done: the rest of its vehicles choose their lanes again
                    self._mode(self.keepers[drove], DEFAULT_LANE_CHANGE_MODE)
            if meant in self.undriven and meant not in self.held and v in self.keeper_ids:
                self.missed[meant] += 1
                if self.missed[meant] >= HOLD_AFTER_MISSES:
                    self.held.add(meant)
                    self._mode(self.keepers[meant], LANE_HOLD_MODE)

    def add_reserves(self, k: int, planned_lane: dict[str, str]) -> bool:
        """Copies of the keepers of each lane still not driven (see `record`). False when there is
        nothing left to wait for: no lane still not driven has copies on the way or any to come."""
        depart_s = round((k + 1) * self.step_length_s, 2)
        batch = []
        pinned: set[str] = set()
        waiting = False
        if any(self.on_the_way.values()):  # a copy SUMO could not insert (max-depart-delay) never arrives
            known = set(self.sumo.vehicle.getIDList()) | set(self.sumo.simulation.getPendingVehicles())
            for ids in self.on_the_way.values():
                ids.intersection_update(known)
        for lane in sorted(self.undriven):
            source = self.keepers.get(lane, [])
            if self.on_the_way.get(lane):
                waiting = True
                continue
            if not source or self.rounds[lane] >= RESERVE_ROUNDS:
                continue
            r = self.rounds[lane]
            self.rounds[lane] += 1
            self.held.add(lane)
            for j in range(RESERVE_BATCH):
                p = source[(r * RESERVE_BATCH + j) % len(source)]
                copy = replace(p, vehicle_id=f"{p.vehicle_id}r{r}{j}", depart_s=depart_s + j * RESERVE_HEADWAY_S,
                               changes_lanes=False)
                copy, arrival_pinned = self._pinned(copy)
                if arrival_pinned:
                    pinned.add(copy.vehicle_id)
                batch.append(copy)
        if not batch:
            return waiting
        add_demand(self.sumo, batch, route_prefix=f"reserve{k}_")
        for p in batch:
            planned_lane[p.vehicle_id] = p.planned_lane_id
            self.on_the_way.setdefault(p.planned_lane_id, set()).add(p.vehicle_id)
            self.keepers[p.planned_lane_id].append(p)
            self.keeper_ids.add(p.vehicle_id)
        self._mode([p for p in batch if p.vehicle_id not in pinned], LANE_HOLD_MODE)
        self.added.extend(batch)
        return True

    def _pinned(self, p: VehiclePlan) -> tuple[VehiclePlan, bool]:
        """A copy's route, made to drive its lane where SUMO would otherwise choose: it ends on its
        exit lane itself where that is long enough (`arrivalLane` then makes SUMO take this lane's
        connection), not on the edges chained after a short exit lane, where any lane will do; and
        where a lane of the road chained before the entrance links to more than one entrance lane
        (SUMO picks the continuation itself), it starts on its from-lane, at the entrance edge's
        start and no faster than lets it stop before the junction. Also returns whether the arrival
        lane was pinned (SUMO's own lane changes then take the copy there)."""
        sumo = self.sumo
        lane = self.by_id[p.planned_lane_id]
        exit_edge, past_m = edge_of(lane.to_lane_id), p.length_m + self.exit_margin_m
        pinned = p.arrival_lane == "current" and exit_edge in p.route_edges \
            and float(sumo.lane.getLength(lane.to_lane_id)) >= past_m
        if pinned:
            p = replace(p, route_edges=p.route_edges[:p.route_edges.index(exit_edge) + 1],
                        arrival_lane=str(index_of(lane.to_lane_id)), arrival_pos_m=past_m)
        entrance = edge_of(lane.from_lane_id)
        if p.route_edges[0] != entrance and entrance in p.route_edges:
            at, k = f"{p.route_edges[0]}_{p.depart_lane_index}", p.route_edges.index(entrance)
            for nxt in p.route_edges[1:k + 1]:
                links = [link[0] for link in sumo.lane.getLinks(at) if sumo.lane.getEdgeID(link[0]) == nxt]
                if len(links) != 1:
                    room_m = max(0.0, float(sumo.lane.getLength(lane.from_lane_id)) - p.length_m - 5.0)
                    return replace(p, route_edges=p.route_edges[k:], depart_lane_index=index_of(lane.from_lane_id),
                                   depart_speed_mps=min(p.depart_speed_mps, 0.98 * float(np.sqrt(
                                       2.0 * p.decel_mps2 * room_m)))), pinned
                at = links[0]
        return p, pinned

    def _mode(self, plans, mode: int) -> None:
        for p in plans:
            if p.vehicle_id in self.gone:
                continue
            try:
                self.sumo.vehicle.setLaneChangeMode(p.vehicle_id, mode)
            except self.sumo.TraCIException:  # skipped at insertion (max-depart-delay): no longer known
                pass


def _driven_lane(per_step: list[dict], vehicle_id: str, matcher: PathMatcher, max_steps: int) -> VirtualLane | None:
    """The virtual lane a just-arrived vehicle drove, from its last recorded lanes back to the lane
    before the junction (at most `max_steps` back); the labeller decides again at the end."""

    seen: list[str] = []
    inside = False
    for d in islice(reversed(per_step), max_steps):
        row = d.get(vehicle_id)
        if row is None:
            if seen:
                break
            continue
        lane = row[VAR_LANE_ID]
        if not seen or seen[-1] != lane:
            seen.append(lane)
        if matcher.inside(lane):
            inside = True
        elif inside:
            break
    return matcher.match(seen[::-1])


@contextmanager
def _gc_paused():
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def bare_run(sumo, steps: int) -> None:
    """The same simulation without recording: the benchmark's reference."""
    for _ in range(steps):
        sumo.simulationStep()


def _flatten(per_step: list[dict], step_length_s: float, finished, collided, teleported, steps: int) -> Recording:
    """The rows of the finished vehicles (the only ones labelled), by C-level iteration over the
    fetched dicts: ids and lanes become integer codes into tables of their distinct values, each
    variable one list, and numpy does the rest."""
    counts = np.fromiter(map(len, per_step), dtype=np.int64, count=len(per_step))
    step_index = np.repeat(np.arange(1, len(per_step) + 1), counts)
    ids = list(chain.from_iterable(per_step))
    names = list(dict.fromkeys(ids))  # vehicles in order of first appearance
    codes = _codes(ids, names)
    done = set(finished)
    mask = np.fromiter(map(done.__contains__, names), dtype=bool, count=len(names))[codes]
    codes, step_index = codes[mask], step_index[mask]
    rows = list(compress(chain.from_iterable(map(dict.values, per_step)), mask.tolist()))
    n = len(rows)
    lanes = [r[VAR_LANE_ID] for r in rows]
    lane_names = list(dict.fromkeys(lanes))
    lane_codes = _codes(lanes, lane_names)
    # Group rows by vehicle (first appearance order), keeping time order inside each group.
    perm = np.argsort(codes, kind="stable")
    return Recording(
        vehicle_ids=np.array(names, dtype=str)[codes[perm]] if n else np.zeros(0, dtype=str),
        time_s=np.round(step_index[perm] * step_length_s, 6),
        front_xy_m=np.fromiter(chain.from_iterable([r[VAR_POSITION] for r in rows]), dtype=float,
                               count=2 * n).reshape(n, 2)[perm],
        angle_deg=np.fromiter([r[VAR_ANGLE] for r in rows], dtype=float, count=n)[perm],
        speed_mps=np.fromiter([r[VAR_SPEED] for r in rows], dtype=float, count=n)[perm],
        lane_ids=np.array(lane_names, dtype=str)[lane_codes[perm]] if n else np.zeros(0, dtype=str),
        finished=finished,
        collided=collided,
        teleported=teleported,
        sim_time_s=round(steps * step_length_s, 6),
        steps=steps,
    )


def _codes(values: list[str], table: list[str]) -> np.ndarray:
    """(N,) int64: each value's index in `table` (which holds every value once)."""
    index = dict(zip(table, range(len(table))))
    return np.fromiter(map(index.__getitem__, values), dtype=np.int64, count=len(values))
