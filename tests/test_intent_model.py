"""The model: padding invariance, permutation equivariance, any number of goals, overfitting one batch,
the goal readouts."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from intent.batch import Batch, SequenceRef, collate, drop_driven_lane, history_refs, training_windows, window_ref
from intent.baselines import KNNBaseline
from intent.config import resolve
from intent.data import load_split
from intent.evaluate import predict
from intent.features import FeatureConfig
from intent.model import Output, build_model, goal_log_probs
from intent.model_config import VARIANTS, ModelConfig
from intent.train import intent_loss
from intent_fixtures import make_junction, trajectory_columns, write_fixture_dataset
from simgen.dataset import Manifest, frames_table, write_manifest, write_shard

NEURAL = [n for n in VARIANTS if n != "knn"]


pytestmark = pytest.mark.usefixtures("one_torch_thread")


@pytest.fixture(scope="module")
def feats(tmp_path_factory):
    data = write_fixture_dataset(tmp_path_factory.mktemp("intent_model"), n_per_lane=2)
    return load_split(data, "all", FeatureConfig(), progress=False)


def _by_id(feats, iid):
    return next(f for f in feats if f.intersection_id == iid)


def trajectory_refs(f):
    """Each whole trajectory at phase 0."""
    return [SequenceRef(f, tr, np.arange(f.traj_start[tr], f.traj_start[tr + 1], f.lag))
            for tr in range(f.n_trajectories)]


@pytest.mark.parametrize("history", [1, 4, 7])
def test_history_chunks_predict_every_frame_once_from_a_bounded_history(feats, history):
    f = _by_id(feats, "x4a")
    counted = []
    for ref, keep in history_refs(f, history):
        assert len(ref.frames) <= history and 0 <= keep < len(ref.frames)
        assert np.all(np.diff(ref.frames) == f.lag)  # one phase, one model step apart
        traj_first = f.traj_start[ref.traj]
        for k, frame in enumerate(ref.frames[keep:], start=keep):
            seen = k + 1  # steps of history the GRU ran before predicting this frame
            steps_since_start = (frame - traj_first) // f.lag + 1
            assert seen <= min(steps_since_start, history)
            assert seen > history - max(1, history // 2) or seen == steps_since_start
            counted.append(frame)
    assert sorted(counted) == list(range(len(f.lane_x)))


@pytest.mark.parametrize("name", NEURAL)
def test_padding_changes_nothing(feats, name):
    torch.manual_seed(0)
    model = build_model(VARIANTS[name]).eval()
    small = trajectory_refs(_by_id(feats, "t3a"))[0]  # 6 lanes, 3 goals
    big = max(trajectory_refs(_by_id(feats, "x4a")), key=lambda r: len(r.frames))  # 12 lanes, 4 goals, longer
    with torch.no_grad():
        alone = model(collate([small]))
        padded = model(collate([small, big]))
    t, n_g, n_l = len(small.frames), 3, 6
    assert padded.goal_logp.shape[1] > t
    torch.testing.assert_close(padded.goal_logp[0, :t, :n_g], alone.goal_logp[0], rtol=1e-5, atol=1e-5)
    assert torch.all(padded.goal_logp[0, :, n_g:] == float("-inf"))
    if alone.lane_logp is not None:
        torch.testing.assert_close(padded.lane_logp[0, :t, :n_l], alone.lane_logp[0], rtol=1e-5, atol=1e-5)
        assert torch.all(padded.lane_logp[0, :, n_l:].exp() == 0)


@pytest.mark.parametrize("name", ["mlp", "knn"])
def test_a_model_without_history_predicts_each_frame_as_alone(feats, name):
    torch.manual_seed(0)
    config = resolve(name, None).model
    model = KNNBaseline.fit(config, feats, seed=0) if name == "knn" else build_model(config)
    f = _by_id(feats, "t3a")
    [pred] = predict(model, [f], history_steps=8, progress=False)
    frames = np.arange(0, len(f.lane_x), 7)
    batch = collate([SequenceRef(f, int(np.searchsorted(f.traj_start, k, "right") - 1), np.array([k]))
                     for k in frames])
    with torch.no_grad():
        alone = model.eval()(batch)
        goal_p = goal_log_probs(alone, batch, config.goal_readout)[:, 0].exp().numpy()
    np.testing.assert_allclose(pred.goal_prob[frames], goal_p, rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(pred.lane_prob[frames], alone.lane_logp[:, 0].exp().numpy(), rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("name", ["maam", "lane-only", "gl-l"])
def test_permuting_lanes_and_goals_permutes_outputs(feats, name):
    torch.manual_seed(0)
    model = build_model(VARIANTS[name]).eval()
    batch = collate(trajectory_refs(_by_id(feats, "x4a"))[:3])
    lane_perm = torch.randperm(batch.lane_x.shape[2], generator=torch.Generator().manual_seed(1))
    goal_perm = torch.tensor([2, 0, 3, 1])
    inverse_goal = torch.argsort(goal_perm)  # new slot of each old goal
    permuted = Batch(
        lane_x=batch.lane_x[:, :, lane_perm], goal_x=batch.goal_x[:, :, goal_perm],
        lane_valid=batch.lane_valid[:, lane_perm], goal_valid=batch.goal_valid[:, goal_perm],
        lane_goal_index=inverse_goal[batch.lane_goal_index[:, lane_perm]], time_valid=batch.time_valid,
        goal_label=inverse_goal[batch.goal_label], lane_label=batch.lane_label,
        lane_unmapped=batch.lane_unmapped, before_entry=batch.before_entry)
    with torch.no_grad():
        a, b = model(batch), model(permuted)
    torch.testing.assert_close(b.goal_logp, a.goal_logp[:, :, goal_perm], rtol=1e-5, atol=1e-5)
    torch.testing.assert_close(b.lane_logp, a.lane_logp[:, :, lane_perm], rtol=1e-5, atol=1e-5)


def test_two_and_nine_goals_through_the_same_weights(tmp_path):
    torch.manual_seed(0)
    model = build_model(VARIANTS["maam"]).eval()
    manifest = Manifest(generator="test", generator_version="1", config={}, seed=0, step_length_s=0.1)
    rng = np.random.default_rng(0)
    for iid, angles in (("two", [0.0, np.pi]), ("nine", list(np.linspace(0, 2 * np.pi, 10)[:-1]))):
        j = make_junction(iid, angles)
        some_lanes = dataclasses.replace(j, lanes=j.lanes[:3])  # a few trajectories suffice
        write_shard(tmp_path, j, frames_table(trajectory_columns(some_lanes, rng, 1, 0.1)))
        manifest.intersections[iid] = {"split": "all"}
    write_manifest(tmp_path, manifest)
    for f in load_split(tmp_path, "all", FeatureConfig(), progress=False):
        with torch.no_grad():
            out = model(collate(trajectory_refs(f)))
        n_goals = {"two": 2, "nine": 9}[f.intersection_id]
        assert out.goal_logp.shape[2] == n_goals and out.lane_logp.shape[2] == n_goals * (n_goals - 1)
        torch.testing.assert_close(out.goal_logp.exp().sum(-1), torch.ones(out.goal_logp.shape[:2]))
        torch.testing.assert_close(out.lane_logp.exp().sum(-1), torch.ones(out.lane_logp.shape[:2]))

def test_dropping_the_driven_lane_is_the_map_without_it(feats):
    """Training's missing-centerline draw: the dropped item scores as on a map that lacks its driven
    lane and has no lane label; the other items are untouched."""
    torch.manual_seed(0)
    model = build_model(VARIANTS["maam"]).eval()
    batch = collate(trajectory_refs(_by_id(feats, "x4a"))[:2])
    driven = int(batch.lane_label[0].max())
    dropped = drop_driven_lane(batch, np.array([True, False]))
    assert (dropped.lane_label[0] == -1).all() and torch.equal(dropped.lane_label[1], batch.lane_label[1])
    assert torch.equal(dropped.lane_unmapped[0], batch.lane_label[0] >= 0) and not dropped.lane_unmapped[1].any()
    assert dropped.lane_valid[0].sum() == batch.lane_valid[0].sum() - 1 and not dropped.lane_valid[0, driven]
    keep = [i for i in range(batch.lane_x.shape[2]) if i != driven]
    without = dataclasses.replace(  # item 0 alone, on its map without the driven lane
        batch, lane_x=batch.lane_x[:1, :, keep], lane_valid=batch.lane_valid[:1, keep],
        lane_goal_index=batch.lane_goal_index[:1, keep], goal_x=batch.goal_x[:1], goal_valid=batch.goal_valid[:1],
        time_valid=batch.time_valid[:1], goal_label=batch.goal_label[:1], lane_label=batch.lane_label[:1],
        lane_unmapped=batch.lane_unmapped[:1], before_entry=batch.before_entry[:1])
    with torch.no_grad():
        a, b, c = model(dropped), model(without), model(batch)
    t = int(batch.time_valid[0].sum())
    torch.testing.assert_close(a.goal_logp[0, :t], b.goal_logp[0, :t], rtol=1e-5, atol=1e-5)
    torch.testing.assert_close(a.lane_logp[0, :t, keep], b.lane_logp[0, :t], rtol=1e-5, atol=1e-5)
    assert torch.all(a.lane_logp[0, :, driven] == float("-inf"))
    torch.testing.assert_close(a.goal_logp[1], c.goal_logp[1])


def test_dropped_windows_learn_the_goal_from_the_entry_on():
    """Two exits, two frames (before and after the entry), goal 0. Dropped, the before-entry frame
    leaves the goal loss with drop_goal_from_entry; kept, and on undropped items, it counts."""
    goal_p = torch.tensor([[[0.5, 0.5], [0.8, 0.2]]])  # [B=1, T=2, G=2]
    out = Output(goal_logp=goal_p.log(), lane_logp=None)
    batch = Batch(lane_x=torch.zeros(1, 2, 2, 1), goal_x=torch.zeros(1, 2, 2, 1),
                  lane_valid=torch.ones(1, 2, dtype=torch.bool), goal_valid=torch.ones(1, 2, dtype=torch.bool),
                  lane_goal_index=torch.tensor([[0, 1]]), time_valid=torch.ones(1, 2, dtype=torch.bool),
                  goal_label=torch.zeros(1, dtype=torch.long), lane_label=torch.zeros(1, 2, dtype=torch.long),
                  lane_unmapped=torch.zeros(1, 2, dtype=torch.bool), before_entry=torch.tensor([[True, False]]))
    dropped = drop_driven_lane(batch, np.array([True]))
    w = 4.0  # the paper's positive weight
    both = -(w * np.log(0.5) + np.log(0.5) + w * np.log(0.8) + np.log(0.8)) / 4
    after = -(w * np.log(0.8) + np.log(0.8)) / 2
    for flag, item, expected in [(True, dropped, after), (False, dropped, both), (True, batch, both)]:
        config = resolve("goal-only", None)
        config = dataclasses.replace(config, train=dataclasses.replace(config.train, drop_goal_from_entry=flag))
        _, parts = intent_loss(out, item, config)
        assert parts["goal_loss"] == pytest.approx(expected, rel=1e-5), flag


@pytest.mark.parametrize("name", NEURAL)
def test_variants_give_finite_losses_and_gradients(feats, name):
    config = resolve(name, None)
    model = build_model(config.model)
    batch = collate([window_ref(feats, r, 10, 1) for r in training_windows(feats, 10, 5)[:16]])
    out = model(batch)
    assert (out.lane_logp is None) == (name == "goal-only")
    loss, parts = intent_loss(out, batch, config)
    loss.backward()
    assert torch.isfinite(loss)
    assert all(torch.isfinite(p.grad).all() for p in model.parameters() if p.grad is not None)
    if name == "stl":  # goal task only: the lane term is reported but not optimised
        assert abs(loss.item() - parts["goal_loss"]) < 1e-6


def test_overfit_one_batch(tmp_path):
    """Near the junction the trajectories are separable: one batch must be learnt to ~100%.

    One torch thread and an annealed learning rate make the result the same on any machine and under
    any load (it ends at 1.0 over torch seeds 0-5; an untrained model scores 0.25 and 0.06)."""
    data = write_fixture_dataset(tmp_path, n_per_lane=1, start_before_entry_m=3.0, end_after_exit_m=3.0, seed=3)
    feats = load_split(data, "train", FeatureConfig(), progress=False)
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # the sums' order, and so the rounding, depends on the thread count
    try:
        torch.manual_seed(0)
        config = resolve("maam", None)
        model = build_model(config.model)
        rows = training_windows(feats, 8, 8)
        batch = collate([window_ref(feats, r, 8, 0) for r in rows[:32]])
        steps = 120
        opt = torch.optim.Adam(model.parameters(), lr=3e-3)
        # at a constant rate the accuracy swings by a few percent from step to step; annealed it settles
        schedule = torch.optim.lr_scheduler.CosineAnnealingLR(opt, steps)
        for _ in range(steps):
            loss, _ = intent_loss(model(batch), batch, config)
            opt.zero_grad()
            loss.backward()
            opt.step()
            schedule.step()
        model.eval()
        with torch.no_grad():
            out = model(batch)
    finally:
        torch.set_num_threads(threads)
    real = batch.time_valid.clone()
    # A window's first steps carry little history: lanes that share their entrance look alike there.
    real[:, :3] = False
    goal_acc = (out.goal_logp.argmax(-1) == batch.goal_label[:, None])[real].float().mean().item()
    lane_acc = (out.lane_logp.argmax(-1) == batch.lane_label)[real].float().mean().item()
    assert goal_acc > 0.97 and lane_acc > 0.97, (goal_acc, lane_acc)


def _two_exit_batch() -> Batch:
    """Two exits of three slots (the third is padding); lanes 0 and 1 lead to exit 0, lane 2 to exit 1,
    lane 3 is padding. One item, one step; only the map's structure matters to a readout."""
    return Batch(lane_x=torch.zeros(1, 1, 4, 1), goal_x=torch.zeros(1, 1, 3, 1),
                 lane_valid=torch.tensor([[True, True, True, False]]), goal_valid=torch.tensor([[True, True, False]]),
                 lane_goal_index=torch.tensor([[0, 0, 1, 0]]), time_valid=torch.ones(1, 1, dtype=torch.bool),
                 goal_label=torch.zeros(1, dtype=torch.long), lane_label=torch.zeros(1, 1, dtype=torch.long),
                 lane_unmapped=torch.zeros(1, 1, dtype=torch.bool), before_entry=torch.zeros(1, 1, dtype=torch.bool))


