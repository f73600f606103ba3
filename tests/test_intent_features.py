"""Features on analytic geometry with exact expected values (straight lane, circular arc, goal line)."""

from __future__ import annotations

import numpy as np
import pytest

from netgen.geometry import project_to_polyline
from netgen.intersection import ControlType, DrivingSide, ExitGoal, Intersection, VirtualLane
from intent.data import feature_key, load_split
from intent.features import (GOAL_FEATURES, LANE_FEATURES, FeatureConfig, goal_features, lane_feature_names,
                             lane_features, model_lag,
                             project_to_polylines)
from intent_fixtures import write_fixture_dataset


def _junction(lanes: list[tuple[str, np.ndarray, float]], goal=None) -> Intersection:
    goal = goal or ExitGoal("g", "g", np.array([[0.0, -3.0], [0.0, 0.0]]), 0.0, 1)
    return Intersection(
        intersection_id="a", source="test", junction_ids=("a",), control=ControlType.PRIORITY,
        driving_side=DrivingSide.RIGHT, center_xy_m=np.zeros(2), outline_xy_m=np.zeros((1, 2)), entrances=(),
        goals=(goal,),
        lanes=tuple(VirtualLane(lid, goal.goal_id, "e", "f", "t", (), line, 0.0, exit_s) for lid, line, exit_s in lanes))


STRAIGHT = np.stack([np.linspace(0.0, 100.0, 101), np.zeros(101)], axis=1)
R = 20.0
THETA = np.linspace(-np.pi / 2, 0.0, 4001)  # quarter circle, ccw, centre (0, 0)
ARC = R * np.stack([np.cos(THETA), np.sin(THETA)], axis=1)


def test_straight_lane_exact():
    j = _junction([("straight", STRAIGHT, 50.0)])
    t = np.arange(6) * 0.1
    xy = np.stack([30.0 + 10.0 * t, np.full(6, 2.0) - 1.0 * t], axis=1)  # 10 m/s along, 1 m/s rightwards
    heading = np.full(6, 0.1)
    f = lane_features(j, xy, heading, t, lag=1)[:, 0]  # [T, F]
    assert f.shape == (6, len(LANE_FEATURES))
    np.testing.assert_allclose(f[:, 0], xy[:, 0] - 50.0, atol=1e-12)  # s relative to the goal crossing
    np.testing.assert_allclose(f[:, 1], xy[:, 1], atol=1e-12)  # left of travel is positive
    np.testing.assert_allclose(f[:, 2], np.sin(0.1))
    np.testing.assert_allclose(f[:, 3], np.cos(0.1))
    np.testing.assert_allclose(f[1:, 4], 10.0, atol=1e-9)
    np.testing.assert_allclose(f[1:, 5], -1.0, atol=1e-9)
    np.testing.assert_allclose(f[1:, 6], 0.0, atol=1e-12)
    np.testing.assert_array_equal(f[0, 4:], 0.0)  # causal: no earlier frame


def test_the_entry_feature_is_s_from_the_entry_line_shared_by_lanes_from_one_source_lane():
    bend = np.concatenate([STRAIGHT[:51], [[50.0, 10.0], [50.0, 60.0]]])  # turns left at x = 50
    j = Intersection(
        intersection_id="a", source="test", junction_ids=("a",), control=ControlType.PRIORITY,
        driving_side=DrivingSide.RIGHT, center_xy_m=np.zeros(2), outline_xy_m=np.zeros((1, 2)), entrances=(),
        goals=(ExitGoal("g", "g", np.array([[0.0, -3.0], [0.0, 0.0]]), 0.0, 1),),
        lanes=(VirtualLane("straight", "g", "e", "f", "t", (), STRAIGHT, 40.0, 70.0),  # a 30 m connector
               VirtualLane("left", "g", "e", "f", "t", (), bend, 40.0, 52.0)))  # a 12 m one
    xy = np.array([[10.0, 0.0], [40.0, 0.0]])  # 30 m before the entry line, then on it
    f = lane_features(j, xy, np.zeros(2), np.array([0.0, 1.0]), lag=1, entry_s=True)  # [T, L, 8]
    assert f.shape == (2, 2, len(LANE_FEATURES) + 1)
    np.testing.assert_allclose(f[:, :, 0], [[-60.0, -42.0], [-30.0, -12.0]])  # s from each goal line differs
    np.testing.assert_allclose(f[:, :, 7], [[-30.0, -30.0], [0.0, 0.0]])  # s from the entry does not
    np.testing.assert_array_equal(f[..., :7], lane_features(j, xy, np.zeros(2), np.array([0.0, 1.0]), lag=1))
    assert lane_feature_names(FeatureConfig(lane_entry_s=True))[-1] == "s_entry_m"
    assert feature_key(FeatureConfig(lane_entry_s=True)) != feature_key(FeatureConfig())


