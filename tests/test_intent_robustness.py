"""`intent robust`: the pure variant transformations with known answers, and the command end to end."""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest
import torch

from intent.cli import main
from intent.features import FeatureConfig, model_lag
from intent.perception_noise import add_noise
from intent.studies.robustness import (NoiseSpec, drop_frames, interpolate_angle, perturb_frames, resample_frames,
                               resample_index, write_variant, _missing_lane_transform)
from intent_fixtures import write_fixture_dataset
from netgen.geometry import wrap_angle
from simgen.dataset import read_frames, read_manifest, read_map, sorted_columns

FAST = ["--epochs", "2", "--batch-size", "32", "--window-steps", "8", "--window-stride-steps", "8",
        "--max-windows-per-epoch", "96", "--val-max-trajectories", "12", "--threads", "1", "--no-progress"]


def _two_tracks_25hz() -> tuple[dict, np.ndarray]:
    """Two straight constant-velocity tracks at 25 Hz: 2.00 s from t=100.00, 1.00 s from t=7.02 (off the 0.1 s grid)."""
    t = np.concatenate([100.0 + 0.04 * np.arange(51), 7.02 + 0.04 * np.arange(26)])
    first = np.arange(77) < 51
    rel = np.where(first, t - 100.0, t - 7.02)
    cols = {"timestamp_s": t, "x_m": np.where(first, 1.0 + 5.0 * rel, -3.0 * rel),
            "y_m": np.where(first, 2.0, 4.0 * rel), "heading_rad": np.where(first, 0.0, np.arctan2(4.0, -3.0)),
            "frame": np.concatenate([np.arange(51), np.arange(26)]),
            "trajectory_id": np.array(["a"] * 51 + ["b"] * 26, dtype=object),
            "goal_id": np.array(["g1"] * 51 + ["g2"] * 26, dtype=object),
            "time_to_entry_s": np.where(first, 1.0 - rel, 0.5 - rel)}
    return cols, np.array([0, 51, 77])


def test_resample_constant_velocity_25hz_to_10hz_exactly():
    cols, start = _two_tracks_25hz()
    out, new_start = resample_frames(cols, start, 0.1)
    # 2.0 s -> 21 samples (the end lies on the grid), 1.0 s -> 11; on each track's own clock
    np.testing.assert_array_equal(new_start, [0, 21, 32])
    k_a, k_b = np.arange(21), np.arange(11)
    np.testing.assert_allclose(out["timestamp_s"], np.concatenate([100.0 + 0.1 * k_a, 7.02 + 0.1 * k_b]), atol=1e-12)
    np.testing.assert_allclose(out["x_m"], np.concatenate([1.0 + 0.5 * k_a, -0.3 * k_b]), atol=1e-9)
    np.testing.assert_allclose(out["y_m"], np.concatenate([np.full(21, 2.0), 0.4 * k_b]), atol=1e-9)
    np.testing.assert_allclose(out["time_to_entry_s"], np.concatenate([1.0 - 0.1 * k_a, 0.5 - 0.1 * k_b]), atol=1e-9)
    np.testing.assert_allclose(out["heading_rad"], np.repeat([0.0, np.arctan2(4.0, -3.0)], [21, 11]), atol=1e-12)
    np.testing.assert_array_equal(out["frame"], np.concatenate([k_a, k_b]))
    assert list(out["trajectory_id"]) == ["a"] * 21 + ["b"] * 11 and list(out["goal_id"]) == ["g1"] * 21 + ["g2"] * 11


def test_resample_weights_and_single_frame_track():
    # 0.1 s lies 2.5 frames into a 25 Hz track: every other sample is exactly halfway between two frames
    ts, new_start, left, weight = resample_index(np.array([0.0, 0.04, 0.08, 0.12, 5.0]), np.array([0, 4, 5]), 0.1)
    np.testing.assert_allclose(ts, [0.0, 0.1, 5.0])
    np.testing.assert_array_equal(new_start, [0, 2, 3])
    np.testing.assert_array_equal(left, [0, 2, 4])
    np.testing.assert_allclose(weight, [0.0, 0.5, 0.0], atol=1e-9)


