"""intent ceiling: the reference model on shared-lane approach frames, and the window bound it gives."""

from __future__ import annotations

import json

import numpy as np
import pyarrow as pa
import pytest

from intent.studies.ceiling import MODEL_INPUTS, ChoiceRows, frame_correct, load_rows, run_ceiling, summarize_ceiling
from intent.cli import main
from intent_fixtures import make_junction, write_fixture_dataset
from netgen.geometry import wrap_angle
from simgen.stats import candidate_lanes


def _turn_speed_mps(lane) -> float:
    """Left turns at 6 m/s, straight on at 12, right turns at 9: the speed shows the choice."""
    line = lane.centerline_xy_m
    d_in, d_out = line[1] - line[0], line[-1] - line[-2]
    turn = float(wrap_angle(np.arctan2(d_out[1], d_out[0]) - np.arctan2(d_in[1], d_in[0])))
    return 12.0 if abs(turn) < np.radians(30) else 6.0 if turn > 0 else 9.0


def test_one_row_per_exit_the_shared_lane_leads_to(tmp_path):
    # fixture junctions have one lane per entrance, so it leads to every other arm's exit
    data = write_fixture_dataset(tmp_path / "d", n_per_lane=2, speed_of=lambda lane: 10.0)
    rows = load_rows(data, "test", history_s=1.6, max_time_to_entry_s=3.0, progress=False)
    per_frame = np.bincount(rows.frame)
    assert (per_frame == 2).all() and (rows.open_exits == 2).all()  # y3t: three arms
    assert (np.bincount(rows.frame, rows.is_goal) == 1).all()  # exactly one candidate is the exit taken
    assert ((rows.time_to_entry_s > 0) & (rows.time_to_entry_s <= 3.0)).all()
    # 10 m/s from 40 m out: the 3 s before the entry (75 frames at 25 Hz) of each of the 12 trajectories
    assert len(rows.open_exits) == 12 * 75
    np.testing.assert_allclose(rows.x[:, :5], 10.0)  # speed now and every 0.4 s back, history inside the track
    assert rows.window_frames > len(rows.open_exits)  # the window also holds the frames inside the junction


def test_candidate_lanes_are_the_first_lane_from_each_lane_to_each_exit():
    y3t = make_junction("y", [0.0, 2.0, 4.0])  # lanes in0_0>out1_0, in0_0>out2_0, in1_0>out0_0, ...
    index = candidate_lanes(pa.array(["in0_0", None, "in2_0", "zz"]), y3t)
    assert index.tolist() == [[-1, 0, 1], [-1, -1, -1], [4, 5, -1], [-1, -1, -1]]


def test_model_inputs_are_each_candidates_lane_and_goal_features_over_the_history(tmp_path):
    data = write_fixture_dataset(tmp_path / "d", n_per_lane=2, speed_of=lambda lane: 10.0)
    rows = load_rows(data, "test", history_s=1.6, max_time_to_entry_s=3.0, inputs=MODEL_INPUTS, progress=False)
    # lane and goal features (reachability's two included) now and 4 steps back, open exits
    assert rows.x.shape[1] == 5 * 7 + 5 * 11 + 1
    ds_now = rows.x[:, 4]  # the speed along the candidate's lane, from positions with 0.1 m of noise
    assert abs(np.median(ds_now) - 10.0) < 0.1
    goal_x_now = rows.x[:, 35:37]
    assert not np.allclose(goal_x_now[0::2], goal_x_now[1::2])  # each candidate's own goal frame
    with_connector = load_rows(data, "test", history_s=1.6, max_time_to_entry_s=3.0,
                               inputs=(*MODEL_INPUTS, "connector"), progress=False)
    assert (with_connector.x[:, -1] > 5).all()  # each candidate's connector, entry to goal line [m]


def test_frame_correct_takes_the_best_candidate_of_each_frame():
    rows = ChoiceRows(x=np.zeros((5, 1), np.float32), is_goal=np.array([False, True, True, False, False]),
                      frame=np.array([0, 0, 1, 1, 1]), open_exits=np.array([2, 3]),
                      time_to_entry_s=np.array([1.0, 2.0]), window_frames=10)
    correct = frame_correct(rows, np.array([0.2, 0.7, 0.1, 0.5, 0.3]))
    assert correct.tolist() == [True, False]
    r = summarize_ceiling(rows, correct, split="test", history_s=0.0, max_time_to_entry_s=3.0)
    assert r["by_open_exits"]["2"]["goal_recall"] == 1.0 and r["by_open_exits"]["3+"]["goal_recall"] == 0.0
    assert r["by_open_exits"]["3+"]["chance"] == pytest.approx(1 / 3)
    assert r["window_recall_if_every_other_frame_right"] == pytest.approx(0.9)  # one wrong frame of ten


def test_the_reference_finds_a_choice_the_speed_shows(tmp_path):
    data = write_fixture_dataset(tmp_path / "d", n_per_lane=3, speed_of=_turn_speed_mps)
    r = run_ceiling(data, "unseen", progress=False)
    assert r["by_open_exits"]["2"]["goal_recall"] > 0.95
    assert r["window_recall_if_every_other_frame_right"] > 0.98


def test_the_reference_is_near_chance_where_every_exit_is_driven_alike(tmp_path):
    data = write_fixture_dataset(tmp_path / "d", n_per_lane=3)  # speeds drawn whatever the exit
    r = run_ceiling(data, "unseen", progress=False)
    assert r["by_open_exits"]["2"]["goal_recall"] < 0.75
    assert r["window_recall_if_every_other_frame_right"] < 0.9


def test_cli_writes_json_and_refuses_a_negative_history(tmp_path, capsys):
    data = write_fixture_dataset(tmp_path / "d", n_per_lane=2)
    out = tmp_path / "ceiling.json"
    assert main(["ceiling", "--data", str(data), "--json", str(out), "--no-progress"]) == 0
    assert "if every other frame were right" in capsys.readouterr().out
    assert json.loads(out.read_text())["split"] == "unseen"
    assert main(["ceiling", "--data", str(data), "--history-s", "-1", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--history-s" in err[0]
    assert main(["ceiling", "--data", str(data), "--inputs", "speed,wheels", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--inputs" in err[0]
