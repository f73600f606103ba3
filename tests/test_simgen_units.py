"""simgen's pure parts, without the simulator: lane matching, goal crossing, curvature, demand,
configuration, catalogue, noise, stats."""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import replace

import numpy as np
import pyarrow as pa
import pytest

from netgen.errors import InputError
from netgen.intersection import ControlType, DrivingSide, Entrance, ExitGoal, Intersection, VirtualLane
from simgen.cli import build_parser
from simgen.config import NoiseConfig, TrafficConfig, config_from_args
from simgen.demand import Approach, LaneInfo, plan_demand
from simgen.label import (centre_from_front, goal_crossings, is_curved, label_vehicle, longest_standing_s,
                          PathMatcher, match_virtual_lane, standing_runs)
from simgen.library import read_library, select, stable_seed
from simgen.noise import perceive
from simgen.simulate import VAR_LANE_ID, _driven_lane
from simgen.stats import lane_exits, open_exits, sequences_in


def _lane(from_lane: str, vias: tuple[str, ...], to_lane: str, uturn: bool = False) -> VirtualLane:
    return VirtualLane(lane_id=f"{from_lane}>{to_lane}", goal_id=to_lane.rsplit("_", 1)[0],
                       entrance_id=from_lane.rsplit("_", 1)[0], from_lane_id=from_lane, to_lane_id=to_lane,
                       via_ids=vias, centerline_xy_m=np.array([[0.0, 0.0], [1.0, 0.0]]), entry_s_m=0.5,
                       exit_s_m=0.8, is_uturn=uturn)


# A 2-lane approach A with a straight connection from each lane and a left turn from lane 1
# split by SUMO into two internal lanes; a single-lane approach B with a u-turn.
LANES = (
    _lane("A_0", (":J_0_0",), "X_0"),
    _lane("A_1", (":J_0_1",), "X_1"),
    _lane("A_1", (":J_1_0", ":J_7_0"), "Y_0"),
    _lane("B_0", (":J_2_0", ":J_8_0"), "Bout_0", uturn=True),
    _lane("B_0", (":J_3_0",), "Y_0"),
)


def test_the_driven_lanes_map_back_to_the_virtual_lane():
    assert match_virtual_lane(["A_0", ":J_0_0", "X_0"], LANES).lane_id == "A_0>X_0"
    # a lane change on the approach: labelled by the lane it finally took
    assert match_virtual_lane(["A_0", "A_1", ":J_1_0", ":J_7_0", "Y_0"], LANES).lane_id == "A_1>Y_0"
    # the short second piece of a connector seen at no step: still that connector
    assert match_virtual_lane(["A_1", ":J_1_0", "Y_0"], LANES).lane_id == "A_1>Y_0"
    # a from-lane too short to be seen at one step: the connector still names the lane
    assert match_virtual_lane(["Up_0", ":J_3_0", "Y_0"], LANES).lane_id == "B_0>Y_0"
    # a path that contradicts the connector it went through, or none at all, has no label
    assert match_virtual_lane(["A_1", ":J_3_0", "Y_0"], LANES) is None
    assert match_virtual_lane(["A_1", ":J_1_0", "X_1"], LANES) is None
    assert match_virtual_lane(["A_1", "A_0"], LANES) is None


def test_the_lane_a_just_arrived_vehicle_drove_is_read_back_from_the_recorded_steps():
    """Coverage asks this of each vehicle as it arrives: the walk back from its last recorded step
    stops at the lane before the junction, so an earlier lane change does not matter."""
    matcher = PathMatcher(LANES, ("J",))

    def steps(*lanes_of_v):  # one per-step subscription dict per lane; "w" is another vehicle
        return [{"w": {VAR_LANE_ID: "B_0"}, **({"v": {VAR_LANE_ID: lane}} if lane else {})} for lane in lanes_of_v]

    drove = _driven_lane(steps("A_0", "A_1", "A_1", ":J_1_0", ":J_7_0", "Y_0", "Y_0"), "v", matcher, 100)
    assert drove.lane_id == "A_1>Y_0"
    # steps after it left the recording radius (or arrived) are skipped, not read as a gap
    assert _driven_lane(steps("A_0", ":J_0_0", "X_0", None, None), "v", matcher, 100).lane_id == "A_0>X_0"
    # a walk too short to reach the connector names no lane; an unknown vehicle neither
    assert _driven_lane(steps("A_0", ":J_0_0", "X_0", "X_0", "X_0"), "v", matcher, 2) is None
    assert _driven_lane(steps("A_0", ":J_0_0", "X_0"), "u", matcher, 100) is None


