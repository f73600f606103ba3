"""`simgen stats`: the dataset as the paper's Table I (straight / curved trajectories, intersections,
sequences, frames per split), and how open the choice still is on the approach.

A "sequence" is one training sample: a window of `seq_len_s` of a trajectory, taken every
`seq_stride_s` (the paper does not define its windows; these defaults are ours and are printed).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from netgen.intersection import Intersection
from simgen.dataset import SPLITS, read_frames, read_manifest, read_map


@dataclass(frozen=True)
class SplitStats:
    split: str
    straight: int
    curved: int
    intersections: int
    sequences: int
    frames: int


def sequences_in(lengths: np.ndarray, seq_len: int, stride: int) -> int:
    """Windows of seq_len frames every stride frames, over trajectories of the given lengths."""
    lengths = np.asarray(lengths)
    return int(np.sum(np.where(lengths >= seq_len, (lengths - seq_len) // stride + 1, 0)))


def dataset_stats(data_dir, seq_len_s: float = 2.0, seq_stride_s: float = 1.0) -> list[SplitStats]:
    manifest = read_manifest(data_dir)
    seq_len = max(1, int(round(seq_len_s / manifest.step_length_s)))
    stride = max(1, int(round(seq_stride_s / manifest.step_length_s)))
    splits = [s for s in (*SPLITS, "all") if any(i["split"] == s for i in manifest.intersections.values())]
    out = []
    for split in splits:
        ids = sorted(i for i, info in manifest.intersections.items() if info["split"] == split)
        straight = curved = sequences = frames = 0
        for iid in ids:
            table = read_frames(data_dir, iid, ["trajectory_id", "is_curved"])
            tids = table.column("trajectory_id")
            counts = pc.value_counts(tids)
            lengths = counts.field("counts").to_numpy()
            per_traj = table.group_by("trajectory_id").aggregate([("is_curved", "max")])
            n_curved = int(pc.sum(per_traj.column("is_curved_max").cast("int64")).as_py() or 0)
            curved += n_curved
            straight += per_traj.num_rows - n_curved
            sequences += sequences_in(lengths, seq_len, stride)
            frames += table.num_rows
        out.append(SplitStats(split, straight, curved, len(ids), sequences, frames))
    return out


def format_table(rows: list[SplitStats], seq_len_s: float, seq_stride_s: float) -> str:
    head = ("split", "straight", "curved", "intersections", "sequences", "frames")
    lines = [head] + [(r.split, r.straight, r.curved, r.intersections, r.sequences, r.frames) for r in rows]
    if len(rows) > 1:
        lines.append(("total", *(sum(getattr(r, f) for r in rows)
                                 for f in ("straight", "curved", "intersections", "sequences", "frames"))))
    widths = [max(len(str(line[k])) for line in lines) for k in range(len(head))]
    text = ["  ".join(str(v).rjust(w) if k else str(v).ljust(w) for k, (v, w) in enumerate(zip(line, widths)))
            for line in lines]
    text.insert(1, "  ".join("-" * w for w in widths))
    text.append(f"(a sequence = a {seq_len_s:g} s window every {seq_stride_s:g} s)")
    return "\n".join(text)


@dataclass(frozen=True)
class ChoiceStats:
    """Approach frames (0 < time to entry <= window) by the exits the current lane still allows."""

    split: str
    window_s: float
    frames: int
    one_exit: int  # the lane the vehicle is on leads to one exit only: the lane decides
    two_exits: int
    three_plus_exits: int
    upstream: int  # on a lane further upstream (no connection starts there), or unknown
    stopped: int  # of all these frames, speed < 0.5 m/s


def lane_codes(source_lane_id: pa.Array | pa.ChunkedArray) -> tuple[list[str], np.ndarray]:
    """The distinct lanes of a frame column and [N] each frame's index among them (a null: their count),
    so that per-lane lookups run once per lane, not per frame."""
    if isinstance(source_lane_id, pa.ChunkedArray):
        source_lane_id = source_lane_id.combine_chunks()
    lanes = pc.dictionary_encode(source_lane_id)
    distinct = lanes.dictionary.to_pylist()
    return distinct, lanes.indices.fill_null(len(distinct)).to_numpy()


def candidate_lanes(source_lane_id: pa.Array | pa.ChunkedArray, intersection: Intersection) -> np.ndarray:
    """[N, G] index of the first virtual lane from each frame's lane to goal g (goals in
    `intersection.goals` order), -1 where none does: upstream, inside the junction, or no lane recorded."""
    distinct, codes = lane_codes(source_lane_id)
    row_of = {lane: k for k, lane in enumerate(distinct)}
    table = np.full((len(distinct) + 1, len(intersection.goals)), -1, dtype=np.int64)  # last row: null
    for i, (v, g) in enumerate(zip(intersection.lanes, intersection.lane_goal_index)):
        k = row_of.get(v.from_lane_id)
        if k is not None and table[k, g] < 0:
            table[k, g] = i
    return table[codes]


def lane_exits(source_lane_id: pa.Array | pa.ChunkedArray, intersection: Intersection) -> np.ndarray:
    """[N, G] True where the lane a frame is on leads to goal g (see candidate_lanes)."""
    return candidate_lanes(source_lane_id, intersection) >= 0


def open_exits(source_lane_id: pa.Array | pa.ChunkedArray, intersection: Intersection) -> np.ndarray:
    """[N] how many exits the lane each frame is on still leads to (0: see lane_exits)."""
    return lane_exits(source_lane_id, intersection).sum(1)


def choice_stats(data_dir, window_s: float = 3.0) -> list[ChoiceStats]:
    """Why approach frames are hard: how many exits the vehicle's current lane still leads to."""
    manifest = read_manifest(data_dir)
    out = []
    for split in [s for s in (*SPLITS, "all") if any(i["split"] == s for i in manifest.intersections.values())]:
        counts = np.zeros(6, dtype=np.int64)  # frames, 1, 2, 3+, upstream, stopped
        for iid in sorted(i for i, info in manifest.intersections.items() if info["split"] == split):
            table = read_frames(data_dir, iid, ["source_lane_id", "time_to_entry_s", "speed_mps"])
            tte = table.column("time_to_entry_s").to_numpy()
            near = (tte > 0) & (tte <= window_s)
            n_exits = open_exits(table.column("source_lane_id").filter(pa.array(near)), read_map(data_dir, iid))
            counts += [len(n_exits), np.sum(n_exits == 1), np.sum(n_exits == 2), np.sum(n_exits >= 3),
                       np.sum(n_exits == 0), np.sum(table.column("speed_mps").to_numpy()[near] < 0.5)]
        out.append(ChoiceStats(split, window_s, *(int(c) for c in counts)))
    return out


def format_choices(rows: list[ChoiceStats]) -> str:
    window = rows[0].window_s if rows else 0.0
    lines = [f"approach frames in the last {window:g} s before the junction entry, by exits the current lane leads to",
             f"{'split':6s} {'frames':>9s} {'1 exit':>8s} {'2 exits':>8s} {'3+ exits':>8s} {'upstream':>8s} "
             f"{'stopped':>8s}"]
    for r in rows:
        shares = [f"{c / max(r.frames, 1):8.1%}" for c in
                  (r.one_exit, r.two_exits, r.three_plus_exits, r.upstream, r.stopped)]
        lines.append(f"{r.split:6s} {r.frames:9d} " + " ".join(shares))
    lines.append("(where the lane leads to 2+ exits, only the motion can tell the choice before the junction)")
    return "\n".join(lines)
