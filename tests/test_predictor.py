"""intent.Predictor: streaming frame by frame gives what `intent eval` gives, at O(vehicles) per update."""

from __future__ import annotations

import importlib.util
from dataclasses import replace

import numpy as np
import pytest
import torch

from intent.config import resolve, with_train
from intent.data import load_split
from intent.evaluate import predict, select_trajectories
from intent.features import FeatureConfig
from intent.model import build_model
from intent.predictor import Predictor, PredictionError
from netgen.geometry import segments_cross
from simgen.dataset import read_frames, read_map, sorted_columns
from tests.intent_fixtures import write_fixture_dataset


pytestmark = pytest.mark.usefixtures("one_torch_thread")


def _predictor(name: str = "maam", window_steps: int = 8, seed: int = 0, backend: str = "torch",
               features: FeatureConfig = FeatureConfig(), skip_far_lanes: bool = True) -> Predictor:
    config = replace(with_train(resolve(name, None), window_steps=window_steps), features=features)
    torch.manual_seed(seed)
    model = build_model(config.model, features)
    for enc in (model.lane_encoder, model.goal_encoder):  # a realistic scale, so that features matter
        if enc is not None:
            enc.std.fill_(10.0)
    return Predictor(model, config, backend=backend, skip_far_lanes=skip_far_lanes)


NO_ORT = importlib.util.find_spec("onnxruntime") is None


PLAIN, ENTRY_S, REACH = FeatureConfig(), FeatureConfig(lane_entry_s=True), FeatureConfig(reachability=True)


@pytest.mark.parametrize("name,window_steps,backend,features", [
    ("maam", 8, "torch", PLAIN), ("maam", 3, "torch", PLAIN), ("mlp", 8, "torch", PLAIN), ("maam", 8, "torch", ENTRY_S),
    ("maam", 8, "torch", REACH),
    pytest.param("maam", 8, "onnxruntime", FeatureConfig(lane_entry_s=True, reachability=True),
                 marks=pytest.mark.skipif(NO_ORT, reason="the [deploy] extra is not installed"))])
def test_stepping_frame_by_frame_gives_the_evaluation_probabilities(tmp_path, name, window_steps, backend, features):
    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1, step_s=0.04)
    f = select_trajectories(load_split(data, "test", features, progress=False)[0], np.array([0, 1, 2]))
    p = _predictor(name, window_steps, backend=backend, features=features, skip_far_lanes=False)  # every lane
    (expected,) = predict(p.model, [f], history_steps=window_steps, progress=False)
    junction = read_map(data, f.intersection_id)
    col, offsets = sorted_columns(read_frames(data, f.intersection_id))
    col = {k: v[:offsets[3]] for k, v in col.items()}  # the same three trajectories, in feature order
    # The frames up to the one whose step crosses the trajectory's own goal line get a prediction, that
    # one the last (the fixture's tracks run on 5 m past the line)
    last = np.zeros(len(col["x_m"]), dtype=bool)
    for a, b in zip(offsets[:3], offsets[1:4]):
        goal = junction.goals[junction.goal_index(col["goal_id"][a])]
        xy = np.stack([col["x_m"][a:b], col["y_m"][a:b]], axis=1)
        last[a + 1 + np.flatnonzero(segments_cross(xy, goal.line_xy_m))[0]] = True
    predicted = np.concatenate([np.cumsum(last[a:b]) - last[a:b] == 0 for a, b in zip(offsets[:3], offsets[1:4])])
    stream = p.stream(junction)
    got_goal = np.full_like(expected.goal_prob, np.nan)
    got_lane = np.full_like(expected.lane_prob, np.nan) if expected.lane_prob is not None else None
    # every trajectory is a vehicle of its own; all vehicles present at a time go through one update
    rows = np.argsort(col["timestamp_s"], kind="stable")
    t_all = col["timestamp_s"][rows]
    for t in np.unique(t_all):
        at = rows[t_all == t]
        out = stream.update(t, {str(col["trajectory_id"][r]): (col["x_m"][r], col["y_m"][r], col["heading_rad"][r])
                                for r in at})
        for r in at:
            vid = str(col["trajectory_id"][r])
            assert (vid in out) == predicted[r]
            if vid in out:
                assert (out[vid].state == "exited") == last[r]
                assert out[vid].exit_goal_id == (col["goal_id"][r] if last[r] else None)
                got_goal[r] = list(out[vid].goals.values())
                if got_lane is not None:
                    got_lane[r] = list(out[vid].lanes.values())
    np.testing.assert_allclose(got_goal[predicted], expected.goal_prob[predicted], atol=1e-5, rtol=0)
    if got_lane is not None:
        np.testing.assert_allclose(got_lane[predicted], expected.lane_prob[predicted], atol=1e-5, rtol=0)
    assert stream.skipped == {"after_exit": int((~predicted).sum())} and stream.resets == {}


