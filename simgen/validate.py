"""`simgen validate`: is a dataset what it claims to be? Schema, labels against the map, physics.

Every check names what failed (file, trajectory, frame). Checks on positions use the clean ground
truth (`x_true_m`, `y_true_m`), so a dataset with perception noise validates as well.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pyarrow as pa

from netgen.errors import InputError
from netgen.geometry import wrap_angle
from netgen.intersection import Intersection
from simgen.config import RunConfig
from simgen.dataset import FRAME_SCHEMA, SPLITS, is_curved, read_frames, read_manifest, read_map, shard_path, sorted_columns
from simgen.label import close_pairs, goal_crossings, implausible_steps, standing_runs
from simgen.run import GENERATOR

MAX_SPEED_MPS = 70.0
MAX_PROBLEMS_PER_SHARD = 5


@dataclass
class Report:
    problems: list[str] = field(default_factory=list)
    counts: dict[str, dict[str, int]] = field(default_factory=dict)  # split -> intersections, trajectories, frames

    @property
    def ok(self) -> bool:
        return not self.problems


def validate(data_dir) -> Report:
    """Check every shard listed in the manifest; a missing manifest is bad input (raises)."""
    manifest = read_manifest(data_dir)
    # simgen drops vehicles that stood too long inside the junction; imported real tracks are what
    # they are. Data from before the rule are held to its default.
    run = manifest.config.get("run", {})
    max_standing_s = (run.get("max_junction_standing_s", RunConfig.max_junction_standing_s)
                      if manifest.generator == GENERATOR else None)
    report = Report()
    for iid in sorted(manifest.intersections):
        info = manifest.intersections[iid]
        split = info.get("split")
        counts = report.counts.setdefault(str(split), {"intersections": 0, "trajectories": 0, "frames": 0})
        if split not in (*SPLITS, "all"):
            report.problems.append(f"manifest: intersection {iid}: unknown split {split!r}")
        try:
            intersection = read_map(data_dir, iid)
            table = read_frames(data_dir, iid)
        except InputError as exc:
            report.problems.append(str(exc))
            continue
        found = check_shard(str(shard_path(data_dir, iid)), iid, intersection, table, info, max_standing_s)
        report.problems.extend(found)
        counts["intersections"] += 1
        counts["trajectories"] += len(np.unique(table.column("trajectory_id").to_numpy(zero_copy_only=False)))
        counts["frames"] += table.num_rows
    return report


def check_shard(name: str, iid: str, intersection: Intersection, table: pa.Table, info: dict,
                max_junction_standing_s: float | None = None) -> list[str]:
    """Problems of one shard (at most a few per kind, each naming where)."""
    problems = _check_schema(name, table)
    if problems:
        return problems
    col, offsets = sorted_columns(table)
    if np.any(col["intersection_id"] != iid):
        problems.append(f"{name}: rows of another intersection ({sorted(set(col['intersection_id']) - {iid})[:3]})")
    tid = col["trajectory_id"]
    starts, ends = offsets[:-1], offsets[1:]
    if info.get("trajectories") is not None and info["trajectories"] != len(starts):
        problems.append(f"{name}: {len(starts)} trajectories, the manifest says {info['trajectories']}")
    if info.get("frames") is not None and info["frames"] != len(tid):
        problems.append(f"{name}: {len(tid)} frames, the manifest says {info['frames']}")
    problems += _check_labels(name, intersection, col, starts, ends)
    problems += _check_motion(name, col, starts)
    problems += _check_collisions(name, col)
    if max_junction_standing_s is not None:
        problems += _check_stalls(name, col, starts, max_junction_standing_s)
    return problems[: 4 * MAX_PROBLEMS_PER_SHARD]


def _check_schema(name: str, table: pa.Table) -> list[str]:
    out = []
    for f in FRAME_SCHEMA:
        got = table.schema.field(f.name).type
        if got != f.type:
            out.append(f"{name}: column {f.name} has type {got}, expected {f.type}")
        elif not f.nullable and table.column(f.name).null_count:
            out.append(f"{name}: column {f.name} has {table.column(f.name).null_count} nulls")
    for f in ("x_m", "y_m", "heading_rad", "x_true_m", "y_true_m", "heading_true_rad", "speed_mps", "timestamp_s"):
        if not out and not np.all(np.isfinite(table.column(f).to_numpy())):
            out.append(f"{name}: column {f} has non-finite values")
    return out


def _check_labels(name: str, intersection: Intersection, col: dict, starts, ends) -> list[str]:
    out: list[str] = []
    goals = {g.goal_id: g for g in intersection.goals}
    lanes = {v.lane_id: v for v in intersection.lanes}
    xy = np.stack([col["x_true_m"], col["y_true_m"]], axis=1)
    for a, b in zip(starts, ends):
        if len(out) >= MAX_PROBLEMS_PER_SHARD:
            break
        tid = col["trajectory_id"][a]
        goal_id, lane_id = col["goal_id"][a], col["lane_label_id"][a]
        if np.any(col["goal_id"][a:b] != goal_id) or np.any(col["lane_label_id"][a:b] != lane_id):
            out.append(f"{name}: trajectory {tid}: its labels change between frames")
            continue
        if goal_id not in goals:
            out.append(f"{name}: trajectory {tid}: goal {goal_id!r} is not an exit of the map")
            continue
        if lane_id is not None:
            lane = lanes.get(lane_id)
            if lane is None:
                out.append(f"{name}: trajectory {tid}: virtual lane {lane_id!r} is not in the map")
                continue
            if lane.goal_id != goal_id:
                out.append(f"{name}: trajectory {tid}: lane {lane_id} leads to {lane.goal_id}, not its goal {goal_id}")
                continue
        if not np.any(goal_crossings(xy[a:b], goals[goal_id])):
            out.append(f"{name}: trajectory {tid}: never crosses the goal line of {goal_id}")
            continue
        if bool(col["is_curved"][a]) != is_curved(col["heading_true_rad"][a:b]):
            out.append(f"{name}: trajectory {tid}: is_curved={bool(col['is_curved'][a])} disagrees with its headings")
    return out


def _check_motion(name: str, col: dict, starts) -> list[str]:
    """Time and frame strictly increasing, no jump beyond what the speed allows, speeds plausible."""
    out = []
    same = np.ones(len(col["frame"]) - 1 if len(col["frame"]) else 0, dtype=bool)
    same[starts[1:] - 1] = False  # steps between two trajectories do not count
    dt = np.diff(col["timestamp_s"])[same]
    dframe = np.diff(col["frame"])[same]
    tid = col["trajectory_id"][:-1][same]
    frame = col["frame"][:-1][same]
    if np.any(col["frame"][starts] != 0):
        out.append(f"{name}: a trajectory does not start at frame 0")
    bad = np.flatnonzero((dt <= 0) | (dframe <= 0))
    if len(bad):
        k = bad[0]
        out.append(f"{name}: trajectory {tid[k]}: time or frame does not increase after frame {frame[k]}")
    xy = np.stack([col["x_true_m"], col["y_true_m"]], axis=1)
    speed = col["speed_mps"].astype(float)
    jump, flip = implausible_steps(col["timestamp_s"], xy, col["heading_true_rad"], speed)
    step = np.linalg.norm(np.diff(xy, axis=0), axis=1)[same]
    bad = np.flatnonzero(jump[same])
    if len(bad):
        k = bad[0]
        out.append(f"{name}: trajectory {tid[k]}: jumps {step[k]:.2f} m after frame {frame[k]} "
                   f"({len(bad)} jumps; a teleport?)")
    bad = np.flatnonzero(flip[same])
    if len(bad):
        k = bad[0]
        dh = np.degrees(np.abs(wrap_angle(np.diff(col["heading_true_rad"])))[same][k])
        out.append(f"{name}: trajectory {tid[k]}: heading flips by {dh:.0f} deg after frame {frame[k]}")
    if np.any((speed < -0.01) | (speed > MAX_SPEED_MPS)):
        out.append(f"{name}: speeds outside [0, {MAX_SPEED_MPS}] m/s")
    return out


def _check_collisions(name: str, col: dict) -> list[str]:
    """Two different vehicles whose centres come within COLLISION_DISTANCE_M at the same instant."""
    pairs = close_pairs(col["timestamp_s"], col["x_true_m"], col["y_true_m"], col["trajectory_id"])
    if len(pairs) == 0:
        return []
    i, j = pairs[0]
    gap = np.hypot(col["x_true_m"][j] - col["x_true_m"][i], col["y_true_m"][j] - col["y_true_m"][i])
    return [f"{name}: collision at t={col['timestamp_s'][i]:.2f} s: {col['trajectory_id'][i]} and "
            f"{col['trajectory_id'][j]} {gap:.2f} m apart ({len(pairs)} close frames)"]


def _check_stalls(name: str, col: dict, starts, max_standing_s: float) -> list[str]:
    """A vehicle standing longer than the run's max_junction_standing_s inside the junction."""
    new_track = np.zeros(len(col["timestamp_s"]), dtype=bool)
    new_track[starts] = True
    first, span = standing_runs(col["timestamp_s"], col["speed_mps"], col["dist_to_entry_m"] <= 0, new_track)
    longest: dict[str, float] = {}
    for k in np.flatnonzero(span > max_standing_s):
        tid = col["trajectory_id"][first[k]]
        longest[tid] = max(longest.get(tid, 0.0), float(span[k]))
    return [f"{name}: trajectory {tid}: stands {stood:.1f} s inside the junction "
            f"(more than max_junction_standing_s = {max_standing_s:g} s: a gridlock)"
            for tid, stood in list(longest.items())[:MAX_PROBLEMS_PER_SHARD]]
