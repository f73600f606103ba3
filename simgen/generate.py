"""One intersection end to end, inside a worker process: map, demand, simulation, labels, shard."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pyarrow as pa

from netgen.intersection import Intersection
from simgen.config import VEHICLE_CLASSES, RunConfig
from simgen.dataset import FRAME_SCHEMA, frames_table, write_shard
from simgen.demand import plan_demand
from simgen.label import Labelled, PathMatcher, label_recording
from simgen.library import IntersectionJob, stable_seed
from simgen.noise import perceive
from simgen.simulate import (add_demand, approaches, fix_traffic_lights, intersection_lane_ids, lane_infos, record,
                             recording_node, recording_radius_m, sumo_session)


@dataclass(frozen=True)
class IntersectionResult:
    """What a worker reports back: the manifest entry of one intersection, or why it failed."""

    intersection_id: str
    split: str
    error: str | None = None
    info: dict = field(default_factory=dict)
    wall_s: float = 0.0


def build_table(intersection_id: str, trajectories: list[Labelled], cfg: RunConfig, seed: int) -> pa.Table:
    """The FRAME_SCHEMA table of an intersection's trajectories (noise applied if enabled)."""
    if not trajectories:
        return FRAME_SCHEMA.empty_table()
    lengths = np.array([len(t.time_s) for t in trajectories])
    n = int(lengths.sum())
    starts = np.concatenate([[0], np.cumsum(lengths)[:-1]])
    frame = np.arange(n) - np.repeat(starts, lengths)
    first = frame == 0
    last = np.zeros(n, dtype=bool)
    last[starts + lengths - 1] = True
    xy = np.concatenate([t.centre_xy_m for t in trajectories])  # [N, 2]
    heading = np.concatenate([t.heading_rad for t in trajectories])
    rng = np.random.default_rng([seed, 1])  # its own stream: noise on or off leaves the traffic alone
    noisy_xy, noisy_heading, keep = perceive(xy, heading, first, last, cfg.noise, rng)

    def per_traj(values) -> np.ndarray:
        return np.repeat(np.array(values, dtype=object), lengths)

    columns = {
        "intersection_id": np.full(n, intersection_id, dtype=object),
        "trajectory_id": per_traj([t.trajectory_id for t in trajectories]),
        "frame": frame.astype(np.int32),
        "timestamp_s": np.concatenate([t.time_s for t in trajectories]),
        "x_m": noisy_xy[:, 0],
        "y_m": noisy_xy[:, 1],
        "heading_rad": noisy_heading,
        "speed_mps": np.concatenate([t.speed_mps for t in trajectories]).astype(np.float32),
        "accel_mps2": np.concatenate([t.accel_mps2 for t in trajectories]).astype(np.float32),
        "x_true_m": xy[:, 0],
        "y_true_m": xy[:, 1],
        "heading_true_rad": heading,
        "source_lane_id": np.concatenate([t.source_lane_ids for t in trajectories]).astype(object),
        "dist_to_entry_m": np.concatenate([t.dist_to_entry_m for t in trajectories]).astype(np.float32),
        "time_to_entry_s": np.concatenate([t.time_to_entry_s for t in trajectories]).astype(np.float32),
        "goal_id": per_traj([t.lane.goal_id for t in trajectories]),
        "lane_label_id": per_traj([t.lane.lane_id for t in trajectories]),
        "vehicle_class": per_traj([t.vehicle_class for t in trajectories]),
        "is_curved": np.repeat(np.array([t.is_curved for t in trajectories]), lengths),
    }
    columns = {k: v[keep] for k, v in columns.items()}
    return frames_table(columns)


def generate_intersection(job: IntersectionJob, cfg: RunConfig, target: int, out_dir: Path) -> IntersectionResult:
    """Simulate, label and write one intersection; failures come back as a result, not a raise."""
    t0 = time.perf_counter()
    try:
        info = _generate(job, cfg, target, Path(out_dir))
    except Exception as exc:  # one bad intersection must not end the run: report it and go on
        return IntersectionResult(job.intersection_id, job.split, error=f"{type(exc).__name__}: {exc}",
                                  wall_s=time.perf_counter() - t0)
    return IntersectionResult(job.intersection_id, job.split, info=info, wall_s=time.perf_counter() - t0)