def test_goal_readouts_of_a_hand_built_junction():
    alpha = torch.tensor([[[0.2, 0.3, 0.5, 0.0]]])  # [B=1, T=1, L=4]
    beta = torch.tensor([[[0.9, 0.1, 0.0]]])  # [B, T, G=3]
    out = Output(goal_logp=beta.log(), lane_logp=alpha.log())
    batch = _two_exit_batch()
    p = {r: goal_log_probs(out, batch, r).exp()[0, 0] for r in ("goal", "lanes", "both")}
    assert torch.allclose(p["goal"], beta[0, 0])
    assert torch.allclose(p["lanes"], torch.tensor([0.5, 0.5, 0.0]))
    # sqrt(0.9 * 0.5) : sqrt(0.1 * 0.5) = 3 : 1
    assert torch.allclose(p["both"], torch.tensor([0.75, 0.25, 0.0]))


def test_the_unmapped_slot_hands_its_mass_to_the_goal_attention():
    # the same junction, with half of alpha on the unmapped slot
    alpha = torch.tensor([[[0.1, 0.1, 0.3, 0.0]]])
    beta = torch.tensor([[[0.9, 0.1, 0.0]]])
    out = Output(goal_logp=beta.log(), lane_logp=alpha.log(), unmapped_logp=torch.tensor([[0.5]]).log())
    batch = _two_exit_batch()
    # exit 0: 0.1 + 0.1 + 0.5 * 0.9; exit 1: 0.3 + 0.5 * 0.1
    assert torch.allclose(goal_log_probs(out, batch, "lanes").exp()[0, 0], torch.tensor([0.65, 0.35, 0.0]))
    everything_unmapped = Output(goal_logp=beta.log(), lane_logp=torch.zeros_like(alpha).log(),
                                 unmapped_logp=torch.zeros(1, 1))
    for readout in ("lanes", "both"):
        assert torch.allclose(goal_log_probs(everything_unmapped, batch, readout).exp(), beta)


