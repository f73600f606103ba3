"""netgen.load_intersection: one call from any map file to the map model, with one-line errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from netgen import load_intersection
from netgen.errors import InputError
from netgen.intersection import intersections_equal
from tests.test_import_commonroad import write_cross_scenario

NETWORKS = Path(__file__).resolve().parents[1] / "networks"


def test_a_library_net_loads_as_its_catalogue_names_it_and_round_trips_through_json(tmp_path):
    inter = load_intersection(NETWORKS / "synth/synth_0_060/net.net.xml")
    assert inter.intersection_id == "synth_0_060" and len(inter.goals) >= 2
    (tmp_path / "map.json").write_text(inter.to_json())
    assert intersections_equal(load_intersection(tmp_path / "map.json"), inter)
    with pytest.raises(InputError, match="holds intersection 'synth_0_060', not 'other'"):
        load_intersection(tmp_path / "map.json", "other")


def test_a_commonroad_scenario_loads_by_its_intersection_element(tmp_path):
    path = write_cross_scenario(tmp_path / "cross.xml", [])
    assert load_intersection(path).intersection_id == "cr_TEST_Cross-1_1_T-1_100"
    with pytest.raises(InputError, match="no intersection 'nope'"):
        load_intersection(path, "nope")


def test_bad_map_files_are_one_line_errors(tmp_path):
    with pytest.raises(InputError, match="no such map file"):
        load_intersection(tmp_path / "none.net.xml")
    (tmp_path / "m.shp").write_text("")
    with pytest.raises(InputError, match="unknown map format"):
        load_intersection(tmp_path / "m.shp")
    (tmp_path / "m.json").write_text("{}")
    with pytest.raises(InputError, match="not a map-model JSON"):
        load_intersection(tmp_path / "m.json")


def _segment(seg_id: int, center_xy, succ=(), pred=(), connector=False, width_m: float = 3.5) -> dict:
    """An Argoverse 2 lane segment along a (P, 2) centreline, its bounds width_m / 2 to either side."""
    from netgen.geometry import offset_polyline

    c = np.asarray(center_xy, dtype=float)
    bound = lambda xy: [{"x": float(x), "y": float(y), "z": 0.0} for x, y in xy]  # noqa: E731
    return {"id": seg_id, "lane_type": "VEHICLE", "is_intersection": connector, "successors": list(succ),
            "predecessors": list(pred), "left_lane_boundary": bound(offset_polyline(c, width_m / 2)),
            "right_lane_boundary": bound(offset_polyline(c, -width_m / 2))}


def write_av2_tee(path: Path) -> Path:
    """A T as an Argoverse 2 map archive: segment 1 from the west into the junction, connectors 2 (straight on)
    and 3 (left), exits 4 (east) and 5 (north)."""
    import json

    turn = np.array([(-10, -1.75), (-2, -1.75), (1.0, -0.5), (1.75, 2.0), (1.75, 10)])
    segs = [_segment(1, [(-50, -1.75), (-10, -1.75)], succ=(2, 3)),
            _segment(2, [(-10, -1.75), (10, -1.75)], succ=(4,), pred=(1,), connector=True),
            _segment(3, turn, succ=(5,), pred=(1,), connector=True),
            _segment(4, [(10, -1.75), (50, -1.75)], pred=(2,)),
            _segment(5, [(1.75, 10), (1.75, 50)], pred=(3,))]
    path.write_text(json.dumps({"lane_segments": {str(s["id"]): s for s in segs}, "drivable_areas": {},
                                "pedestrian_crossings": {}}))
    return path


def test_an_argoverse_2_map_archive_loads_with_the_importers_ids(tmp_path):
    from intent.importers.av2 import Av2Source, av2_intersections
    from intent.importers.config import Av2ImportConfig
    from netgen.load import load_intersections

    path = write_av2_tee(tmp_path / "log_map_archive_log7____PIT_city_1.json")
    inter = load_intersection(path)
    assert inter.intersection_id == "av2_log7_j0"
    assert sorted(g.goal_id for g in inter.goals) == ["x4", "x5"] and len(inter.lanes) == 2
    imported = av2_intersections(Av2Source("log7", "sensor", path, path), Av2ImportConfig())
    assert len(imported) == 1 and intersections_equal(inter, imported[0])
    assert [i.intersection_id for i in load_intersections(path)] == ["av2_log7_j0"]
    # Named otherwise, an archive is known by its lane segments; a map-model JSON still is one.
    other = write_av2_tee(tmp_path / "tee.json")
    assert load_intersection(other).intersection_id == "av2_tee_j0"
    inter.save(tmp_path / "model.json")
    assert intersections_equal(load_intersection(tmp_path / "model.json"), inter)


def test_lane_polygons_are_the_lanes_near_a_point(tmp_path):
    from netgen.load import lane_polygons

    path = write_av2_tee(tmp_path / "log_map_archive_log7.json")
    assert len(lane_polygons(path, np.array([0.0, 0.0]), 15.0)) == 5
    assert len(lane_polygons(path, np.array([45.0, -1.75]), 10.0)) == 1  # only segment 4 reaches there
    assert lane_polygons(tmp_path / "none.json", np.zeros(2), 10.0) == []