def plan_in_session(sumo, intersection, cfg: RunConfig, target: int, rng: np.random.Generator):
    """The demand for one intersection, from what the running simulation knows about its lanes."""
    # Room after the goal line for the longest vehicle to leave it behind before it leaves.
    exit_m = max(c.length_m[1] for c in VEHICLE_CLASSES) + cfg.traffic.exit_margin_m + 5.0
    ways, after = approaches(sumo, intersection, cfg.approach_m, exit_m)
    lanes = lane_infos(sumo, intersection_lane_ids(intersection, ways, after))
    plans = plan_demand(intersection, lanes, ways, after, cfg.traffic, rng, cfg.sim_time_cap_s,
                        max_vehicles=3 * max(target, len(intersection.lanes)) + 20)
    return plans, lanes


def _generate(job: IntersectionJob, cfg: RunConfig, target: int, out_dir: Path) -> dict:
    from netgen.sumo_net import read_intersection

    seed = stable_seed(cfg.seed, job.intersection_id)
    intersection = read_intersection(job.net_path, job.junction_id, intersection_id=job.intersection_id,
                                     include_uturns=cfg.include_uturns)
    # Label against the map exactly as it is saved (JSON rounds coordinates to 0.1 mm), so that a
    # vehicle just past its goal line is past it in the saved map too. The text is saved as it is:
    # encoding the parsed map again gives the same text, at the price of a second (slow) encoding.
    map_text = intersection.to_json()
    intersection = Intersection.from_json(map_text)
    rng = np.random.default_rng(seed)
    with sumo_session(job.net_path, seed, cfg) as sumo:
        signals_changed = fix_traffic_lights(sumo)
        plans, lanes = plan_in_session(sumo, intersection, cfg, target, rng)
        if not plans:
            raise RuntimeError("no vehicle could be planned (no virtual lane known to the simulation)")
        add_demand(sumo, plans)
        node, offset_m = recording_node(sumo, intersection)
        radius_m = recording_radius_m(intersection, lanes, cfg.pre_entry_s, cfg.pre_entry_m) + offset_m
        keepers: dict[str, list] = {}
        for p in plans:
            if not p.changes_lanes:
                keepers.setdefault(p.planned_lane_id, []).append(p)
        rec = record(sumo, node, radius_m, cfg.step_length_s, target, cfg.sim_time_cap_s,
                     {p.vehicle_id: p.planned_lane_id for p in plans}, cfg.stall_s, PathMatcher.of(intersection), keepers,
                     cfg.traffic.exit_margin_m)
    plans = plans + list(rec.added)
    by_id = {p.vehicle_id: p for p in plans}
    labelled, dropped = label_recording(rec, by_id, intersection, target, cfg.step_length_s,
                                        cfg.pre_entry_s, cfg.pre_entry_m, cfg.max_pre_entry_s,
                                        cfg.max_junction_standing_s)
    if not labelled:
        raise RuntimeError(f"no vehicle completed a labelled pass in {rec.sim_time_s:.0f} s of simulation "
                           f"({dict(dropped) or 'none dropped'})")
    table = build_table(job.intersection_id, labelled, cfg, seed)
    write_shard(out_dir, intersection, table, map_text=map_text)
    surplus = dropped.pop("surplus", 0)
    curved = sum(t.is_curved for t in labelled)
    return {
        "split": job.split,
        "net": str(job.net_path.name),
        "junction": job.junction_id,
        "seed": seed,
        "target": target,
        "trajectories": len(labelled),
        "straight": len(labelled) - curved,
        "curved": curved,
        "frames": table.num_rows,
        "virtual_lanes": len(intersection.lanes),
        "virtual_lanes_driven": len({t.lane.lane_id for t in labelled}),
        "vehicles_planned": len(plans),
        "sim_time_s": rec.sim_time_s,
        "recording_radius_m": round(radius_m, 2),
        "signals_changed": signals_changed,
        "dropped": dict(sorted(dropped.items())),
        "surplus": surplus,
    }