def test_circular_arc():
    j = _junction([("arc", ARC, 0.0)])
    phi = np.array([-1.2, -0.8, -0.3])  # positions on a circle of radius 18 (2 m inside = left)
    xy = 18.0 * np.stack([np.cos(phi), np.sin(phi)], axis=1)
    tangent = phi + np.pi / 2
    heading = tangent + 0.05
    f = lane_features(j, xy, heading, np.array([0.0, 1.0, 2.0]), lag=1)[:, 0]
    np.testing.assert_allclose(f[:, 0], R * (phi + np.pi / 2), atol=2e-3)
    np.testing.assert_allclose(f[:, 1], 2.0, atol=1e-3)
    np.testing.assert_allclose(f[:, 2], np.sin(0.05), atol=1e-3)
    # heading relative to the tangent stays 0.05 rad, so its change is 0; s grows by R * dphi per second
    np.testing.assert_allclose(f[1:, 6], 0.0, atol=1e-3)
    np.testing.assert_allclose(f[1:, 4], R * np.diff(phi), atol=2e-3)


def test_goal_frame_exact():
    goal = ExitGoal("north", "n", np.array([[11.5, 5.0], [8.5, 5.0]]), np.pi / 2, 1)  # origin (10, 5)
    j = _junction([("straight", STRAIGHT, 50.0)], goal)
    xy = np.array([[12.0, 8.0], [12.0, 10.0]])
    heading = np.array([np.pi / 2 + 0.2, np.pi / 2 + 0.2])
    g = goal_features(j, xy, heading, np.array([0.0, 0.5]), lag=1)[:, 0]
    assert g.shape == (2, len(GOAL_FEATURES))
    np.testing.assert_allclose(g[0, :5], [3.0, -2.0, np.sin(0.2), np.cos(0.2), np.sqrt(13.0)], atol=1e-12)
    np.testing.assert_allclose(g[1, 5:], [4.0, 0.0, 0.0, (np.sqrt(29.0) - np.sqrt(13.0)) / 0.5], atol=1e-12)


@pytest.mark.parametrize("hz", [10.0, 25.0])
def test_rates_agree(hz):
    """10 Hz and 25 Hz recordings of the same motion give the same features (per-second changes)."""
    lag = model_lag(1.0 / hz, FeatureConfig())
    assert lag == {10.0: 2, 25.0: 5}[hz]  # both step at the 5 Hz model rate
    j = _junction([("straight", STRAIGHT, 50.0)])
    t = np.arange(0.0, 2.0 + 1e-9, 1.0 / hz)
    xy = np.stack([20.0 + 8.0 * t, 1.0 + 0.5 * t], axis=1)
    f = lane_features(j, xy, np.full(len(t), 0.3), t, lag)[:, 0]
    np.testing.assert_allclose(f[lag:, 4], 8.0, atol=1e-9)
    np.testing.assert_allclose(f[lag:, 5], 0.5, atol=1e-9)


