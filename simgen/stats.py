"""`simgen stats`: the dataset as the paper's Table I (straight / curved trajectories, intersections,
sequences, frames per split).

A "sequence" is one training sample: a window of `seq_len_s` of a trajectory, taken every
`seq_stride_s` (the paper does not define its windows; these defaults are ours and are printed).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pyarrow.compute as pc
import pyarrow.parquet as pq

from simgen.dataset import SPLITS, read_manifest, shard_path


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
            table = pq.read_table(shard_path(data_dir, iid), columns=["trajectory_id", "is_curved"])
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
