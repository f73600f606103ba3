"""`simgen validate`: is a dataset what it claims to be? Layout, manifest, schema, labels against
the map, physics.

Every check names what failed (file, trajectory, frame). Checks on positions use the clean ground
truth (`x_true_m`, `y_true_m`), so a dataset with perception noise validates as well.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pyarrow as pa

from netgen.errors import InputError
from netgen.geometry import wrap_angle
from netgen.intersection import Intersection
from simgen.config import RunConfig, config_from_dict
from simgen.dataset import (FRAME_SCHEMA, SPLITS, Manifest, is_curved, map_path, read_frames, read_manifest, read_map,
                            shard_path, sorted_columns)
from simgen.label import close_pairs, ends_on_lane, goal_crossings, implausible_steps, standing_runs
from simgen.library import stable_seed
from simgen.run import GENERATOR

MAX_SPEED_MPS = 70.0
MAX_PROBLEMS_PER_SHARD = 5
IMPORTED = "intent import "  # the generator of `intent import <source>` datasets (intent.importers.writer)
# What every entry of such a manifest states about its shard (simgen.generate, intent.importers.writer).
SIMGEN_KEYS = ("trajectories", "frames", "curved", "straight", "virtual_lanes", "virtual_lanes_driven", "target",
               "seed", "dropped", "surplus", "sim_time_s")
IMPORTED_KEYS = ("trajectories", "frames", "curved", "straight", "goals", "virtual_lanes", "virtual_lanes_driven")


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
    # simgen drops vehicles that stood too long inside the junction; imported real tracks are what
    # they are. Data from before the rule are held to its default (the field's default when read).
    cfg = run_config(manifest) if manifest.generator == GENERATOR else None
    max_standing_s = cfg.max_junction_standing_s if isinstance(cfg, RunConfig) else None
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
        name = str(shard_path(data_dir, iid))
        report.problems.extend(check_shard(name, iid, intersection, table, info, max_standing_s))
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
    if imported:
        without = manifest.config.get("intersections_without_tracks", [])
        if not isinstance(without, list):
            out.append(f"{name}: intersections_without_tracks is not a list")
        elif both := sorted(set(map(str, without)) & set(manifest.intersections)):
            out.append(f"{name}: intersection {both[0]} is listed both with and without tracks")
    return out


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
    problems += _check_claims(name, intersection, col, starts, info)
    problems += _check_labels(name, intersection, col, starts, ends)
    problems += _check_motion(name, col, starts)
    problems += _check_collisions(name, col)
    if max_junction_standing_s is not None:
        problems += _check_stalls(name, col, starts, max_junction_standing_s)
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
        # A real track may end inside the junction on a lane of its goal, cut off by the sensor view.
        if not np.any(goal_crossings(xy[a:b], goals[goal_id])) and not ends_on_lane(xy[a:b], lanes.get(lane_id)):
            out.append(f"{name}: trajectory {tid}: never crosses the goal line of {goal_id} (nor ends on its lane inside)")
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