def test_a_longer_rate_span_averages_position_noise_out():
    j = _junction([("straight", STRAIGHT, 50.0)])
    t = np.arange(0.0, 60.0, 0.2)
    rng = np.random.default_rng(0)
    xy = np.stack([10.0 + 8.0 * t, np.zeros_like(t)], axis=1) + rng.normal(0.0, 0.3, (len(t), 2))
    ds = {span: lane_features(j, xy, np.zeros(len(t)), t, span)[span:, 0, 4] for span in (1, 3)}
    # white noise of sigma over a span of k steps of dt: rate noise sigma * sqrt(2) / (k * dt)
    for span, rate in ds.items():
        assert rate.mean() == pytest.approx(8.0, abs=0.1)
        assert rate.std() == pytest.approx(0.3 * np.sqrt(2) / (span * 0.2), rel=0.1)


def test_rate_span_steps_reach_the_cached_features(tmp_path):
    data = write_fixture_dataset(tmp_path, n_per_lane=1)
    one, three = (load_split(data, "unseen", FeatureConfig(rate_span_steps=k), progress=False)[0] for k in (1, 3))
    # caches from before a field stay valid under their key, and are never read as another feature set's
    assert feature_key(FeatureConfig(reachability=False)) == "v1-model_rate_hz5.0"
    assert feature_key(FeatureConfig()) == "v1-model_rate_hz5.0-reachabilityTrue"
    assert feature_key(FeatureConfig(rate_span_steps=3)) != feature_key(FeatureConfig())
    assert three.rate_span_steps == 3 and one.rate_span_steps == 1
    lag, start = one.lag, one.traj_start[0]
    s = one.lane_x[start:one.traj_start[1], :, 0]  # [T, L] s of the first trajectory
    frames = np.arange(3 * lag, len(s))
    ts = np.arange(len(s)) * 0.04  # the fixture's 25 Hz clock
    expected = (s[frames] - s[frames - 3 * lag]) / (ts[frames] - ts[frames - 3 * lag])[:, None]
    np.testing.assert_allclose(three.lane_x[start + frames, :, 4], expected, atol=1e-3)
    np.testing.assert_array_equal(three.lane_x[..., :4], one.lane_x[..., :4])  # only the changes differ
    with pytest.raises(ValueError, match="rate_span_steps"):
        FeatureConfig(rate_span_steps=0)


def test_stacked_trajectories_do_not_leak_changes():
    j = _junction([("straight", STRAIGHT, 50.0)])
    xy = np.array([[10.0, 0.0], [11.0, 0.0], [70.0, 1.0], [71.0, 1.0]])
    f = lane_features(j, xy, np.zeros(4), np.array([0.0, 1.0, 0.0, 1.0]), 1, trajectory_start=np.array([0, 2, 4]))
    np.testing.assert_allclose(f[:, 0, 4], [0.0, 1.0, 0.0, 1.0])


def test_batched_projection_matches_single_line_projection():
    rng = np.random.default_rng(1)
    lines = [STRAIGHT, ARC[::50], ARC[::200] + 5.0]
    p = max(len(x) for x in lines)
    padded = np.stack([np.concatenate([x, np.repeat(x[-1:], p - len(x), axis=0)]) for x in lines])
    seg_valid = np.stack([np.arange(p - 1) < len(x) - 1 for x in lines])
    xy = rng.uniform(-30, 110, size=(200, 2))
    s, d, h = project_to_polylines(xy, padded, seg_valid)
    for i, line in enumerate(lines):
        s1, d1, h1 = project_to_polyline(xy, line)
        np.testing.assert_allclose(s[:, i], s1, atol=1e-9)
        # Off the convex side of a vertex both neighbouring segments have the vertex as foot (a tie);
        # the two implementations may break it differently, so there only the side must agree.
        at_vertex = np.isclose(s1[:, None], np.cumsum(np.r_[0.0, np.linalg.norm(np.diff(line, axis=0), axis=1)])[None],
                               atol=1e-9).any(axis=1)
        np.testing.assert_array_equal(np.sign(d[:, i]), np.sign(d1))
        np.testing.assert_allclose(d[~at_vertex, i], d1[~at_vertex], atol=1e-9)
        np.testing.assert_allclose(h[~at_vertex, i], h1[~at_vertex], atol=1e-9)
