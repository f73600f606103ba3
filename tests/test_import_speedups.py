"""The map matching's fast paths give what their plain definitions give, value for value: the pruned
projection (project_to_polyline), the junction test (the closest approach), the goal crossing
(segments_cross per goal), the lane under a frame (nearest centreline of the lanes holding it) and
the writer's shard columns (each trajectory's columns, one after the other)."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from intent.importers.matching import (MatchConfig, _box, _closest_approach_m, _goal_crossing, _Lines, _passes, _project,
                                       match_track)
from intent.importers.tracks import Track
from intent.importers.writer import shard_columns
from lanelet2_fixtures import ARMS, STEP_S, _drive, centerline, write_osm
from netgen.geometry import project_to_polyline, segments_cross
from netgen.lanegraph import build_intersections, lane_index_at
from netgen.lanelet2_map import read_lanelet2
from simgen.dataset import is_curved


@pytest.fixture(scope="module")
def fixture_map(tmp_path_factory):
    path = tmp_path_factory.mktemp("speedups") / "fx.osm"
    write_osm(path)
    m = read_lanelet2(path)
    (inter,) = build_intersections(m.graph, source="fx", id_prefix="fx")
    return m.graph, inter


def _track(xy: np.ndarray, tid: str = "t") -> Track:
    d = np.gradient(xy, axis=0)
    return Track(tid, "car", "car", np.arange(len(xy)) * STEP_S, xy, np.arctan2(d[:, 1], d[:, 0]), np.full(len(xy), 8.0))


def _drives(rng) -> list[np.ndarray]:
    """Every movement through the fixture junction, forwards and backwards, and a few random walks across it."""
    out = [_drive(centerline(a, b), 10.0, 125.0, rng, 0.3) for a in ARMS for b in ARMS if a != b]
    out += [xy[::-1] for xy in out[:4]]
    out += [np.cumsum(rng.normal(0.0, 1.5, (300, 2)), axis=0) + rng.uniform(-30, 30, 2) for _ in range(6)]
    return out


def _assert_projects_as_project_to_polyline(lines: list[np.ndarray], xy: np.ndarray) -> None:
    s, d, h = _project(xy, _Lines.of(lines), np.arange(len(lines)))
    for k, line in enumerate(lines):
        for got, want in zip((s[:, k], d[:, k], h[:, k]), project_to_polyline(xy, line)):
            np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("offset_m", [0.0, 4.0e6])  # local and UTM-sized coordinates
def test_the_pruned_projection_is_project_to_polyline_value_for_value(offset_m):
    rng = np.random.default_rng(7)
    for _ in range(40):
        walk = np.cumsum(rng.normal(size=(int(rng.integers(2, 150)), 2)) * rng.uniform(0.2, 4.0), axis=0)
        walk[int(rng.integers(len(walk)))] = walk[int(rng.integers(len(walk)))]  # repeated vertices, zero-length steps
        # a line, the same there and back (two arms at one distance), its first segment alone, a straight one
        lines = [walk, np.concatenate([walk, walk[::-1]]), walk[:2], np.linspace(walk[0], walk[-1] + 1.0, 60)]
        lines = [line + offset_m for line in lines]
        xy = rng.uniform(walk.min() - 80.0, walk.max() + 80.0, (150, 2)) + offset_m
        xy[:30] = lines[0][rng.integers(0, len(walk), 30)]  # points on vertices: ties between segments
        _assert_projects_as_project_to_polyline(lines, xy)


def test_the_pruned_projection_keeps_what_project_to_polyline_makes_of_non_finite_points():
    rng = np.random.default_rng(1)
    line = np.cumsum(rng.normal(size=(80, 2)), axis=0)
    xy = rng.uniform(-20.0, 20.0, (40, 2))
    xy[3, 0], xy[7], xy[9, 1] = np.nan, np.inf, -np.inf
    with np.errstate(all="ignore"):
        _assert_projects_as_project_to_polyline([line, line[:2]], xy)


def test_a_track_passes_a_junction_when_its_closest_approach_is_within_near_m(fixture_map):
    _, inter = fixture_map
    near_m = MatchConfig().near_m
    rng = np.random.default_rng(2)
    tracks = [xy + rng.normal(0.0, 0.3, xy.shape) for xy in _drives(rng)]
    # Beside the upstream end of a lane, at and around near_m to its right (away from the other lanes).
    lane = inter.lanes[0].centerline_xy_m
    u = (lane[1] - lane[0]) / np.linalg.norm(lane[1] - lane[0])
    right = np.array([u[1], -u[0]])
    tracks += [lane[:20] + k * right for k in (near_m - 1e-3, near_m - 1e-12, near_m, near_m + 1e-12, near_m + 1e-3, 50.0)]
    tracks += [lane + 400.0, lane[:1], lane[:0]]
    assert any(abs(_closest_approach_m(xy, inter) - near_m) < 1e-9 for xy in tracks)
    for xy in tracks:
        assert _passes(xy, inter, near_m, _box(xy)) == (_closest_approach_m(xy, inter) <= near_m)


def test_the_first_goal_crossed_is_the_earliest_crossing_of_any_goal_line(fixture_map):
    _, inter = fixture_map
    margin = MatchConfig().goal_line_margin_m

    def reference(xy):
        best = None
        for g in inter.goals:
            a, b = g.line_xy_m
            u = (b - a) / max(np.linalg.norm(b - a), 1e-9)
            along = np.diff(xy, axis=0) @ np.array([np.cos(g.heading_rad), np.sin(g.heading_rad)]) > 0
            hits = np.flatnonzero(segments_cross(xy, np.stack([a - margin * u, b + margin * u])) & along)
            if len(hits) and (best is None or hits[0] < best[0]):
                best = (int(hits[0]), g.goal_id)
        return best

    drives = _drives(np.random.default_rng(4))
    assert any(reference(xy) for xy in drives)
    for xy in drives:
        assert _goal_crossing(xy, inter, margin) == reference(xy)


def test_a_frame_gets_the_nearest_centreline_of_the_lanes_that_hold_it(fixture_map):
    graph, _ = fixture_map

    def reference(xy, lane_ids):
        if not lane_ids:
            return np.full(len(xy), -1)
        offset = np.full((len(lane_ids), len(xy)), np.inf)
        for k, lane_id in enumerate(lane_ids):
            lane = graph.lanes.get(lane_id)
            if lane is not None:
                inside = shapely.intersects_xy(lane.polygon, xy[:, 0], xy[:, 1])
                if inside.any():
                    offset[k, inside] = np.abs(project_to_polyline(xy[inside], lane.centerline_xy_m)[1])
        return np.where(np.isfinite(offset.min(axis=0)), offset.argmin(axis=0), -1)

    rng = np.random.default_rng(5)
    ids = list(graph.lanes)
    centre = np.mean([lane.centerline_xy_m.mean(axis=0) for lane in graph.lanes.values()], axis=0)
    xy = centre + rng.uniform(-60.0, 60.0, (400, 2))
    xy[:50] = np.concatenate([lane.right_xy_m for lane in graph.lanes.values()])[:50]  # on bounds
    for lane_ids in (ids, ids[::-1], ids[:3] + ["not-a-lane"] + ids[:2], []):
        np.testing.assert_array_equal(lane_index_at(graph, xy, lane_ids), reference(xy, lane_ids))


def test_a_shards_columns_are_its_trajectories_frames_one_after_the_other(fixture_map):
    graph, inter = fixture_map
    rng = np.random.default_rng(6)
    ms = [match_track(_track(_drive(centerline(a, b), 10.0, 125.0, rng, 0.1), f"{a}{b}"), inter, MatchConfig(), graph)
          for a in ARMS for b in ARMS if a != b]
    ms = [m for m in ms if not isinstance(m, str)]
    assert len(ms) > 3
    cols = shard_columns(ms)
    start = 0
    for m in ms:
        t, n = m.track, len(m.track.timestamp_s)
        rows = slice(start, start + n)
        start += n
        assert set(cols["intersection_id"][rows]) == {m.intersection_id}
        assert set(cols["trajectory_id"][rows]) == {f"{m.intersection_id}/{t.track_id}"}
        assert (set(cols["goal_id"][rows]), set(cols["lane_label_id"][rows])) == ({m.goal_id}, {m.lane_id})
        assert set(cols["vehicle_class"][rows]) == {t.vehicle_class}
        assert set(cols["is_curved"][rows]) == {is_curved(t.heading_rad)}
        np.testing.assert_array_equal(cols["frame"][rows], np.arange(n))
        for name, want in (("timestamp_s", t.timestamp_s), ("x_m", t.xy_m[:, 0]), ("y_true_m", t.xy_m[:, 1]),
                           ("heading_true_rad", t.heading_rad), ("speed_mps", t.speed_mps),
                           ("accel_mps2", np.gradient(t.speed_mps, t.timestamp_s)),
                           ("dist_to_entry_m", m.dist_to_entry_m), ("time_to_entry_s", m.time_to_entry_s)):
            np.testing.assert_array_equal(cols[name][rows], want, err_msg=name)
        assert list(cols["source_lane_id"][rows]) == list(m.source_lane_ids)
    assert start == len(cols["frame"])
