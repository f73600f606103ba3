"""What a vehicle shows before an exit of a roundabout, leaving or staying on (issue 37 §3).

For every exit pass (intent.roundabout: the exits a trajectory reaches on the ring and each one's
diverge point), by the distance before the diverge point: the lateral offset from the ring lane's
centerline toward the outer edge, the speed, the heading against the ring lane's tangent (toward the
outer edge positive), and on a ring of two or more lanes whether the vehicle is on the outer one.
The ring lane of a pass is a virtual lane that runs on past that exit: for a stay pass the
vehicle's own path; for a leave pass the path of another exit that shares the vehicle's path over
the last REFERENCE_M before the diverge point (the vehicle's own path bends off it just before).
Only frames on the ring count (a ring road or a connector leaving one, from `source_lane_id`),
so simulated data only. Each pass's frames are averaged per distance bin first, then the passes.

    python -m intent.studies.ring_cues --data DATA [--data DATA2] [--split SPLIT] [--frame-step 5]
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from intent.features import JunctionArrays, project_to_lanes
from intent.metrics import layout_of
from intent.roundabout import DIVERGE_TOL_M, SAME_DIRECTION_RAD, driven_lane, half_width_m, roundabout_frames
from netgen.config import AT_LEAST_ONE, check_range
from netgen.errors import InputError
from netgen.geometry import arc_length_m, wrap_angle
from netgen.intersection import DrivingSide, Intersection
from simgen.dataset import SPLIT_ALIASES, read_frames, read_manifest, read_map, sorted_columns

CUE_EDGES_M = tuple(float(x) for x in range(0, 45, 5))  # 0-5, 5-10, ... 35-40 m before the diverge point
REFERENCE_M = 40.0  # the leave pass's ring lane shares its path over this stretch before the diverge point
CUES = ("outer_offset_m", "speed_mps", "outer_heading_deg", "outer_lane")
COLUMNS = ["trajectory_id", "frame", "x_m", "y_m", "heading_rad", "speed_mps", "source_lane_id", "goal_id"]


@dataclass(frozen=True, eq=False)
class CueFrames:
    """The counted frames of one roundabout's exit passes, [M] each."""

    pass_index: np.ndarray  # into the passes of this roundabout
    leave: np.ndarray  # bool: the pass leaves by that exit
    dist_m: np.ndarray  # before the diverge point, > 0
    outer_offset_m: np.ndarray  # from the ring lane's centerline, toward the outer edge
    speed_mps: np.ndarray
    outer_heading_deg: np.ndarray  # heading against the ring lane's tangent, toward the outer edge
    outer_lane: np.ndarray  # 1.0 on the outer ring lane, 0.0 on another, nan on a one-lane ring road


def ring_lane_index(intersection: Intersection) -> dict[str, tuple[int, int]]:
    """{SUMO lane on the ring: (its lane index on the ring road, that road's lane count)}.

    The ring's lanes are the lanes of the inner roads the paths run on, and the connectors that
    leave one (a connector counts as the ring lane it leaves; one entering the ring is not on it)."""
    inner = set(intersection.meta.get("inner_edges", ()))
    lane_count: dict[str, int] = {}
    for v in intersection.lanes:
        for piece in v.via_ids:
            road, _, k = piece.rpartition("_")
            if not piece.startswith(":") and road in inner and k.isdigit():
                lane_count[road] = max(lane_count.get(road, 0), int(k) + 1)
    out: dict[str, tuple[int, int]] = {}
    for v in intersection.lanes:
        before = None  # the last ring lane on this path
        for piece in v.via_ids:
            road, _, k = piece.rpartition("_")
            if not piece.startswith(":") and road in lane_count:
                before = (int(k), lane_count[road])
                out[piece] = before
            elif piece.startswith(":") and before is not None:
                out.setdefault(piece, before)
    return out


def pass_ring_lane(intersection: Intersection, j: JunctionArrays, lane: int, goal: int, diverge_s_m: float,
                   leave: bool) -> int:
    """The virtual lane whose centerline is the ring lane of a pass (see the module's docstring)."""
    if not leave:
        return lane
    line = intersection.lanes[lane].centerline_xy_m
    s_line = arc_length_m(line)
    sel = (s_line >= diverge_s_m - REFERENCE_M) & (s_line < diverge_s_m)
    if not sel.any():
        return lane
    heading = np.arctan2(*np.diff(line, axis=0).T[::-1])
    heading = np.r_[heading, heading[-1]][sel]
    s_m, d_m, tangent = project_to_lanes(j, line[sel])  # [P, L]
    length_m = np.array([arc_length_m(v.centerline_xy_m)[-1] for v in intersection.lanes])
    on = ((np.abs(d_m) < DIVERGE_TOL_M) & (s_m >= 0) & (s_m <= length_m[None])
          & (np.abs(wrap_angle(heading[:, None] - tangent)) < SAME_DIRECTION_RAD))  # [P, L]
    other = (intersection.lane_goal_index != goal) & on[-1]  # goes on past the diverge point
    if not other.any():
        return lane
    # the longest shared stretch first, then the closest
    score = on.mean(axis=0) - 1e-3 * np.mean(np.abs(d_m), axis=0)
    return int(np.flatnonzero(other)[np.argmax(score[other])])


