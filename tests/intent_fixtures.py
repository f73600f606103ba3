"""Tiny hand-built junctions and trajectory datasets for the intent tests (no SUMO needed).

A junction has arms at given compass-free angles (radians ccw from +x), one lane each way,
right-hand traffic; every entrance connects to every other arm's exit by a virtual lane made of a
straight approach, a quadratic-Bezier connector and a straight departure. Trajectories follow one
virtual lane's centerline at constant speed with small lateral and heading noise.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

from netgen.geometry import arc_length_m, point_at_s, resample_polyline, wrap_angle
from netgen.intersection import (ControlType, DrivingSide, Entrance, ExitGoal, Intersection,
                                 VirtualLane)
from simgen.dataset import Manifest, frames_table, write_manifest, write_shard

LANE_WIDTH_M = 3.5
JUNCTION_RADIUS_M = 10.0
UPSTREAM_M = 60.0
DOWNSTREAM_M = 30.0


def _unit(angle: float) -> np.ndarray:
    return np.array([np.cos(angle), np.sin(angle)])


def _right(direction: np.ndarray) -> np.ndarray:
    return np.array([direction[1], -direction[0]])


def make_junction(intersection_id: str, arm_angles_rad: list[float],
                  center_xy_m: tuple[float, float] = (0.0, 0.0)) -> Intersection:
    """A junction with one arm per angle; virtual lanes between every pair of different arms."""
    c = np.asarray(center_xy_m, dtype=float)
    entrances, goals, lanes = [], [], []
    for k, ang in enumerate(arm_angles_rad):
        out_dir = _unit(ang)  # leaving the junction along this arm
        in_dir = -out_dir
        edge = c + JUNCTION_RADIUS_M * out_dir
        # exit lane: right of out_dir; goal line from road boundary (row 0) to separator (row 1)
        goals.append(ExitGoal(goal_id=f"out{k}", road_id=f"arm{k}",
                              line_xy_m=np.stack([edge + LANE_WIDTH_M * _right(out_dir), edge]),
                              heading_rad=float(ang), lane_count=1))
        entrances.append(Entrance(entrance_id=f"in{k}", road_id=f"arm{k}",
                                  line_xy_m=np.stack([edge, edge + LANE_WIDTH_M * _right(in_dir)]),
                                  heading_rad=float(wrap_angle(ang + np.pi)), lane_ids=(f"in{k}_0",)))
    for a, ang_a in enumerate(arm_angles_rad):
        in_dir = -_unit(ang_a)
        entry = c + JUNCTION_RADIUS_M * _unit(ang_a) + 0.5 * LANE_WIDTH_M * _right(in_dir)
        for b, ang_b in enumerate(arm_angles_rad):
            if a == b:
                continue
            out_dir = _unit(ang_b)
            exit_pt = c + JUNCTION_RADIUS_M * out_dir + 0.5 * LANE_WIDTH_M * _right(out_dir)
            lanes.append(_virtual_lane(f"in{a}_0>out{b}_0", f"out{b}", f"in{a}", entry, in_dir, exit_pt, out_dir))
    return Intersection(
        intersection_id=intersection_id, source="intent-fixture", junction_ids=(intersection_id,),
        control=ControlType.PRIORITY, driving_side=DrivingSide.RIGHT, center_xy_m=c,
        outline_xy_m=c + JUNCTION_RADIUS_M * np.stack([_unit(t) for t in np.linspace(0, 2 * np.pi, 17)[:-1]]),
        entrances=tuple(entrances), goals=tuple(goals), lanes=tuple(lanes))


def _virtual_lane(lane_id, goal_id, entrance_id, entry, in_dir, exit_pt, out_dir) -> VirtualLane:
    # Bezier control point: where the approach and departure tangent lines meet (midpoint if parallel)
    m = np.stack([in_dir, -out_dir], axis=1)
    if abs(np.linalg.det(m)) < 1e-6:
        ctrl = 0.5 * (entry + exit_pt)
    else:
        t = np.linalg.solve(m, exit_pt - entry)
        ctrl = entry + t[0] * in_dir
    u = np.linspace(0.0, 1.0, 40)[:, None]
    connector = (1 - u) ** 2 * entry + 2 * u * (1 - u) * ctrl + u ** 2 * exit_pt
    before = entry - UPSTREAM_M * in_dir
    after = exit_pt + DOWNSTREAM_M * out_dir
    raw = np.concatenate([before[None], connector, after[None]])
    centerline = resample_polyline(raw, 1.0)
    entry_s = UPSTREAM_M
    exit_s = UPSTREAM_M + float(arc_length_m(connector)[-1])
    return VirtualLane(lane_id=lane_id, goal_id=goal_id, entrance_id=entrance_id, from_lane_id=lane_id.split(">")[0],
                       to_lane_id=lane_id.split(">")[1], via_ids=(f":{lane_id}",), centerline_xy_m=centerline,
                       entry_s_m=entry_s, exit_s_m=exit_s)


def follow_lane(lane: VirtualLane, rng: np.random.Generator, step_s: float, *, start_before_entry_m: float = 40.0,
                end_after_exit_m: float = 5.0, speed_mps: float | None = None, noise_m: float = 0.1,
                lateral_m: float | None = None) -> dict[str, np.ndarray]:
    """Frames of a vehicle driving along a virtual lane's centerline at constant speed."""
    speed = float(rng.uniform(6.0, 14.0)) if speed_mps is None else speed_mps
    lateral = float(rng.normal(0.0, 0.3)) if lateral_m is None else lateral_m
    s_start = lane.entry_s_m - start_before_entry_m
    s_end = lane.exit_s_m + end_after_exit_m
    n = int((s_end - s_start) / (speed * step_s)) + 1
    t = np.arange(n) * step_s
    s = s_start + speed * t
    line = lane.centerline_xy_m
    xy = point_at_s(line, s)
    ahead = point_at_s(line, s + 0.5)
    behind = point_at_s(line, s - 0.5)
    tangent = ahead - behind
    heading = np.arctan2(tangent[:, 1], tangent[:, 0])
    normal_left = np.stack([-np.sin(heading), np.cos(heading)], axis=1)
    xy_true = xy + lateral * normal_left
    xy_obs = xy_true + rng.normal(0.0, noise_m, size=xy.shape)
    heading_obs = wrap_angle(heading + rng.normal(0.0, 0.02, size=n))
    dist_to_entry = lane.entry_s_m - s
    return {"timestamp_s": t, "xy_true": xy_true, "xy": xy_obs, "heading_true": heading, "heading": heading_obs,
            "speed": np.full(n, speed), "dist_to_entry": dist_to_entry, "time_to_entry": dist_to_entry / speed}