def _goal(line, heading) -> ExitGoal:
    return ExitGoal(goal_id="G", road_id="G", line_xy_m=np.array(line, dtype=float), heading_rad=heading, lane_count=1)


def test_goal_crossing_counts_the_exit_direction_only():
    goal = _goal([[10.0, -2.0], [10.0, 2.0]], 0.0)  # a line at x = 10, exit heading +x
    path = np.stack([np.linspace(0, 20, 21), np.zeros(21)], axis=1)
    assert np.flatnonzero(goal_crossings(path, goal)).tolist() == [9]  # from x=9 to x=10
    assert not goal_crossings(path[::-1], goal).any()  # driving the other way
    beside = path + np.array([0.0, 2.0 + 3.5])  # beyond the line's end and its margin
    assert not goal_crossings(beside, goal).any()


def test_curved_means_the_ends_differ_by_more_than_30_degrees():
    assert not is_curved(np.full(50, 0.3))
    assert not is_curved(np.linspace(0.0, np.radians(25), 50))
    assert is_curved(np.linspace(0.0, np.pi / 2, 50))
    assert is_curved(np.linspace(3.0, 3.0 + np.pi, 50))  # a u-turn across the +-pi seam


def test_the_centre_is_half_a_length_behind_the_front_bumper():
    centre = centre_from_front(np.array([[10.0, 5.0]]), np.array([np.pi / 2]), 4.0)
    assert np.allclose(centre, [[10.0, 3.0]])


def _junction() -> Intersection:
    goals = tuple(ExitGoal(goal_id=g, road_id=g, line_xy_m=np.zeros((2, 2)), heading_rad=0.0, lane_count=1)
                  for g in ("X", "Y", "Bout"))
    entrances = (Entrance("A", "A", np.zeros((2, 2)), 0.0, ("A_0", "A_1")),
                 Entrance("B", "B", np.zeros((2, 2)), 0.0, ("B_0",)))
    return Intersection("j", "test", ("J",), ControlType.PRIORITY, DrivingSide.RIGHT, np.zeros(2), np.zeros((1, 2)),
                        entrances, goals, LANES)


def _plan(cfg: TrafficConfig, seed: int, horizon_s: float, max_vehicles: int):
    """The demand of `_junction`, every class allowed but on lane A_1 (no heavy vehicles there)."""
    every = frozenset({"passenger", "delivery", "truck", "bus", "motorcycle"})
    lanes = {l: LaneInfo(100.0, 13.9, every) for l in ("A_0", "A_1", "B_0", "X_0", "X_1", "Y_0", "Bout_0")}
    lanes["A_1"] = LaneInfo(100.0, 13.9, frozenset({"passenger", "motorcycle"}))
    ways = {l: Approach(edges=(l.split("_")[0],), depart_lane_id=l, first_edge_lane_ids=("A_0", "A_1")
                        if l.startswith("A") else ("B_0",), length_m=100.0, allowed=lanes[l].allowed)
            for l in ("A_0", "A_1", "B_0")}
    after = {"X_0": (), "X_1": (), "Y_0": (), "Bout_0": ()}
    return plan_demand(_junction(), lanes, ways, after, cfg, np.random.default_rng(seed), horizon_s, max_vehicles)


def test_demand_is_uniform_over_virtual_lanes_and_keeps_long_vehicles_off_u_turns():
    plans = _plan(TrafficConfig(), 1, 1200.0, 1500)
    per_lane = Counter(p.planned_lane_id for p in plans)
    assert set(per_lane) == {v.lane_id for v in LANES}
    counts = np.array(list(per_lane.values()))
    assert counts.min() > 0.5 * counts.mean()  # rare movements are not starved
    uturn = [p for p in plans if p.planned_lane_id == "B_0>Bout_0"]
    assert uturn and all(p.vehicle_class == "car" for p in uturn)
    assert {p.vehicle_class for p in plans} == {"car", "van", "truck", "bus", "motorcycle"}
    # nobody is sent on, or inserted on, a lane its class may not use
    on_a1 = [p for p in plans if p.planned_lane_id.startswith("A_1>") or (p.route_edges[0] == "A" and p.depart_lane_index == 1)]
    assert on_a1 and {p.vehicle_class for p in on_a1} <= {"car", "motorcycle"}
    assert all(p.route_edges[-1] == p.planned_lane_id.split(">")[1].rsplit("_", 1)[0] for p in plans)
    assert _plan(TrafficConfig(), 1, 1200.0, 1500) == plans


