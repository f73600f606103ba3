"""Leave or stay at roundabout exits (intent.roundabout) on a 4-arm ring built in code.

Ring of radius 20 m, counterclockwise (right-hand traffic), arms at 0, 90, 180 and 270 degrees,
one lane each way 1.6 m either side of the arm's axis: arm k's inbound lane joins the ring at
theta_k + asin(1.6 / 20), its outbound lane leaves at theta_k - asin(1.6 / 20). A path from arm k
to arm j runs 40 m of approach, the ring arc, and 30 m out; it passes every exit between.
"""

from __future__ import annotations

import json
import math

from pathlib import Path

import numpy as np
import pytest

from intent.cli import main
from intent.features import LANE_FEATURES, JunctionArrays, lane_features, project_to_lanes
from intent.roundabout import (lane_diverges, position_reference, roundabout_frames, settled_m,
                               summarize_roundabouts)
from netgen.geometry import arc_length_m, point_at_s
from netgen.intersection import ControlType, DrivingSide, Entrance, ExitGoal, Intersection, VirtualLane
from simgen.dataset import Manifest, frames_table, write_manifest, write_shard
from tests.intent_fixtures import trajectory_columns

PRETRAINED = Path(__file__).resolve().parents[1] / "intent" / "models" / "maam_paper.pt"

R_M = 20.0
OFFSET_M = 1.6
ARMS = 4
T_RING_M = math.sqrt(R_M**2 - OFFSET_M**2)  # where a lane offset from the arm's axis meets the ring
APPROACH_M = 60.0 - T_RING_M
PHI_M = math.asin(OFFSET_M / R_M)


def _u(a: float) -> np.ndarray:
    return np.array([math.cos(a), math.sin(a)])


def _n(a: float) -> np.ndarray:
    return np.array([-math.sin(a), math.cos(a)])


def _theta(k: int) -> float:
    return k * 2 * math.pi / ARMS


def _phi_in(k: int) -> float:
    return _theta(k) + PHI_M


def _phi_out(k: int) -> float:
    return _theta(k) - PHI_M


def _ccw(a: float, b: float) -> float:
    return (b - a) % (2 * math.pi)


def fork_s_m(k: int, m: int) -> float:
    """Arc length along a path from arm k where it reaches exit m's fork (the ring point it leaves by)."""
    return APPROACH_M + R_M * _ccw(_phi_in(k), _phi_out(m))


def ring(meta: dict | None = None, far_goal_line: int | None = None) -> Intersection:
    """The ring; `far_goal_line`: that arm's exit road runs 120 m further and its goal line lies 60 m further out."""
    step = 0.5
    goals, entrances, lanes = [], [], []
    for k in range(ARMS):
        th = _theta(k)
        edge = (R_M + 2.0) * _u(th)
        goals.append(ExitGoal(f"out{k}", f"arm{k}", np.stack([edge - 2 * OFFSET_M * _n(th), edge]), th, 1))
        entrances.append(Entrance(f"in{k}", f"arm{k}", np.stack([edge, edge + 2 * OFFSET_M * _n(th)]),
                                  th + math.pi, (f"in{k}_0",)))
    for k in range(ARMS):
        for j in range(ARMS):
            if j == k:
                continue
            t_in = np.arange(60.0, T_RING_M, -step)
            approach = t_in[:, None] * _u(_theta(k)) + OFFSET_M * _n(_theta(k))
            sweep = _ccw(_phi_in(k), _phi_out(j))
            a = _phi_in(k) + np.linspace(0.0, sweep, int(R_M * sweep / step) + 1)
            arc = R_M * np.stack([np.cos(a), np.sin(a)], axis=1)
            far_m = 60.0 if j == far_goal_line else 0.0
            t_out = np.arange(T_RING_M + step, 50.0 + 2 * far_m, step)
            out = t_out[:, None] * _u(_theta(j)) - OFFSET_M * _n(_theta(j))
            line = np.concatenate([approach, arc, out])
            lanes.append(VirtualLane(f"in{k}>out{j}", f"out{j}", f"in{k}", f"in{k}_0", f"out{j}_0",
                                     (f":ring_{k}_{j}",), line,
                                     APPROACH_M, APPROACH_M + R_M * sweep + (R_M + 2.0 - T_RING_M) + far_m))
    return Intersection("ring4", "test", ("R0", "R1", "R2", "R3"), ControlType.PRIORITY, DrivingSide.RIGHT,
                        np.zeros(2), (R_M + 2.0) * np.stack([_u(a) for a in np.linspace(0, 2 * np.pi, 33)[:-1]]),
                        tuple(entrances), tuple(goals), tuple(lanes),
                        {"cluster": "roundabout"} if meta is None else meta)


