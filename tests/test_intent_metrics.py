"""intent.metrics on hand-made predictions with known answers: calibration, settling, off-lane frames, intervals."""

from __future__ import annotations

import numpy as np
import pytest

from intent.metrics import calibration


def test_an_overconfident_and_an_underconfident_bin():
    # Two frames at 0.95 (one right): accuracy 0.5. Two at 0.55 (both right): accuracy 1.
    correct = np.array([True, False, True, True])
    conf = np.array([0.95, 0.95, 0.55, 0.55])
    p_true = np.array([0.95, 0.05, 0.55, 0.55])
    c = calibration(correct, conf, p_true)
    assert c["ece"] == pytest.approx((2 * 0.45 + 2 * 0.45) / 4)
    assert c["nll"] == pytest.approx(np.mean(-np.log(p_true)))
    assert c["mean_confidence"] == pytest.approx(0.75) and c["accuracy"] == pytest.approx(0.75)
    filled = {round(b["from"], 1): (b["confidence"], b["accuracy"], b["frames"]) for b in c["bins"] if b["frames"]}
    assert filled == {0.9: (pytest.approx(0.95), 0.5, 2), 0.5: (pytest.approx(0.55), 1.0, 2)}
    assert len(c["bins"]) == 10 and all(b["confidence"] is None for b in c["bins"] if not b["frames"])


def test_certain_and_right_is_perfectly_calibrated():
    c = calibration(np.ones(5, dtype=bool), np.ones(5), np.ones(5))
    assert c["ece"] == 0.0 and c["nll"] == pytest.approx(0.0)
    assert c["bins"][-1]["frames"] == 5  # a probability of exactly 1 belongs to the top bin


def test_a_coin_flip_said_as_one_is_calibrated_said_as_certain_is_not():
    correct = np.array([True, False] * 50)
    assert calibration(correct, np.full(100, 0.5), np.where(correct, 0.5, 0.5))["ece"] == pytest.approx(0.0)
    sure = calibration(correct, np.full(100, 0.99), np.where(correct, 0.99, 0.01))
    assert sure["ece"] == pytest.approx(0.49) and sure["nll"] > 2.0


def test_no_frames_no_calibration():
    assert calibration(np.zeros(0, dtype=bool), np.zeros(0), np.zeros(0)) is None


def test_a_trajectory_is_settled_from_its_first_frame_that_is_never_followed_by_a_wrong_one():
    from intent.metrics import _settled, settled_time_to_entry_s
    ok = np.array([False, True, True, True, True, True, False, False, False, True])
    time = np.array([3.0, 2.0, 1.0, 4.0, 3.0, 2.0, 1.0, 1.0, 0.0, -1.0])
    new = np.array([True, False, False, True, False, True, False, True, False, False])
    got = settled_time_to_entry_s(ok, time, new)
    # wrong then right: from 2 s; right throughout: its first frame; wrong at the end: never; right only inside: -1 s
    np.testing.assert_array_equal(got, [2.0, 4.0, np.nan, -1.0])
    s = _settled(got)
    assert s["trajectories"] == 4 and s["share_settled_by_s"] == {"0": 0.5, "1": 0.5, "2": 0.5, "3": 0.25}
    assert s["median_s_before_entry"] == pytest.approx(0.5)  # of 4, 2, -1 and never (lowest)
    assert _settled(np.array([np.nan, np.nan, 1.0]))["median_s_before_entry"] is None  # most never settle


