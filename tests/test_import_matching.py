"""Map matching (intent.importers.matching) on the code-built Lanelet2 intersection: noise, partial tracks, determinism."""

from __future__ import annotations

import numpy as np
import pytest

from intent.importers.interaction import import_interaction
from netgen.lanelet2_map import lanelet2_intersections
from intent.importers.matching import (NO_EXIT_CROSSED, NOT_AT_INTERSECTION, STARTS_INSIDE_JUNCTION, Match, MatchConfig,
                                       match_track)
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