def cue_frames(intersection: Intersection, xy_m: np.ndarray, heading_rad: np.ndarray, speed_mps: np.ndarray,
               source_lane_id: np.ndarray, traj_start: np.ndarray, goal_label: np.ndarray) -> CueFrames:
    """The cues of every exit pass of one roundabout's trajectories.

    xy_m: [N, 2] vehicle centres, heading_rad / speed_mps / source_lane_id: [N]; traj_start: [n+1]
    frame offsets (frames in time order); goal_label: [n] each trajectory's exit (goal index)."""
    j = JunctionArrays.of(intersection)
    s_m, d_m, tangent = project_to_lanes(j, np.asarray(xy_m, dtype=float))
    # the passes and their frames exactly as the leave-or-stay metric finds them (no model: no probabilities)
    rf = roundabout_frames(intersection, xy_m, np.zeros((len(xy_m), len(intersection.goals))), traj_start,
                           goal_label, projected=(s_m, d_m))
    on_ring = ring_lane_index(intersection)
    ring_index = np.array([on_ring.get(str(x), (-1, 0))[0] for x in source_lane_id])  # [N]
    ring_lanes = np.array([on_ring.get(str(x), (-1, 0))[1] for x in source_lane_id])
    outward = -1.0 if intersection.driving_side is DrivingSide.RIGHT else 1.0  # the ring's outer side
    path = {t: driven_lane(intersection, int(goal_label[t]), d_m[a:b], s_m[a:b])
            for t, (a, b) in enumerate(zip(traj_start[:-1], traj_start[1:]))}
    ref = np.array([pass_ring_lane(intersection, j, path[p.trajectory], p.goal_index, p.diverge_s_m, p.leave)
                    for p in rf.passes], dtype=np.int64)
    rows = rf.frame_row
    keep = ring_index[rows] >= 0
    rows, pas = rows[keep], rf.frame_pass[keep]
    q = ref[pas] if len(pas) else np.zeros(0, dtype=np.int64)
    leave = np.array([p.leave for p in rf.passes], dtype=bool)
    rel_heading = wrap_angle(np.asarray(heading_rad, dtype=float)[rows] - tangent[rows, q])
    two = ring_lanes[rows] >= 2
    # offset and heading against the ring lane the vehicle is on: not where it rides beside it (another ring lane)
    beside = np.abs(d_m[rows, q]) > half_width_m(intersection)[q]
    return CueFrames(
        pass_index=pas, leave=leave[pas] if len(pas) else np.zeros(0, dtype=bool), dist_m=rf.frame_dist_m[keep],
        outer_offset_m=np.where(beside, np.nan, outward * d_m[rows, q]),
        speed_mps=np.asarray(speed_mps, dtype=float)[rows],
        outer_heading_deg=np.where(beside, np.nan, np.degrees(outward * rel_heading)),
        outer_lane=np.where(two, (ring_index[rows] == 0).astype(float), np.nan))


def summarize_cues(frames: list[CueFrames], edges_m: Sequence[float] = CUE_EDGES_M) -> dict:
    """{leave|stay: {cue: [per bin {from, to, passes, mean}]}}: each pass's frames averaged per bin, then
    the passes (a pass counts in a bin where it has a frame with that cue)."""
    out: dict = {}
    for name, kind in (("leave", True), ("stay", False)):
        out[name] = {}
        for cue in CUES:
            rows = []
            for lo, hi in zip(edges_m[:-1], edges_m[1:]):
                per_pass = []
                for k, f in enumerate(frames):
                    value = getattr(f, cue)
                    sel = (f.leave == kind) & (f.dist_m >= lo) & (f.dist_m < hi) & ~np.isnan(value)
                    if sel.any():
                        ids, inverse = np.unique(f.pass_index[sel], return_inverse=True)
                        per_pass.append(np.bincount(inverse, weights=value[sel]) / np.bincount(inverse))
                v = np.concatenate(per_pass) if per_pass else np.zeros(0)
                rows.append({"from": float(lo), "to": float(hi), "passes": int(len(v)),
                             "mean": float(np.mean(v)) if len(v) else None,
                             "sem": float(np.std(v, ddof=1) / np.sqrt(len(v))) if len(v) > 1 else None})
            out[name][cue] = rows
    return out


