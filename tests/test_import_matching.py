"""Map matching (intent.importers.matching) on the code-built Lanelet2 intersection: noise, partial tracks, determinism."""

from __future__ import annotations

import numpy as np
import pytest

from intent.importers.interaction import import_interaction
from netgen.lanelet2_map import lanelet2_intersections
from intent.importers.matching import (NO_EXIT_CROSSED, NO_LANE_FITS, NOT_AT_INTERSECTION, STARTS_INSIDE_JUNCTION, Match,
                                       MatchConfig, match_track)
from intent.importers.tracks import Track
from lanelet2_fixtures import ARMS, STEP_S, _drive, centerline, in_lanelet_id, out_lanelet_id, write_scenario


@pytest.fixture(scope="module")
def inter(tmp_path_factory):
    from lanelet2_fixtures import write_osm
    path = tmp_path_factory.mktemp("m") / "fx.osm"
    write_osm(path)
    (i,) = lanelet2_intersections(path)
    return i


def _track(xy: np.ndarray, tid: str = "t") -> Track:
    d = np.gradient(xy, axis=0)
    t = np.arange(len(xy)) * STEP_S
    return Track(tid, "car", "car", t, xy, np.arctan2(d[:, 1], d[:, 0]), np.full(len(xy), 8.0))


@pytest.mark.parametrize("noise_m", [0.0, 0.5])
def test_every_movement_is_labelled_under_noise(inter, noise_m):
    rng = np.random.default_rng(3)
    for a in ARMS:
        for b in ARMS:
            if a == b:
                continue
            xy = _drive(centerline(a, b), 15.0, 125.0, rng, 0.0)
            # Heavy position noise, but a heading that still follows the road (as trackers smooth it).
            track = _track(xy)
            noisy = Track("n", "car", "car", track.timestamp_s, xy + rng.normal(0, noise_m, xy.shape),
                          track.heading_rad + rng.normal(0, 0.05, len(xy)), track.speed_mps)
            m = match_track(noisy, inter, MatchConfig())
            assert isinstance(m, Match), (a, b, m)
            assert m.goal_id == f"x{out_lanelet_id(b)}" and m.lane_id == f"{in_lanelet_id(a)}>{out_lanelet_id(b)}"


def test_partial_tracks_get_their_reason(inter):
    path = centerline("S", "N")
    assert match_track(_track(_drive(path, 5.0, 50.0, np.random.default_rng(0), 0.0)), inter, MatchConfig()) == NO_EXIT_CROSSED
    inside = _track(_drive(path, 66.0, 125.0, np.random.default_rng(0), 0.0))
    assert match_track(inside, inter, MatchConfig(keep_started_inside=False)) == STARTS_INSIDE_JUNCTION
    far = _drive(path, 15.0, 125.0, np.random.default_rng(0), 0.0) + 400.0
    assert match_track(_track(far), inter, MatchConfig()) == NOT_AT_INTERSECTION


def test_kept_frames_start_at_most_max_upstream_before_entry(inter):
    xy = _drive(centerline("W", "E"), 0.0, 125.0, np.random.default_rng(0), 0.0)
    m = match_track(_track(xy), inter, MatchConfig(max_upstream_m=30.0))
    assert m.dist_to_entry_m[0] <= 30.0 and m.dist_to_entry_m[0] > 29.0
    assert m.time_to_entry_s[0] == pytest.approx(m.dist_to_entry_m[0] / 8.0, abs=0.15)


def test_import_is_deterministic(tmp_path):
    maps, tracks, _ = write_scenario(tmp_path / "src")
    a = import_interaction(maps, tracks, tmp_path / "a")
    b = import_interaction(maps, tracks, tmp_path / "b")
    (iid,) = a.intersections
    for rel in (f"frames/{iid}.parquet", f"maps/{iid}.json", "manifest.json"):
        assert (tmp_path / "a" / rel).read_bytes() == (tmp_path / "b" / rel).read_bytes()


def _cut_off_inside(lane, drift_m: np.ndarray) -> Track:
    """A car driving along `lane` at 8 m/s from 40 m before the junction to 60 % of the way through it,
    its last frames drifting `drift_m` to the right (the way a tracker's box slides at a view's edge)."""
    line = lane.centerline_xy_m
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(line, axis=0), axis=1))])
    q = np.arange(lane.entry_s_m - 40.0, lane.entry_s_m + 0.6 * (lane.exit_s_m - lane.entry_s_m), 8.0 * STEP_S)
    xy = np.stack([np.interp(q, s, line[:, 0]), np.interp(q, s, line[:, 1])], axis=1)
    tangent = np.gradient(xy, axis=0)
    right = np.stack([tangent[:, 1], -tangent[:, 0]], axis=1) / np.linalg.norm(tangent, axis=1)[:, None]
    xy[-len(drift_m):] += np.asarray(drift_m)[:, None] * right[-len(drift_m):]
    return _track(xy)


def test_a_track_cut_off_inside_is_kept_exactly_where_simgen_validate_accepts_it(inter, tmp_path):
    """The last five frames drift to 2.7 m off the lane, 1.2 m on average: the importer keeps the track,
    labelled by that lane, and the written dataset validates (the matcher once judged the mean, validate
    the last point); drifting to 4.5 m, 2.5 m on average, it ends off its lane, on another entrance's lane
    that the rest of it does not follow: not kept."""
    from intent.importers.config import InteractionImportConfig
    from intent.importers.writer import write_import
    from simgen.label import ends_on_lane
    from simgen.validate import validate
    lane = inter.lanes[inter.lane_index("1002>2000")]  # W -> E, straight on
    track = _cut_off_inside(lane, np.array([0.0, 0.5, 1.0, 1.8, 2.7]))
    m = match_track(track, inter, MatchConfig())
    assert isinstance(m, Match) and (m.goal_id, m.lane_id) == ("x2000", "1002>2000"), m
    assert ends_on_lane(m.track.xy_m, m.track.heading_rad, lane)
    write_import(tmp_path / "d", generator="intent import interaction", config=InteractionImportConfig(),
                 step_length_s=STEP_S, sources={}, intersections=[inter], matches=[m], dropped={})
    assert validate(tmp_path / "d").problems == []
    off = _cut_off_inside(lane, np.array([0.5, 1.5, 2.5, 3.5, 4.5]))
    assert not ends_on_lane(off.xy_m, off.heading_rad, lane)
    assert match_track(off, inter, MatchConfig()) == NO_LANE_FITS


def test_one_vehicle_under_two_ids_is_kept_once(inter):
    """Two ids 0.05 m apart at the same instants: the longer is kept; the same path driven 10 s later by
    another car is no duplicate."""
    from intent.importers.matching import drop_duplicates
    xy = _drive(centerline("W", "E"), 15.0, 125.0, np.random.default_rng(0), 0.0)
    long_, short = _track(xy, "long"), _track(xy[:-20] + 0.05, "short")
    later = Track("later", "car", "car", long_.timestamp_s + 10.0, xy, long_.heading_rad, long_.speed_mps)
    ms = [match_track(t, inter, MatchConfig()) for t in (short, long_, later)]
    kept, n = drop_duplicates(ms)
    assert n == 1 and [m.track.track_id for m in kept] == ["long", "later"]