def _lane(x: Intersection, k: int, j: int) -> int:
    return x.lane_index(f"in{k}>out{j}")


def test_diverge_points_are_where_each_exit_leaves_the_ring():
    x = ring()
    # from arm 0 to arm 2: passes exit 1, leaves at exit 2; never reaches exits 3 or 0
    d = lane_diverges(x, _lane(x, 0, 2))
    assert sorted(d) == [1, 2]
    assert d[1] == pytest.approx(fork_s_m(0, 1), abs=1.0)
    assert d[2] == pytest.approx(fork_s_m(0, 2), abs=1.0)
    # from arm 2 to arm 1: three quarters round, exits 3 and 0 passed
    d = lane_diverges(x, _lane(x, 2, 1))
    assert sorted(d) == [0, 1, 3]
    assert d[3] == pytest.approx(fork_s_m(2, 3), abs=1.0)
    assert d[0] == pytest.approx(fork_s_m(2, 0), abs=1.0)
    assert d[1] == pytest.approx(fork_s_m(2, 1), abs=1.0)
    # the first exit: only its own
    assert sorted(lane_diverges(x, _lane(x, 1, 2))) == [2]


def test_the_branch_that_turns_outward_leaves_however_far_its_goal_line():
    x = ring(far_goal_line=2)
    # from arm 0 to arm 3 the path passes exit 2 although exit 2's goal line lies further than its own
    d = lane_diverges(x, _lane(x, 0, 3))
    assert sorted(d) == [1, 2, 3] and d[2] == pytest.approx(fork_s_m(0, 2), abs=1.0)
    assert d[3] == pytest.approx(fork_s_m(0, 3), abs=1.0)


def test_a_bypass_that_parts_on_the_approach_is_no_exit_on_the_ring():
    x = ring()
    # a right-turn bypass from arm 0's approach (40 m out) straight across to arm 3's exit road
    start, end = 40.0 * _u(_theta(0)) + OFFSET_M * _n(_theta(0)), 40.0 * _u(_theta(3)) - OFFSET_M * _n(_theta(3))
    approach = np.arange(60.0, 40.0, -0.5)[:, None] * _u(_theta(0)) + OFFSET_M * _n(_theta(0))
    across = start + np.linspace(0.0, 1.0, 114)[:, None] * (end - start)
    out = np.arange(40.5, 50.0, 0.5)[:, None] * _u(_theta(3)) - OFFSET_M * _n(_theta(3))
    line = np.concatenate([approach, across, out])
    bypass = VirtualLane("in0>out3 bypass", "out3", "in0", "in0_0", "out3_0", (":bypass",), line, 15.0,
                         float(arc_length_m(line)[-1]) - 5.0)
    with_bypass = Intersection(x.intersection_id, x.source, x.junction_ids, x.control, x.driving_side,
                               x.center_xy_m, x.outline_xy_m, x.entrances, x.goals, (*x.lanes, bypass), x.meta)
    # from arm 0 to arm 1 the bypass parts 20 m before the ring, where only arm 0's lanes run: exit 1 alone
    d = lane_diverges(with_bypass, _lane(with_bypass, 0, 1))
    assert sorted(d) == [1] and d[1] == pytest.approx(fork_s_m(0, 1), abs=1.0)
    assert lane_diverges(with_bypass, len(x.lanes)) == {}  # a bypass vehicle reaches no exit on the ring


def _track(x: Intersection, k: int, j: int, s0_m: float = 10.0) -> tuple[np.ndarray, np.ndarray]:
    line = x.lanes[_lane(x, k, j)].centerline_xy_m
    s = np.arange(s0_m, arc_length_m(line)[-1] - 1.0, 1.0)
    return s, point_at_s(line, s)