def dataset_cues(data_dir: Path, split: str = "all", frame_step: int = 1) -> tuple[dict, dict]:
    """summarize_cues over the roundabouts of a dataset (one split or all), every `frame_step`-th frame of each
    trajectory, and counts of what it read."""
    check_range("--frame-step", frame_step, AT_LEAST_ONE)
    manifest = read_manifest(data_dir)
    frames, n_traj = [], 0
    for iid in manifest.ids_in(split):
        intersection = read_map(data_dir, iid)
        if layout_of(intersection.meta) != "roundabout":
            continue
        cols, start = sorted_columns(read_frames(data_dir, iid, COLUMNS))
        kept = np.flatnonzero(cols["frame"] % frame_step == 0)  # frame 0 of every trajectory stays
        cols, start = {k: v[kept] for k, v in cols.items()}, np.searchsorted(kept, start)
        if len(start) < 2:
            continue
        goal_of = {g.goal_id: k for k, g in enumerate(intersection.goals)}
        goal_label = np.array([goal_of[str(cols["goal_id"][a])] for a in start[:-1]])
        xy = np.stack([cols["x_m"], cols["y_m"]], axis=1).astype(float)
        frames.append(cue_frames(intersection, xy, cols["heading_rad"], cols["speed_mps"], cols["source_lane_id"],
                                 start, goal_label))
        n_traj += len(start) - 1
    if not frames:
        raise InputError(f"{data_dir}: no roundabout with trajectories in split {split!r}")
    passes = {name: int(sum(len(np.unique(f.pass_index[f.leave == kind])) for f in frames))
              for name, kind in (("leave", True), ("stay", False))}
    return summarize_cues(frames), {"roundabouts": len(frames), "trajectories": n_traj, **passes}


_CUE_TITLES = {"outer_offset_m": "lateral offset toward the outer edge [m]", "speed_mps": "speed [m/s]",
               "outer_heading_deg": "heading toward the outer edge [deg]",
               "outer_lane": "share on the outer lane (rings of two lanes)"}


def format_cues(results: list[tuple[str, dict, dict]]) -> str:
    """Markdown tables, one per cue: rows the distance bins, per dataset leave and stay (mean ± standard error,
    passes)."""
    lines = []
    for name, _, counts in results:
        lines.append(f"{name}: {counts['roundabouts']} roundabouts, {counts['trajectories']} trajectories, "
                     f"{counts['leave']} leave passes, {counts['stay']} stay passes")
    for cue in CUES:
        lines += ["", f"{_CUE_TITLES[cue]}: mean over passes ± its standard error (passes)", ""]
        head = ["m before the diverge point"] + [f"{n}: {k}" for n, _, _ in results for k in ("leave", "stay")]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        bins = results[0][1]["leave"][cue]
        for b in range(len(bins) - 1, -1, -1):  # far to near, as the vehicle drives
            cells = [f"{bins[b]['from']:g}-{bins[b]['to']:g}"]
            for _, r, _ in results:
                for k in ("leave", "stay"):
                    x = r[k][cue][b]
                    if x["mean"] is None:
                        cells.append("-")
                    else:
                        mean = round(x["mean"], _DIGITS[cue]) + 0.0  # no "-0.00"
                        sem = "" if x["sem"] is None else f" ± {x['sem']:.{_DIGITS[cue]}f}"
                        cells.append(f"{mean:.{_DIGITS[cue]}f}{sem} ({x['passes']})")
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


_DIGITS = {"outer_offset_m": 2, "speed_mps": 2, "outer_heading_deg": 1, "outer_lane": 2}


def main(argv: Sequence[str] | None = None) -> int:
    from netgen.cli_util import run_cli

    parser = argparse.ArgumentParser(prog="python -m intent.studies.ring_cues", description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", type=Path, action="append", required=True,
                        help="a simulated dataset (repeat to print several side by side)")
    parser.add_argument("--frame-step", type=int, default=1,
                        help="every this many frames of a trajectory (5: 5 Hz of simgen's 25 Hz; default: all)")
    parser.add_argument("--split", choices=tuple(SPLIT_ALIASES), default="all", help="which split (default: all)")

    def run(args: argparse.Namespace) -> int:
        results = [(d.name, *dataset_cues(d, args.split, args.frame_step)) for d in args.data]
        print(format_cues(results))
        return 0

    parser.set_defaults(func=run)
    return run_cli(parser, argv)


if __name__ == "__main__":
    sys.exit(main())
