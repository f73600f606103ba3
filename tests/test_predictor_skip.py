"""The predictor's shortcuts: lanes that cannot matter skipped (probability 0, the rest within 1e-3), and the
spatial index of the centerlines, which picks the segments that projecting onto every one of them picks."""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

from intent.features import JunctionArrays, LaneIndex, project_indexed, project_to_segments
from intent.model_config import PRETRAINED
from intent.predictor import Predictor
from netgen.geometry import arc_length_m
from tests.intent_fixtures import make_junction

pytestmark = pytest.mark.usefixtures("one_torch_thread")
NO_ORT = importlib.util.find_spec("onnxruntime") is None


def _drive(junction, lane_id: str, from_s_m: float, to_s_m: float, step_s: float = 0.04, speed_mps: float = 10.0):
    """(t_s, x_m, y_m, heading_rad) rows along one virtual lane's centerline between two arc lengths."""
    line = junction.lanes[junction.lane_index(lane_id)].centerline_xy_m
    s = arc_length_m(line)
    q = np.arange(from_s_m, to_s_m, speed_mps * step_s)
    x, y = np.interp(q, s, line[:, 0]), np.interp(q, s, line[:, 1])
    heading = np.unwrap(np.arctan2(np.gradient(y), np.gradient(x)))
    return [(k * step_s, x[k], y[k], heading[k]) for k in range(len(q))]


@pytest.mark.skipif(not PRETRAINED.is_file(), reason="the pretrained model is not installed")
@pytest.mark.parametrize("backend", ["torch", pytest.param("onnxruntime", marks=pytest.mark.skipif(
    NO_ORT, reason="the [deploy] extra is not installed"))])
def test_a_vehicle_on_one_approach_scores_only_that_entrances_lanes(backend):
    # Four arms, one lane each way: from the approach of in0 only in0's three lanes can be driven. The other
    # entrances' lanes into out1..out3 merge with one of them before the goal line (the model might take one
    # for the other there) and are kept; the three into out0, back along the vehicle's own arm, are skipped.
    junction = make_junction("x4", [0.0, np.pi / 2, np.pi, 3 * np.pi / 2])
    own = {v.lane_id for v in junction.lanes if v.goal_id != "out0"}
    assert len(own) == 9 and len(junction.lanes) == 12
    track = _drive(junction, "in0_0>out2_0", 20.0, 90.0, step_s=0.1)  # from 40 m before the entry past the goal line
    fast = Predictor.pretrained(backend=backend, skip_far_lanes=True).stream(junction)
    full = Predictor.pretrained(backend=backend).stream(junction)
    worst, frames = 0.0, 0
    for t, x, y, h in track:
        a, b = fast.update(t, {"v": (x, y, h)}).get("v"), full.update(t, {"v": (x, y, h)}).get("v")
        assert (a is None) == (b is None)
        if a is None:
            continue
        frames += 1
        assert all(a.lanes[k] == 0.0 for k in a.lanes if k not in own)
        assert sum(a.lanes.values()) == pytest.approx(1.0, abs=1e-5)
        worst = max(worst, max(abs(a.lanes[k] - b.lanes[k]) for k in own),
                    max(abs(a.goals[k] - b.goals[k]) for k in a.goals))
        assert a.state == b.state
    assert frames > 60 and worst <= 1e-3


def test_nothing_is_skipped_by_default_or_before_a_vehicle_is_on_an_approach():
    junction = make_junction("x3", [0.0, 2.0, 4.0])
    p = Predictor.pretrained() if PRETRAINED.is_file() else None
    if p is None:
        pytest.skip("the pretrained model is not installed")
    stream = p.stream(junction)
    out = stream.update(0.0, {"v": tuple(_drive(junction, "in0_0>out1_0", 30.0, 31.0)[0][1:])})
    assert all(v > 0 for v in out["v"].lanes.values())
    # at the junction's centre every arm's lanes pass within the scope: no entrance is ruled out
    stream = Predictor.pretrained(skip_far_lanes=True).stream(junction)
    out = stream.update(0.0, {"c": (0.0, 0.0, 0.0)})
    assert all(v > 0 for v in out["c"].lanes.values())


def test_the_spatial_index_picks_the_segment_projecting_onto_every_segment_picks():
    junction = make_junction("x5", [0.0, 1.1, 2.5, 3.6, 5.0], center_xy_m=(512000.0, 5400000.0))  # UTM-sized
    arrays = JunctionArrays.of(junction)
    index = LaneIndex.of(arrays.segments, run_segments=8)  # short runs: many of them, several candidates each
    rng = np.random.default_rng(0)
    lines = arrays.lines_xy_m[arrays.seg_valid.any(axis=1)].reshape(-1, 2)
    near = lines[rng.integers(len(lines), size=1500)] + rng.normal(0.0, 3.0, size=(1500, 2))
    wide = rng.uniform(lines.min(axis=0) - 80.0, lines.max(axis=0) + 80.0, size=(500, 2))  # beyond the ends too
    vertices = lines[rng.integers(len(lines), size=100)]  # exactly on a vertex: a tie the earlier segment wins
    xy = np.concatenate([near, wide, vertices])
    want = project_to_segments(xy, arrays.segments)
    for got, expected in zip(project_indexed(xy, arrays.segments, index), want):
        np.testing.assert_array_equal(got, expected)
    # only the pairs asked for are projected, the others are NaN
    wanted = rng.random((len(xy), len(junction.lanes))) < 0.3
    for got, expected in zip(project_indexed(xy, arrays.segments, index, wanted), want):
        np.testing.assert_array_equal(got[wanted], expected[wanted])
        assert np.isnan(got[~wanted]).all()
