"""Evaluation shares the history chunks of a chain (IntentModel.forward_history): the probabilities of
running every chunk alone through the model, in bounded memory. Training runs a batch forward and
backward in parts (intent.train.backward_in_parts): the whole batch's loss and gradients."""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from intent import evaluate, train
from intent.batch import (collate, drop_driven_lane, history_refs, history_segments, split_items, training_windows,
                          window_ref)
from intent.config import resolve
from intent.data import load_split
from intent.evaluate import predict
from intent.features import FeatureConfig
from intent.model import build_model, goal_log_probs
from intent.model_config import VARIANTS
from intent_fixtures import write_fixture_dataset

pytestmark = pytest.mark.usefixtures("one_torch_thread")


@pytest.fixture(scope="module")
def feats(tmp_path_factory):
    data = write_fixture_dataset(tmp_path_factory.mktemp("eval_fast"), n_per_lane=1)
    return [f for f in load_split(data, "all", FeatureConfig(), progress=False) if f.intersection_id in ("x4a", "y3t")]


def _model(name: str, **changes):
    torch.manual_seed(0)
    model = build_model(replace(VARIANTS[name], **changes)).eval()
    for enc in (model.lane_encoder, model.goal_encoder):  # a realistic scale, so that features matter
        if enc is not None:
            enc.std.fill_(10.0)
    return model


@torch.no_grad()
def per_chunk(model, f, history_steps: int, readout: str) -> tuple[np.ndarray, np.ndarray | None]:
    """The earlier evaluation: every history chunk of history_refs through the model's forward on its own."""
    goal = np.full(f.goal_x.shape[:2], np.nan, dtype=np.float32)
    lane = np.full(f.lane_x.shape[:2], np.nan, dtype=np.float32)
    refs = history_refs(f, history_steps)
    for i in range(0, len(refs), 256):
        chunk = refs[i:i + 256]
        batch = collate([r for r, _ in chunk])
        out = model(batch)
        g = goal_log_probs(out, batch, readout).exp().numpy()
        for b, (r, keep) in enumerate(chunk):
            goal[r.frames[keep:]] = g[b, keep:len(r.frames)]
            if out.lane_logp is not None:
                lane[r.frames[keep:]] = out.lane_logp[b, keep:len(r.frames)].exp().numpy()
    return goal, None if model.lane_encoder is None else lane


@pytest.mark.parametrize("name,history_steps,changes", [
    ("maam", 8, {}), ("maam", 5, {"unmapped_lane": True, "goal_readout": "both"}),
    ("goal-only", 3, {}), ("lane-only", 4, {"goal_readout": "lanes"}), ("gl-l", 1, {})])
def test_shared_chunks_give_the_per_chunk_probabilities(feats, name, history_steps, changes):
    model = _model(name, **changes)
    preds = predict(model, feats, history_steps=history_steps, progress=False)
    for f, pred in zip(feats, preds):
        goal, lane = per_chunk(model, f, history_steps, model.config.goal_readout)
        assert not np.isnan(goal).any()  # the chunks predict every frame
        np.testing.assert_allclose(pred.goal_prob, goal, rtol=0, atol=1e-6)
        if lane is not None:
            np.testing.assert_allclose(pred.lane_prob, lane, rtol=0, atol=1e-6)