def test_a_whole_track_in_memory_gives_arrays_and_derives_a_missing_heading(tmp_path):
    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1, step_s=0.1)
    feats = load_split(data, "test", FeatureConfig(), progress=False)
    junction = read_map(data, feats[0].intersection_id)
    col, offsets = sorted_columns(read_frames(data, feats[0].intersection_id))
    a, b = offsets[0], offsets[1]
    xy = np.stack([col["x_m"][a:b], col["y_m"][a:b]], axis=1)
    p = _predictor()
    goals, lanes = p.predict_track(junction, col["timestamp_s"][a:b], xy, col["heading_rad"][a:b])
    assert goals.shape == (b - a, len(junction.goals)) and lanes.shape == (b - a, len(junction.lanes))
    exited = 1 + np.flatnonzero(segments_cross(xy, junction.goals[junction.goal_index(col["goal_id"][a])].line_xy_m))[0]
    np.testing.assert_allclose(goals[:exited + 1].sum(axis=1), 1.0, atol=1e-5)
    assert np.isnan(goals[exited + 1:]).all() and np.isnan(lanes[exited + 1:]).all()  # after the goal line: none
    no_heading, _ = p.predict_track(junction, col["timestamp_s"][a:b], xy)
    # the heading from the motion is close to the recorded one after the first frames
    assert np.abs(no_heading[5:exited + 1] - goals[5:exited + 1]).max() < 0.2


@pytest.mark.parametrize("backend", ["torch", pytest.param("onnxruntime", marks=pytest.mark.skipif(
    NO_ORT, reason="the [deploy] extra is not installed"))])
def test_a_vehicle_gets_the_same_probabilities_alone_and_among_many(tmp_path, backend):
    """Batching all vehicles of an update (projection chunks, one step network call over their chunks)
    does not mix them: 24 vehicles together, more than one projection chunk, as each alone."""
    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1)
    junction = read_map(data, load_split(data, "test", FeatureConfig(), progress=False)[0].intersection_id)
    rng = np.random.default_rng(0)
    tracks = {}  # vehicle -> [frames, 3] along a random lane at 10 m/s, 25 Hz, starting at a random arc length
    for k in range(24):
        line = junction.lanes[rng.integers(len(junction.lanes))].centerline_xy_m
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(line, axis=0), axis=1))])
        q = rng.uniform(0.0, 0.5 * s[-1]) + 10.0 * 0.04 * np.arange(30)
        xy = np.stack([np.interp(q, s, line[:, 0]), np.interp(q, s, line[:, 1])], axis=1)
        d = np.gradient(xy, axis=0)
        tracks[f"v{k}"] = np.column_stack([xy, np.arctan2(d[:, 1], d[:, 0])])
    p = _predictor(backend=backend)
    together = p.stream(junction)
    alone = {vid: p.stream(junction) for vid in tracks}
    for f in range(30):
        out = together.update(0.04 * f, {vid: tuple(tr[f]) for vid, tr in tracks.items()})
        for vid, tr in tracks.items():
            one = alone[vid].update(0.04 * f, {vid: tuple(tr[f])})
            assert set(one) == ({vid} if vid in out else set())
            if one:
                np.testing.assert_allclose(list(out[vid].goals.values()), list(one[vid].goals.values()), atol=1e-5)
                np.testing.assert_allclose(list(out[vid].lanes.values()), list(one[vid].lanes.values()), atol=1e-5)
    assert len(out) > 16


