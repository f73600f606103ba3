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
