"""TAF-BW (Karlsruhe, INTERACTION layout with its own frame): the projection it names, headings from box
axes, stray lanelets, and the real recordings imported end to end."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from intent.importers.tracks import orient_by_motion
from netgen.lanegraph import LaneGraph, MapLane, derive_connectors
from netgen.projection import WGS84_A_M, ScaledMercator

REALDATA = Path(__file__).resolve().parents[1] / ".." / "shared" / "realdata"
TAF = REALDATA / "taf-bw"


def test_scaled_mercator_is_the_datasets_formula():
    """x = R*s*lon, y = R*s*ln(tan(pi/4 + lat/2)), s = cos(lat0), from the origin; and back."""
    p = ScaledMercator(49.0, 8.4)
    lat, lon = np.array([49.0, 49.001, 48.9995]), np.array([8.4, 8.4, 8.4012])
    xy = p.forward(lat, lon)
    s = np.cos(np.radians(49.0))
    merc_y = np.log(np.tan(np.pi / 4 + np.radians(lat) / 2))
    assert xy[:, 0] == pytest.approx(WGS84_A_M * s * np.radians(lon - 8.4), abs=1e-9)
    assert xy[:, 1] == pytest.approx(WGS84_A_M * s * (merc_y - merc_y[0]), abs=1e-9)
    # true scale at the origin on the sphere of radius a: 0.001 deg of latitude, R * 0.001 deg (111.32 m;
    # WGS84's meridian gives 111.21 m there, the sphere's error at the scale of a junction: 0.1 %)
    assert xy[1, 1] == pytest.approx(WGS84_A_M * np.radians(0.001), rel=1e-4)
    back_lat, back_lon = p.inverse(xy)
    assert back_lat == pytest.approx(lat, abs=1e-12) and back_lon == pytest.approx(lon, abs=1e-12)


def test_box_axis_turned_the_way_the_vehicle_moves():
    """A car standing, then driving west, then standing: its axis 0 rad becomes pi throughout; one driving
    east keeps it; one that never moves keeps what it was given."""
    x = np.concatenate([np.zeros(5), -np.arange(1, 21) * 0.8, np.full(5, -16.0)])
    xy = np.stack([x, np.zeros_like(x)], axis=1)
    assert np.allclose(np.abs(orient_by_motion(xy, np.zeros(len(x)))), np.pi)
    assert np.allclose(orient_by_motion(xy * [-1, 1], np.full(len(x), 0.1)), 0.1)
    still = np.zeros((8, 2))
    assert np.allclose(orient_by_motion(still, np.full(8, 1.2)), 1.2)


def test_box_axis_keeps_one_way_through_noise_and_reversing():
    """A car driving east, then backing up 4 m: it faces east throughout (a frame-by-frame choice from the
    motion turned the backing frames west, a 180 deg flip); an axis that wanders across +-pi/2 (a north-
    bound car) stays continuous."""
    x = np.concatenate([np.arange(20) * 0.8, 15.2 - np.arange(1, 11) * 0.4])
    xy = np.stack([x, np.zeros_like(x)], axis=1)
    assert np.allclose(orient_by_motion(xy, np.full(len(x), 0.1)), 0.1)
    north = np.stack([np.zeros(20), np.arange(20) * 0.8], axis=1)
    axis = np.where(np.arange(20) % 2 == 0, np.pi / 2 - 0.02, -np.pi / 2 + 0.02)  # the same axis, either way
    heading = orient_by_motion(north, axis)
    assert np.allclose(np.cos(heading - np.pi / 2), np.cos(0.02), atol=1e-9)


def test_track_files_are_timed_from_the_recordings_start(tmp_path):
    """meta_data.csv's date and startTime (seconds not always two digits) place each file on one clock,
    from the folder's first; without startTime every file starts at 0."""
    from intent.importers.interaction import track_start_s
    files = [tmp_path / f"vehicle_tracks_00{k}.csv" for k in range(3)]
    (tmp_path / "meta_data.csv").write_text(
        "id,date,startTime,originLat,originLon\n001,2022-03-16,11:30:1.698,49,8\n"
        "000,2022-03-16,11:29:59.5,49,8\n002,2022-03-17,00:00:00.000,49,8\n")
    start = track_start_s(tmp_path, files)
    assert [start[f] for f in files] == pytest.approx([0.0, 2.198, 45000.5])
    (tmp_path / "meta_data.csv").write_text("id,originLat,originLon\n000,49,8\n001,49,8\n002,49,8\n")
    assert set(track_start_s(tmp_path, files).values()) == {0.0}