def test_vehicles_outside_the_scope_or_with_bad_states_get_no_prediction(tmp_path):
    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1)
    feats = load_split(data, "test", FeatureConfig(), progress=False)
    junction = read_map(data, feats[0].intersection_id)
    stream = _predictor().stream(junction, max_gap_s=0.5)
    x0, y0 = junction.lanes[0].centerline_xy_m[0]
    out = stream.update(0.0, {"near": (x0, y0, 0.0), "far": (x0 + 500.0, y0, 0.0), "nan": (np.nan, y0, 0.0),
                              "bad": ("x",)})
    assert set(out) == {"near"}
    assert stream.skipped == {"outside_scope": 1, "non_finite_state": 1, "malformed_state": 1}
    assert stream.update(0.0, {"near": (x0, y0, 0.0)}) == {} and stream.skipped["time_not_increasing"] == 1
    stream.update(2.0, {})
    assert stream.vehicles == {}  # not seen for longer than max_gap_s: forgotten
    with pytest.raises(PredictionError, match="timestamps must increase"):
        _predictor().predict_track(junction, [0.0, 0.0], [[x0, y0], [x0, y0]])


def _track_file(tmp_path, data, step: int = 1, heading: bool = False, suffix: str = ".csv"):
    """One fixture trajectory as a user's track file (every `step`-th frame), its junction's map, its row
    count and {vehicle_id: (goal_id, rows up to the one whose step crosses that goal line)}."""
    import pyarrow as pa
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    from simgen.dataset import map_path

    feats = load_split(data, "test", FeatureConfig(), progress=False)
    iid = feats[0].intersection_id
    junction = read_map(data, iid)
    col, offsets = sorted_columns(read_frames(data, iid))
    rows = np.arange(offsets[0], offsets[2], step)  # two vehicles
    vehicles = np.array([f"car {v[-1]}" for v in col["trajectory_id"][rows]])
    table = pa.table({"vehicle_id": vehicles,
                      "timestamp_s": col["timestamp_s"][rows], "x_m": col["x_m"][rows], "y_m": col["y_m"][rows],
                      **({"heading_rad": col["heading_rad"][rows]} if heading else {})})
    path = tmp_path / f"tracks{suffix}"
    (pq.write_table if suffix == ".parquet" else pacsv.write_csv)(table, path)
    passage = {}
    for vid in np.unique(vehicles):
        mine = rows[vehicles == vid]
        goal_id = col["goal_id"][mine[0]]
        xy = np.stack([col["x_m"][mine], col["y_m"][mine]], axis=1)
        passage[vid] = (goal_id, 2 + int(np.flatnonzero(segments_cross(
            xy, junction.goals[junction.goal_index(goal_id)].line_xy_m))[0]))
    return path, map_path(data, iid), len(rows), passage


def test_intent_predict_writes_a_long_and_a_wide_table_up_to_each_vehicle_s_exit(tmp_path, capsys):
    import pyarrow.compute as pc
    import pyarrow.parquet as pq

    from intent.checkpoint import save_checkpoint
    from intent.cli import main
    from intent.export import LABEL_COLUMNS, PREDICTIONS_SCHEMA

    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1, step_s=0.04)
    p = _predictor()
    save_checkpoint(tmp_path / "best.pt", p.model, p.config)
    for step, heading, suffix in ((1, True, ".parquet"), (5, False, ".csv"), (5, False, ".csv")):
        # 25 Hz, and 5 Hz without headings, twice: a rerun replaces both of its files
        tracks, map_json, n, passage = _track_file(tmp_path, data, step, heading, suffix)
        out = tmp_path / f"pred{step}.parquet"
        assert main(["predict", "--map", str(map_json), "--tracks", str(tracks), "--out", str(out),
                     "--checkpoint", str(tmp_path / "best.pt"), "--no-progress"]) == 0
        assert "intent predict:" in capsys.readouterr().out
        table = pq.read_table(out)
        assert table.schema.names == [c for c in PREDICTIONS_SCHEMA.names if c not in LABEL_COLUMNS]
        assert all(table.column(c).null_count < table.num_rows for c in table.schema.names)  # none always null
        goals = table.filter(pc.equal(table.column("kind"), "goal"))
        per_frame = goals.group_by(["trajectory_id", "frame"]).aggregate([("prob", "sum"), ("prob", "max")])
        # every frame up to the one crossing the goal line, none after it
        assert per_frame.num_rows == sum(k for _, k in passage.values()) < n
        np.testing.assert_allclose(per_frame.column("prob_sum").to_numpy(), 1.0, atol=1e-5)
        wide = pq.read_table(tmp_path / f"pred{step}.wide.parquet").to_pylist()
        assert len(wide) == per_frame.num_rows
        top = {(r["trajectory_id"], r["frame"]): r["prob_max"] for r in per_frame.to_pylist()}
        for vid, (goal_id, k) in passage.items():
            mine = [r for r in wide if r["vehicle_id"] == vid]
            assert [r["frame"] for r in mine] == list(range(k))
            states = [r["state"] for r in mine]
            order = [["approaching", "inside", "exited"].index(v) for v in states]
            assert order == sorted(order) and states[0] == "approaching" and "inside" in states  # in this order
            assert states[-1] == "exited" and [r["exit_goal_id"] for r in mine] == [None] * (k - 1) + [goal_id]
            assert all(r["top_goal_prob"] == pytest.approx(top[(vid, r["frame"])]) for r in mine)
            assert all(r["top_lane_id"] in {v.lane_id for v in read_map(data, "y3t").lanes} for r in mine)