@pytest.mark.parametrize("history_steps,segment_steps", [(8, 8), (8, 32), (3, 10), (5, 9), (1, 4)])
def test_segments_count_every_frame_once_from_its_chunks_history(feats, history_steps, segment_steps):
    f = next(f for f in feats if f.intersection_id == "x4a")
    hop = max(1, history_steps // 2)
    counted = []
    for ref, keep in history_segments(f, history_steps, segment_steps):
        assert len(ref.frames) <= segment_steps and 0 <= keep < len(ref.frames)
        assert np.all(np.diff(ref.frames) == f.lag)
        first = (ref.frames[0] - f.traj_start[ref.traj]) // f.lag  # the segment's first step in its chain
        assert first % hop == 0 and keep == (0 if first == 0 else history_steps - hop)
        counted += list(ref.frames[keep:])
    assert sorted(counted) == list(range(len(f.lane_x)))


def test_a_segment_length_off_the_chunk_grid_is_refused(feats):
    with pytest.raises(ValueError, match="segment_steps 10"):
        history_segments(feats[0], 8, 10)  # 10 - 8 is not a multiple of the hop, 4


def test_forward_history_needs_items_longest_first(feats):
    chains = sorted((r for r, _ in history_refs(feats[0], None)), key=lambda r: len(r.frames))
    short, long = chains[0], chains[-1]
    assert len(short.frames) < len(long.frames)
    with pytest.raises(ValueError, match="longest first"):
        _model("maam").forward_history(collate([short, long]), 8)


def _peak_kib() -> int:
    return int(re.search(r"VmHWM:\s+(\d+)", Path("/proc/self/status").read_text()).group(1))


@pytest.mark.skipif(not Path("/proc/self/clear_refs").exists(), reason="peak memory reset needs Linux /proc")
def test_evaluation_memory_does_not_grow_with_frames(tmp_path, monkeypatch):
    monkeypatch.setattr(evaluate, "EVAL_ROWS_PER_STEP", 256)  # 16 items a batch: both runs fill whole batches
    model = _model("maam")
    growth_mib = {}
    for n in (1, 1, 8):  # 8 times the frames (the first run once more: it allocates what any run needs once)
        data = write_fixture_dataset(tmp_path / str(n), n_per_lane=n)
        # in memory, so that only the evaluation's own memory counts
        [f] = [f for f in load_split(data, "train", FeatureConfig(), progress=False, mapped=False)
               if f.intersection_id == "x4a"]
        Path("/proc/self/clear_refs").write_text("5")  # the peak resident memory starts over from the current
        before = _peak_kib()
        [pred] = predict(model, [f], history_steps=8, progress=False)
        outputs = pred.goal_prob.nbytes + pred.lane_prob.nbytes
        growth_mib[n] = (_peak_kib() - before - outputs // 1024) / 1024
    # the per-chunk evaluation took some 300 MiB at n = 8 (batches of 1,024 chunks of 8 steps of 12 lanes)
    assert growth_mib[8] < growth_mib[1] + 2 and growth_mib[8] < 16, growth_mib


@pytest.mark.parametrize("name,changes", [("maam", {}), ("maam", {"unmapped_lane": True}), ("goal-only", {}),
                                          ("mlp", {})])
def test_a_batch_in_parts_gives_the_whole_batch_loss_and_gradients(feats, monkeypatch, name, changes):
    config = resolve(name, None)
    config = replace(config, model=replace(config.model, **changes))
    rows = training_windows(feats, 8, 4)
    batch = collate([window_ref(feats, r, 8, k % 5) for k, r in enumerate(rows[::3])])
    batch = drop_driven_lane(batch, np.arange(batch.size) % 3 == 0)
    assert len(split_items(batch, 64)) > 2
    grads = []
    for rows_per_part in (0, 64):  # 0: the batch whole, intent_loss as before; 64: parts of 4 items of 16 lanes
        model = _model(name, **changes).train()
        if rows_per_part:
            monkeypatch.setattr(train, "TRAIN_ROWS_PER_PART", rows_per_part)
            loss, parts = train.backward_in_parts(model, batch, config)
        else:
            whole, parts = train.intent_loss(model(batch), batch, config)
            whole.backward()
            loss = whole.item()
        grads.append(({k: p.grad.clone() for k, p in model.named_parameters() if p.grad is not None}, loss, parts))
    (whole_grads, whole_loss, whole_parts), (part_grads, part_loss, part_parts) = grads
    assert part_loss == pytest.approx(whole_loss, rel=1e-6)
    assert part_parts == pytest.approx(whole_parts, rel=1e-6)
    assert whole_grads.keys() == part_grads.keys()
    for k, g in whole_grads.items():
        torch.testing.assert_close(part_grads[k], g, rtol=1e-4, atol=1e-6, msg=k)
