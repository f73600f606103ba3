"""`simgen validate`: is a dataset what it claims to be? Layout, manifest, completeness, map geometry,
schema, labels against the map, physics of the true and of the recorded columns.

Every check names what failed (file, trajectory, frame). Labels and motion are checked on the clean
ground truth (`x_true_m`, `y_true_m`); the recorded columns the model reads (`x_m`, `y_m`,
`heading_rad`, times, distances to the entry) are held to it within the run's perception noise, to
the map's extent and to the same motion rules, so that corrupted bytes fail here and not in training.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa

from netgen.errors import InputError
from netgen.geometry import point_at_s, wrap_angle
from netgen.intersection import Intersection
from simgen.config import RunConfig, config_from_dict
from simgen.dataset import (FRAME_SCHEMA, SPLITS, Manifest, is_curved, map_path, read_frames, read_manifest, read_map,
                            shard_path, sorted_columns)
from simgen.label import (JUMP_SLACK_M, JUMP_SLACK_MPS, MAX_HEADING_STEP_RAD, close_pairs, ends_on_lane,
                          goal_crossings, implausible_steps, standing_runs)
from simgen.library import stable_seed
from simgen.run import GENERATOR

MAX_SPEED_MPS = 70.0
MAX_PROBLEMS_PER_SHARD = 5
IMPORTED = "intent import "  # the generator of `intent import <source>` datasets (intent.importers.writer)
# What every entry of such a manifest states about its shard (simgen.generate, intent.importers.writer).
SIMGEN_KEYS = ("trajectories", "frames", "curved", "straight", "virtual_lanes", "virtual_lanes_driven", "target",
               "seed", "dropped", "surplus", "sim_time_s")
IMPORTED_KEYS = ("trajectories", "frames", "curved", "straight", "goals", "virtual_lanes", "virtual_lanes_driven")

# Bounds on the recorded columns and the map, each at least twice the most that real data reached
# (simgen over the whole shipped library and the multi-node library, a small run with noise; the
# Argoverse 2 and NGSIM imports; docs/dataset.md#checks-simgen-validate has the figures), but the
# noise bound: 8 standard deviations, which a frame's noise exceeds with a chance of 1e-14.
MAP_MARGIN_M = 100.0  # every position within this of the map's bounding box (its lanes run upstream already)
NOISE_SIGMAS = 8.0  # recorded minus true within this many standard deviations of the run's noise
UNKNOWN_NOISE_M = 5.0  # noise bound for the recorded-motion rule where the generator does not say
EXACT_M = 1e-6  # recorded equals true (no noise): within float rounding
MAX_ABS_HEADING_RAD = 2 * np.pi  # either convention, (-pi, pi] or [0, 2 pi)
STEP_TOLERANCE = 0.5  # each time step within (1 +- this) x frames x step_length_s (imports split at 1.5 steps)
TIME_TO_ENTRY_TOL_S = 0.01  # time_to_entry_s + timestamp_s is one instant, the entry, per trajectory
DIST_SLACK_M = 10.0  # dist_to_entry_m moves like the vehicle, plus this (a real track's projection: up to 4.6 m)
# simgen's speeds (SUMO's) change at most this fast, plus SPEED_SLACK_MPS. Imported speeds come from
# the tracker or from differenced positions and are not held to it (TAF-BW: 20 m/s in 0.1 s).
MAX_ACCEL_MPS2 = 10.0
SPEED_SLACK_MPS = 2.0
MAP_NEAR_M = 50.0  # goal lines, entrance lines, lane connectors and centre within this of the outline's box
LANE_GOAL_NEAR_M = 10.0  # a lane crosses its goal line (the point at exit_s_m) within this of it
LANE_S_TOL_M = 0.5  # 0 <= entry_s_m <= exit_s_m <= length_m, up to the rounding of the saved points


@dataclass(frozen=True)
class Limits:
    """What the manifest says a shard's recorded columns may hold."""

    step_length_s: float | None = None
    position_tol_m: float | None = None  # recorded minus true position; None: not known for this generator
    heading_tol_rad: float | None = None
    max_junction_standing_s: float | None = None
    speed_steps: bool = False  # whether speed_mps is held to MAX_ACCEL_MPS2
    # A real track may end inside the junction on a lane of its goal, cut off by the sensor view; a
    # simulated one always reaches its goal line.
    may_end_inside: bool = False