def _hand_tracks(x: Intersection):
    """A: 0 -> 2, right to stay at 1 all along, right to leave at 2 from 12.3 m before its fork.
    B: 1 -> 2, never says leave. C: 2 -> 1, says leave at 3 until 5 m before its fork, leave at 0 from
    there until 8 m before 0's fork, leave at 1 only from then on."""
    tracks = []
    s, xy = _track(x, 0, 2)
    p = np.full((len(s), 4), 0.1)
    p[:, 2] = np.where(s >= fork_s_m(0, 2) - 12.3, 0.7, 0.3)
    tracks.append((xy, p, 2))
    s, xy = _track(x, 1, 2)
    p = np.full((len(s), 4), 0.7 / 3)
    p[:, 2] = 0.3
    tracks.append((xy, p, 2))
    s, xy = _track(x, 2, 1)
    p = np.full((len(s), 4), 0.1)
    first, second = s < fork_s_m(2, 3) - 5.0, (s >= fork_s_m(2, 3) - 5.0) & (s < fork_s_m(2, 0) - 8.0)
    p[first, 3] = 0.7
    p[second, 0], p[second, 1] = 0.6, 0.2
    p[~first & ~second, 1] = 0.7
    tracks.append((xy, p, 1))
    xy = np.concatenate([t[0] for t in tracks])
    prob = np.concatenate([t[1] for t in tracks])
    start = np.cumsum([0] + [len(t[0]) for t in tracks])
    return xy, prob, start, np.array([t[2] for t in tracks])


def test_passes_and_the_distance_from_which_each_is_right():
    x = ring()
    rf = roundabout_frames(x, *_hand_tracks(x))
    got = {(p.trajectory, p.goal_index): (p.leave, s) for p, s in zip(rf.passes, settled_m(rf))}
    assert sorted(got) == [(0, 1), (0, 2), (1, 2), (2, 0), (2, 1), (2, 3)]
    tol = 1.5  # a 1 m frame step and the fork found where the centerlines are 0.5 m apart
    assert got[(0, 1)] == (False, pytest.approx(fork_s_m(0, 1) - 10.0, abs=tol))  # right from the first frame
    assert got[(0, 2)] == (True, pytest.approx(12.3, abs=tol))
    assert got[(1, 2)] == (True, 0.0)  # never right
    assert got[(2, 3)] == (False, pytest.approx(5.0, abs=tol))
    assert got[(2, 0)] == (False, pytest.approx(8.0, abs=tol))
    assert got[(2, 1)] == (True, pytest.approx(fork_s_m(2, 1) - fork_s_m(2, 0) + 8.0, abs=tol))


def test_summary_reports_leave_and_stay_apart():
    x = ring()
    r = summarize_roundabouts([roundabout_frames(x, *_hand_tracks(x))])
    leave, stay = r["leave"], r["stay"]
    assert (leave["passes"], stay["passes"]) == (3, 3)
    assert leave["median_settled_m"] == pytest.approx(12.3, abs=1.5)  # of 12.3, 0 and about 39.4
    assert leave["share_settled_10m"] == pytest.approx(2 / 3)
    assert leave["share_never_right"] == pytest.approx(1 / 3)
    assert stay["median_settled_m"] == pytest.approx(8.0, abs=1.5)  # of about 38.3, 5 and 8
    assert stay["share_settled_10m"] == pytest.approx(1 / 3)
    # the last 5 m before each leave fork: 5 frames a pass, right in A and C, wrong in B
    first_bin = leave["by_dist_to_diverge_m"][0]
    assert (first_bin["from"], first_bin["to"], first_bin["frames"]) == (0.0, 5.0, 15)
    assert first_bin["accuracy"] == pytest.approx(2 / 3)
    assert r["trajectories"] == 3


def test_position_reference_is_uniform_over_the_exits_of_the_lanes_the_position_is_on():
    x = ring()
    points = np.array([40.0 * _u(0) + OFFSET_M * _n(0),           # approach of arm 0: its three exits
                       R_M * _u(math.pi / 4),                      # the ring at 45 deg: exits 1, 2 and 3
                       40.0 * _u(math.pi) - OFFSET_M * _n(math.pi),  # out along arm 2: exit 2 alone
                       [40.0, 5.0]])                               # on no lane: the nearest, arm 0's approach
    s_m, d_m, _ = project_to_lanes(JunctionArrays.of(x), points)
    ref = position_reference(x, d_m, s_m)
    third = 1 / 3
    np.testing.assert_allclose(ref, [[0, third, third, third], [0, third, third, third], [0, 0, 1, 0],
                                     [0, third, third, third]])


