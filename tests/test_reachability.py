"""netgen.reachability: the exits a vehicle's lane leads to, and those a lane change still reaches, from
position, heading and the map alone, on a tiny hand-built junction with known answers."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from netgen.geometry import arc_length_m, resample_polyline
from netgen.intersection import ControlType, DrivingSide, Entrance, ExitGoal, Intersection, VirtualLane
from netgen.reachability import LANE_CHANGE_M, approach_lanes, reachable_exits

REPO = Path(__file__).resolve().parents[1]
# One entrance from the west, driving east (+x) to the entry line x = 0, three lanes right to left:
# in_0 (y = -8.0) turns right only, in_1 (y = -4.8) goes straight only, in_2 (y = -1.6) straight or left.
LANE_Y_M = {"in_0": -8.0, "in_1": -4.8, "in_2": -1.6}
GOALS = ("south", "east", "north")


def _vlane(from_lane: str, goal: str) -> VirtualLane:
    y = LANE_Y_M[from_lane]
    connector = {"south": [(0.0, y), (10.0, y - 10.0), (10.0, y - 40.0)],
                 "east": [(0.0, y), (20.0, y), (50.0, y)],
                 "north": [(0.0, y), (15.0, 10.0), (15.0, 40.0)]}[goal]
    raw = np.array([(-60.0, y)] + connector)
    exit_s = 60.0 + float(arc_length_m(raw[1:3])[-1])
    return VirtualLane(lane_id=f"{from_lane}>{goal}", goal_id=goal, entrance_id="west", from_lane_id=from_lane,
                       to_lane_id=f"{goal}_0", via_ids=(), centerline_xy_m=resample_polyline(raw, 1.0),
                       entry_s_m=60.0, exit_s_m=exit_s)


def three_lane_junction() -> Intersection:
    goals = tuple(ExitGoal(goal_id=g, road_id=g, line_xy_m=np.zeros((2, 2)), heading_rad=0.0, lane_count=1)
                  for g in GOALS)
    entrance = Entrance(entrance_id="west", road_id="west", line_xy_m=np.array([[0.0, -9.6], [0.0, 0.0]]),
                        heading_rad=0.0, lane_ids=("in_0", "in_1", "in_2"))
    lanes = (_vlane("in_0", "south"), _vlane("in_1", "east"), _vlane("in_2", "east"), _vlane("in_2", "north"))
    return Intersection(intersection_id="three_lane", source="test", junction_ids=("j",), control=ControlType.PRIORITY,
                        driving_side=DrivingSide.RIGHT, center_xy_m=np.zeros(2), outline_xy_m=np.zeros((1, 2)),
                        entrances=(entrance,), goals=goals, lanes=lanes)


def _names(row: np.ndarray) -> set[str]:
    return {g for g, on in zip(GOALS, row) if on}


def test_approach_lanes_group_virtual_lanes_by_incoming_lane_and_count_changes_across_the_road():
    ap = approach_lanes(three_lane_junction())
    assert ap.lane_ids == ("in_0", "in_1", "in_2")
    assert ap.of_virtual_lane.tolist() == [0, 1, 2, 2]
    assert [_names(r) for r in ap.exits] == [{"south"}, {"east"}, {"east", "north"}]
    assert ap.changes.tolist() == [[0, 1, 2], [1, 0, 1], [2, 1, 0]]


@pytest.mark.parametrize("xy, heading, on_lane, by_change", [
    ((-10.0, -8.0), 0.0, {"south"}, {"south"}),                         # 10 m left: no lane change
    ((-10.0, -6.0), 0.0, {"east"}, {"east"}),                           # 1.2 m off in_1, 2.0 m off in_0: in_1 only
    ((-45.0, -8.0), 0.0, {"south"}, {"south", "east"}),                 # 45 m left: one change, to in_1
    ((-45.0, -1.6), 0.0, {"east", "north"}, {"east", "north"}),         # in_1 adds nothing new
    ((-65.0, -8.0), 0.0, {"south"}, {"south", "east", "north"}),        # past the centerline's start: two changes
    ((1.5, -1.6), 0.0, {"east", "north"}, {"east", "north"}),           # inside, where in_2's connectors still overlap
    ((15.0, 20.0), np.pi / 2, {"north"}, {"north"}),                    # inside, on the left turn only
    ((-10.0, -8.0), np.pi, set(), set()),                               # driving the wrong way: no lane holds it
    ((-10.0, -8.0), np.nan, {"south"}, {"south"}),                      # heading unknown: any direction
    ((-10.0, 30.0), 0.0, set(), set()),                                 # beyond the scope of every lane
])
def test_reachable_exits_on_a_three_lane_approach(xy, heading, on_lane, by_change):
    on, by = reachable_exits(three_lane_junction(), np.array([xy]), np.array([heading]))
    assert (_names(on[0]), _names(by[0])) == (on_lane, by_change)


def test_reachable_exits_is_per_frame_over_a_batch_and_the_lane_change_distance_is_a_parameter():
    inter = three_lane_junction()
    xy = np.array([[-10.0, -8.0], [-45.0, -8.0], [-65.0, -8.0]])
    on, by = reachable_exits(inter, xy, np.zeros(3))
    assert on.shape == by.shape == (3, 3) and not (on & ~by).any()  # what the lane leads to is reachable
    _, by_short = reachable_exits(inter, xy, np.zeros(3), lane_change_m=LANE_CHANGE_M / 3)  # 10 m a change
    assert [_names(r) for r in by_short] == [{"south", "east"}, {"south", "east", "north"}] + [{"south", "east", "north"}]
    empty_on, empty_by = reachable_exits(inter, np.zeros((0, 2)), np.zeros(0))
    assert empty_on.shape == empty_by.shape == (0, 3)


def test_the_reachability_goal_features_are_the_rule_s_answers_per_frame_after_the_nine_plain_ones():
    from intent.features import GOAL_FEATURES, GOAL_REACH_FEATURES, FeatureConfig, goal_feature_names, goal_features

    inter = three_lane_junction()
    xy = np.array([[-45.0, -8.0], [-10.0, -8.0], [15.0, 20.0]])  # one change left, none left, on the left turn
    heading, ts = np.array([0.0, 0.0, np.pi / 2]), np.arange(3) * 0.2
    plain = goal_features(inter, xy, heading, ts, 1)
    reach = goal_features(inter, xy, heading, ts, 1, reachability=True)  # [T, G, 11]
    assert goal_feature_names(FeatureConfig(reachability=True)) == GOAL_FEATURES + GOAL_REACH_FEATURES
    assert reach.shape == (3, 3, 11) and np.array_equal(reach[..., :9], plain)
    # columns: south, east, north
    assert reach[..., 9].tolist() == [[1, 0, 0], [1, 0, 0], [0, 0, 1]]  # the lane it is on leads there
    assert reach[..., 10].tolist() == [[1, 1, 0], [1, 0, 0], [0, 0, 1]]  # ... or after the changes left


def test_a_sumo_entrance_lists_its_approach_lanes_in_order_across_the_road():
    from netgen.load import load_intersection

    net = REPO / "networks" / "real" / "braunschweig_fokr_38" / "net.net.xml"
    if not net.exists():
        pytest.skip(f"{net} absent (the shipped library)")
    inter = load_intersection(net)
    ap = approach_lanes(inter)
    assert (ap.changes >= 0).any(axis=1).all() and set(ap.lane_ids) <= {l for e in inter.entrances for l in e.lane_ids}
    tail = {v.from_lane_id: v.centerline_xy_m[int(v.entry_s_m) - 1] for v in inter.lanes}  # 1 m before the entry
    for a, b in zip(*np.nonzero(ap.changes == 1)):
        gap_m = float(np.linalg.norm(tail[ap.lane_ids[a]] - tail[ap.lane_ids[b]]))
        assert 2.0 < gap_m < 5.0, (ap.lane_ids[a], ap.lane_ids[b], gap_m)  # one lane width apart
    assert ap.changes.max() >= 2  # a 5-lane entrance: more than one change apart


def test_the_summary_counts_top1_exits_the_lane_cannot_reach_per_class_of_lane():
    from intent.reachability_metrics import frame_flags, unreachable_summary

    # three frames on the three-lane approach: in_0 (south only), in_2 (east, north), on no lane
    on = np.array([[1, 0, 0], [0, 1, 1], [0, 0, 0]], dtype=bool)
    by = np.array([[1, 1, 0], [1, 1, 1], [0, 0, 0]], dtype=bool)
    top = np.array([1, 0, 2])  # east from in_0 (one change away), south from in_2 (two away), north on no lane
    truth = np.array([0, 2, 2])
    s = unreachable_summary(frame_flags(on, by, top, truth))
    one, two, more = s["by_lane_exits"]
    assert (one["frames"], one["top1_unreachable"], one["top1_unreachable_after_lane_changes"]) == (1, 1, 0)
    assert (two["frames"], two["top1_unreachable"], two["top1_unreachable_after_lane_changes"]) == (1, 1, 0)
    assert more["frames"] == 0 and more["top1_unreachable_share"] is None
    assert (s["frames"], s["frames_on_no_lane"], s["on_a_lane"]["top1_unreachable_share"]) == (3, 1, 1.0)
    assert s["on_a_lane"]["truth_unreachable"] == 0


def test_unreachable_exit_of_an_evaluation_reads_the_lane_from_recorded_positions(tmp_path):
    """Fixture junctions: one lane per entrance, leading to every other arm. A model that always names the
    entrance's own arm (no virtual lane goes back) is unreachable on every frame; the true exit never is."""
    from intent.data import load_split
    from intent.evaluate import FramePredictions
    from intent.features import FeatureConfig
    from intent.reachability_metrics import unreachable_exit
    from intent_fixtures import write_fixture_dataset
    from simgen.dataset import read_map

    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1)
    feats = [f for f in load_split(data, "all", FeatureConfig(), progress=False) if f.intersection_id in ("t3a", "x4a")]
    preds = []
    for truth_first in (True, False):
        for f in feats:
            inter = read_map(data, f.intersection_id)
            own_arm = np.array([inter.goal_index("out" + v.entrance_id[2:]) for v in inter.lanes])[f.lane_label]
            pick = np.repeat(f.goal_label, np.diff(f.traj_start)) if truth_first else own_arm
            prob = np.zeros(f.goal_x.shape[:2], dtype=np.float32)
            prob[np.arange(len(prob)), pick] = 1.0
            preds.append(FramePredictions(f, prob, None))
    right = unreachable_exit(data, preds[:2], max_time_to_entry_s=3.0)
    wrong = unreachable_exit(data, preds[2:], max_time_to_entry_s=3.0)
    assert right["frames"] == wrong["frames"] > 0 and right["frames_on_no_lane"] == 0
    assert right["on_a_lane"]["top1_unreachable"] == 0 and right["on_a_lane"]["truth_unreachable"] == 0
    assert wrong["on_a_lane"]["top1_unreachable_share"] == 1.0
    assert [r["exits"] for r in wrong["by_lane_exits"] if r["frames"]] == ["2", "3+"]  # t3a's lanes: 2, x4a's: 3


def test_intent_eval_reports_it_and_finds_the_recorded_lane_from_position(tmp_path, capsys):
    """On the fixture's unseen three-arm junction every approach lane leads to the two other exits: the lane
    found from position must put every approach frame where the recorded lane (by_open_exits) does."""
    import json

    from intent.cli import main
    from intent_fixtures import write_fixture_dataset

    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1)
    js = tmp_path / "r.json"
    assert main(["eval", "--data", str(data), "--split", "unseen", "--checkpoint",
                 str(REPO / "intent" / "models" / "maam_paper.pt"), "--json", str(js), "--no-progress", "--threads", "1"]) == 0
    r = json.loads(js.read_text())
    u = r["unreachable_exit"]
    recorded = {b["exits"]: b["frames"] for b in r["by_open_exits"]}
    assert {b["exits"]: b["frames"] for b in u["by_lane_exits"]} == {"1": 0, "2": recorded["2"], "3+": 0}
    assert u["frames_on_no_lane"] == 0 and u["on_a_lane"]["truth_unreachable"] == 0
    assert "top-1 exit the lane cannot reach" in capsys.readouterr().out
