"""intent export: onnxruntime on the exported step network gives the torch model's probabilities and states."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from intent.batch import Batch
from intent.checkpoint import save_checkpoint
from intent.config import resolve
from intent.data import load_split
from intent.features import FeatureConfig
from intent.model import State, StepNetwork, build_model, goal_log_probs
from tests.intent_fixtures import write_fixture_dataset

ort = pytest.importorskip("onnxruntime", reason="the [deploy] extra (onnx, onnxruntime) is not installed")
pytestmark = pytest.mark.usefixtures("one_torch_thread")


def _checkpoint(tmp_path, **model_changes):
    from dataclasses import replace

    config = resolve("maam", None)
    config = replace(config, model=replace(config.model, **model_changes))
    torch.manual_seed(1)
    model = build_model(config.model)
    for enc in (model.lane_encoder, model.goal_encoder):
        enc.std.fill_(10.0)
    if model.unmapped_logit is not None:
        model.unmapped_logit.data.fill_(-1.0)
    save_checkpoint(tmp_path / "best.pt", model, config)
    return model.eval(), config


def _torch_step(model, lane_x, goal_x, h_lane, h_goal, lane_goal_index, readout):
    """The model's own forward pass (packed elements) for one step of B items at one junction:
    goal and lane probabilities [B, G|L], states after the step [B, L|G, H]."""
    b, n_l, n_g = lane_x.shape[0], lane_x.shape[1], goal_x.shape[1]
    batch = Batch(lane_x=lane_x[:, None], goal_x=goal_x[:, None], lane_valid=torch.ones(b, n_l, dtype=torch.bool),
                  goal_valid=torch.ones(b, n_g, dtype=torch.bool), lane_goal_index=lane_goal_index.expand(b, n_l),
                  time_valid=torch.ones(b, 1, dtype=torch.bool), goal_label=torch.zeros(b, dtype=torch.long),
                  lane_label=torch.full((b, 1), -1), lane_unmapped=torch.zeros(b, 1, dtype=torch.bool),
                  before_entry=torch.zeros(b, 1, dtype=torch.bool))
    with torch.no_grad():
        out = model(batch, State(h_g=h_goal.reshape(b * n_g, -1), h_l=h_lane.reshape(b * n_l, -1)))
        goal = goal_log_probs(out, batch, readout)[:, 0].exp()
    return goal, out.lane_logp[:, 0].exp(), out.state.h_l.reshape(b, n_l, -1), out.state.h_g.reshape(b, n_g, -1)


@pytest.mark.parametrize("changes,readout", [({}, "goal"), ({"unmapped_lane": True}, "both"),
                                             ({"lane_lateral_log_m": 0.5}, "lanes")])
def test_onnxruntime_matches_torch_on_real_junction_features(tmp_path, changes, readout):
    from intent.cli import main

    model, config = _checkpoint(tmp_path, **changes)
    assert main(["export", "--checkpoint", str(tmp_path / "best.pt"), "--out", str(tmp_path / "m.onnx"),
                 "--goal-readout", readout]) == 0
    f = load_split(write_fixture_dataset(tmp_path / "data", n_per_lane=1), "test", FeatureConfig(), progress=False)[0]
    rows = np.arange(0, len(f.lane_x), max(1, len(f.lane_x) // 16))[:16]  # 16 vehicles' frames of real features
    rng = np.random.default_rng(0)
    lane_x, goal_x = torch.as_tensor(f.lane_x[rows]), torch.as_tensor(f.goal_x[rows])
    v, n_l, n_g, hidden = len(rows), f.n_lanes, goal_x.shape[1], config.model.hidden
    # every vehicle continues one chunk (random states), every third also starts one; a third read the new one
    chunk_vehicle, fresh_vehicle = np.arange(v), np.arange(0, v, 3)
    read_row = np.arange(v)  # the rows of the states out (continuing chunks, then new ones) read out
    read_row[fresh_vehicle] = v + np.arange(len(fresh_vehicle))
    h_lane = torch.as_tensor(rng.normal(0, 0.5, (v, n_l, hidden)), dtype=torch.float32)
    h_goal = torch.as_tensor(rng.normal(0, 0.5, (v, n_g, hidden)), dtype=torch.float32)
    lane_goal_index = torch.as_tensor(f.lane_goal_index)
    lane_goal = torch.nn.functional.one_hot(lane_goal_index, n_g).float()
    go_on = _torch_step(model, lane_x, goal_x, h_lane, h_goal, lane_goal_index, readout)
    start = _torch_step(model, lane_x[fresh_vehicle], goal_x[fresh_vehicle], torch.zeros(len(fresh_vehicle), n_l, hidden),
                        torch.zeros(len(fresh_vehicle), n_g, hidden), lane_goal_index, readout)
    # the model's forward pass on every chunk: predictions of the chunk read out, states of all chunks
    want = [torch.cat([a, b])[read_row] for a, b in zip(go_on[:2], start[:2])] + [
        torch.cat([a, b]) for a, b in zip(go_on[2:], start[2:])]
    feed = {"lane_x": lane_x.numpy(), "goal_x": goal_x.numpy(), "h_lane": h_lane.numpy(), "h_goal": h_goal.numpy(),
            "chunk_vehicle": chunk_vehicle, "fresh_vehicle": fresh_vehicle, "readout": read_row,
            "lane_goal": lane_goal.numpy()}
    got = ort.InferenceSession(str(tmp_path / "m.onnx"), providers=["CPUExecutionProvider"]).run(None, feed)
    with torch.no_grad():  # the same network in torch, as the streaming predictor's torch backend runs it
        got_torch = StepNetwork(model, readout)(*(torch.from_numpy(a) for a in feed.values()))
    assert len(got) == len(got_torch) == (5 if changes.get("unmapped_lane") else 4)
    for a, a_torch, b in zip(got, got_torch, want):
        assert a.shape == b.shape and np.abs(a - b.numpy()).max() <= 1e-5
        assert np.abs(a_torch.numpy() - b.numpy()).max() <= 1e-5
    meta = {p.key: p.value for p in __import__("onnx").load(str(tmp_path / "m.onnx")).metadata_props}
    assert meta["window_steps"] == "8" and meta["hop_steps"] == "4" and meta["goal_readout"] == readout


def test_a_model_without_a_gru_is_refused_in_one_line(tmp_path, capsys):
    from intent.cli import main

    config = resolve("mlp", None)
    save_checkpoint(tmp_path / "mlp.pt", build_model(config.model), config)
    assert main(["export", "--checkpoint", str(tmp_path / "mlp.pt"), "--out", str(tmp_path / "m.onnx")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "needs a GRU" in err[0]
    assert not (tmp_path / "m.onnx").exists()
