"""A/B of the predictor's shortcuts: every lane scored and projected onto every segment (A, the path before
skip_far_lanes and the spatial index) against both (B), frame by frame over datasets.

    python benchmarks/ab_predict_skip.py --data DIR [--data DIR ...] [--checkpoint CK] [--split all]
                                         [--max-trajectories N] [--backend torch] [--json OUT]

Per intersection, its trajectories are streamed through one stream each for A and B, every vehicle
present at a timestamp in one update (as `intent eval` runs them, one vehicle per trajectory). Prints, per
dataset, the frames both predicted (and those only one did: there should be none), the share with the
same top-1 exit and the same top-1 virtual lane, the largest change of any probability, the largest
probability A gave a lane that B skipped, and the share of lanes B scored.
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np
import torch

from intent.predictor import Predictor
from simgen.dataset import read_frames, read_manifest, read_map, sorted_columns

ROOT = Path(__file__).resolve().parents[1]


def compare(a: Predictor, b: Predictor, data: Path, split: str, max_trajectories: int | None) -> dict:
    """The A/B figures of one dataset (the module docstring)."""
    stats = {"frames": 0, "only_one": 0, "same_goal": 0, "same_lane": 0, "max_goal_change": 0.0,
             "max_lane_change": 0.0, "max_skipped_prob": 0.0, "lanes_scored": 0, "lanes_total": 0, "trajectories": 0}
    for iid in read_manifest(data).ids_in(split):
        junction = read_map(data, iid)
        col, offsets = sorted_columns(read_frames(data, iid))
        n = len(offsets) - 1 if max_trajectories is None else min(len(offsets) - 1, max_trajectories)
        if n <= 0:
            continue
        stats["trajectories"] += n
        end = offsets[n]
        rows = np.argsort(col["timestamp_s"][:end], kind="stable")
        t_all = col["timestamp_s"][rows]
        sa, sb = a.stream(junction), b.stream(junction)
        bounds = np.flatnonzero(np.r_[True, t_all[1:] != t_all[:-1], True])
        for lo, hi in zip(bounds[:-1], bounds[1:]):
            at = rows[lo:hi]
            states = {str(col["trajectory_id"][r]): (col["x_m"][r], col["y_m"][r], col["heading_rad"][r]) for r in at}
            t = float(t_all[lo])
            out_a, out_b = sa.update(t, states), sb.update(t, states)
            stats["only_one"] += len(set(out_a) ^ set(out_b))
            for vid in set(out_a) & set(out_b):
                pa, pb = out_a[vid], out_b[vid]
                ga, gb = np.array(list(pa.goals.values())), np.array(list(pb.goals.values()))
                la, lb = np.array(list(pa.lanes.values())), np.array(list(pb.lanes.values()))
                skipped = lb == 0.0
                stats["frames"] += 1
                stats["same_goal"] += int(ga.argmax() == gb.argmax())
                stats["same_lane"] += int(la.argmax() == lb.argmax())
                stats["max_goal_change"] = max(stats["max_goal_change"], float(np.abs(ga - gb).max()))
                if (~skipped).any():
                    stats["max_lane_change"] = max(stats["max_lane_change"], float(np.abs(la - lb)[~skipped].max()))
                if skipped.any():
                    stats["max_skipped_prob"] = max(stats["max_skipped_prob"], float(la[skipped].max()))
                stats["lanes_scored"] += int((~skipped).sum())
                stats["lanes_total"] += len(lb)
    frames = max(stats["frames"], 1)
    return {**stats, "same_goal_share": stats["same_goal"] / frames, "same_lane_share": stats["same_lane"] / frames,
            "lanes_scored_share": stats["lanes_scored"] / max(stats["lanes_total"], 1)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", type=Path, action="append", required=True, help="a dataset folder (repeatable)")
    ap.add_argument("--checkpoint", type=Path, default=ROOT / "intent/models/maam_paper.pt")
    ap.add_argument("--split", default="all", help="the split of each dataset (all, unseen, test, ...)")
    ap.add_argument("--max-trajectories", type=int, help="at most this many trajectories per intersection")
    ap.add_argument("--backend", default="torch", help="torch or onnxruntime")
    ap.add_argument("--json", type=Path, help="write the figures here")
    args = ap.parse_args()
    torch.set_num_threads(1)
    a = Predictor.from_checkpoint(args.checkpoint, backend=args.backend, skip_far_lanes=False, spatial_index=False)
    b = Predictor.from_checkpoint(args.checkpoint, backend=args.backend, skip_far_lanes=True)
    results = {}
    for data in args.data:
        r = compare(a, b, data, args.split, args.max_trajectories)
        results[str(data)] = r
        print(f"{data}: {r['trajectories']} trajectories, {r['frames']} frames (predicted by one only: "
              f"{r['only_one']}), same top-1 exit {r['same_goal_share']:.5f}, lane {r['same_lane_share']:.5f}; "
              f"max change exit {r['max_goal_change']:.2e}, lane {r['max_lane_change']:.2e}; skipped lanes' "
              f"max probability {r['max_skipped_prob']:.2e}; lanes scored {r['lanes_scored_share']:.3f}", flush=True)
    if args.json is not None:
        args.json.write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
