"""`simgen compare`: turn classes from lane geometry, per-trajectory weighted Wasserstein-1 distances,
deceleration from speed, and the command line, on a hand-built four-arm junction (no SUMO)."""

from __future__ import annotations

import argparse
import itertools
import json
from dataclasses import replace

import numpy as np
import pytest

from intent_fixtures import LANE_WIDTH_M, make_junction, trajectory_columns
from netgen.cli_util import run_cli
from netgen.errors import InputError
from netgen.geometry import resample_polyline
from netgen.intersection import Intersection, VirtualLane
from simgen.compare import (TURN_CLASSES, compare, dataset_samples, decel_mps2, lane_turn_rad, register,
                            turn_classes, wasserstein1)
from simgen.dataset import Manifest, frames_table, write_manifest, write_shard

SPEEDS_MPS = (6.0, 8.0, 10.0, 12.0)


def _with_uturn(junction: Intersection) -> Intersection:
    """The junction plus a u-turn from arm 0 back into arm 0: a half circle between its two lanes."""
    r = LANE_WIDTH_M / 2
    theta = np.linspace(np.pi / 2, 3 * np.pi / 2, 30)
    arc = np.stack([10.0 + r * np.cos(theta), r * np.sin(theta)], axis=1)  # (10, 1.75) heading -x to (10, -1.75)
    line = resample_polyline(np.concatenate([[[70.0, r]], arc, [[40.0, -r]]]), 1.0)
    lane = VirtualLane(lane_id="in0_0>out0_0", goal_id="out0", entrance_id="in0", from_lane_id="in0_0",
                       to_lane_id="out0_0", via_ids=(":u",), centerline_xy_m=line, entry_s_m=60.0,
                       exit_s_m=60.0 + np.pi * r)
    return replace(junction, lanes=(*junction.lanes, lane))


JUNCTION = _with_uturn(make_junction("x4", [0.0, np.pi / 2, np.pi, 3 * np.pi / 2]))


def _dataset(path, split: str, speed_shift_mps: float = 0.0, lateral_m: float = 0.0, step_s: float = 0.04):
    """A one-junction dataset: 4 trajectories per lane at SPEEDS_MPS (+ shift), `lateral_m` left of the centre."""
    speeds = itertools.cycle(SPEEDS_MPS)
    cols = trajectory_columns(JUNCTION, np.random.default_rng(0), 4, step_s,
                              speed_of=lambda lane: next(speeds) + speed_shift_mps, noise_m=0.0, lateral_m=lateral_m)
    write_shard(path, JUNCTION, frames_table(cols))
    manifest = Manifest(generator="test", generator_version="1", config={}, seed=0, step_length_s=step_s)
    manifest.intersections["x4"] = {"split": split, "trajectories": len(set(cols["trajectory_id"])),
                                    "frames": len(cols["frame"])}
    write_manifest(path, manifest)
    return path


def test_each_lane_of_a_four_arm_junction_gets_its_turn_class():
    # arm k points along k * 90 degrees; entering from arm 0 (heading west), arm 1 (north) is a right
    # turn, arm 2 straight on, arm 3 (south) a left turn, arm 0 itself the u-turn
    got = {v.lane_id: TURN_CLASSES[turn_classes(np.array([lane_turn_rad(v)]), np.array([v.is_uturn]))[0]]
           for v in JUNCTION.lanes}
    assert got["in0_0>out1_0"] == "right"
    assert got["in0_0>out2_0"] == "straight"
    assert got["in0_0>out3_0"] == "left"
    assert got["in0_0>out0_0"] == "u-turn"
    assert sorted(got.values()).count("left") == 4 and sorted(got.values()).count("right") == 4
    assert np.degrees(lane_turn_rad(JUNCTION.lanes[0])) == pytest.approx(-90.0, abs=2.0)


def test_thresholds_are_30_degrees_for_straight_and_150_for_a_uturn_and_the_maps_flag_wins():
    deg = np.array([29.0, 31.0, -31.0, -29.0, 149.0, 151.0, -151.0, 10.0])
    flag = np.array([False] * 7 + [True])
    assert [TURN_CLASSES[c] for c in turn_classes(np.radians(deg), flag)] == [
        "straight", "left", "right", "straight", "left", "u-turn", "u-turn", "u-turn"]


