"""Perception noise on training windows (intent.augment): features recomputed from noisy tracks."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from intent.augment import add_perception_noise, load_tracks
from intent.batch import collate, training_windows, window_ref
from intent.data import load_split
from intent.features import GOAL_FEATURES, FeatureConfig
from intent_fixtures import write_fixture_dataset

STEPS = 6
X, Y, DX = GOAL_FEATURES.index("x_m"), GOAL_FEATURES.index("y_m"), GOAL_FEATURES.index("dx_mps")


@pytest.fixture(scope="module", params=[1, 3], ids=["rate-span-1", "rate-span-3"])
def windows(request, tmp_path_factory):
    """Windows from every fixture junction, at phase 0 and 1: some start on the trajectory's first frame."""
    data = write_fixture_dataset(tmp_path_factory.mktemp("augment"), n_per_lane=1)
    feats = load_split(data, "all", FeatureConfig(rate_span_steps=request.param), progress=False)
    rows = training_windows(feats, STEPS, 3)
    refs = [window_ref(feats, r, STEPS, phase) for r in rows[::7] for phase in (0, 1)]
    return refs, load_tracks(data, feats)


def _noisy(refs, tracks, noisy, position_sigma_m, heading_sigma_deg, seed=0):
    return add_perception_noise(collate(refs), refs, noisy, tracks, np.random.default_rng(seed),
                                max_position_sigma_m=position_sigma_m, max_heading_sigma_deg=heading_sigma_deg)


def test_noise_of_sigma_zero_gives_the_recorded_features_back(windows):
    refs, tracks = windows
    assert any(r.frames[0] == r.feats.traj_start[r.traj] for r in refs)  # a window without a previous frame
    assert len({r.feats.intersection_id for r in refs}) > 1
    clean = collate(refs)
    again = _noisy(refs, tracks, np.ones(len(refs), bool), 0.0, 0.0)
    torch.testing.assert_close(again.lane_x, clean.lane_x, rtol=0, atol=1e-4)
    torch.testing.assert_close(again.goal_x, clean.goal_x, rtol=0, atol=1e-4)


def test_noise_moves_only_the_drawn_windows_one_draw_per_point(windows):
    refs, tracks = windows
    noisy = np.arange(len(refs)) % 2 == 0
    clean, out = collate(refs), _noisy(refs, tracks, noisy, 0.5, 4.0)
    assert torch.equal(out.lane_x[~noisy], clean.lane_x[~noisy]) and torch.equal(out.goal_x[~noisy], clean.goal_x[~noisy])
    for name in ("lane_valid", "goal_valid", "time_valid", "goal_label", "lane_label"):
        assert torch.equal(getattr(out, name), getattr(clean, name))
    for i in np.flatnonzero(noisy):
        k, g = int(clean.time_valid[i].sum()), int(clean.goal_valid[i].sum())
        shift = out.goal_x[i, :k, :g, X:Y + 1] - clean.goal_x[i, :k, :g, X:Y + 1]  # [k, G, 2]
        norm = shift.norm(dim=-1)  # one position error per frame, seen rotated by every goal frame
        assert norm.max() > 0
        torch.testing.assert_close(norm, norm[:, :1].expand_as(norm), rtol=0, atol=1e-3)
        # a step's change is taken from the noisy point `span` steps earlier, the one the window holds
        span = refs[i].feats.rate_span_steps
        ts = tracks[refs[i].feats.intersection_id].timestamp_s[refs[i].frames]
        dt = torch.tensor((ts[span:k] - ts[:k - span])[:, None], dtype=torch.float32)
        change = (out.goal_x[i, span:k, :g, X] - out.goal_x[i, :k - span, :g, X]) / dt
        torch.testing.assert_close(out.goal_x[i, span:k, :g, DX], change, rtol=1e-4, atol=1e-3)


def test_the_same_seed_gives_the_same_noise(windows):
    refs, tracks = windows
    noisy = np.ones(len(refs), bool)
    a, b = _noisy(refs, tracks, noisy, 0.5, 4.0, seed=3), _noisy(refs, tracks, noisy, 0.5, 4.0, seed=3)
    c = _noisy(refs, tracks, noisy, 0.5, 4.0, seed=4)
    assert torch.equal(a.lane_x, b.lane_x) and not torch.equal(a.lane_x, c.lane_x)
