"""The paper's Figure 5 for one trajectory: junction, trajectory, goal and lane probabilities over time.

Only that trajectory is read and featurized, and the probabilities come from the streaming predictor, frame
by frame, as a vehicle would compute them (the same numbers as `intent eval`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow.compute as pc
import torch

from netgen.errors import InputError
from netgen.geometry import offset_polyline
from netgen.io import atomic_path
from netgen.show import CLUSTER_PATH_GAP_M
from simgen.dataset import read_frames, read_manifest, read_map, sorted_columns
from intent.predictor import Predictor


def find_trajectory(data_dir: Path, trajectory_id: str) -> tuple[str, dict[str, np.ndarray]]:
    """(intersection id, the trajectory's frame columns in frame order), reading one column of each shard
    until it is found (its own intersection first: ids usually start with it)."""
    manifest = read_manifest(data_dir)
    ids = sorted(manifest.intersections, key=lambda i: (not trajectory_id.startswith(f"{i}/"), i))
    for iid in ids:
        if pc.any(pc.equal(read_frames(data_dir, iid, ["trajectory_id"]).column(0), trajectory_id)).as_py():
            table = read_frames(data_dir, iid)
            table = table.filter(pc.equal(table.column("trajectory_id"), trajectory_id))
            cols, _ = sorted_columns(table)
            return iid, cols
    raise InputError(f"{data_dir}: no trajectory {trajectory_id!r} in {len(manifest.intersections)} intersections")


def show_trajectory(data_dir: Path, trajectory_id: str, checkpoint: Path, out_path: Path) -> dict:
    """Draw the figure from the streaming predictor over that one trajectory; returns its final-frame prediction."""
    predictor = Predictor.from_checkpoint(checkpoint)
    torch.set_num_threads(1)  # one vehicle: a model step is a few small matrices
    iid, col = find_trajectory(Path(data_dir), trajectory_id)
    intersection = read_map(data_dir, iid)
    xy = np.stack([col["x_m"], col["y_m"]], axis=1).astype(float)
    goal_prob, lane_prob = predictor.predict_track(intersection, col["timestamp_s"], xy, col["heading_rad"])
    if predictor.config.model.lane_inputs:
        unmapped_prob = 1.0 - lane_prob.sum(axis=1) if predictor.config.model.unmapped_lane else None
    else:
        lane_prob = unmapped_prob = None
    goal_index = {g.goal_id: j for j, g in enumerate(intersection.goals)}
    lane_index = {v.lane_id: i for i, v in enumerate(intersection.lanes)}
    true_goal = goal_index[col["goal_id"][0]]
    label = col["lane_label_id"][0]
    true_lane = lane_index.get(label, -1) if label is not None else -1
    t_s = col["timestamp_s"] - col["timestamp_s"][0]
    config = predictor.config

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(11, 8))
    ax_map = fig.add_subplot(2, 1, 1)
    ax_goal = fig.add_subplot(2, 2, 3)
    ax_lane = fig.add_subplot(2, 2, 4)
    colors = plt.get_cmap("tab10")
    ax_map.fill(*intersection.outline_xy_m.T, color="0.92", zorder=0)
    cluster = "cluster" in intersection.meta
    for i, lane in enumerate(intersection.lanes):
        j = int(intersection.lane_goal_index[i])
        c = colors(j % 10)
        line = lane.centerline_xy_m
        if cluster:  # a ring or inner road carries paths to several exits: side by side, as netgen show draws them
            line = offset_polyline(line, CLUSTER_PATH_GAP_M * (j - (len(intersection.goals) - 1) / 2))
        ax_map.plot(*line.T, ":", color=c, lw=1)
        mid = lane.centerline_xy_m[np.searchsorted(np.cumsum(np.r_[0, np.linalg.norm(np.diff(
            lane.centerline_xy_m, axis=0), axis=1)]), 0.5 * (lane.entry_s_m + lane.exit_s_m))
            .clip(0, len(lane.centerline_xy_m) - 1)]
        ax_map.text(*mid, str(i), fontsize=7, color=c)
    for j, goal in enumerate(intersection.goals):
        ax_map.plot(*goal.line_xy_m.T, "-", color="red" if j == true_goal else colors(j % 10),
                    lw=3 if j == true_goal else 1.5)
        ax_map.text(*(goal.origin_xy_m + 3 * np.array([np.cos(goal.heading_rad), np.sin(goal.heading_rad)])),
                    f"g{j}", fontsize=9, weight="bold", color=colors(j % 10))
    ax_map.plot(*xy.T, "r-", lw=1.5, label="trajectory")
    ax_map.plot(*xy[0], "gs", ms=8, label="start")
    ax_map.plot(*xy[-1], "g*", ms=12, label="end")
    pad = 15.0
    lo, hi = xy.min(0) - pad, xy.max(0) + pad
    span = max(hi - lo) / 2
    mid = (lo + hi) / 2
    ax_map.set_xlim(mid[0] - 1.8 * span, mid[0] + 1.8 * span)
    ax_map.set_ylim(mid[1] - span, mid[1] + span)
    ax_map.set_aspect("equal")
    ax_map.legend(loc="upper right", fontsize=8)
    # Trajectory ids start with the intersection id; a line break keeps long real-data ids inside the figure.
    ax_map.set_title(f"{trajectory_id}\ntrue goal g{true_goal}" + (f", lane {true_lane}" if true_lane >= 0 else "")
                     + f"  ({config.model.name})")
    for j in range(goal_prob.shape[1]):
        ax_goal.plot(t_s, goal_prob[:, j], color=colors(j % 10), lw=2.5 if j == true_goal else 1, label=f"g{j}")
    ax_goal.set_title("goal intention")
    ax_goal.set_xlabel("time [s]")
    ax_goal.set_ylabel("probability")
    ax_goal.set_ylim(-0.02, 1.02)
    ax_goal.legend(fontsize=7, ncol=2)
    if lane_prob is not None:
        for i in range(lane_prob.shape[1]):
            j = int(intersection.lane_goal_index[i])
            ax_lane.plot(t_s, lane_prob[:, i], color=colors(j % 10), lw=2.5 if i == true_lane else 0.8,
                         label=str(i) if np.nanmax(lane_prob[:, i], initial=0.0) > 0.05 else None)
        if unmapped_prob is not None:
            ax_lane.plot(t_s, unmapped_prob, "k--", lw=1.5, label="unmapped")
        ax_lane.legend(fontsize=7, ncol=2, title="lane (colour: its goal)", title_fontsize=7)
    else:
        ax_lane.text(0.5, 0.5, "model predicts no lanes", ha="center", transform=ax_lane.transAxes)
    ax_lane.set_title("lane intention")
    ax_lane.set_xlabel("time [s]")
    ax_lane.set_ylim(-0.02, 1.02)
    fig.tight_layout()
    out_path = Path(out_path)
    with atomic_path(out_path) as tmp:
        fig.savefig(tmp, dpi=110, format=out_path.suffix.lstrip(".") or "png")
    plt.close(fig)
    last = goal_prob[np.isfinite(goal_prob).all(axis=1)]
    return {"trajectory": trajectory_id, "intersection": iid, "true_goal": true_goal,
            "final_goal": int(last[-1].argmax()) if len(last) else None, "frames": len(t_s)}
