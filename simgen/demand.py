"""Randomized demand for one intersection: which vehicles, of which kind, on which movement, when.

Pure numpy: the simulator only hands in what it knows about the lanes (`LaneInfo`). Each virtual
lane gets its own Poisson stream, so every movement (u-turns and rare turns included) is driven
about as often as the common ones; the stream rate is redrawn per entrance and demand window,
log-uniformly from free flow to saturation.
"""

from __future__ import annotations

from dataclasses import dataclass

from collections import Counter

import numpy as np

from netgen.intersection import Intersection, VirtualLane
from simgen.config import VEHICLE_CLASSES, TrafficConfig, VehicleClass

# Only cars and motorcycles turn round inside a junction: SUMO folds longer vehicles through a
# U-turn of a few metres, and their centre never crosses the exit's goal line.
UTURN_MAX_LENGTH_M = 5.5
MIN_VEHICLES_PER_LANE = 2
LAT_ALIGNMENTS = ("center", "center", "right", "left", "arbitrary", "nice", "compact")


@dataclass(frozen=True)
class LaneInfo:
    """What the simulation says about one SUMO lane."""

    length_m: float
    speed_limit_mps: float
    allowed: frozenset[str]  # SUMO vClasses allowed on the lane


@dataclass(frozen=True)
class VehiclePlan:
    """One vehicle: its movement (virtual lane it is sent along), its type and its departure."""

    vehicle_id: str
    planned_lane_id: str  # the virtual lane it is routed along (its label is what it actually drives)
    from_edge: str
    to_edge: str
    depart_lane_index: int
    arrival_lane_index: int
    arrival_pos_m: float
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
    lat_alignment: str
    max_speed_lat_mps: float
    lc_assertive: float
    lc_speed_gain: float
    impatience: float


def edge_of(lane_id: str) -> str:
    return lane_id.rsplit("_", 1)[0]


def index_of(lane_id: str) -> int:
    return int(lane_id.rsplit("_", 1)[1])


def _uniform(rng: np.random.Generator, bounds: tuple[float, float]) -> float:
    return float(rng.uniform(bounds[0], bounds[1]))


def _departure_times(rng: np.random.Generator, lanes: tuple[VirtualLane, ...], cfg: TrafficConfig,
                     horizon_s: float) -> list[tuple[float, int]]:
    """(depart time, virtual lane index) of every arrival of every lane's Poisson stream, by time."""
    n_windows = max(1, int(np.ceil(horizon_s / cfg.demand_window_s)))
    entrances = sorted({v.entrance_id for v in lanes})
    log_lo, log_hi = np.log(cfg.flow_per_movement_vph_min), np.log(cfg.flow_per_movement_vph_max)
    # [entrances, windows] vehicles per hour per virtual lane
    flow_vph = np.exp(rng.uniform(log_lo, log_hi, size=(len(entrances), n_windows)))
    row = {e: k for k, e in enumerate(entrances)}
    events = []
    for li, lane in enumerate(lanes):
        for w in range(n_windows):
            rate_per_s = flow_vph[row[lane.entrance_id], w] / 3600.0
            t0 = w * cfg.demand_window_s
            n = rng.poisson(rate_per_s * cfg.demand_window_s)
            times = np.sort(t0 + rng.uniform(0.0, cfg.demand_window_s, size=n))
            events.extend((float(t), li) for t in times if t < horizon_s)
    events.sort()
    return events


def _pick_class(rng: np.random.Generator, allowed: frozenset[str], uturn: bool) -> VehicleClass:
    ok = [c for c in VEHICLE_CLASSES if (not allowed or c.sumo_vclass in allowed)
          and not (uturn and c.length_m[1] > UTURN_MAX_LENGTH_M)]
    shares = np.array([c.share for c in ok])
    return ok[int(rng.choice(len(ok), p=shares / shares.sum()))]


def plan_demand(intersection: Intersection, lane_info: dict[str, LaneInfo], cfg: TrafficConfig,
                rng: np.random.Generator, horizon_s: float, max_vehicles: int) -> list[VehiclePlan]:
    """The first `max_vehicles` departures within `horizon_s`, each with its own drawn vehicle type."""
    lanes = tuple(v for v in intersection.lanes if v.from_lane_id in lane_info and v.to_lane_id in lane_info)
    entrance_lanes = {e.entrance_id: e.lane_ids for e in intersection.entrances}
    events = _departure_times(rng, lanes, cfg, horizon_s)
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
        src, dst = lane_info[lane.from_lane_id], lane_info[lane.to_lane_id]
        allowed = src.allowed & dst.allowed if src.allowed and dst.allowed else (src.allowed or dst.allowed)
        vc = _pick_class(rng, allowed, lane.is_uturn)
        depart_lane = lane.from_lane_id
        others = [l for l in entrance_lanes.get(lane.entrance_id, ()) if l != lane.from_lane_id and l in lane_info
                  and (not lane_info[l].allowed or vc.sumo_vclass in lane_info[l].allowed)]
        if others and rng.random() < cfg.lane_change_share:
            depart_lane = others[int(rng.integers(len(others)))]
        length_m = _uniform(rng, vc.length_m)
        decel = _uniform(rng, vc.decel_mps2)
        max_speed = _uniform(rng, vc.max_speed_mps)
        speed_factor = float(np.clip(rng.normal(cfg.speed_factor_mean, cfg.speed_factor_std), 0.6, 1.5))
        # SUMO refuses a departure faster than the vehicle's own desired speed on that lane.
        desired = min(src.speed_limit_mps * speed_factor, max_speed)
        plans.append(VehiclePlan(
            vehicle_id=f"v{k:05d}",
            planned_lane_id=lane.lane_id,
            from_edge=edge_of(lane.from_lane_id),
            to_edge=edge_of(lane.to_lane_id),
            depart_lane_index=index_of(depart_lane),
            arrival_lane_index=index_of(lane.to_lane_id),
            arrival_pos_m=float(min(dst.length_m, length_m + cfg.exit_margin_m)),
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
            impatience=float(rng.uniform(0.0, 0.6)),
        ))
    return plans
