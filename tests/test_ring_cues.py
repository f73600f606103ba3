"""The cues before a roundabout exit (intent.studies.ring_cues) on the 4-arm ring of test_roundabout_metric.

Ring road m runs from arm m to arm m + 1. Ring road 0 has two lanes (a path from arm 3 uses its inner
one) and so has ring road 1 (a path from arm 1 uses its inner one); 2 and 3 have one. Vehicle A drives
from arm 0 to arm 2 on the inner lane of ring road 0, then the outer lane of ring road 1; from 30 m
before exit 2's fork it drifts outward by 0.02 m a metre and from 20 m before it slows from 8 to 5 m/s.
Vehicle B drives from arm 1 to arm 3 at 8 m/s on the centerline.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from intent.roundabout import lane_diverges
from intent.studies.ring_cues import cue_frames, format_cues, main, ring_lane_index, summarize_cues
from netgen.geometry import arc_length_m, point_at_s
from simgen.dataset import Manifest, frames_table, write_manifest, write_shard
from tests.intent_fixtures import trajectory_columns
from tests.test_roundabout_metric import APPROACH_M, ARMS, _lane, ring

DRIFT_PER_M = 0.02
DRIFT_FROM_M, SLOW_FROM_M = 30.0, 20.0
INNER = {(0, 2): {0}, (3, 1): {0}, (1, 3): {1}}  # (from arm, to arm): ring roads it takes on the inner lane


def _via(k: int, j: int) -> tuple[str, ...]:
    roads = [(k + i) % ARMS for i in range((j - k) % ARMS)]
    return tuple(f"ring{m}_{1 if m in INNER.get((k, j), ()) else 0}" for m in roads) + (f":exit{j}_0",)


def two_lane_ring():
    x = ring()
    lanes = tuple(replace(v, via_ids=_via(int(v.entrance_id[2:]), int(v.goal_id[3:]))) for v in x.lanes)
    return replace(x, lanes=lanes, meta={"cluster": "roundabout", "inner_edges": [f"ring{m}" for m in range(ARMS)]})


def _drive(x, k: int, j: int, drift: bool):
    """Frames every 0.25 m along the path from arm k to arm j: xy, heading, speed, SUMO lane."""
    line = x.lanes[_lane(x, k, j)].centerline_xy_m
    s = np.arange(10.0, arc_length_m(line)[-1] - 1.0, 0.25)
    xy = point_at_s(line, s)
    before = lane_diverges(x, _lane(x, k, j))[j] - s  # to its own exit's diverge point
    offset = np.where(drift, DRIFT_PER_M * np.clip(DRIFT_FROM_M - before, 0.0, DRIFT_FROM_M), 0.0)
    on_arc = (s > APPROACH_M) & (before > 0)
    angle = np.arctan2(xy[:, 1], xy[:, 0])
    outward = np.stack([np.cos(angle), np.sin(angle)], axis=1)
    xy = xy + np.where(on_arc, offset, 0.0)[:, None] * outward
    heading = np.where(on_arc, angle + math.pi / 2 - (math.atan(DRIFT_PER_M) * (offset > 0) if drift else 0.0),
                       np.arctan2(*np.gradient(xy, axis=0).T[::-1]))
    speed = np.where(drift & (before < SLOW_FROM_M), 5.0 + 3.0 * np.clip(before, 0, None) / SLOW_FROM_M, 8.0)
    road = np.floor((angle % (2 * math.pi)) / (2 * math.pi / ARMS)).astype(int)
    inner = INNER.get((k, j), set())
    lane = np.where(s <= APPROACH_M, f"in{k}_0",
                    np.where(on_arc, [f"ring{m}_{1 if m in inner else 0}" for m in road], f"out{j}_0"))
    return xy, heading, speed, lane


def _cues():
    x = two_lane_ring()
    a, b = _drive(x, 0, 2, drift=True), _drive(x, 1, 3, drift=False)
    cat = [np.concatenate([u, v]) for u, v in zip(a, b)]
    start = np.array([0, len(a[0]), len(a[0]) + len(b[0])])
    return summarize_cues([cue_frames(x, *cat, start, np.array([2, 3]))])


def _bin(rows, lo_m: float):
    return next(r for r in rows if r["from"] == lo_m)


def test_ring_lanes_and_their_lane_counts_from_the_paths():
    on_ring = ring_lane_index(two_lane_ring())
    assert on_ring["ring0_1"] == (1, 2) and on_ring["ring0_0"] == (0, 2)
    assert on_ring["ring2_0"] == (0, 1)
    assert on_ring[":exit2_0"] == (0, 2)  # a connector: the ring lane it leaves (A's and others' ring road 1, outer)
    assert "in0_0" not in on_ring and "out2_0" not in on_ring


def test_a_driver_that_drifts_out_and_slows_before_leaving_beside_one_that_stays():
    r = _cues()
    leave, stay = r["leave"], r["stay"]
    # A leaves at exit 2 (one pass), stays at exit 1; B stays at exit 2, leaves at exit 3
    for lo in (0.0, 5.0, 10.0, 20.0):
        assert _bin(leave["outer_offset_m"], lo)["passes"] == 2
    # the drift: 0.02 m a metre from 30 m before the fork; bin [lo, lo + 5) averages lo + 2.5 m before it
    for lo in (5.0, 10.0, 15.0, 20.0):
        mean_offset = np.mean([DRIFT_PER_M * (DRIFT_FROM_M - lo - 2.5), 0.0])  # A drifts, B leaving exit 3 does not
        assert _bin(leave["outer_offset_m"], lo)["mean"] == pytest.approx(mean_offset, abs=0.01)
        assert _bin(leave["outer_heading_deg"], lo)["mean"] == pytest.approx(
            np.mean([math.degrees(math.atan(DRIFT_PER_M)), 0.0]), abs=0.3)
    assert _bin(leave["outer_offset_m"], 35.0)["mean"] == pytest.approx(0.0, abs=0.01)
    # slowing from 20 m before the fork: 5 + 3 * (lo + 2.5) / 20 for A, 8 for B
    for lo in (0.0, 5.0, 10.0, 15.0):
        assert _bin(leave["speed_mps"], lo)["mean"] == pytest.approx(
            np.mean([5.0 + 3.0 * (lo + 2.5) / SLOW_FROM_M, 8.0]), abs=0.02)
    assert _bin(leave["speed_mps"], 30.0)["mean"] == pytest.approx(8.0)
    # staying: on the centerline at 8 m/s (A before exit 1, where it does not drift yet, and B at exit 2;
    # both are on the ring 28 m before those exits)
    for lo in (0.0, 10.0, 20.0):
        assert _bin(stay["outer_offset_m"], lo)["mean"] == pytest.approx(0.0, abs=0.01)
        assert _bin(stay["speed_mps"], lo)["mean"] == pytest.approx(8.0)
        assert _bin(stay["outer_heading_deg"], lo)["mean"] == pytest.approx(0.0, abs=0.3)


def test_the_lane_on_a_two_lane_ring_road():
    r = _cues()
    # A on ring road 1's outer lane for the last 30 m before exit 2 and on ring road 0's inner lane before;
    # B leaves exit 3 from ring road 2, one lane: no lane to count
    assert _bin(r["leave"]["outer_lane"], 10.0) == {"from": 10.0, "to": 15.0, "passes": 1, "mean": 1.0, "sem": None}
    assert _bin(r["leave"]["outer_lane"], 35.0)["mean"] == 0.0
    # B stays at exit 2 on ring road 1's inner lane; A stays at exit 1 on ring road 0's inner lane
    assert _bin(r["stay"]["outer_lane"], 5.0)["mean"] == 0.0 and _bin(r["stay"]["outer_lane"], 5.0)["passes"] == 2


def test_the_table_names_each_bin_and_its_passes():
    r = _cues()
    text = format_cues([("hand", r, {"roundabouts": 1, "trajectories": 2, "leave": 2, "stay": 2})])
    offset = text.split("lateral offset toward the outer edge [m]")[1].split("speed [m/s]")[0]
    rows = [line for line in offset.splitlines() if line.startswith("| ")]
    assert rows[0].startswith("| m before the diverge point | hand: leave | hand: stay |")
    assert rows[1].startswith("| 35-40 | 0.00 ± 0.00 (2) | - |") and rows[-1].startswith("| 0-5 | 0.2")


def _dataset(data_dir):
    x = two_lane_ring()
    cols = trajectory_columns(x, np.random.default_rng(0), 1, 0.04, speed_mps=8.0, start_before_entry_m=30.0,
                              lateral_m=0.0, noise_m=0.0)
    write_shard(data_dir, x, frames_table(cols))
    manifest = Manifest(generator="intent-fixture", generator_version="1", config={}, seed=0, step_length_s=0.04)
    manifest.intersections[x.intersection_id] = {"split": "test", "trajectories": len(x.lanes),
                                                 "frames": len(cols["frame"])}
    write_manifest(data_dir, manifest)
    return data_dir


def test_the_command_prints_a_datasets_passes_at_5_hz(tmp_path, capsys):
    data = _dataset(tmp_path / "ring")
    assert main(["--data", str(data), "--frame-step", "5"]) == 0
    out = capsys.readouterr().out
    # one trajectory per path: each leaves once; from arm k the paths to k+2 and k+3 pass one and two exits
    assert out.splitlines()[0] == "ring: 1 roundabouts, 12 trajectories, 12 leave passes, 12 stay passes"
    offset = out.split("lateral offset toward the outer edge [m]")[1].split("speed [m/s]")[0]
    assert "| 0-5 | 0.00 ± 0.00 (12) | 0.00 ± 0.00 (12) |" in offset  # on the centerline, leave and stay
    speed = out.split("speed [m/s]")[1].split("heading toward")[0]
    assert "| 20-25 | 8.00 ± 0.00 (12) | 8.00 ± 0.00 (12) |" in speed
    assert main(["--data", str(data), "--frame-step", "0"]) == 2
    assert capsys.readouterr().err.count("\n") == 1