def test_heading_interpolates_across_pi():
    across = np.array([np.pi - 0.1, -np.pi + 0.1])  # 0.2 rad apart the short way, not 6.08 the long way
    np.testing.assert_allclose(interpolate_angle(across, np.array([0]), np.array([0.5])), [-np.pi], atol=1e-12)
    np.testing.assert_allclose(interpolate_angle(across, np.array([0]), np.array([0.25])), [np.pi - 0.05], atol=1e-12)
    # a constant left turn through +-pi at 25 Hz, resampled to 10 Hz: the heading stays on the turn
    t = 0.04 * np.arange(76)
    omega = 0.5
    heading = wrap_angle(2.8 + omega * t)
    cols = {"timestamp_s": t, "heading_rad": heading, "heading_true_rad": heading}
    out, _ = resample_frames(cols, np.array([0, 76]), 0.1)
    expected = wrap_angle(2.8 + omega * 0.1 * np.arange(31))
    assert np.all(np.abs(wrap_angle(out["heading_rad"] - expected)) < 1e-9)
    naive = np.interp(0.1 * np.arange(31), t, cols["heading_rad"])  # the straight-line blend this must not be
    assert np.max(np.abs(wrap_angle(naive - expected))) > 1.0


def test_noise_sigma_zero_is_identity_and_drops_about_the_fraction():
    rng = np.random.default_rng(0)
    n_traj, per = 200, 100
    start = np.arange(0, n_traj * per + 1, per)
    xy = rng.uniform(-50, 50, size=(n_traj * per, 2))
    heading = rng.uniform(-np.pi, np.pi, size=n_traj * per)
    same_xy, same_h = add_noise(xy, heading, np.random.default_rng(1), position_sigma_m=0.0, heading_sigma_rad=0.0)
    np.testing.assert_allclose(same_xy, xy, atol=0)
    assert np.all(np.abs(wrap_angle(same_h - heading)) < 1e-12)
    assert drop_frames(start, 0.0, np.random.default_rng(1)).all()
    keep = drop_frames(start, 0.05, np.random.default_rng(2))
    assert keep[start[:-1]].all() and keep[start[1:] - 1].all()  # the ends stay
    assert 0.04 < 1.0 - keep.mean() < 0.06  # 20,000 frames: the binomial spread is +-0.0015
    noisy_xy, noisy_h = add_noise(xy, heading, np.random.default_rng(3), position_sigma_m=0.3,
                                  heading_sigma_rad=np.radians(2.0))
    assert abs(np.std(noisy_xy - xy) - 0.3) < 0.01
    assert abs(np.std(wrap_angle(noisy_h - heading)) - np.radians(2)) < 0.001


def test_perturb_frames_keeps_labels_truth_and_offsets():
    cols, start = _two_tracks_25hz()
    cols = {**cols, "x_true_m": cols["x_m"].copy()}
    out, new_start = perturb_frames(cols, start, np.random.default_rng(5), NoiseSpec(drop_prob=0.3))
    again, _ = perturb_frames(cols, start, np.random.default_rng(5), NoiseSpec(drop_prob=0.3))
    np.testing.assert_array_equal(out["x_m"], again["x_m"])  # seeded: the same noise
    n = new_start[-1]
    assert new_start[0] == 0 and n == len(out["x_m"]) and n < 77
    assert list(out["trajectory_id"][:new_start[1]]) == ["a"] * new_start[1]
    assert set(out["goal_id"][new_start[1]:]) == {"g2"}
    source_row = np.concatenate([out["frame"][:new_start[1]], 51 + out["frame"][new_start[1]:]])  # frame keeps counting
    np.testing.assert_array_equal(out["x_true_m"], cols["x_true_m"][source_row])
    assert np.all(np.diff(out["timestamp_s"][:new_start[1]]) > 0)


