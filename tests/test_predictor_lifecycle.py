"""A vehicle's passage through the stream (approaching, inside, exited, forgotten), its jumps, torch's
threads around an update, and bad input through the API: on a hand-built four-arm junction."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from intent.config import resolve, with_train
from intent.model import build_model
from intent.predictor import MAX_SPEED_MPS, GoalLines, Outline, PredictionError, Predictor
from netgen.geometry import point_at_s
from tests.intent_fixtures import JUNCTION_RADIUS_M, UPSTREAM_M, make_junction

pytestmark = pytest.mark.usefixtures("one_torch_thread")

# Arms east (0), north (1), west (2), south (3); lane "in0_0>out2_0" drives from the east straight west.
JUNCTION = make_junction("x4", [0.0, np.pi / 2, np.pi, 3 * np.pi / 2])
STRAIGHT = JUNCTION.lanes[JUNCTION.lane_index("in0_0>out2_0")]


def _predictor(**kwargs) -> Predictor:
    config = with_train(resolve("maam", None), window_steps=8)
    torch.manual_seed(0)
    return Predictor(build_model(config.model, config.features), config, **kwargs)


def _on(lane, s_m: float, lateral_m: float = 0.0) -> tuple[float, float, float]:
    """(x_m, y_m, heading_rad) at arc length s_m of a virtual lane (before its start: on the line's
    prolongation), lateral_m to its left."""
    line = lane.centerline_xy_m
    (xa, ya), = point_at_s(line, max(s_m, 0.0) + 0.5)
    first = (line[1] - line[0]) / np.hypot(*(line[1] - line[0]))
    (x, y), = point_at_s(line, s_m) if s_m >= 0 else line[:1] + s_m * first
    h = float(np.arctan2(ya - y, xa - x))
    return x - lateral_m * np.sin(h), y + lateral_m * np.cos(h), h


def test_a_vehicle_approaches_enters_exits_once_and_is_then_forgotten():
    stream = _predictor().stream(JUNCTION, max_gap_s=10.0)
    s = STRAIGHT
    path = [(0.0, s.entry_s_m - 30.0), (1.5, s.entry_s_m + 2.0), (2.0, s.exit_s_m - 1.0), (2.2, s.exit_s_m + 1.0),
            (2.4, s.exit_s_m + 3.0)]
    got = [stream.update(t, {"a": _on(s, s_m)}).get("a") for t, s_m in path]
    assert [p.state for p in got[:4]] == ["approaching", "inside", "inside", "exited"]
    assert [p.exit_goal_id for p in got[:4]] == [None, None, None, "out2"]
    assert got[4] is None and stream.skipped == {"after_exit": 1} and "a" not in stream.vehicles
    # leaving the scope (70 m down the exit, past the western entrance's upstream extension too) ends it;
    # the same id back on an approach is a new vehicle
    (x, y), = point_at_s(s.centerline_xy_m, s.exit_s_m + 3.0) + np.array([[-67.0, 0.0]])
    assert stream.update(6.4, {"a": (x, y, np.pi)}) == {} and stream.skipped["outside_scope"] == 1
    again = stream.update(7.0, {"a": _on(s, s.entry_s_m - 20.0)})["a"]
    assert again.state == "approaching" and stream.resets == {}


def test_the_scope_before_the_entry_is_the_virtual_lanes_upstream_extension():
    """The fixture's lanes reach UPSTREAM_M (60 m) before the entry; the scope, scope_m (5 m) beyond and beside."""
    stream = _predictor().stream(JUNCTION)
    near = {"55 m before": _on(STRAIGHT, STRAIGHT.entry_s_m - 55.0),
            "63 m before": _on(STRAIGHT, STRAIGHT.entry_s_m - UPSTREAM_M - 3.0),
            "4 m beside": _on(STRAIGHT, STRAIGHT.entry_s_m - 30.0, lateral_m=-4.0)}
    far = {"68 m before": _on(STRAIGHT, STRAIGHT.entry_s_m - UPSTREAM_M - 8.0),
           "7 m beside": _on(STRAIGHT, STRAIGHT.entry_s_m - 30.0, lateral_m=-7.0)}
    out = stream.update(0.0, {**near, **far})
    assert set(out) == set(near) and all(p.state == "approaching" for p in out.values())
    assert stream.skipped == {"outside_scope": 2}