def shard_limits(manifest: Manifest) -> Limits:
    """The limits a dataset's generator and run configuration set: simgen's noise, or none at all for
    `intent import` (it writes the recorded state as the truth); None where the generator is unknown."""
    step = float(manifest.step_length_s)
    if str(manifest.generator).startswith(IMPORTED):
        return Limits(step, EXACT_M, EXACT_M, may_end_inside=True)
    if manifest.generator != GENERATOR:
        return Limits(step)
    # simgen drops vehicles that stood too long inside the junction; imported real tracks are what
    # they are. Data from before the rule are held to its default (the field's default when read).
    cfg = run_config(manifest)
    if not isinstance(cfg, RunConfig):
        return Limits(step)
    noise = cfg.noise
    sigmas = (noise.position_std_m, noise.heading_std_rad)
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) and 0 <= v < float("inf") for v in sigmas):
        return Limits(step, max_junction_standing_s=cfg.max_junction_standing_s, speed_steps=True)
    on = noise.enabled is True
    return Limits(step, NOISE_SIGMAS * sigmas[0] + EXACT_M if on else EXACT_M,
                  NOISE_SIGMAS * sigmas[1] + EXACT_M if on else EXACT_M, cfg.max_junction_standing_s, speed_steps=True)


@dataclass
class Report:
    problems: list[str] = field(default_factory=list)
    counts: dict[str, dict[str, int]] = field(default_factory=dict)  # split -> intersections, trajectories, frames

    @property
    def ok(self) -> bool:
        return not self.problems


def validate(data_dir) -> Report:
    """Check the folder against the manifest, the manifest against its run, and every listed shard;
    a folder that holds no readable manifest is bad input (raises)."""
    data_dir = Path(data_dir)
    manifest = read_manifest(data_dir)
    limits = shard_limits(manifest)
    report = Report(problems=check_layout(data_dir, manifest) + check_manifest(data_dir / "manifest.json", manifest))
    owner: dict[str, str] = {}  # trajectory id -> the intersection it was first seen in
    for iid in sorted(manifest.intersections):
        info = manifest.intersections[iid]
        counts = report.counts.setdefault(info["split"], {"intersections": 0, "trajectories": 0, "frames": 0})
        if not (shard_path(data_dir, iid).is_file() and map_path(data_dir, iid).is_file()):
            continue  # check_layout has named what is missing
        try:
            intersection = read_map(data_dir, iid)
            table = read_frames(data_dir, iid)
        except InputError as exc:
            report.problems.append(str(exc))
            continue
        report.problems.extend(check_map(str(map_path(data_dir, iid)), intersection))
        name = str(shard_path(data_dir, iid))
        report.problems.extend(check_shard(name, iid, intersection, table, info, limits))
        tids = np.unique(table.column("trajectory_id").to_numpy(zero_copy_only=False))
        again = [t for t in tids if owner.setdefault(t, iid) != iid]
        if again:
            report.problems.append(f"{name}: trajectory {again[0]} is also in {owner[again[0]]} "
                                   f"({len(again)} ids not unique in the dataset)")
        counts["intersections"] += 1
        counts["trajectories"] += len(tids)
        counts["frames"] += table.num_rows
    return report