def test_a_track_is_split_after_a_step_no_vehicle_drives():
    """A tracker's 3 m jump of a car at 5 m/s, and later a heading thrown round by 130 deg: three pieces,
    each sound; a sound track stays whole."""
    from intent.importers.tracks import Track, split_at_implausible_steps
    from simgen.label import implausible_steps
    t = np.arange(30) * 0.1
    xy = np.stack([t * 5.0, np.zeros(30)], axis=1)
    xy[10:, 0] += 3.0
    heading = np.where(np.arange(30) >= 20, np.radians(130.0), 0.0)
    track = Track("v", "car", "car", t, xy, heading, np.full(30, 5.0))
    pieces = split_at_implausible_steps(track)
    assert [p.track_id for p in pieces] == ["v~0", "v~1", "v~2"]
    assert [len(p.timestamp_s) for p in pieces] == [10, 10, 10]
    assert not any(np.any(np.concatenate(implausible_steps(p.timestamp_s, p.xy_m, p.heading_rad, p.speed_mps)))
                   for p in pieces)
    whole = Track("w", "car", "car", t, np.stack([t * 5.0, np.zeros(30)], axis=1), np.zeros(30), np.full(30, 5.0))
    assert split_at_implausible_steps(whole) == [whole]


def _lane(lane_id: str, a, b, succ=(), pred=()) -> MapLane:
    a, b = np.asarray(a, float), np.asarray(b, float)
    u = (b - a) / np.linalg.norm(b - a)
    n = np.array([-u[1], u[0]]) * 1.75
    return MapLane(lane_id, np.stack([a, b]), np.stack([a + n, b + n]), np.stack([a - n, b - n]), succ, pred)


def test_a_lane_linked_to_nothing_marks_no_junction():
    """A road of two lanes in a row, crossed by a stray lanelet (a slip lane drawn without shared end
    nodes, as at TAF-BW k733): neither road lane is a junction lane; a linked crossing lane still makes one."""
    road = {"a": _lane("a", (0, 0), (30, 0), succ=("b",)), "b": _lane("b", (30, 0), (60, 0), pred=("a",))}
    stray = _lane("s", (40, -10), (50, 10))
    assert derive_connectors(LaneGraph(lanes={**road, "s": stray})) == set()
    linked = {"in": _lane("in", (45, -40), (45, -10), succ=("x",)), "x": _lane("x", (45, -10), (45, 10), pred=("in",))}
    assert derive_connectors(LaneGraph(lanes={**road, **linked})) == {"b", "x"}


def test_real_taf_bw_imports_on_its_lanes(tmp_path):
    """The two Karlsruhe junctions (three recordings): at least 250 of the roughly 300 vehicles that cross
    are kept, and the kept frames lie on their labelled virtual lanes (median lateral offset below 1.2 m;
    0.6 to 1.0 m measured), so map and tracks share one frame."""
    if not TAF.exists():
        pytest.skip(f"real data not present: {TAF} (the repo's sibling ../shared/realdata)")
    from intent.importers.interaction import import_interaction
    from netgen.geometry import project_to_polyline
    from simgen.dataset import read_frames, read_map, trajectories
    out = tmp_path / "tafbw"
    m = import_interaction(TAF / "maps", TAF / "recorded_trackfiles", out)
    counts = {iid: v["trajectories"] for iid, v in m.intersections.items()}
    assert len(counts) == 3 and sum(counts.values()) >= 250, counts
    for iid in m.ids_in("all"):
        inter = read_map(out, iid)
        offsets = [np.abs(project_to_polyline(t.xy_m, inter.lanes[inter.lane_index(t.lane_label_id)].centerline_xy_m)[1])
                   for t in trajectories(read_frames(out, iid))]
        assert np.median(np.concatenate(offsets)) < 1.2, iid
