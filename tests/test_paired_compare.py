"""intent compare: two recipes' seeds scored on the same frames, each recipe's recall and B - A with paired
intervals from resampling whole trajectories (hand-made outcomes with known answers, then the command)."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
import torch

from intent.checkpoint import save_checkpoint
from intent.cli import main
from intent.config import resolve, with_train
from intent.features import FeatureConfig
from intent.model import build_model
from intent.studies.paired import RunFrames, paired_comparison
from netgen.errors import InputError
from tests.intent_fixtures import write_fixture_dataset

# Four trajectories of 10 frames: 4 frames 3-5 s before the entry (outside the approach window),
# 3 before the entry within it, 3 inside the junction.
TRAJ = np.repeat(np.arange(4), 10)
TIME_S = np.tile([5.0, 4.5, 4.0, 3.5, 2.0, 1.0, 0.5, -0.5, -1.0, -1.5], 4)
DIST_M = np.tile([50.0, 45, 40, 35, 20, 10, 5, -5, -10, -15], 4)


def _run(hits: np.ndarray) -> RunFrames:
    return RunFrames(np.asarray(hits, dtype=bool), TRAJ, TIME_S, DIST_M)


def test_each_recipe_is_its_seeds_mean_and_b_minus_a_is_paired():
    a_hits = np.zeros(40, dtype=bool)
    a_hits[TRAJ < 2] = True  # A is right on trajectories 0 and 1 only
    b_hits = a_hits.copy()
    b_hits[(TRAJ == 2) & (DIST_M <= 0)] = True  # B is right there too, and inside trajectory 2
    r = paired_comparison([_run(a_hits), _run(a_hits)], [_run(b_hits), _run(np.ones(40, dtype=bool))])
    approach, inside = r["approach"], r["inside"]
    assert (approach["frames"], approach["trajectories"], inside["frames"]) == (24, 4, 12)
    assert approach["a"] == pytest.approx(0.5) and approach["a_seeds"] == [0.5, 0.5]
    assert approach["b_seeds"] == [pytest.approx(15 / 24), 1.0]
    assert approach["b"] == pytest.approx((15 / 24 + 1.0) / 2)
    assert inside["b_minus_a"] == pytest.approx((0.75 + 1.0) / 2 - 0.5)
    lo, hi = approach["b_minus_a_ci95"]
    # B is right wherever A is: no resampling favours A (one of only trajectories 0 and 1, 1 in 16, ties)
    assert 0.0 == lo < approach["b_minus_a"] < hi


def test_a_recipe_against_itself_differs_by_exactly_zero():
    hits = np.random.default_rng(1).random(40) < 0.7
    r = paired_comparison([_run(hits)], [_run(hits)])
    assert r["approach"]["b_minus_a_ci95"] == [0.0, 0.0] and r["inside"]["b_minus_a"] == 0.0
    assert r["approach"]["a_ci95"][0] < r["approach"]["a"] < r["approach"]["a_ci95"][1]


def test_the_share_of_unreachable_top_exits_counts_frames_on_a_lane_before_the_entry_only():
    on_a_lane = TRAJ != 3  # trajectory 3 is on no lane of the junction
    off_a = np.zeros(40, dtype=bool)
    off_a[(TRAJ == 0)] = True  # A's top exit is one the lane cannot reach on all of trajectory 0
    a = RunFrames(np.ones(40, dtype=bool), TRAJ, TIME_S, DIST_M, off_a, on_a_lane)
    b = RunFrames(np.ones(40, dtype=bool), TRAJ, TIME_S, DIST_M, np.zeros(40, dtype=bool), on_a_lane)
    u = paired_comparison([a], [b])["top1_unreachable_before_entry"]
    assert (u["frames"], u["trajectories"]) == (9, 3)  # 3 frames within 3 s before the entry, 3 trajectories
    assert u["a"] == pytest.approx(1 / 3) and u["b"] == 0.0 and u["b_minus_a"] == pytest.approx(-1 / 3)
    assert "top1_unreachable_before_entry" not in paired_comparison([_run(np.ones(40))], [_run(np.ones(40))])


def test_runs_over_different_frames_are_refused():
    other = RunFrames(np.ones(30, dtype=bool), TRAJ[:30], TIME_S[:30], DIST_M[:30])
    with pytest.raises(InputError, match="same frames"):
        paired_comparison([_run(np.ones(40, dtype=bool))], [other])


def _checkpoint(path, features: FeatureConfig, seed: int):
    config = replace(with_train(resolve("maam", None), window_steps=4, threads=1), features=features)
    torch.manual_seed(seed)
    save_checkpoint(path, build_model(config.model, features),
                    config, epoch=1)
    return path


@pytest.mark.usefixtures("one_torch_thread")
def test_intent_compare_scores_runs_of_two_feature_sets_on_one_split(tmp_path, capsys):
    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1)
    a = [_checkpoint(tmp_path / f"a{s}.pt", FeatureConfig(), s) for s in (0, 1)]
    b = [_checkpoint(tmp_path / "b0.pt", FeatureConfig(reachability=True), 0)]
    out = tmp_path / "ab.json"
    assert main(["compare", "--data", str(data), "--split", "test", "--a", *map(str, a), "--b", *map(str, b),
                 "--json", str(out), "--no-progress"]) == 0
    r = json.loads(out.read_text())
    assert r["seeds_a"] == 2 and r["seeds_b"] == 1 and r["approach"]["frames"] > 0
    assert r["approach"]["a"] == pytest.approx(np.mean(r["approach"]["a_seeds"]))
    assert r["top1_unreachable_before_entry"]["frames"] > 0
    assert "B-A" in capsys.readouterr().out
    # two datasets pooled: a second copy of the set doubles the frames and the trajectories, not the recall
    twin = write_fixture_dataset(tmp_path / "twin", n_per_lane=1)
    pooled = tmp_path / "pooled.json"
    assert main(["compare", "--data", str(data), "--data", str(twin), "--split", "test", "--a", *map(str, a),
                 "--b", *map(str, b), "--json", str(pooled), "--no-progress"]) == 0
    p = json.loads(pooled.read_text())
    assert p["approach"]["frames"] == 2 * r["approach"]["frames"]
    assert p["approach"]["trajectories"] == 2 * r["approach"]["trajectories"]
    assert p["approach"]["a"] == pytest.approx(r["approach"]["a"])
    # the JSON never replaces what the comparison reads
    assert main(["compare", "--data", str(data), "--split", "test", "--a", str(a[0]), "--b", str(b[0]),
                 "--json", str(a[1])]) == 2
    assert "a1.pt" in capsys.readouterr().err
