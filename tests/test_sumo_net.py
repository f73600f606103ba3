"""The SUMO reader: hand-built junctions with known exits, goal lines and virtual lanes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from conftest import FOUR_ARM, junction
from netgen.errors import InputError
from netgen.geometry import point_at_s
from netgen.intersection import ControlType, DrivingSide, Intersection, intersections_equal
from netgen.sumo_net import discover_intersections, read_intersection

LANE_WIDTH_M = 3.2  # netconvert's default


def _dist_to_segment(p: np.ndarray, seg: np.ndarray) -> float:
    a, b = seg
    t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
    return float(np.linalg.norm(p - (a + t * (b - a))))


def _by_id(items, attr):
    return {getattr(x, attr): x for x in items}


def test_four_arm_goals_and_goal_lines(four_arm_net):
    it = read_intersection(four_arm_net, "C")
    goals = _by_id(it.goals, "goal_id")
    assert set(goals) == {"C2E", "C2N", "C2W", "C2S"}
    # North exit, one lane: the line runs from the right road boundary (x = 3.2) to the centre line (x = 0).
    north = goals["C2N"]
    assert north.heading_rad == pytest.approx(np.pi / 2, abs=1e-3)
    assert north.line_xy_m[0, 0] == pytest.approx(LANE_WIDTH_M, abs=0.05)
    assert north.line_xy_m[1, 0] == pytest.approx(0.0, abs=0.05)
    assert north.line_xy_m[0, 1] == pytest.approx(north.line_xy_m[1, 1], abs=1e-6)
    assert north.line_xy_m[0, 1] > 0  # at the junction's north edge
    # East exit, two lanes: boundary is south of the road axis (right of eastward travel).
    east = goals["C2E"]
    assert east.lane_count == 2
    assert east.line_xy_m[0, 1] == pytest.approx(-2 * LANE_WIDTH_M, abs=0.05)
    assert east.line_xy_m[1, 1] == pytest.approx(0.0, abs=0.05)
    assert east.width_m == pytest.approx(2 * LANE_WIDTH_M, abs=0.05)
    np.testing.assert_allclose(east.origin_xy_m, east.line_xy_m.mean(axis=0))


def test_four_arm_virtual_lanes_per_exit(four_arm_net):
    it = read_intersection(four_arm_net, "C", include_uturns=False)
    per_goal = {g.goal_id: len(it.lanes_of(g.goal_id)) for g in it.goals}
    # 1-lane exits get one lane from each other arm; 2-lane exits get the straight pair plus two turns.
    assert per_goal == {"C2N": 3, "C2S": 3, "C2E": 4, "C2W": 4}
    assert not any(v.is_uturn for v in it.lanes)
    with_uturns = read_intersection(four_arm_net, "C")
    assert len(with_uturns.lanes) == len(it.lanes) + 4
    assert sum(v.is_uturn for v in with_uturns.lanes) == 4


def _check_lanes_meet_entrances_and_goals(it: Intersection) -> None:
    goals = _by_id(it.goals, "goal_id")
    entrances = _by_id(it.entrances, "entrance_id")
    for v in it.lanes:
        entry = point_at_s(v.centerline_xy_m, v.entry_s_m)[0]
        exit_ = point_at_s(v.centerline_xy_m, v.exit_s_m)[0]
        assert _dist_to_segment(entry, entrances[v.entrance_id].line_xy_m) < 0.5, v.lane_id
        assert _dist_to_segment(exit_, goals[v.goal_id].line_xy_m) < 0.5, v.lane_id
        assert v.entry_s_m >= 50.0  # a Frenet frame at least 50 m up the approach
        steps = np.linalg.norm(np.diff(v.centerline_xy_m, axis=0), axis=1)
        assert steps.max() < 1.01 and steps.min() > 0.5  # resampled by arc length


def test_lanes_start_on_entrances_and_end_on_goal_lines(four_arm_net, skewed_t_net):
    _check_lanes_meet_entrances_and_goals(read_intersection(four_arm_net, "C"))
    _check_lanes_meet_entrances_and_goals(read_intersection(skewed_t_net, "C"))


def test_skewed_t(skewed_t_net):
    it = read_intersection(skewed_t_net, "C", include_uturns=False)
    assert it.control is ControlType.TRAFFIC_LIGHT
    assert len(it.goals) == 3 and len(it.lanes) == 6
    stem = _by_id(it.goals, "goal_id")["C2S"]
    assert stem.heading_rad == pytest.approx(np.radians(-120), abs=1e-2)
    along = stem.line_xy_m[1] - stem.line_xy_m[0]
    heading = np.array([np.cos(stem.heading_rad), np.sin(stem.heading_rad)])
    assert abs(np.dot(along, heading)) < 1e-2  # the goal line is square to the exit
    assert stem.width_m == pytest.approx(LANE_WIDTH_M, abs=0.05)
    # boundary on the right of the travel direction: cross(heading, boundary - separator) < 0
    rel = stem.line_xy_m[0] - stem.line_xy_m[1]
    assert heading[0] * rel[1] - heading[1] * rel[0] < 0


def test_left_hand_network_puts_the_boundary_on_the_left(tmp_path):
    net = junction(tmp_path, "lh", FOUR_ARM, extra=["--lefthand", "true"])
    it = read_intersection(net, "C")
    assert it.driving_side is DrivingSide.LEFT
    north = _by_id(it.goals, "goal_id")["C2N"]
    assert north.line_xy_m[0, 0] == pytest.approx(-LANE_WIDTH_M, abs=0.05)
    _check_lanes_meet_entrances_and_goals(it)


def test_json_round_trip(four_arm_net, tmp_path):
    it = read_intersection(four_arm_net, "C")
    path = tmp_path / "map.json"
    it.save(path)
    back = Intersection.load(path)
    assert intersections_equal(it, back)
    assert not intersections_equal(it, it.without_lane(it.lanes[0].lane_id))


def test_discovery_on_a_real_city_network():
    import sumo

    net = Path(sumo.SUMO_HOME) / "tools" / "game" / "DRT" / "osm.net.xml"
    found = discover_intersections(net)
    assert len(found) > 50  # of ~1000 nodes, most are bends and road joins with no choice
    rng = np.random.default_rng(0)
    for junction_id in rng.choice(found, size=15, replace=False):
        it = read_intersection(net, str(junction_id))
        assert len(it.goals) >= 2
        assert all(v.goal_id in {g.goal_id for g in it.goals} for v in it.lanes)


def test_no_choice_dead_end_and_bad_inputs(tmp_path, four_arm_net):
    road = junction(tmp_path, "road", [("E", 200, 0, 1, 1), ("W", -200, 0, 1, 1)])
    assert discover_intersections(road) == []
    with pytest.raises(InputError, match="no entrance reaches two exits"):
        read_intersection(road, "C")
    with pytest.raises(InputError, match="no junction 'nope'"):
        read_intersection(four_arm_net, "nope")
    with pytest.raises(InputError, match="no such file"):
        read_intersection(tmp_path / "missing.net.xml", "C")
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge id='a'")
    with pytest.raises(InputError, match="broken.net.xml: malformed SUMO network"):
        read_intersection(broken, "C")
    garbage = tmp_path / "garbage.net.xml"
    garbage.write_text("this is not XML")
    with pytest.raises(InputError, match="garbage.net.xml: not a readable XML file"):
        read_intersection(garbage, "C")
    nodes = tmp_path / "road.nod.xml"
    with pytest.raises(InputError, match="not a SUMO network"):
        read_intersection(nodes, "C")