@pytest.fixture(scope="module")
def data(tmp_path_factory) -> Path:
    return write_fixture_dataset(tmp_path_factory.mktemp("robust_data"), n_per_lane=2, step_s=0.04)


def test_missing_lane_variant_holds_each_trajectory_once_without_its_lane(data, tmp_path):
    ids = read_manifest(data).ids_in("all")
    manifest = write_variant(data, tmp_path / "ml", "missing-lane", ids, _missing_lane_transform,
                             step_length_s=0.04, params={})
    seen: list[str] = []
    for did, info in manifest.intersections.items():
        source = read_map(data, info["derived_from"])
        derived = read_map(tmp_path / "ml", did)
        dropped = info["dropped_lane_id"]
        assert {v.lane_id for v in source.lanes} - {v.lane_id for v in derived.lanes} == {dropped}
        assert len(derived.lanes) == len(source.lanes) - 1 and len(derived.goals) == len(source.goals)
        cols, start = sorted_columns(read_frames(tmp_path / "ml", did))
        assert set(cols["lane_label_id"]) == {dropped} and set(cols["intersection_id"]) == {did}
        assert info["split"] == read_manifest(data).intersections[info["derived_from"]]["split"]
        seen += list(cols["trajectory_id"][start[:-1]])
    every = [tid for iid in ids for tid in np.unique(read_frames(data, iid).column("trajectory_id").to_numpy())]
    assert sorted(seen) == sorted(every) and len(set(seen)) == len(seen)


def test_10hz_variant_manifest_sets_the_lag(data, tmp_path, monkeypatch):
    from intent.data import load_split
    from intent.studies.robustness import _resample_transform

    manifest = write_variant(data, tmp_path / "10", "10hz", ["y3t"], _resample_transform, step_length_s=0.1,
                             params={})
    assert read_manifest(tmp_path / "10").step_length_s == 0.1
    monkeypatch.setenv("INTENT_CACHE_DIR", str(tmp_path / "cache"))
    feats = load_split(tmp_path / "10", "test", FeatureConfig(), progress=False)
    assert feats[0].lag == model_lag(0.1, FeatureConfig()) != model_lag(0.04, FeatureConfig())
    t = read_frames(tmp_path / "10", "y3t").column("timestamp_s").to_numpy()
    assert manifest.intersections["y3t"]["frames"] == len(t) < 0.45 * read_manifest(data).intersections["y3t"]["frames"]