def test_wasserstein1_is_the_mean_gap_of_sorted_samples_and_a_shift_is_its_size():
    rng = np.random.default_rng(1)
    x, y = rng.normal(size=500), rng.normal(2.0, 3.0, size=500)
    assert wasserstein1(x, y) == pytest.approx(np.mean(np.abs(np.sort(x) - np.sort(y))))
    assert wasserstein1(x, x + 0.7) == pytest.approx(0.7)
    assert wasserstein1(x, y) == pytest.approx(wasserstein1(y, x))
    # a weight of 2 counts as the value twice
    assert wasserstein1(np.array([0.0, 1.0]), np.array([0.0, 0.0, 1.0]), np.array([2.0, 1.0])) == pytest.approx(0.0)
    assert np.isnan(wasserstein1(x, np.zeros(0)))


def test_deceleration_is_the_speed_drop_per_second_and_does_not_cross_into_the_next_trajectory():
    t = np.concatenate([np.arange(0, 3, 0.04), np.arange(0, 2, 0.1)])  # 25 Hz, then a 10 Hz trajectory
    v = np.concatenate([10.0 - 2.0 * t[:75], np.full(20, 4.0)])
    offsets = np.array([0, 75, 95])
    d = decel_mps2(t, v, offsets)
    assert d[:75] == pytest.approx(2.0)
    assert d[75:] == pytest.approx(0.0)
    assert np.isnan(decel_mps2(np.zeros(1), np.ones(1), np.array([0, 1])))[0]


def test_speeds_shifted_by_a_known_amount_give_that_wasserstein_distance_per_class(tmp_path):
    # The faster trajectories of each set have fewer frames in the 5 s window (they start 40 m out):
    # only with every trajectory weighing the same is the distance exactly the shift.
    sim = dataset_samples(_dataset(tmp_path / "sim", "test"), "test")
    real = dataset_samples(_dataset(tmp_path / "real", "all", speed_shift_mps=1.5, lateral_m=0.3, step_s=0.1), "all")
    result = compare(sim, [real])
    for cls in TURN_CLASSES:
        d = result["distances"]["real"][cls]
        assert d["speed_mps"]["wasserstein"] == pytest.approx(1.5, abs=1e-3)
        assert d["offset_m"]["wasserstein"] == pytest.approx(0.3, abs=1e-3)
        assert d["lane_position"]["wasserstein"] == pytest.approx(0.3 / (LANE_WIDTH_M / 2), abs=1e-3)
        assert d["decel_mps2"]["wasserstein"] == pytest.approx(0.0, abs=1e-3)
        assert d["lane_position"]["real"]["median"] == pytest.approx(0.3 / (LANE_WIDTH_M / 2), abs=1e-3)
    assert result["distances"]["real"]["left"]["speed_mps"]["sim"]["trajectories"] == 16
    assert result["distances"]["real"]["u-turn"]["speed_mps"]["real"]["trajectories"] == 4
    assert result["datasets"]["real"]["split"] == "all"


def test_a_missing_dataset_folder_is_one_line_naming_it_and_exit_code_2(tmp_path, capsys):
    with pytest.raises(InputError, match="nope"):
        dataset_samples(tmp_path / "nope", "test")
    parser = argparse.ArgumentParser(prog="simgen")
    register(parser.add_subparsers())
    sim = _dataset(tmp_path / "sim", "test")
    code = run_cli(parser, ["compare", "--sim", str(sim), "--real", str(tmp_path / "nope"), "--out",
                            str(tmp_path / "out"), "--no-progress"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and "nope" in err
    assert not (tmp_path / "out").exists()


def test_the_command_writes_the_json_and_the_figure(tmp_path, capsys):
    parser = argparse.ArgumentParser(prog="simgen")
    register(parser.add_subparsers())
    sim, real = _dataset(tmp_path / "sim", "test"), _dataset(tmp_path / "real", "all", speed_shift_mps=1.0)
    assert run_cli(parser, ["compare", "--sim", str(sim), "--real", str(real), "--out", str(tmp_path / "out"),
                            "--no-progress"]) == 0
    result = json.loads((tmp_path / "out" / "compare.json").read_text())
    assert result["distances"]["real"]["straight"]["speed_mps"]["wasserstein"] == pytest.approx(1.0, abs=1e-3)
    assert result["datasets"]["sim"]["data"] == str(sim)
    assert (tmp_path / "out" / "compare.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "straight" in capsys.readouterr().out
    # a sim split with no intersection is refused, naming the manifest and the splits it has
    code = run_cli(parser, ["compare", "--sim", str(sim), "--split", "train", "--real", str(real), "--out",
                            str(tmp_path / "out2"), "--no-progress"])
    assert code == 2 and "has test" in capsys.readouterr().err