def test_a_jump_no_vehicle_can_make_restarts_the_vehicle_and_is_counted():
    p = _predictor()
    stream = p.stream(JUNCTION)
    north = JUNCTION.lanes[JUNCTION.lane_index("in1_0>out3_0")]
    for k in range(6):  # a history of a second on the eastern approach
        stream.update(0.2 * k, {"a": _on(STRAIGHT, STRAIGHT.entry_s_m - 40.0 + 2.0 * k)})
    # 0.2 s later on the northern approach, about 60 m away: 300 m/s
    there = _on(north, north.entry_s_m - 30.0)
    jumped = stream.update(1.2, {"a": there})["a"]
    assert stream.resets == {"jump": 1}
    fresh = p.stream(JUNCTION).update(1.2, {"a": there})["a"]  # what a vehicle first seen there gets
    assert jumped.goals == pytest.approx(fresh.goals, abs=1e-6) and jumped.lanes == pytest.approx(fresh.lanes, abs=1e-6)
    # fast, but a vehicle can: 80 m/s over 0.2 s on the same approach, no reset
    stream.update(1.4, {"a": _on(north, north.entry_s_m - 30.0 + 0.2 * (MAX_SPEED_MPS - 10.0))})
    assert stream.resets == {"jump": 1}


def test_an_exited_id_that_jumps_back_is_a_new_vehicle():
    stream = _predictor().stream(JUNCTION)
    stream.update(0.0, {"a": _on(STRAIGHT, STRAIGHT.exit_s_m - 1.0)})
    assert stream.update(0.1, {"a": _on(STRAIGHT, STRAIGHT.exit_s_m + 0.5)})["a"].state == "exited"
    back = stream.update(0.2, {"a": _on(STRAIGHT, STRAIGHT.entry_s_m - 40.0)})  # 50 m in 0.1 s: another vehicle
    assert back["a"].state == "approaching" and stream.resets == {"jump": 1} and stream.skipped == {}


def test_goal_line_crossing_counts_outward_steps_only():
    lines = np.stack([g.line_xy_m for g in JUNCTION.goals])
    heading = np.array([g.heading_rad for g in JUNCTION.goals])
    r = JUNCTION_RADIUS_M
    prev = np.array([[r - 1.0, -1.75], [r + 1.0, 1.75], [r - 1.0, -6.0], [-r + 1.0, 1.75], [0.0, 0.0]])
    now = np.array([[r + 1.0, -1.75], [r - 1.0, 1.75], [r + 1.0, -6.0], [-r - 1.0, 1.75], [1.0, 0.0]])
    # out of the east exit; into the junction on the east entrance; 2.5 m beyond the east line's end; out
    # of the west exit; not near a line
    assert GoalLines.of(lines, heading).crossed(prev, now).tolist() == [0, -1, -1, 2, -1]
    square = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])
    assert Outline.of(square).contains(np.array([[1.0, 1.0], [3.0, 1.0], [1.0, -0.5]])).tolist() == [True, False, False]
    assert not Outline.of(square[:2]).contains(np.array([[1.0, 1.0]])).any()  # not an area: nothing inside


@pytest.mark.parametrize("threads,inside", [(1, 1), (None, 2)])
def test_an_update_runs_on_the_predictor_s_threads_and_gives_the_caller_s_back(threads, inside):
    p = _predictor(threads=threads)
    seen = []
    p.step_network.register_forward_pre_hook(lambda module, args: seen.append(torch.get_num_threads()))
    before = torch.get_num_threads()
    torch.set_num_threads(2)
    try:
        p.stream(JUNCTION).update(0.0, {"a": _on(STRAIGHT, STRAIGHT.entry_s_m - 20.0)})
        after = torch.get_num_threads()
    finally:
        torch.set_num_threads(before)
    assert seen == [inside] and after == 2


def test_bad_input_through_the_api_is_one_prediction_error():
    p = _predictor()
    stream = p.stream(JUNCTION)
    here = _on(STRAIGHT, STRAIGHT.entry_s_m - 20.0)
    with pytest.raises(PredictionError, match="states must be a mapping"):
        stream.update(0.0, None)
    with pytest.raises(PredictionError, match="'0.5' is not a number of seconds"):
        stream.update("0.5", {"a": here})
    with pytest.raises(PredictionError, match="vehicle 'a': state .* is a dict"):
        stream.update(0.0, {"a": {"x": 1}})
    assert stream.update(0.0, {"b": ("x", 1.0)}) == {} and stream.skipped == {"malformed_state": 1}
    t, xy = np.arange(5) * 0.1, np.array([here[:2]] * 5)
    with pytest.raises(PredictionError, match=r"shape \(2, 5\), expected \(N, 2\) \(transposed"):
        p.predict_track(JUNCTION, t, xy.T)
    with pytest.raises(PredictionError, match="timestamps_s must be numbers"):
        p.predict_track(JUNCTION, [str(v) for v in t], xy)
    with pytest.raises(PredictionError, match="goal_readout 'bogus': choose from goal, lanes, both"):
        Predictor(p.model, p.config, goal_readout="bogus")
    with pytest.raises(PredictionError, match="threads 0"):
        Predictor(p.model, p.config, threads=0)