def test_turn_alignment_is_drawn_last_and_changes_nothing_else():
    off = _plan(TrafficConfig(), 3, 600.0, 400)
    on = _plan(TrafficConfig(turn_alignment_share=0.5, turn_alignment_m_min=10.0, turn_alignment_m_max=50.0), 3, 600.0, 400)
    assert [replace(p, turn_alignment_m=0.0) for p in on] == off
    dist = np.array([p.turn_alignment_m for p in on])
    assert all(p.turn_alignment_m == 0.0 for p in off)
    assert 0.35 < np.mean(dist > 0) < 0.65
    assert dist[dist > 0].min() >= 10.0 and dist.max() <= 50.0


def _straight_through(stand_s: float, stand_at_x_m: float):
    """A 4 m car driving +x at 10 m/s through a junction from x = 0 (entrance line) to x = 20 (goal
    line), standing `stand_s` with its centre at `stand_at_x_m`; labelled at 25 Hz."""
    dt = 0.04
    drive = np.arange(-80.0, 40.0, 10.0 * dt)  # centre positions while moving
    centre_x = np.insert(drive, np.searchsorted(drive, stand_at_x_m), np.full(int(round(stand_s / dt)), stand_at_x_m))
    speed = np.where(np.r_[np.diff(centre_x), 1.0] == 0.0, 0.0, 10.0)
    lanes = np.where(centre_x + 2.0 < 0.0, "A_0", np.where(centre_x + 2.0 < 20.0, ":J_0_0", "X_0"))
    lane = VirtualLane(lane_id="A_0>X_0", goal_id="X", entrance_id="A", from_lane_id="A_0", to_lane_id="X_0",
                       via_ids=(":J_0_0",), centerline_xy_m=np.array([[-80.0, 0.0], [40.0, 0.0]]), entry_s_m=80.0,
                       exit_s_m=100.0)
    junction = Intersection("j", "test", ("J",), ControlType.PRIORITY, DrivingSide.RIGHT, np.zeros(2), np.zeros((1, 2)),
                            (Entrance("A", "A", np.array([[0.0, -2.0], [0.0, 2.0]]), 0.0, ("A_0",)),),
                            (ExitGoal(goal_id="X", road_id="X", line_xy_m=np.array([[20.0, -2.0], [20.0, 2.0]]),
                                      heading_rad=0.0, lane_count=1),), (lane,))
    plan = replace(_plan(TrafficConfig(), 0, 60.0, 1)[0], length_m=4.0, vehicle_class="car")
    t = np.arange(len(centre_x)) * dt
    front = np.stack([centre_x + 2.0, np.zeros_like(centre_x)], axis=1)
    return label_vehicle("j:v", plan, t, front, np.full(len(t), 90.0), speed, lanes, junction, dt,
                         pre_entry_s=5.0, pre_entry_m=60.0, max_junction_standing_s=60.0)


def test_a_vehicle_standing_over_a_minute_inside_the_junction_is_dropped():
    kept, why = _straight_through(59.0, 10.0)
    assert why is None and kept.time_to_entry_s.min() < -59.0
    assert _straight_through(61.0, 10.0) == (None, "junction_stall")
    # the same wait before the entrance line is a queue, not a stall (and it is cut to 20 s)
    kept, why = _straight_through(61.0, -10.0)
    assert why is None and kept.time_to_entry_s.max() <= 20.0 + 1e-6


def test_standing_is_measured_per_stretch_and_inside_only():
    t = np.arange(10) * 1.0
    speed = np.array([5, 0, 0, 5, 0, 0, 0, 0, 5, 0.05])
    inside = np.array([1, 1, 1, 1, 1, 1, 1, 0, 0, 1], dtype=bool)
    assert longest_standing_s(t, speed, inside) == 2.0  # frames 4-6: stretch from t = 4 to t = 6
    assert longest_standing_s(t, np.full(10, 3.0), inside) == 0.0
    # two trajectories that stand back to back are two stretches
    first, span = standing_runs(t, np.zeros(10), np.ones(10, dtype=bool), np.isin(np.arange(10), [0, 4]))
    assert first.tolist() == [0, 4] and span.tolist() == [3.0, 5.0]


def test_every_config_field_is_overridable_on_the_command_line():
    args = build_parser().parse_args(["run", "--networks", "n", "--out", "o", "--preset", "small", "--seed", "7",
                                      "--traffic.sigma-max", "0.2", "--noise.enabled", "--pre-entry-m", "50"])
    cfg = config_from_args(args)
    assert (cfg.preset, cfg.seed, cfg.traffic.sigma_max, cfg.noise.enabled, cfg.pre_entry_m) == ("small", 7, 0.2, True, 50.0)
    assert cfg.max_intersections == 4  # the rest stays the preset's
    with pytest.raises(InputError, match="unknown preset"):
        config_from_args(build_parser().parse_args(["run", "--networks", "n", "--out", "o", "--preset", "big"]))