def test_the_unmapped_slot_shares_the_lane_softmax_and_is_the_target_of_a_removed_lane(feats):
    torch.manual_seed(0)
    config = resolve("maam", None)
    config = dataclasses.replace(config, model=dataclasses.replace(config.model, unmapped_lane=True))
    model = build_model(config.model)
    batch = collate([window_ref(feats, r, 10, 1) for r in training_windows(feats, 10, 5)[:8]])
    out = model(batch)
    total = out.lane_logp.exp().sum(-1) + out.unmapped_logp.exp()  # [B, T]
    torch.testing.assert_close(total, torch.ones_like(total))
    dropped = drop_driven_lane(batch, np.ones(batch.size, dtype=bool))
    out = model(dropped)
    loss, parts = intent_loss(out, dropped, config)
    real = dropped.time_valid & dropped.lane_unmapped
    assert real.any()
    assert parts["lane_loss"] == pytest.approx(-out.unmapped_logp[real].mean().item(), rel=1e-6)
    loss.backward()
    assert model.unmapped_logit.grad is not None and model.unmapped_logit.grad.item() < 0  # pulled up
    with pytest.raises(ValueError, match="unmapped_lane needs a lane branch"):
        dataclasses.replace(VARIANTS["goal-only"], unmapped_lane=True)