@pytest.fixture(scope="module")
def checkpoint(data, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("robust_runs") / "maam"
    assert main(["train", "--data", str(data), "--out", str(out), *FAST]) == 0
    return out / "best.pt"


def test_robust_end_to_end(data, checkpoint, tmp_path, monkeypatch, capsys):
    user_cache = tmp_path / "user_cache"
    monkeypatch.setenv("INTENT_CACHE_DIR", str(user_cache))
    js = tmp_path / "robust.json"
    threads = torch.get_num_threads()
    try:
        assert main(["robust", "--data", str(data), "--split", "unseen", "--checkpoint", str(checkpoint),
                     "--json", str(js), "--seed", "3", "--threads", "2", "--no-progress"]) == 0
        assert torch.get_num_threads() == 2  # not the run's 1
    finally:
        torch.set_num_threads(threads)
    out = capsys.readouterr().out
    assert all(v in out for v in ("clean", "10hz", "noise", "missing-lane"))
    r = json.loads(js.read_text())
    assert list(r) == ["clean", "10hz", "noise", "missing-lane"]
    clean, hz, noisy, ml = (r[v] for v in r)
    assert all(x["trajectories"] == clean["trajectories"] == 12 for x in (hz, noisy, ml))
    assert 0.35 * clean["frames"] < hz["frames"] < 0.45 * clean["frames"]  # 10 of every 25 frames
    assert 0.9 * clean["frames"] < noisy["frames"] < clean["frames"]  # 5 % dropped
    assert ml["frames"] == clean["frames"] and ml["lane_recall"] is None and ml["frames_lane_labelled"] == 0
    assert ml["intersections"] == 6 and clean["lane_recall"] is not None  # y3t: 6 virtual lanes, each driven
    assert noisy["params"]["seed"] == 3 and noisy["params"]["position_sigma_m"] == 0.3
    assert all(0.0 <= x["goal_calibration"]["ece"] <= 1.0 and "median_s_before_entry" in x["goal_settled"] for x in r.values())
    # The features are per second and the lag follows the manifest, so 10 Hz should score like 25 Hz. Measured on
    # this tiny 2-epoch model, training seeds 0-2, goal recall ~0.64: |10hz - clean| <= 0.0084 at a 12.5 Hz model
    # rate over every frame, <= 0.0052 at 5 Hz over every frame, <= 0.0014 at 5 Hz in the 3 s window. 0.05 is six
    # times the largest: room for other seeds and torch builds, still far below a real loss (missing-lane: -0.13).
    assert abs(hz["goal_recall"] - clean["goal_recall"]) <= 0.05
    # Only the clean dataset's features went to the user's cache; the derived ones stayed in the temporary folder.
    assert os.environ["INTENT_CACHE_DIR"] == str(user_cache)
    assert [p.name.rsplit("-", 1)[0] for p in user_cache.iterdir()] == [data.name]


def test_robust_work_dir_and_variant_subset(data, checkpoint, tmp_path):
    def robust(work: Path) -> int:
        return main(["robust", "--data", str(data), "--checkpoint", str(checkpoint), "--work", str(work),
                     "--variants", "10hz", "--no-progress"])

    work = tmp_path / "work"
    assert robust(work) == 0
    assert read_manifest(work / "10hz").generator == "intent-robust" and (work / "cache").is_dir()
    assert robust(work) == 0  # a rerun replaces its own derived dataset
    (tmp_path / "other" / "10hz").mkdir(parents=True)
    (tmp_path / "other" / "10hz" / "mine.txt").write_text("keep")
    assert robust(tmp_path / "other") == 2  # a folder that is not ours is never deleted
    assert (tmp_path / "other" / "10hz" / "mine.txt").read_text() == "keep"


def test_robust_bad_input_one_line_exit_2(data, checkpoint, tmp_path, capsys):
    ckpt = str(checkpoint)
    cases = [
        (["--data", str(tmp_path / "nope"), "--checkpoint", ckpt], "no manifest.json"),
        (["--data", str(data), "--checkpoint", str(tmp_path / "none.pt")], "checkpoint missing"),
        (["--data", str(data), "--checkpoint", ckpt, "--split", "everything"], "unknown split 'everything'"),
        (["--data", str(data), "--checkpoint", ckpt, "--variants", "clean,fog"], "unknown variant 'fog'"),
        (["--data", str(data), "--checkpoint", ckpt, "--drop-prob", "1.5"], "--drop-prob must be in [0, 1)"),
    ]
    for args, message in cases:
        assert main(["robust", *args, "--no-progress"]) == 2
        err = capsys.readouterr().err
        assert message in err and len(err.strip().splitlines()) == 1, err


def test_missing_lane_groups_skip_what_has_no_lane_to_remove():
    from intent.studies.robustness import missing_lane_groups
    from intent_fixtures import make_junction

    t3 = make_junction("t3", [0.0, np.pi / 2, np.pi])
    lanes = [v.lane_id for v in t3.lanes]
    groups, skipped = missing_lane_groups(t3, np.array([lanes[2], None, "nope", lanes[2], lanes[0]], dtype=object))
    assert [(g[0], list(g[2])) for g in groups] == [("t3--nolane000", [4]), ("t3--nolane002", [0, 3])]
    assert skipped == {"no_lane_label": 1, "lane_not_in_map": 1}
    one = t3.without_lane(lanes[0]).without_lane(lanes[1]).without_lane(lanes[2]).without_lane(lanes[3])
    one = one.without_lane(lanes[4])  # a single lane left: dropping it would leave nothing to score
    assert missing_lane_groups(one, np.array([lanes[5]], dtype=object)) == ([], {"only_lane": 1})
