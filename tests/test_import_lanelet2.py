"""Lanelet2 maps -> map model: projection, topology, goals and virtual lanes (fixture built in code + real maps)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from netgen.lanelet2_map import lanelet2_intersections, read_lanelet2
from netgen.projection import TransverseMercator
from lanelet2_fixtures import ARMS, CENTER_XY_M, LANE_W_M, connector_lanelet_id, in_lanelet_id, out_lanelet_id, write_osm
from netgen.errors import InputError
from netgen.geometry import arc_length_m, wrap_angle
from netgen.intersection import Intersection, intersections_equal

REALDATA = Path(__file__).resolve().parents[1] / ".." / "shared" / "realdata"


def _need(path: Path) -> Path:
    if not path.exists():
        pytest.skip(f"real data not present: {path} (the repo's sibling ../shared/realdata)")
    return path


def test_utm_at_origin_reproduces_interaction_sample_xy():
    """The format sample places node 1 at lat/lon that UTM-at-(0,0) maps to x=1, y=1 (its README)."""
    m = read_lanelet2(_need(REALDATA / "interaction-format" / "maps" / "TestScenarioForScripts.osm"))
    assert m.projection.central_meridian_deg == 3.0
    assert np.allclose(m.extent_xy_m, [[1.0, 1.0], [101.0, 7.0]], atol=0.01)


def test_projection_inverse_round_trip():
    proj = TransverseMercator.utm_at(0.0, 0.0)
    xy = np.array([[0.0, 0.0], [1234.5, -678.9], [-50.0, 3000.0]])
    lat, lon = proj.inverse(xy)
    assert np.allclose(proj.forward(lat, lon), xy, atol=1e-4)


def test_fixture_intersection_goals_and_lanes(tmp_path):
    write_osm(tmp_path / "fx.osm")
    (inter,) = lanelet2_intersections(tmp_path / "fx.osm")
    assert sorted(g.goal_id for g in inter.goals) == sorted(f"x{out_lanelet_id(a)}" for a in ARMS)
    assert len(inter.lanes) == 12 and len(inter.entrances) == 4
    assert np.allclose(inter.center_xy_m, CENTER_XY_M, atol=0.5)
    for v in inter.lanes:
        a = next(x for x in ARMS if in_lanelet_id(x) == int(v.from_lane_id))
        b = next(x for x in ARMS if out_lanelet_id(x) == int(v.to_lane_id))
        assert v.goal_id == f"x{out_lanelet_id(b)}" and v.via_ids == (str(connector_lanelet_id(a, b)),)
        assert v.entry_s_m == pytest.approx(50.0, abs=0.3)
        assert arc_length_m(v.centerline_xy_m)[-1] - v.exit_s_m == pytest.approx(50.0, abs=0.3)
        steps = np.linalg.norm(np.diff(v.centerline_xy_m, axis=0), axis=1)
        assert steps.max() <= 0.5 + 1e-6
    for g in inter.goals:
        assert g.width_m == pytest.approx(LANE_W_M, abs=0.05)
        d = np.array([np.cos(g.heading_rad), np.sin(g.heading_rad)])
        across = g.line_xy_m[1] - g.line_xy_m[0]
        assert d[0] * across[1] - d[1] * across[0] > 0  # row 0 (road boundary) lies right of travel
        outward = g.origin_xy_m - CENTER_XY_M
        assert abs(wrap_angle(g.heading_rad - np.arctan2(outward[1], outward[0]))) < np.radians(20)
    assert intersections_equal(inter, Intersection.from_json(inter.to_json()))


def test_map_without_connectors_has_no_intersection(tmp_path):
    write_osm(tmp_path / "roads.osm", only_roads=True)
    assert lanelet2_intersections(tmp_path / "roads.osm") == []


def test_not_a_lanelet_map(tmp_path):
    (tmp_path / "x.osm").write_text('<osm version="0.6"><node id="1" lat="0" lon="0"/></osm>')
    with pytest.raises(InputError, match="no type=lanelet relations"):
        read_lanelet2(tmp_path / "x.osm")
    (tmp_path / "bad.osm").write_text("<osm>")
    with pytest.raises(InputError, match="not a readable OSM XML"):
        read_lanelet2(tmp_path / "bad.osm")


@pytest.mark.parametrize("name", ["sind_Changchun__Changchun_Pudong", "sind_Chongqing__NR_ll2",
                                  "sind_Tianjin__map_relink_law_save", "sind_Xian__Xian_Shanglin"])
def test_real_sind_maps_give_one_four_arm_intersection(name):
    path = _need(REALDATA / "lanelet2" / f"{name}.osm")
    (inter,) = lanelet2_intersections(path)
    assert len(inter.goals) == 4 and len(inter.entrances) == 4
    assert {v.goal_id for v in inter.lanes} == {g.goal_id for g in inter.goals}
    reach = {}
    for v in inter.lanes:
        reach.setdefault(v.entrance_id, set()).add(v.goal_id)
    assert all(len(r) >= 2 for r in reach.values())
    for g in inter.goals:
        assert 2.5 < g.width_m < 4.0 + 4.5 * g.lane_count  # lanes plus, at most, a slip-lane island


def test_real_georeferenced_map_projects_locally():
    m = read_lanelet2(_need(REALDATA / "lanelet2" / "karlsruhe_mapping_example.osm"))
    assert m.projection.scale == 1.0 and abs(m.projection.origin_lat_deg - 49.0) < 0.1
    inters = lanelet2_intersections(m.path)
    assert len(inters) >= 3
    assert all(len(i.goals) >= 2 for i in inters)