def check_layout(data_dir: Path, manifest: Manifest) -> list[str]:
    """The files against the manifest: every listed shard and map there, nothing else in frames/ and maps/."""
    out = []
    if not manifest.intersections:
        out.append(f"{data_dir / 'manifest.json'}: lists no intersections")
    for iid in sorted(manifest.intersections):
        out += [f"{path}: missing (listed in the manifest)"
                for path in (map_path(data_dir, iid), shard_path(data_dir, iid)) if not path.is_file()]
    out += [f"{p}: the temporary of an unfinished write (a failed run's leftover)"
            for p in sorted(data_dir.glob(".manifest.json.*.tmp"))]
    for sub, suffix in (("maps", ".json"), ("frames", ".parquet")):
        folder = data_dir / sub
        for p in sorted(folder.iterdir()) if folder.is_dir() else ():
            if p.name.startswith("."):
                out.append(f"{p}: a hidden file, the temporary of an unfinished write (a failed run's leftover?)")
            elif not (p.is_file() and p.name.endswith(suffix)):
                out.append(f"{p}: not a {suffix} file: not part of the dataset")
            elif p.name[: -len(suffix)] not in manifest.intersections:
                out.append(f"{p}: not listed in the manifest (a failed run's leftover?)")
    return out


def check_manifest(name: Path, manifest: Manifest) -> list[str]:
    """What the manifest states that its own entries and its run's configuration must bear out."""
    out = []
    simgen, imported = manifest.generator == GENERATOR, str(manifest.generator).startswith(IMPORTED)
    splits = SPLITS if simgen else ("all",) if imported else (*SPLITS, "all")
    required = SIMGEN_KEYS if simgen else IMPORTED_KEYS if imported else ()
    for iid in sorted(manifest.intersections):
        info = manifest.intersections[iid]
        if info["split"] not in splits:
            out.append(f"{name}: intersection {iid}: split {info['split']!r} is not one of {', '.join(splits)}")
        missing = [k for k in required if k not in info]
        if missing:
            out.append(f"{name}: intersection {iid}: lacks {', '.join(missing)}")
        out += _check_count_fields(name, iid, info)
    if simgen or any("dropped" in info for info in manifest.intersections.values()):
        out += _check_dropped(name, manifest)
    if simgen:
        out += _check_run(name, manifest)
        out += _check_complete(name, manifest)
    if imported:
        without = manifest.config.get("intersections_without_tracks", [])
        if not isinstance(without, list):
            out.append(f"{name}: intersections_without_tracks is not a list")
        elif both := sorted(set(map(str, without)) & set(manifest.intersections)):
            out.append(f"{name}: intersection {both[0]} is listed both with and without tracks")
    return out


def _check_complete(name: Path, manifest: Manifest) -> list[str]:
    """A simgen manifest lists every intersection of the library its run recorded: the ids it was to
    make (simgen.run.library_digest), or, in a manifest from before they were recorded, at least as
    many intersections as network files it hashed (each intersection reads one)."""
    library = manifest.config.get("library")
    if not isinstance(library, dict):
        return []  # from before the hashes: nothing recorded to compare with
    listed = set(manifest.intersections)
    wanted = library.get("intersections")
    if isinstance(wanted, list) and all(isinstance(i, str) for i in wanted):
        missing = sorted(set(wanted) - listed)
        extra = sorted(listed - set(wanted))
        out = []
        if missing:
            out.append(f"{name}: unfinished: {len(missing)} of the {len(set(wanted))} intersections its run was to "
                       f"make are missing ({', '.join(missing[:3])}{', ...' if len(missing) > 3 else ''}); "
                       "a killed or failed run: the same simgen run command continues it")
        if extra:
            out.append(f"{name}: intersection {extra[0]} is not in the library its run recorded "
                       f"({len(extra)} such)")
        return out
    nets = library.get("nets_sha256")
    if isinstance(nets, dict) and len(listed) < len(nets):
        return [f"{name}: unfinished: lists {len(listed)} intersections, its run read {len(nets)} network files "
                "(one intersection each at least); a killed or failed run: the same simgen run command continues it"]
    return []