def test_intent_predict_bad_input_is_one_line(tmp_path, capsys):
    import pyarrow as pa
    import pyarrow.csv as pacsv

    from intent.cli import main

    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1)
    tracks, map_json, _, _ = _track_file(tmp_path, data)
    no_y = tmp_path / "no_y.csv"
    pacsv.write_csv(pa.table({"vehicle_id": ["a"], "timestamp_s": [0.0], "x_m": [1.0]}), no_y)
    header_only = tmp_path / "header_only.csv"
    header_only.write_text("vehicle_id,timestamp_s,x_m,y_m\n")
    (tmp_path / "taken.wide.parquet").write_text("someone else's file")
    twice = tmp_path / "twice.csv"
    pacsv.write_csv(pa.table({"vehicle_id": ["a", "a"], "timestamp_s": [0.0, 0.0], "x_m": [1.0, 1.0],
                              "y_m": [1.0, 1.0]}), twice)
    cases = [(["--map", str(map_json), "--tracks", str(no_y)], "missing column(s) y_m"),
             (["--map", str(map_json), "--tracks", str(twice)], "two rows at timestamp_s 0"),
             (["--map", str(map_json), "--tracks", str(tracks), "--junction", "elsewhere"], "not 'elsewhere'"),
             (["--map", str(tmp_path / "none.osm"), "--tracks", str(tracks)], "no such map file"),
             (["--map", str(map_json), "--tracks", str(tracks), "--out", str(no_y)], "not a predictions file"),
             (["--map", str(map_json), "--tracks", str(tracks), "--out", str(tracks)], "one of the command's inputs"),
             (["--map", str(map_json), "--tracks", str(tracks), "--out", str(tmp_path / "taken.parquet")],
              "taken.wide.parquet: exists and is not a wide predictions file"),
             (["--map", str(map_json), "--tracks", str(header_only)], "no track rows (only a header)")]
    for args, message in cases:
        argv = ["predict", *args] + ([] if "--out" in args else ["--out", str(tmp_path / "p.parquet")])
        assert main([*argv, "--checkpoint", str(tmp_path / "none.pt"), "--no-progress"]) == 2
        err = capsys.readouterr().err
        assert message in err and len(err.strip().splitlines()) == 1, err


def test_intent_predict_reads_the_vehicles_of_a_commonroad_scenario_on_its_own_map(tmp_path, capsys):
    import pyarrow.parquet as pq

    from intent.checkpoint import save_checkpoint
    from intent.cli import main
    from tests.test_import_commonroad import _obstacle, _route, write_cross_scenario

    scenario = write_cross_scenario(tmp_path / "cross.xml.xz", [
        _obstacle(1, "car", _route("inS", "cSE", "outE")),  # right turn
        _obstacle(2, "truck", _route("inW", "cWE", "cWE2", "outE")),  # straight on
        _obstacle(3, "pedestrian", _route("inN", "cNS", "cNS2", "outS"), speed_mps=1.5)], compress=True)
    p = _predictor()
    save_checkpoint(tmp_path / "best.pt", p.model, p.config)
    out = tmp_path / "pred.parquet"
    assert main(["predict", "--map", str(scenario), "--tracks", str(scenario), "--out", str(out),
                 "--checkpoint", str(tmp_path / "best.pt"), "--no-progress"]) == 0
    assert "obstacles not read: not_a_vehicle 1" in capsys.readouterr().out
    wide = pq.read_table(tmp_path / "pred.wide.parquet").to_pylist()
    last = {r["vehicle_id"]: r for r in wide}  # rows come in time order: each vehicle's final one
    assert sorted(last) == ["TEST_Cross-1_1_T-1:1", "TEST_Cross-1_1_T-1:2"]
    assert all(r["state"] == "exited" and r["exit_goal_id"] == "xoutE" for r in last.values())