def test_catalogue_entries_are_checked(tmp_path):
    (tmp_path / "catalogue.json").write_text(json.dumps({"intersections": [
        {"id": "b", "net": "b/net.net.xml", "junction": "C", "split": "test"},
        {"id": "a", "net": "a/net.net.xml", "junction": "C", "split": "train"},
        {"id": "c", "net": "c/net.net.xml", "junction": "C", "split": "train"},
        {"id": "d", "net": "d/net.net.xml", "junction": "C", "split": "val"}]}))
    jobs = read_library(tmp_path)
    assert [j.intersection_id for j in jobs] == ["a", "b", "c", "d"]
    assert jobs[0].net_path == tmp_path / "a" / "net.net.xml"
    assert {j.split for j in select(jobs, 3)} == {"train", "val", "test"}
    (tmp_path / "catalogue.json").write_text(json.dumps([{"id": "a", "net": "x", "split": "train"}]))
    with pytest.raises(InputError, match="lacks junction"):
        read_library(tmp_path)
    (tmp_path / "catalogue.json").write_text(json.dumps([{"id": "a", "net": "x", "junction": "C", "split": "dev"}]))
    with pytest.raises(InputError, match="split 'dev'"):
        read_library(tmp_path)


def test_seeds_depend_on_run_seed_and_id_only():
    assert stable_seed(0, "a") == 2059793309  # a hash of the text, the same in every process (not hash())
    assert len({stable_seed(0, "a"), stable_seed(0, "b"), stable_seed(1, "a")}) == 3


def test_perception_noise_keeps_the_ends_and_the_truth():
    rng = np.random.default_rng(0)
    xy = np.zeros((1000, 2))
    heading = np.zeros(1000)
    first = np.zeros(1000, dtype=bool)
    last = np.zeros(1000, dtype=bool)
    first[[0, 500]] = True
    last[[499, 999]] = True
    cfg = NoiseConfig(enabled=True, position_std_m=0.2, heading_std_rad=0.01, drop_prob=0.1)
    noisy, noisy_h, keep = perceive(xy, heading, first, last, cfg, rng)
    assert keep[first | last].all() and 0.85 < keep.mean() < 0.95
    assert 0.15 < noisy.std() < 0.25 and np.all(xy == 0)
    clean, _, keep_all = perceive(xy, heading, first, last, NoiseConfig(), rng)
    assert clean is xy and keep_all.all()


def test_sequences_are_sliding_windows():
    assert sequences_in(np.array([50, 75, 49, 100]), seq_len=50, stride=25) == 1 + 2 + 0 + 3


def test_a_signal_program_that_starves_a_movement_is_recognised():
    from types import SimpleNamespace as NS

    from simgen.simulate import _serves_every_link

    cyclic = NS(phases=[NS(duration=30.0, state="GGrr"), NS(duration=3.0, state="yyrr"), NS(duration=30.0, state="rrGg")])
    starving = NS(phases=[NS(duration=4.0, state="rryy"), NS(duration=1000.0, state="rrGG")])  # a city cut's program
    never_green = NS(phases=[NS(duration=30.0, state="GGrr"), NS(duration=30.0, state="GGry")])
    assert _serves_every_link(cyclic)
    assert not _serves_every_link(starving) and not _serves_every_link(never_green)


def test_lane_exits_marks_the_exits_each_frames_lane_leads_to(four_arm_net):
    from netgen.sumo_net import read_intersection

    # Single-lane arms N and S reach the three other exits; of E's two lanes, each shares the
    # straight exit (C2W) with one turn, so neither lane alone decides the exit. A frame upstream
    # (no connector starts from its lane) or without a recorded lane leads to none.
    inter = read_intersection(four_arm_net, "C", include_uturns=False)
    assert [g.goal_id for g in inter.goals] == ["C2N", "C2W", "C2S", "C2E"]
    frames = pa.array(["N2C_0", "E2C_0", "E2C_1", "E2C_0", "upstream_0", None])
    assert lane_exits(frames, inter).tolist() == [
        [False, True, True, True], [True, True, False, False], [False, True, True, False],
        [True, True, False, False], [False, False, False, False], [False, False, False, False]]
    assert open_exits(frames, inter).tolist() == [3, 2, 2, 2, 0, 0]