def _is_count(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def _check_count_fields(name: Path, iid: str, info: dict) -> list[str]:
    out = [f"{name}: intersection {iid}: {k} = {info[k]!r} is not a count"
           for k in ("trajectories", "frames", "curved", "straight", "goals", "virtual_lanes", "virtual_lanes_driven",
                     "target", "surplus") if k in info and not _is_count(info[k])]
    if not out and all(k in info for k in ("trajectories", "curved", "straight")) \
            and info["curved"] + info["straight"] != info["trajectories"]:
        out.append(f"{name}: intersection {iid}: {info['curved']} curved + {info['straight']} straight "
                   f"!= {info['trajectories']} trajectories")
    return out


def _check_dropped(name: Path, manifest: Manifest) -> list[str]:
    """Per-intersection dropped counts add up to the manifest's total."""
    total: Counter = Counter()
    for iid in sorted(manifest.intersections):
        dropped = manifest.intersections[iid].get("dropped", {})
        if not isinstance(dropped, dict) or not all(_is_count(v) for v in dropped.values()):
            return [f"{name}: intersection {iid}: dropped {dropped!r} is not a table of counts"]
        total.update(dropped)
    stated = manifest.dropped
    if dict(+total) != {k: v for k, v in stated.items() if v != 0}:
        return [f"{name}: dropped {dict(sorted(stated.items()))} is not the sum over the intersections "
                f"{dict(sorted((+total).items()))}"]
    return []


def run_config(manifest: Manifest) -> RunConfig | str:
    """A simgen manifest's run configuration, or why it cannot be read."""
    run = manifest.config.get("run", {})
    if not isinstance(run, dict):
        return "'run' is not an object"
    try:
        cfg = config_from_dict(run)
    except (InputError, TypeError, ValueError) as exc:
        return str(exc)
    for f in ("seed", "trajectories_train", "trajectories_val", "trajectories_test", "min_per_intersection",
              "max_intersections", "sim_time_cap_s", "step_length_s", "max_junction_standing_s"):
        value = getattr(cfg, f)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value != value:
            return f"{f} = {value!r} is not a number"
    return cfg


def target_possible(target: int, total: int, minimum: int, lo: int, hi: float) -> bool:
    """Whether RunConfig.target_for, max(minimum, ceil(total / n)), is `target` for some split size n in [lo, hi]."""
    def ceil_div(a: int, b: int) -> int:
        return -(-a // b)

    hi = int(min(hi, max(lo, total, 1)))  # from n = total on, ceil(total / n) stays the same
    if target < minimum or hi < lo:
        return False
    if target == minimum:
        return ceil_div(total, hi) <= minimum  # ceil(total / n) is smallest at the largest n
    if total <= 0:
        return False
    # ceil(total / n) == target  <=>  total / target <= n < total / (target - 1)
    n_max = hi if target == 1 else ceil_div(total, target - 1) - 1
    return max(ceil_div(total, target), lo) <= min(n_max, hi)


def _check_run(name: Path, manifest: Manifest) -> list[str]:
    """A simgen manifest's entries against its run: seeds, one target per split as the run sets it,
    trajectory counts that the target and the stopping rules allow."""
    cfg = run_config(manifest)
    if isinstance(cfg, str):
        return [f"{name}: the run's configuration cannot be read ({cfg})"]
    out = []
    infos = manifest.intersections
    if cfg.max_intersections > 0 and len(infos) > cfg.max_intersections:
        out.append(f"{name}: lists {len(infos)} intersections, the run's max_intersections is {cfg.max_intersections}")
    per_split = Counter(info["split"] for info in infos.values())
    for split in sorted(per_split):
        targets: list = []  # a list, not a set: a malformed target need not be hashable
        for info in infos.values():
            if info["split"] == split and info.get("target") not in targets:
                targets.append(info.get("target"))
        if len(targets) > 1:
            out.append(f"{name}: split {split}: intersections with different targets {targets} (one run sets one)")
            continue
        target = targets[0]
        if not _is_count(target):
            continue  # named by _check_count_fields
        others = len(infos) - per_split[split]
        hi = cfg.max_intersections - others if cfg.max_intersections > 0 else float("inf")
        total = {"train": cfg.trajectories_train, "val": cfg.trajectories_val, "test": cfg.trajectories_test}[split] \
            if split in SPLITS else cfg.trajectories_train
        if not target_possible(target, total, cfg.min_per_intersection, per_split[split], hi):
            out.append(f"{name}: split {split}: target {target} is not what the run's configuration gives "
                       f"{per_split[split]} or more intersections")
    for iid in sorted(infos):
        out += _check_run_entry(name, iid, infos[iid], cfg)
    return out


def _check_run_entry(name: Path, iid: str, info: dict, cfg: RunConfig) -> list[str]:
    """One intersection's counts against how simgen stops and labels (simgen.label._cover_then_fill): every
    driven lane keeps one trajectory, the rest fill up to the target; a run may end short of it (time cap,
    stall, demand used up, more dropped than the spare), but then nothing was left over."""
    where = f"{name}: intersection {iid}"
    if info.get("seed") is not None and info["seed"] != stable_seed(cfg.seed, iid):
        return [f"{where}: seed {info['seed']} is not the run's seed for it ({stable_seed(cfg.seed, iid)})"]
    if not all(_is_count(info.get(k)) for k in ("trajectories", "target", "virtual_lanes_driven", "surplus")):
        return []  # named by check_manifest
    n, full = info["trajectories"], max(info["target"], info["virtual_lanes_driven"])
    if n == 0:
        return [f"{where}: no trajectories (a run writes an intersection only with some)"]
    if n > full:
        return [f"{where}: {n} trajectories, more than its target {info['target']} "
                f"(or one per driven lane, {info['virtual_lanes_driven']})"]
    if n < full and info["surplus"] > 0:
        return [f"{where}: {n} trajectories, short of its target {full}, yet {info['surplus']} surplus dropped"]
    sim_time_s = info.get("sim_time_s")
    if isinstance(sim_time_s, (int, float)) and sim_time_s > cfg.sim_time_cap_s + cfg.step_length_s:
        return [f"{where}: simulated {sim_time_s} s, beyond the run's sim_time_cap_s {cfg.sim_time_cap_s}"]
    return []


def check_shard(name: str, iid: str, intersection: Intersection, table: pa.Table, info: dict,
                limits: Limits = Limits()) -> list[str]:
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
    problems += _check_claims(name, intersection, col, starts, info)
    problems += _check_labels(name, intersection, col, starts, ends, limits.may_end_inside)
    problems += _check_motion(name, col, starts)
    problems += _check_recorded(name, intersection, col, starts, limits)
    problems += _check_collisions(name, col)
    if limits.max_junction_standing_s is not None:
        problems += _check_stalls(name, col, starts, limits.max_junction_standing_s)
    return problems[: 4 * MAX_PROBLEMS_PER_SHARD]


def _check_claims(name: str, intersection: Intersection, col: dict, starts, info: dict) -> list[str]:
    """The manifest entry's other counts against the shard and the map."""
    curved = int(np.sum(col["is_curved"][starts]))
    lanes = col["lane_label_id"][starts]
    found = {"curved": curved, "straight": len(starts) - curved, "goals": len(intersection.goals),
             "virtual_lanes": len(intersection.lanes),
             "virtual_lanes_driven": len({lane for lane in lanes if lane is not None})}
    source = {"goals": "map", "virtual_lanes": "map"}
    return [f"{name}: {found[k]} {k.replace('_', ' ')} in the {source.get(k, 'shard')}, the manifest says {info[k]}"
            for k in found if info.get(k) is not None and info[k] != found[k]]


def _check_schema(name: str, table: pa.Table) -> list[str]:
    out = []
    for f in FRAME_SCHEMA:
        got = table.schema.field(f.name).type
        if got != f.type:
            out.append(f"{name}: column {f.name} has type {got}, expected {f.type}")
        elif not f.nullable and table.column(f.name).null_count:
            out.append(f"{name}: column {f.name} has {table.column(f.name).null_count} nulls")
    for f in ("x_m", "y_m", "heading_rad", "x_true_m", "y_true_m", "heading_true_rad", "speed_mps", "accel_mps2",
              "timestamp_s", "dist_to_entry_m", "time_to_entry_s"):
        if not out and not np.all(np.isfinite(table.column(f).to_numpy())):
            out.append(f"{name}: column {f} has non-finite values")
    return out


def _check_labels(name: str, intersection: Intersection, col: dict, starts, ends, may_end_inside: bool = False
                  ) -> list[str]:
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
        if not np.any(goal_crossings(xy[a:b], goals[goal_id])) and not (
                may_end_inside and ends_on_lane(xy[a:b], col["heading_true_rad"][a:b], lanes.get(lane_id))):
            out.append(f"{name}: trajectory {tid}: never crosses the goal line of {goal_id}"
                       + (" (nor ends on its lane inside)" if may_end_inside else ""))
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


def _where(col: dict, row: int) -> str:
    return f"trajectory {col['trajectory_id'][row]}, frame {col['frame'][row]}"


def _check_recorded(name: str, intersection: Intersection, col: dict, starts, limits: Limits) -> list[str]:
    """The columns the model reads, as recorded: in the map's extent, near the truth, moving the way a
    vehicle can, time steps of the dataset's step length, one entry instant per trajectory."""
    out: list[str] = []
    n = len(col["frame"])
    if n == 0:
        return out
    xy = np.stack([col["x_m"], col["y_m"]], axis=1)
    true_xy = np.stack([col["x_true_m"], col["y_true_m"]], axis=1)
    points = _map_points(intersection)
    if len(points):
        lo, hi = points.min(axis=0) - MAP_MARGIN_M, points.max(axis=0) + MAP_MARGIN_M
        for (xs, ys), pos in ((("x_m", "y_m"), xy), (("x_true_m", "y_true_m"), true_xy)):
            excess = np.max(np.maximum(lo - pos, pos - hi), axis=1)
            bad = np.flatnonzero(excess > 0)
            if len(bad):
                out.append(f"{name}: {xs}, {ys}: {len(bad)} rows outside the map's extent by up to "
                           f"{excess[bad].max():.3g} m (more than {MAP_MARGIN_M:g} m beyond its lanes, goals and "
                           f"outline; first: {_where(col, bad[0])})")
    if limits.position_tol_m is not None:
        dev = np.linalg.norm(xy - true_xy, axis=1)
        bad = np.flatnonzero(dev > limits.position_tol_m)
        if len(bad):
            out.append(f"{name}: x_m, y_m: {len(bad)} rows up to {dev[bad].max():.3g} m from the true position, "
                       f"the dataset's perception noise allows {limits.position_tol_m:.3g} m "
                       f"(first: {_where(col, bad[0])})")
    if limits.heading_tol_rad is not None:
        dev = np.abs(wrap_angle(col["heading_rad"] - col["heading_true_rad"]))
        bad = np.flatnonzero(dev > limits.heading_tol_rad)
        if len(bad):
            out.append(f"{name}: heading_rad: {len(bad)} rows up to {dev[bad].max():.3g} rad from the true heading, "
                       f"the dataset's perception noise allows {limits.heading_tol_rad:.3g} rad "
                       f"(first: {_where(col, bad[0])})")
    for f in ("heading_rad", "heading_true_rad"):
        bad = np.flatnonzero(np.abs(col[f]) > MAX_ABS_HEADING_RAD)
        if len(bad):
            out.append(f"{name}: {f}: {len(bad)} rows beyond +-2 pi (up to {np.abs(col[f][bad]).max():.3g} rad; "
                       f"first: {_where(col, bad[0])})")

    same = np.ones(n - 1, dtype=bool)
    same[starts[1:] - 1] = False  # steps between two trajectories do not count
    k = np.flatnonzero(same)  # step k: row k to row k + 1
    dt = np.diff(col["timestamp_s"])[k]
    dframe = np.diff(col["frame"]).astype(float)[k]
    if limits.step_length_s:
        nominal = dframe * limits.step_length_s
        # dt <= 0 and dframe <= 0 are _check_motion's
        bad = np.flatnonzero((dt > 0) & (dframe > 0) & (np.abs(dt - nominal) > STEP_TOLERANCE * nominal))
        if len(bad):
            j = bad[0]
            out.append(f"{name}: timestamp_s: {len(bad)} steps not their frames' {limits.step_length_s:g} s each "
                       f"(first: {dt[j]:.4g} s for {dframe[j]:g} frame(s) after {_where(col, k[j])})")
    dt = np.maximum(dt, 0.0)
    speed = col["speed_mps"].astype(float)
    vmax = np.maximum(speed[:-1], speed[1:])[k]
    noise_m = limits.position_tol_m if limits.position_tol_m is not None else UNKNOWN_NOISE_M
    step = np.linalg.norm(np.diff(xy, axis=0), axis=1)[k]
    bad = np.flatnonzero(step > (vmax + JUMP_SLACK_MPS) * dt + JUMP_SLACK_M + 2 * noise_m)
    if len(bad):
        out.append(f"{name}: x_m, y_m: the recorded position jumps {step[bad[0]]:.3g} m after {_where(col, k[bad[0]])} "
                   f"({len(bad)} steps longer than the speed and the noise allow)")
    if limits.heading_tol_rad is not None:
        turn = np.abs(wrap_angle(np.diff(col["heading_rad"])))[k]
        bad = np.flatnonzero(turn > MAX_HEADING_STEP_RAD + 2 * limits.heading_tol_rad)
        if len(bad):
            out.append(f"{name}: heading_rad: the recorded heading flips by {np.degrees(turn[bad[0]]):.0f} deg after "
                       f"{_where(col, k[bad[0]])} ({len(bad)} such steps)")
    dv = np.abs(np.diff(speed))[k]
    bad = np.flatnonzero(dv > MAX_ACCEL_MPS2 * dt + SPEED_SLACK_MPS) if limits.speed_steps else []
    if len(bad):
        out.append(f"{name}: speed_mps: changes by {dv[bad[0]]:.3g} m/s in {dt[bad[0]]:.3g} s after "
                   f"{_where(col, k[bad[0]])} ({len(bad)} steps beyond {MAX_ACCEL_MPS2:g} m/s^2)")
    dd = np.abs(np.diff(col["dist_to_entry_m"].astype(float)))[k]
    bad = np.flatnonzero(dd > (vmax + JUMP_SLACK_MPS) * dt + DIST_SLACK_M)
    if len(bad):
        out.append(f"{name}: dist_to_entry_m: jumps {dd[bad[0]]:.3g} m after {_where(col, k[bad[0]])} "
                   f"({len(bad)} steps longer than the speed allows)")
    entry_s = col["time_to_entry_s"].astype(float) + col["timestamp_s"]
    spread = np.maximum.reduceat(entry_s, starts) - np.minimum.reduceat(entry_s, starts)
    bad = np.flatnonzero(spread > TIME_TO_ENTRY_TOL_S)
    if len(bad):
        out.append(f"{name}: time_to_entry_s: trajectory {col['trajectory_id'][starts[bad[0]]]}: its entry instant "
                   f"(timestamp_s + time_to_entry_s) moves by {spread[bad[0]]:.3g} s along it ({len(bad)} trajectories)")
    return out


def _xy_points(a: Any) -> np.ndarray | None:
    """An (N, 2) float array, or None where `a` is not one."""
    a = np.asarray(a, dtype=float)
    return a if a.ndim == 2 and a.shape[1] == 2 else None


def _map_points(intersection: Intersection) -> np.ndarray:
    """(N, 2) every finite point of the map: centre, outline, goal and entrance lines, lane centerlines."""
    parts = [np.asarray(intersection.center_xy_m, dtype=float).reshape(1, -1)[:, :2], intersection.outline_xy_m,
             *(g.line_xy_m for g in intersection.goals), *(e.line_xy_m for e in intersection.entrances),
             *(v.centerline_xy_m for v in intersection.lanes)]
    xy = [p for p in map(_xy_points, parts) if p is not None]
    points = np.concatenate(xy) if xy else np.zeros((0, 2))
    return points[np.all(np.isfinite(points), axis=1)]


def _geometry_problem(a: Any, min_points: int) -> str | None:
    """What is wrong with a polyline of the map: not (N, 2), not finite, fewer distinct points than needed."""
    xy = _xy_points(a)
    if xy is None:
        return f"is not a list of x, y points (shape {np.shape(a)})"
    if not np.all(np.isfinite(xy)):
        return "has non-finite coordinates"
    distinct = len(np.unique(xy, axis=0))
    if distinct < min_points:
        return f"has {distinct} distinct point(s), at least {min_points} needed"
    return None


def _box_distance_m(xy: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> float:
    """Distance from the nearest of the (N, 2) points to the box [lo, hi]; 0 inside it."""
    return float(np.min(np.linalg.norm(np.maximum(np.maximum(lo - xy, xy - hi), 0.0), axis=1)))


def _segment_distance_m(p: np.ndarray, line: np.ndarray) -> float:
    a, b = line
    t = np.clip(np.dot(p - a, b - a) / max(float(np.dot(b - a, b - a)), 1e-12), 0.0, 1.0)
    return float(np.linalg.norm(p - (a + t * (b - a))))


def check_map(name: str, intersection: Intersection) -> list[str]:
    """A map's geometry: finite, lanes and lines of distinct points, arc lengths that fit each lane, and
    goals, entrances, lanes and centre near the outline and each lane's goal line near the lane."""
    out = []
    centre = np.asarray(intersection.center_xy_m, dtype=float)
    if centre.shape != (2,) or not np.all(np.isfinite(centre)):
        out.append(f"{name}: center_xy_m {centre.tolist()} is not a finite x, y point")
    problem = _geometry_problem(intersection.outline_xy_m, 3)
    if problem:
        out.append(f"{name}: outline_xy_m {problem}")
    for kind, items in (("goal", intersection.goals), ("entrance", intersection.entrances)):
        for item in items:
            problem = _geometry_problem(item.line_xy_m, 2)
            if problem is None and len(item.line_xy_m) != 2:
                problem = f"has {len(item.line_xy_m)} points, not 2"
            if problem is None and not np.isfinite(item.heading_rad):
                problem = f"heading_rad {item.heading_rad}"
            if problem:
                out.append(f"{name}: {kind} {getattr(item, f'{kind}_id')}: line_xy_m {problem}")
    for lane in intersection.lanes:
        problem = _geometry_problem(lane.centerline_xy_m, 2)
        if problem:
            out.append(f"{name}: virtual lane {lane.lane_id}: centerline_xy_m {problem}")
        elif not (np.isfinite(lane.entry_s_m) and np.isfinite(lane.exit_s_m)
                  and -LANE_S_TOL_M <= lane.entry_s_m <= lane.exit_s_m <= lane.length_m + LANE_S_TOL_M):
            out.append(f"{name}: virtual lane {lane.lane_id}: entry_s_m {lane.entry_s_m} and exit_s_m "
                       f"{lane.exit_s_m} do not fit 0 <= entry <= exit <= its length {lane.length_m:.2f} m")
    if out:
        return out[: 2 * MAX_PROBLEMS_PER_SHARD]
    lo, hi = intersection.outline_xy_m.min(axis=0), intersection.outline_xy_m.max(axis=0)
    far = []

    def near(what: str, xy: np.ndarray) -> None:
        d = _box_distance_m(np.atleast_2d(xy), lo, hi)
        if d > MAP_NEAR_M:
            far.append(f"{name}: {what} is {d:.3g} m from the junction's outline (more than {MAP_NEAR_M:g} m: "
                       "parts of the map moved apart?)")

    near("center_xy_m", centre)
    for g in intersection.goals:
        near(f"goal {g.goal_id}", g.line_xy_m)
    for e in intersection.entrances:
        near(f"entrance {e.entrance_id}", e.line_xy_m)
    goals = {g.goal_id: g for g in intersection.goals}
    for lane in intersection.lanes:
        ends = point_at_s(lane.centerline_xy_m, np.array([lane.entry_s_m, lane.exit_s_m]))
        near(f"virtual lane {lane.lane_id}: its connector", ends)
        d = _segment_distance_m(ends[1], goals[lane.goal_id].line_xy_m)
        if d > LANE_GOAL_NEAR_M:
            far.append(f"{name}: virtual lane {lane.lane_id}: crosses its goal line {d:.3g} m from goal "
                       f"{lane.goal_id}'s line (more than {LANE_GOAL_NEAR_M:g} m)")
    return far[: 2 * MAX_PROBLEMS_PER_SHARD]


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