def trajectory_columns(intersection: Intersection, rng: np.random.Generator, n_per_lane: int, step_s: float,
                       speed_of: Callable[[VirtualLane], float] | None = None, **kwargs) -> dict[str, list | np.ndarray]:
    """FRAME_SCHEMA columns for n_per_lane trajectories along each virtual lane (at `speed_of(lane)` m/s if given)."""
    cols: dict[str, list] = {k: [] for k in (
        "intersection_id", "trajectory_id", "frame", "timestamp_s", "x_m", "y_m", "heading_rad", "speed_mps",
        "accel_mps2", "x_true_m", "y_true_m", "heading_true_rad", "dist_to_entry_m", "time_to_entry_s", "goal_id",
        "lane_label_id", "source_lane_id", "vehicle_class", "is_curved")}
    k = 0
    for lane in intersection.lanes:
        for _ in range(n_per_lane):
            f = follow_lane(lane, rng, step_s, **({"speed_mps": speed_of(lane)} if speed_of else {}), **kwargs)
            n = len(f["timestamp_s"])
            turn = abs(float(wrap_angle(f["heading_true"][-1] - f["heading_true"][0])))
            cols["intersection_id"] += [intersection.intersection_id] * n
            cols["trajectory_id"] += [f"{intersection.intersection_id}-{k:04d}"] * n
            cols["frame"] += list(range(n))
            cols["timestamp_s"] += list(f["timestamp_s"] + 100.0 + 7.0 * k)
            cols["x_m"] += list(f["xy"][:, 0])
            cols["y_m"] += list(f["xy"][:, 1])
            cols["heading_rad"] += list(f["heading"])
            cols["speed_mps"] += list(f["speed"])
            cols["accel_mps2"] += [0.0] * n
            cols["x_true_m"] += list(f["xy_true"][:, 0])
            cols["y_true_m"] += list(f["xy_true"][:, 1])
            cols["heading_true_rad"] += list(f["heading_true"])
            cols["dist_to_entry_m"] += list(f["dist_to_entry"])
            cols["time_to_entry_s"] += list(f["time_to_entry"])
            cols["goal_id"] += [lane.goal_id] * n
            cols["lane_label_id"] += [lane.lane_id] * n
            s_m = lane.entry_s_m - f["dist_to_entry"]  # the lane under the vehicle: approach, connector, exit
            cols["source_lane_id"] += [lane.from_lane_id if s < lane.entry_s_m else lane.via_ids[0] if s < lane.exit_s_m
                                       else lane.to_lane_id for s in s_m]
            cols["vehicle_class"] += ["passenger"] * n
            cols["is_curved"] += [turn > np.radians(30.0)] * n
            k += 1
    return cols


def fixture_junctions() -> dict[str, tuple[Intersection, str]]:
    """Four small junctions and their splits: two for training, one for validation, one unseen test."""
    return {
        "t3a": (make_junction("t3a", [0.0, np.pi / 2, np.pi]), "train"),
        "x4a": (make_junction("x4a", [0.0, np.pi / 2, np.pi, 3 * np.pi / 2], (200.0, 50.0)), "train"),
        "x4v": (make_junction("x4v", [0.3, 1.8, 3.3, 4.9], (-100.0, 0.0)), "val"),
        "y3t": (make_junction("y3t", [0.2, 1.9, 0.2 + np.pi], (50.0, -300.0)), "test"),
    }


def write_fixture_dataset(data_dir: Path, *, n_per_lane: int = 4, step_s: float = 0.04, seed: int = 0,
                          id_prefix: str = "", **kwargs) -> Path:
    """A complete dataset folder (manifest, maps, frames) built from fixture_junctions(), their ids
    prefixed with `id_prefix`."""
    rng = np.random.default_rng(seed)
    data_dir = Path(data_dir)
    manifest = Manifest(generator="intent-fixture", generator_version="1", config={"n_per_lane": n_per_lane},
                        seed=seed, step_length_s=step_s)
    for iid, (junction, split) in fixture_junctions().items():
        iid = id_prefix + iid
        junction = replace(junction, intersection_id=iid)
        cols = trajectory_columns(junction, rng, n_per_lane, step_s, **kwargs)
        write_shard(data_dir, junction, frames_table(cols))
        manifest.intersections[iid] = {"split": split, "trajectories": len(set(cols["trajectory_id"])),
                                       "frames": len(cols["frame"])}
    write_manifest(data_dir, manifest)
    return data_dir