def test_a_top1_exit_the_vehicles_lane_does_not_lead_to_counts_as_off_lane():
    from intent.data import IntersectionFeatures
    from intent.evaluate import FramePredictions
    from intent.metrics import summarize

    # One trajectory to goal 0, four approach frames: on a lane to goals 0 and 1 (twice), on a lane
    # to goal 0 only, and upstream of every connector. The top-1 exits: 0, 2 (off its lane), 0, 1.
    n, g = 4, 3
    feats = IntersectionFeatures(
        intersection_id="j", lane_x=np.zeros((n, 1, 2), np.float32), goal_x=np.zeros((n, g, 2), np.float32),
        lane_goal_index=np.array([0]), traj_start=np.array([0, n]), trajectory_ids=np.array(["t"]),
        goal_label=np.array([0]), lane_label=np.full(n, -1), is_curved=np.array([False]),
        dist_to_entry_m=np.array([30.0, 20.0, 10.0, 5.0], np.float32),
        time_to_entry_s=np.array([2.5, 2.0, 1.5, 1.0], np.float32), lag=1)
    goal_prob = np.eye(g, dtype=np.float32)[[0, 2, 0, 1]] * 0.7 + 0.1
    reach = np.array([[1, 1, 0], [1, 1, 0], [1, 0, 0], [0, 0, 0]], dtype=bool)
    r = summarize([FramePredictions(feats, goal_prob, None, lane_exits=reach)], split="unseen", model="maam")
    rows = {b["exits"]: b for b in r["by_open_exits"]}
    assert {k: b["frames"] for k, b in rows.items()} == {"1": 1, "2": 2, "3+": 0, "unknown or upstream": 1}
    assert rows["2"]["goal_recall"] == 0.5 and rows["2"]["goal_off_lane"] == 0.5
    assert rows["1"]["goal_off_lane"] == 0.0 and rows["3+"]["goal_off_lane"] is None
    # restricted to the exits its lane leads to, the off-lane frame picks exit 0 (0 and 1 tie; the first wins)
    assert rows["2"]["goal_recall_among_lane_exits"] == 1.0 and rows["1"]["goal_recall_among_lane_exits"] == 1.0
    assert rows["unknown or upstream"]["goal_off_lane"] is None  # no lane: nothing to be off
    assert r["goal_off_lane_before_entry"] == pytest.approx(1 / 3)
    assert r["goal_recall_ci95"] == [0.5, 0.5]  # one trajectory: resampling it changes nothing
    assert r["lane_recall_ci95"] is None  # no lane probabilities


def test_the_interval_resamples_whole_trajectories():
    from intent.metrics import trajectory_bootstrap_ci
    # Trajectory 0: 9 of 10 frames right, trajectory 1: none of 10. A draw holds each of them 0, 1 or
    # 2 times, so the window recall of a draw is 0.9, 0.45 or 0.
    ok = np.r_[np.ones(9, bool), False, np.zeros(10, bool)]
    traj = np.repeat([0, 1], 10)
    lo, hi = trajectory_bootstrap_ci(ok, traj)
    assert (lo, hi) == (0.0, 0.9)
    assert trajectory_bootstrap_ci(ok, traj) == [lo, hi]  # a fixed seed
    assert trajectory_bootstrap_ci(np.ones(5, bool), np.zeros(5, int)) == [1.0, 1.0]
    assert trajectory_bootstrap_ci(np.zeros(0, bool), np.zeros(0, int)) is None


def test_more_trajectories_of_the_same_kind_give_a_narrower_interval():
    from intent.metrics import trajectory_bootstrap_ci
    # Each trajectory is all right or all wrong, 80 % right: the frames of one trajectory add no
    # information, so the width follows the number of trajectories, not of frames.
    def width(n_traj: int, frames: int) -> float:
        right = np.arange(n_traj) % 5 != 0
        lo, hi = trajectory_bootstrap_ci(np.repeat(right, frames), np.repeat(np.arange(n_traj), frames))
        return hi - lo
    assert width(40, 30) > 3 * width(1000, 1)
    assert width(40, 30) == pytest.approx(width(40, 1), abs=0.03)
    assert 0.15 < width(40, 30) < 0.35  # about 4 sd of a binomial over 40: 4 * sqrt(0.16 / 40) = 0.25


def test_inside_the_junction_has_an_interval_of_its_own():
    from intent.data import IntersectionFeatures
    from intent.evaluate import FramePredictions
    from intent.metrics import summarize

    # Two trajectories of four frames, two before the entry and two inside. Trajectory 0 is right
    # only inside, trajectory 1 only before: inside, resampling gives 0, 0.5 or 1.
    n, g = 8, 2
    feats = IntersectionFeatures(
        intersection_id="j", lane_x=np.zeros((n, 1, 2), np.float32), goal_x=np.zeros((n, g, 2), np.float32),
        lane_goal_index=np.array([0]), traj_start=np.array([0, 4, 8]), trajectory_ids=np.array(["a", "b"]),
        goal_label=np.array([0, 0]), lane_label=np.full(n, -1), is_curved=np.array([False, False]),
        dist_to_entry_m=np.tile(np.array([10.0, 5.0, -1.0, -5.0], np.float32), 2),
        time_to_entry_s=np.tile(np.array([1.0, 0.5, -0.1, -0.5], np.float32), 2), lag=1)
    top = np.array([1, 1, 0, 0, 0, 0, 1, 1])
    goal_prob = np.eye(g, dtype=np.float32)[top] * 0.8 + 0.1
    r = summarize([FramePredictions(feats, goal_prob, None)], split="unseen", model="maam")
    assert r["goal_recall_in_junction"] == 0.5
    assert r["goal_recall_in_junction_ci95"] == [0.0, 1.0]
    assert r["lane_recall_in_junction_ci95"] is None
