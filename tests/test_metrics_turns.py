"""The per-turn breakdown of intent.metrics: a trajectory's turn from its heading change, entry to exit."""

from __future__ import annotations

import numpy as np

from intent.features import GOAL_FEATURES
from intent.metrics import summarize, trajectory_turns_rad, turn_classes


def test_turn_classes_by_heading_change():
    deg = np.radians([90.0, 35.0, 34.0, 0.0, -34.0, -35.0, -100.0, 350.0])
    assert list(turn_classes(deg)) == ["left", "left", "straight", "straight", "straight", "right", "right", "straight"]


def _goal_x(rel_heading_rad: np.ndarray) -> np.ndarray:
    """[N, G, F] goal features holding only each frame's heading relative to each goal."""
    x = np.zeros(rel_heading_rad.shape + (len(GOAL_FEATURES),), np.float32)
    x[..., GOAL_FEATURES.index("sin_rel_heading")] = np.sin(rel_heading_rad)
    x[..., GOAL_FEATURES.index("cos_rel_heading")] = np.cos(rel_heading_rad)
    return x


def test_turn_is_read_at_the_last_frame_before_the_entry():
    """Two goals heading 0 (east) and +90 deg (north). Trajectory 0 drives east, then turns north
    (labelled goal 1): +90, a left turn, read before the turn; trajectory 1, first seen inside while
    heading north-east to goal 0: its first frame, -45 deg, a right turn."""
    heading = np.radians([0.0, 0.0, 45.0, 90.0, 45.0, 20.0])  # vehicle headings, frames of both
    rel = heading[:, None] - np.radians([0.0, 90.0])[None]  # [N, G]
    dist = np.array([10.0, 2.0, -3.0, -8.0, -1.0, -5.0])
    turn = trajectory_turns_rad(_goal_x(rel), np.array([0, 4, 6]), np.array([1, 0]), dist)
    assert np.allclose(np.degrees(turn), [90.0, -45.0], atol=1e-4)
    assert list(turn_classes(turn)) == ["left", "right"]


def test_summary_splits_recall_by_turn():
    from intent.data import IntersectionFeatures
    from intent.evaluate import FramePredictions
    heading = np.radians([0.0, 0.0, 45.0, 90.0, 0.0, 0.0, 0.0, 0.0])
    rel = heading[:, None] - np.radians([0.0, 90.0])[None]
    n = len(heading)
    feats = IntersectionFeatures(
        intersection_id="j", lane_x=np.zeros((n, 1, 7), np.float32), goal_x=_goal_x(rel),
        lane_goal_index=np.array([0]), traj_start=np.array([0, 4, 8]), trajectory_ids=np.array(["l", "s"]),
        goal_label=np.array([1, 0]), lane_label=np.full(n, -1), is_curved=np.array([True, False]),
        dist_to_entry_m=np.array([5.0, 1.0, -2.0, -6.0, 5.0, 1.0, -2.0, -6.0], np.float32),
        time_to_entry_s=np.array([1.0, 0.2, -0.4, -1.0, 1.0, 0.2, -0.4, -1.0], np.float32), lag=1)
    # the left turner: right on 1 of its 4 frames (inside: 1 of 2); the straight one: every frame
    goal_prob = np.eye(2, dtype=np.float32)[[0, 0, 0, 1, 0, 0, 0, 0]]
    r = summarize([FramePredictions(feats, goal_prob, None)], split="all", model="maam")
    rows = {b["turn"]: b for b in r["by_turn"]}
    assert rows["left"]["trajectories"] == 1 and rows["left"]["goal_recall"] == 0.25
    assert rows["left"]["inside"]["goal_recall"] == 0.5
    assert rows["straight"]["goal_recall"] == 1.0 and rows["right"]["frames"] == 0 and rows["right"]["goal_recall"] is None
