"""netgen.load_intersection: one call from any map file to the map model, with one-line errors."""

from __future__ import annotations

from pathlib import Path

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
