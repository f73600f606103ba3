"""The paper's Figure 5 for one trajectory: junction, trajectory, goal and lane probabilities over time."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from netgen.errors import InputError
from netgen.io import atomic_path
from simgen.dataset import read_manifest, read_map
from intent.checkpoint import load_model
from intent.data import load_split
from intent.evaluate import predict, select_trajectories


def show_trajectory(data_dir: Path, trajectory_id: str, checkpoint: Path, out_path: Path) -> dict:
    """Draw the figure; returns the final-frame prediction for the caller to print."""
    model, config, _ = load_model(checkpoint)
    torch.set_num_threads(config.train.threads)
    manifest = read_manifest(data_dir)
    # The id's prefix is not guaranteed to name its intersection: search the split "all".
    for feats in load_split(data_dir, "all", config.features, progress=False):
        hit = np.flatnonzero(feats.trajectory_ids == trajectory_id)
        if len(hit):
            break
    else:
        raise InputError(f"{data_dir}: no trajectory {trajectory_id!r} in {len(manifest.intersections)} intersections")
    one = select_trajectories(feats, hit)
    pred = predict(model, [one], history_steps=config.train.window_steps, progress=False)[0]
    intersection = read_map(data_dir, feats.intersection_id)
    from simgen.dataset import read_frames, trajectories

    traj = next(t for t in trajectories(read_frames(data_dir, feats.intersection_id)) if t.trajectory_id == trajectory_id)
    t_s = traj.timestamp_s - traj.timestamp_s[0]

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(11, 8))
    ax_map = fig.add_subplot(2, 1, 1)
    ax_goal = fig.add_subplot(2, 2, 3)
    ax_lane = fig.add_subplot(2, 2, 4)
    colors = plt.get_cmap("tab10")
    true_goal = int(one.goal_label[0])
    ax_map.fill(*intersection.outline_xy_m.T, color="0.92", zorder=0)
    for i, lane in enumerate(intersection.lanes):
        j = int(intersection.lane_goal_index[i])
        c = colors(j % 10)
        ax_map.plot(*lane.centerline_xy_m.T, ":", color=c, lw=1)
        mid = lane.centerline_xy_m[np.searchsorted(np.cumsum(np.r_[0, np.linalg.norm(np.diff(
            lane.centerline_xy_m, axis=0), axis=1)]), 0.5 * (lane.entry_s_m + lane.exit_s_m))
            .clip(0, len(lane.centerline_xy_m) - 1)]
        ax_map.text(*mid, str(i), fontsize=7, color=c)
    for j, goal in enumerate(intersection.goals):
        ax_map.plot(*goal.line_xy_m.T, "-", color="red" if j == true_goal else colors(j % 10),
                    lw=3 if j == true_goal else 1.5)
        ax_map.text(*(goal.origin_xy_m + 3 * np.array([np.cos(goal.heading_rad), np.sin(goal.heading_rad)])),
                    f"g{j}", fontsize=9, weight="bold", color=colors(j % 10))
    ax_map.plot(*traj.xy_m.T, "r-", lw=1.5, label="trajectory")
    ax_map.plot(*traj.xy_m[0], "gs", ms=8, label="start")
    ax_map.plot(*traj.xy_m[-1], "g*", ms=12, label="end")
    pad = 15.0
    lo, hi = traj.xy_m.min(0) - pad, traj.xy_m.max(0) + pad
    span = max(hi - lo) / 2
    mid = (lo + hi) / 2
    ax_map.set_xlim(mid[0] - 1.8 * span, mid[0] + 1.8 * span)
    ax_map.set_ylim(mid[1] - span, mid[1] + span)
    ax_map.set_aspect("equal")
    ax_map.legend(loc="upper right", fontsize=8)
    # Trajectory ids start with the intersection id; a line break keeps long real-data ids inside the figure.
    ax_map.set_title(f"{trajectory_id}\ntrue goal g{true_goal}"
                     + (f", lane {int(one.lane_label[-1])}" if one.lane_label[-1] >= 0 else "")
                     + f"  ({config.model.name})")
    for j in range(pred.goal_prob.shape[1]):
        ax_goal.plot(t_s, pred.goal_prob[:, j], color=colors(j % 10), lw=2.5 if j == true_goal else 1, label=f"g{j}")
    ax_goal.set_title("goal intention")
    ax_goal.set_xlabel("time [s]")
    ax_goal.set_ylabel("probability")
    ax_goal.set_ylim(-0.02, 1.02)
    ax_goal.legend(fontsize=7, ncol=2)
    if pred.lane_prob is not None:
        true_lane = int(one.lane_label[-1])
        for i in range(pred.lane_prob.shape[1]):
            j = int(intersection.lane_goal_index[i])
            ax_lane.plot(t_s, pred.lane_prob[:, i], color=colors(j % 10), lw=2.5 if i == true_lane else 0.8,
                         label=str(i) if pred.lane_prob[:, i].max() > 0.05 else None)
        if pred.unmapped_prob is not None:
            ax_lane.plot(t_s, pred.unmapped_prob, "k--", lw=1.5, label="unmapped")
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
    return {"trajectory": trajectory_id, "intersection": feats.intersection_id, "true_goal": true_goal,
            "final_goal": int(pred.goal_prob[-1].argmax()), "frames": len(t_s)}
