"""Randomized demand for one intersection: which vehicles, of which kind, on which movement, when.

Pure numpy: the simulator only hands in what it knows about the lanes (`LaneInfo`). Each virtual
lane gets its own Poisson stream, so every movement (u-turns and rare turns included) is driven
about as often as the common ones; the stream rate is redrawn per entrance and demand window,
log-uniformly from free flow to saturation.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, replace

import numpy as np

from netgen.intersection import Intersection, VirtualLane
from simgen.config import VEHICLE_CLASSES, TrafficConfig, VehicleClass

# Only cars turn round inside a junction: SUMO folds longer vehicles through a u-turn of a few
# metres (their centre never crosses the exit's goal line), and spins motorcycles on it.
UTURN_CLASSES = ("car",)
MIN_VEHICLES_PER_LANE = 3
LANE_CHANGE_ROOM_M = 50.0
LAT_ALIGNMENTS = ("center", "center", "right", "left", "arbitrary", "nice", "compact")


@dataclass(frozen=True)
class LaneInfo:
    """What the simulation says about one SUMO lane."""

    length_m: float
    speed_limit_mps: float
    allowed: frozenset[str]  # SUMO vClasses allowed on the lane (SUMO lists them all; empty = none)


@dataclass(frozen=True)
class Approach:
    """Where vehicles for one entrance lane start: upstream edges chained in front of it."""

    edges: tuple[str, ...]  # from the first (upstream) edge to the entrance edge itself
    depart_lane_id: str  # a lane of edges[0] leading towards the entrance lane
    first_edge_lane_ids: tuple[str, ...]  # every lane of edges[0]
    length_m: float  # road from the start of the depart lane to the junction
    allowed: frozenset[str] = frozenset({"passenger"})  # classes allowed on every lane of the chain


@dataclass(frozen=True)
class VehiclePlan:
    """One vehicle: its movement (virtual lane it is sent along), its type and its departure."""

    vehicle_id: str
    planned_lane_id: str  # the virtual lane it is routed along (its label is what it actually drives)
    route_edges: tuple[str, ...]  # upstream edges, the entrance edge, the exit edge
    depart_lane_index: int
    arrival_lane: str  # lane index on the last edge, or "current"
    arrival_pos_m: float  # on the last edge
    depart_s: float
    depart_speed_mps: float
    vehicle_class: str
    sumo_vclass: str
    length_m: float
    width_m: float
    min_gap_m: float
    accel_mps2: float
    decel_mps2: float
    max_speed_mps: float
    speed_factor: float
    sigma: float
    tau_s: float
    lat_alignment: str  # a SUMO latAlignment name, or an offset from the lane centre in m ("0.15", left > 0)
    max_speed_lat_mps: float
    lc_assertive: float
    lc_speed_gain: float
    lc_keep_right: float
    changes_lanes: bool  # started beside its planned lane, so it changes lanes before the junction
    impatience: float
    turn_alignment_m: float = 0.0  # rides on the turning side of its lane this far before the turn; 0 = never


def edge_of(lane_id: str) -> str:
    return lane_id.rsplit("_", 1)[0]


def inner_roads(lane_ids) -> tuple[str, ...]:
    """The normal edges among connector pieces (a cluster's inner roads; none at a single node),
    each run of one edge once, in driving order."""
    roads: list[str] = []
    for piece in lane_ids:
        if not piece.startswith(":") and (not roads or roads[-1] != edge_of(piece)):
            roads.append(edge_of(piece))
    return tuple(roads)


def changes_lanes_inside(lane_ids) -> bool:
    """Whether a path's connector pieces change lanes on an inner road (two lanes of one road in a row)."""
    return sum(not piece.startswith(":") for piece in lane_ids) > len(inner_roads(lane_ids))


def index_of(lane_id: str) -> int:
    return int(lane_id.rsplit("_", 1)[1])


def _uniform(rng: np.random.Generator, bounds: tuple[float, float]) -> float:
    return float(rng.uniform(bounds[0], bounds[1]))


def _departure_times(rng: np.random.Generator, lanes: tuple[VirtualLane, ...], cfg: TrafficConfig,
                     horizon_s: float, entrance_scale: dict[str, float] | None = None) -> list[tuple[float, int]]:
    """(depart time, virtual lane index) of every arrival of every lane's Poisson stream, by time;
    `entrance_scale` scales the rates of an entrance's streams (1 where it is not named)."""
    n_windows = max(1, int(np.ceil(horizon_s / cfg.demand_window_s)))
    entrances = sorted({v.entrance_id for v in lanes})
    log_lo, log_hi = np.log(cfg.flow_per_movement_vph_min), np.log(cfg.flow_per_movement_vph_max)
    # [entrances, windows] vehicles per hour per virtual lane
    flow_vph = np.exp(rng.uniform(log_lo, log_hi, size=(len(entrances), n_windows)))
    row = {e: k for k, e in enumerate(entrances)}
    events = []
    for li, lane in enumerate(lanes):
        for w in range(n_windows):
            rate_per_s = flow_vph[row[lane.entrance_id], w] / 3600.0 * (entrance_scale or {}).get(lane.entrance_id, 1.0)
            t0 = w * cfg.demand_window_s
            n = rng.poisson(rate_per_s * cfg.demand_window_s)
            times = np.sort(t0 + rng.uniform(0.0, cfg.demand_window_s, size=n))
            events.extend((float(t), li) for t in times if t < horizon_s)
    events.sort()
    return events


def _arrival(to_lane: str, after: tuple[str, ...], lane_info: dict[str, LaneInfo], past_m: float) -> tuple[str, float]:
    """Where to leave the simulation: `past_m` beyond the start of the exit lane, on its own lane if
    it is long enough, else on the chained edges after it."""
    if not after:
        return str(index_of(to_lane)), float(min(lane_info[to_lane].length_m, past_m))
    left = past_m - lane_info[to_lane].length_m
    for edge in after[:-1]:
        left -= lane_info[f"{edge}_0"].length_m
    last = lane_info[f"{after[-1]}_0"].length_m
    return "current", float(np.clip(left, 0.1, last))


def _pick_class(rng: np.random.Generator, allowed: frozenset[str], uturn: bool) -> VehicleClass:
    ok = [c for c in VEHICLE_CLASSES if c.sumo_vclass in allowed] or [VEHICLE_CLASSES[0]]
    if uturn and any(c.name in UTURN_CLASSES for c in ok):
        ok = [c for c in ok if c.name in UTURN_CLASSES]
    shares = np.array([c.share for c in ok])
    return ok[int(rng.choice(len(ok), p=shares / shares.sum()))]


def cluster_entrance_scale(intersection: Intersection, lanes: tuple[VirtualLane, ...]) -> dict[str, float]:
    """Per entrance of a cluster, the share of the per-movement rate its streams get: entering lanes
    over movements, so an entrance's total stays that of one movement per lane. Through a cluster an
    entrance lane has a stream to every exit (a roundabout's lane to all of them) and the ring or
    inner roads carry them all: at full rate they lock up. Empty for a single node (unchanged there)."""
    if "cluster" not in intersection.meta:
        return {}
    entering = {e.entrance_id: len(e.lane_ids) for e in intersection.entrances}
    movements = Counter(v.entrance_id for v in lanes)
    return {e: min(1.0, entering.get(e, 1) / n) for e, n in movements.items()}


def plan_demand(intersection: Intersection, lane_info: dict[str, LaneInfo], approach: dict[str, Approach],
                after_exit: dict[str, tuple[str, ...]], cfg: TrafficConfig, rng: np.random.Generator,
                horizon_s: float, max_vehicles: int) -> list[VehiclePlan]:
    """The earliest departures within `horizon_s` (at least a few per virtual lane), each with its
    own drawn vehicle type, from the upstream end of the lane's approach to a little past its exit.

    `after_exit[to_lane]` are the edges chained after a short exit lane (lengths in `lane_info`).
    """
    lanes = tuple(v for v in intersection.lanes if v.from_lane_id in approach and v.from_lane_id in lane_info
                  and v.to_lane_id in lane_info and v.to_lane_id in after_exit)
    events = _departure_times(rng, lanes, cfg, horizon_s, cluster_entrance_scale(intersection, lanes))
    # The earliest departures, plus the first few of every lane's stream, so that no movement is
    # left out by a slow stream.
    firsts = Counter()
    chosen = []
    for k, (t, li) in enumerate(events):
        firsts[li] += 1
        if k < max_vehicles or firsts[li] <= MIN_VEHICLES_PER_LANE:
            chosen.append((t, li))
    events = chosen
    plans = []
    for k, (depart_s, li) in enumerate(events):
        lane = lanes[li]
        way = approach[lane.from_lane_id]
        src, dst = lane_info.get(way.depart_lane_id, lane_info[lane.from_lane_id]), lane_info[lane.to_lane_id]
        allowed = way.allowed & lane_info[lane.from_lane_id].allowed & dst.allowed
        vc = _pick_class(rng, allowed, lane.is_uturn)
        depart_lane = way.depart_lane_id
        # A neighbour lane, where the first edge leaves room to change back (SUMO refuses an
        # insertion that needs more lane changes than the road allows).
        others = [l for l in way.first_edge_lane_ids if abs(index_of(l) - index_of(depart_lane)) == 1
                  and l in lane_info and lane_info[l].length_m >= LANE_CHANGE_ROOM_M
                  and vc.sumo_vclass in lane_info[l].allowed]
        changes = bool(others) and rng.random() < cfg.lane_change_share
        if changes:
            depart_lane = others[int(rng.integers(len(others)))]
        length_m = _uniform(rng, vc.length_m)
        decel = _uniform(rng, vc.decel_mps2)
        arrival_lane, arrival_pos = _arrival(lane.to_lane_id, after_exit[lane.to_lane_id], lane_info,
                                             length_m + cfg.exit_margin_m)
        max_speed = _uniform(rng, vc.max_speed_mps)
        speed_factor = float(np.clip(rng.normal(cfg.speed_factor_mean, cfg.speed_factor_std), 0.6, 1.5))
        # SUMO refuses a departure faster than the vehicle's own desired speed on that lane.
        desired = min(src.speed_limit_mps * speed_factor, max_speed)
        # ... or one too fast to stop before the end of its first edge (the next junction).
        room_m = max(0.0, lane_info.get(depart_lane, src).length_m - length_m - 5.0)
        desired = min(desired, float(np.sqrt(2.0 * decel * room_m)))
        plans.append(VehiclePlan(
            vehicle_id=f"v{k:05d}",
            planned_lane_id=lane.lane_id,
            route_edges=(*way.edges, *inner_roads(lane.via_ids), edge_of(lane.to_lane_id), *after_exit[lane.to_lane_id]),
            depart_lane_index=index_of(depart_lane),
            arrival_lane=arrival_lane,
            arrival_pos_m=arrival_pos,
            depart_s=round(depart_s, 2),
            depart_speed_mps=float(0.98 * desired * rng.uniform(cfg.depart_speed_frac_min, cfg.depart_speed_frac_max)),
            vehicle_class=vc.name,
            sumo_vclass=vc.sumo_vclass,
            length_m=length_m,
            width_m=_uniform(rng, vc.width_m),
            min_gap_m=_uniform(rng, vc.min_gap_m),
            accel_mps2=_uniform(rng, vc.accel_mps2),
            decel_mps2=decel,
            max_speed_mps=max_speed,
            speed_factor=speed_factor,
            sigma=float(rng.uniform(cfg.sigma_min, cfg.sigma_max)),
            tau_s=float(rng.uniform(cfg.tau_s_min, cfg.tau_s_max)),
            lat_alignment=LAT_ALIGNMENTS[int(rng.integers(len(LAT_ALIGNMENTS)))],
            max_speed_lat_mps=float(rng.uniform(cfg.max_speed_lat_mps_min, cfg.max_speed_lat_mps_max)),
            lc_assertive=float(rng.uniform(0.8, 2.0)),
            lc_speed_gain=float(rng.uniform(0.5, 2.0)),
            lc_keep_right=float(rng.uniform(0.5, 1.5)),
            changes_lanes=changes,
            impatience=float(rng.uniform(0.0, 0.3)),
        ))
    if cfg.turn_alignment_share > 0.0 and plans:
        # Drawn after everything else, so that switching it on leaves every other draw as it was.
        aligns = rng.random(len(plans)) < cfg.turn_alignment_share
        align_m = np.round(rng.uniform(cfg.turn_alignment_m_min, cfg.turn_alignment_m_max, size=len(plans)))
        plans = [replace(p, turn_alignment_m=float(a)) if on else p for p, a, on in zip(plans, align_m, aligns)]
    if cfg.lateral_offset_share > 0.0 and plans:
        # Last of all, for the same reason; clipped so that a car still fits in a 3 m lane.
        offsets = rng.random(len(plans)) < cfg.lateral_offset_share
        offset_m = np.clip(rng.normal(cfg.lateral_offset_m_mean, cfg.lateral_offset_m_std, size=len(plans)), -0.6, 0.6)
        plans = [replace(p, lat_alignment=f"{d:.2f}") if on else p for p, d, on in zip(plans, offset_m, offsets)]
    return plans