def test_the_lane_features_hold_the_projection_intent_eval_passes_in():
    x = ring()
    xy, prob, start, goal = _hand_tracks(x)
    s_m, d_m, _ = project_to_lanes(JunctionArrays.of(x), xy)
    lane_x = lane_features(x, xy, np.zeros(len(xy)), np.arange(len(xy)) * 0.1, 1, start)
    exit_s_m = np.array([v.exit_s_m for v in x.lanes])
    np.testing.assert_allclose(lane_x[..., LANE_FEATURES.index("s_m")] + exit_s_m, s_m, atol=1e-6)
    np.testing.assert_allclose(lane_x[..., LANE_FEATURES.index("d_m")], d_m, atol=1e-6)


def test_nll_beside_the_position_reference_over_a_window():
    x = ring()
    xy, prob, start, goal = _hand_tracks(x)
    rf = roundabout_frames(x, xy, prob, start, goal)
    # track B's frames on its approach only: the model gives its exit 0.3, the reference a third
    s_b, _ = _track(x, 1, 2)
    window = np.zeros(len(xy), dtype=bool)
    window[start[1]:start[2]] = s_b < APPROACH_M - 2.0
    nll = summarize_roundabouts([rf], [window])["nll"]
    assert nll["frames"] == int(window.sum()) > 0
    assert nll["model"] == pytest.approx(-math.log(0.3))
    assert nll["position_reference"] == pytest.approx(math.log(3))
    assert nll["reference_excludes_truth"] == 0.0


def _ring_dataset(data_dir: Path, meta: dict | None = None) -> Path:
    x = ring(meta)
    cols = trajectory_columns(x, np.random.default_rng(0), 1, 0.2, speed_mps=10.0, start_before_entry_m=30.0)
    write_shard(data_dir, x, frames_table(cols))
    manifest = Manifest(generator="intent-fixture", generator_version="1", config={}, seed=0, step_length_s=0.2)
    manifest.intersections[x.intersection_id] = {"split": "test", "trajectories": len(x.lanes),
                                                 "frames": len(cols["frame"])}
    write_manifest(data_dir, manifest)
    return data_dir


def test_intent_eval_reports_roundabout_exits_and_draws_them(tmp_path, capsys):
    data = _ring_dataset(tmp_path / "ring")
    js, png = tmp_path / "r.json", tmp_path / "rb.png"
    assert main(["eval", "--data", str(data), "--checkpoint", str(PRETRAINED), "--json", str(js),
                 "--roundabout-plot", str(png), "--no-progress"]) == 0
    r = json.loads(js.read_text())["roundabout_exits"]
    # 12 paths, one leave each; from arm k the paths to k+2 and k+3 pass one and two exits
    assert (r["leave"]["passes"], r["stay"]["passes"], r["trajectories"]) == (12, 12, 12)
    for name in ("leave", "stay"):
        rows = r[name]["by_dist_to_diverge_m"]
        assert sum(b["frames"] for b in rows) > 0
        assert all(b["accuracy"] is None or 0 <= b["accuracy"] <= 1 for b in rows)
    assert r["nll"]["frames"] > r["nll_in_junction"]["frames"] > 0
    assert "roundabout exits (1 roundabouts, 12 trajectories)" in capsys.readouterr().out
    assert png.stat().st_size > 10_000


def test_roundabout_plot_without_a_roundabout_is_one_line(tmp_path, capsys):
    data = _ring_dataset(tmp_path / "plain", meta={})
    assert main(["eval", "--data", str(data), "--checkpoint", str(PRETRAINED), "--roundabout-plot",
                 str(tmp_path / "rb.png"), "--json", str(tmp_path / "r.json"), "--no-progress"]) == 2
    assert "--roundabout-plot" in capsys.readouterr().err and not (tmp_path / "rb.png").exists()
    assert not (tmp_path / "r.json").exists()  # refused before the evaluation, so nothing else is written either


def test_roundabout_plot_refuses_a_users_file_before_any_work(tmp_path, capsys):
    mine = tmp_path / "notes.png"
    mine.write_text("keep")
    assert main(["eval", "--data", str(tmp_path / "no_data"), "--checkpoint", str(PRETRAINED), "--roundabout-plot",
                 str(mine), "--no-progress"]) == 2
    assert "--roundabout-plot" in capsys.readouterr().err and mine.read_text() == "keep"
