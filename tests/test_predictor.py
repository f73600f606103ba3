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
from intent.features import FeatureConfig, lane_feature_names
from intent.model import build_model
from intent.predictor import Predictor, PredictionError
from simgen.dataset import read_frames, read_map, sorted_columns
from tests.intent_fixtures import write_fixture_dataset


pytestmark = pytest.mark.usefixtures("one_torch_thread")


def _predictor(name: str = "maam", window_steps: int = 8, seed: int = 0, backend: str = "torch",
               features: FeatureConfig = FeatureConfig()) -> Predictor:
    config = replace(with_train(resolve(name, None), window_steps=window_steps), features=features)
    torch.manual_seed(seed)
    model = build_model(config.model, lane_feature_names(features))
    for enc in (model.lane_encoder, model.goal_encoder):  # a realistic scale, so that features matter
        if enc is not None:
            enc.std.fill_(10.0)
    return Predictor(model, config, backend=backend)


NO_ORT = importlib.util.find_spec("onnxruntime") is None


@pytest.mark.parametrize("name,window_steps,backend,entry_s", [
    ("maam", 8, "torch", False), ("maam", 3, "torch", False), ("mlp", 8, "torch", False), ("maam", 8, "torch", True),
    pytest.param("maam", 8, "onnxruntime", True,
                 marks=pytest.mark.skipif(NO_ORT, reason="the [deploy] extra is not installed"))])
def test_stepping_frame_by_frame_gives_the_evaluation_probabilities(tmp_path, name, window_steps, backend, entry_s):
    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1, step_s=0.04)
    features = FeatureConfig(lane_entry_s=entry_s)
    f = select_trajectories(load_split(data, "test", features, progress=False)[0], np.array([0, 1, 2]))
    p = _predictor(name, window_steps, backend=backend, features=features)
    (expected,) = predict(p.model, [f], history_steps=window_steps, progress=False)
    junction = read_map(data, f.intersection_id)
    col, offsets = sorted_columns(read_frames(data, f.intersection_id))
    col = {k: v[:offsets[3]] for k, v in col.items()}  # the same three trajectories, in feature order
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
            pred = out[str(col["trajectory_id"][r])]
            got_goal[r] = list(pred.goals.values())
            if got_lane is not None:
                got_lane[r] = list(pred.lanes.values())
    np.testing.assert_allclose(got_goal, expected.goal_prob, atol=1e-5, rtol=0)
    if got_lane is not None:
        np.testing.assert_allclose(got_lane, expected.lane_prob, atol=1e-5, rtol=0)
    assert stream.skipped == {}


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
    np.testing.assert_allclose(goals.sum(axis=1), 1.0, atol=1e-5)
    no_heading, _ = p.predict_track(junction, col["timestamp_s"][a:b], xy)
    # the heading from the motion is close to the recorded one after the first frames
    assert np.abs(no_heading[5:] - goals[5:]).max() < 0.2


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
    """One fixture trajectory as a user's track file (every `step`-th frame), and its junction's map."""
    import pyarrow as pa
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    from simgen.dataset import map_path

    feats = load_split(data, "test", FeatureConfig(), progress=False)
    iid = feats[0].intersection_id
    col, offsets = sorted_columns(read_frames(data, iid))
    rows = np.arange(offsets[0], offsets[2], step)  # two vehicles
    table = pa.table({"vehicle_id": [f"car {v[-1]}" for v in col["trajectory_id"][rows]],
                      "timestamp_s": col["timestamp_s"][rows], "x_m": col["x_m"][rows], "y_m": col["y_m"][rows],
                      **({"heading_rad": col["heading_rad"][rows]} if heading else {})})
    path = tmp_path / f"tracks{suffix}"
    (pq.write_table if suffix == ".parquet" else pacsv.write_csv)(table, path)
    return path, map_path(data, iid), len(rows)


def test_intent_predict_writes_every_frame_of_a_track_file(tmp_path, capsys):
    import pyarrow.compute as pc
    import pyarrow.parquet as pq

    from intent.checkpoint import save_checkpoint
    from intent.cli import main
    from intent.export import PREDICTIONS_SCHEMA

    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1, step_s=0.04)
    p = _predictor()
    save_checkpoint(tmp_path / "best.pt", p.model, p.config)
    for step, heading, suffix in ((1, True, ".parquet"), (5, False, ".csv")):  # 25 Hz, and 5 Hz without headings
        tracks, map_json, n = _track_file(tmp_path, data, step, heading, suffix)
        out = tmp_path / f"pred{step}.parquet"
        assert main(["predict", "--map", str(map_json), "--tracks", str(tracks), "--out", str(out),
                     "--checkpoint", str(tmp_path / "best.pt"), "--no-progress"]) == 0
        assert "intent predict:" in capsys.readouterr().out
        table = pq.read_table(out)
        assert table.schema.names == PREDICTIONS_SCHEMA.names
        goals = table.filter(pc.equal(table.column("kind"), "goal"))
        per_frame = goals.group_by(["trajectory_id", "frame"]).aggregate([("prob", "sum")])
        assert per_frame.num_rows == n  # every frame in the junction's scope
        np.testing.assert_allclose(per_frame.column("prob_sum").to_numpy(), 1.0, atol=1e-5)


def test_intent_predict_bad_input_is_one_line(tmp_path, capsys):
    import pyarrow as pa
    import pyarrow.csv as pacsv

    from intent.cli import main

    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1)
    tracks, map_json, _ = _track_file(tmp_path, data)
    no_y = tmp_path / "no_y.csv"
    pacsv.write_csv(pa.table({"vehicle_id": ["a"], "timestamp_s": [0.0], "x_m": [1.0]}), no_y)
    twice = tmp_path / "twice.csv"
    pacsv.write_csv(pa.table({"vehicle_id": ["a", "a"], "timestamp_s": [0.0, 0.0], "x_m": [1.0, 1.0],
                              "y_m": [1.0, 1.0]}), twice)
    cases = [(["--map", str(map_json), "--tracks", str(no_y)], "missing column(s) y_m"),
             (["--map", str(map_json), "--tracks", str(twice)], "two rows at timestamp_s 0"),
             (["--map", str(map_json), "--tracks", str(tracks), "--junction", "elsewhere"], "not 'elsewhere'"),
             (["--map", str(tmp_path / "none.osm"), "--tracks", str(tracks)], "no such map file"),
             (["--map", str(map_json), "--tracks", str(tracks), "--out", str(tracks)], "not a predictions file")]
    for args, message in cases:
        argv = ["predict", *args] + ([] if "--out" in args else ["--out", str(tmp_path / "p.parquet")])
        assert main([*argv, "--checkpoint", str(tmp_path / "none.pt"), "--no-progress"]) == 2
        err = capsys.readouterr().err
        assert message in err and len(err.strip().splitlines()) == 1, err