def test_a_goal_readout_from_lanes_needs_a_lane_branch():
    with pytest.raises(ValueError, match="needs a lane branch"):
        dataclasses.replace(VARIANTS["goal-only"], goal_readout="lanes")
    with pytest.raises(ValueError, match="choose from goal, lanes, both"):
        ModelConfig(goal_readout="lane")


def test_the_lateral_squash_keeps_offsets_within_a_lane_beside_far_lanes():
    # d of the vehicle's own lane (tenths of a metre) beside lanes 25 m away, as in a junction's standardisation
    d = torch.tensor([-25.0, -0.2, 0.0, 0.2, 25.0])
    x = torch.zeros(5, 7)
    x[:, 0], x[:, 1], x[:, 5] = 7.0, d, d  # s, d, dd
    raw = build_model(ModelConfig()).lane_encoder
    squashed = build_model(ModelConfig(lane_lateral_log_m=0.5)).lane_encoder
    assert torch.equal(raw.transform(x), x)  # off: the paper's raw features
    y = squashed.transform(x)
    expected = torch.sign(d) * torch.log1p(d.abs() / 0.5)
    torch.testing.assert_close(y[:, 1], expected)
    torch.testing.assert_close(y[:, 5], expected)
    torch.testing.assert_close(y[:, [0, 2, 3, 4, 6]], x[:, [0, 2, 3, 4, 6]])  # only d and its rate
    # after standardising over all five, 0.2 m either side of the lane centre is ten times further apart
    gap = [(v[3, 1] - v[1, 1]) / v[:, 1].std() for v in (x, y)]
    assert gap[1] > 10 * gap[0]
    with pytest.raises(ValueError, match="lane_lateral_log_m must be a finite number >= 0"):
        ModelConfig(lane_lateral_log_m=-1.0)
