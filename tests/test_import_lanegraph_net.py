"""Lanelet2 maps -> SUMO networks through the real netconvert (netgen.lanegraph_net)."""

from __future__ import annotations

from pathlib import Path

import pytest

from lanelet2_fixtures import ARMS, out_lanelet_id, write_osm
from netgen.errors import InputError
from netgen.lanegraph_net import convert_lanelet2, is_lanelet2
from netgen.sumo_net import discover_intersections, read_intersection

REALDATA = Path(__file__).resolve().parents[1] / ".." / "shared" / "realdata"


def test_fixture_map_becomes_a_four_arm_sumo_junction(tmp_path):
    write_osm(tmp_path / "fx.osm")
    assert is_lanelet2(tmp_path / "fx.osm")
    net = convert_lanelet2(tmp_path / "fx.osm", tmp_path / "net")
    assert net.name == "net.net.xml" and (tmp_path / "net" / "lanelet2.edg.xml").is_file()
    (junction,) = discover_intersections(net)
    inter = read_intersection(net, junction, include_uturns=False)
    assert sorted(g.goal_id for g in inter.goals) == sorted(f"e{out_lanelet_id(a)}" for a in ARMS)
    assert len(inter.lanes) == 12  # every connector lanelet became a connection


def test_map_without_junction_is_refused(tmp_path):
    write_osm(tmp_path / "roads.osm", only_roads=True)
    with pytest.raises(InputError, match="no junction"):
        convert_lanelet2(tmp_path / "roads.osm", tmp_path / "net")
    assert not (tmp_path / "net" / "net.net.xml").exists()


def test_real_sind_map_converts():
    path = REALDATA / "lanelet2" / "sind_Chongqing__NR_ll2.osm"
    if not path.exists():
        pytest.skip(f"real data not present: {path} (the repo's sibling ../shared/realdata)")
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        net = convert_lanelet2(path, Path(tmp))
        (junction,) = discover_intersections(net)
        inter = read_intersection(net, junction, include_uturns=False)
        assert len(inter.goals) == 4 and len(inter.lanes) == 16


def test_netgen_import_reads_lanelet2_maps(tmp_path):
    from netgen.cli import main

    write_osm(tmp_path / "fx.osm")
    assert main(["import", str(tmp_path / "fx.osm"), "--out", str(tmp_path / "net")]) == 0
    (junction,) = discover_intersections(tmp_path / "net" / "net.net.xml")
    assert len(read_intersection(tmp_path / "net" / "net.net.xml", junction).goals) == 4


def test_a_ring_of_ordinary_lanelets_becomes_one_sumo_junction(tmp_path):
    # The ring's lanelets are no connectors (test_lanegraph._roundabout): the lane-graph rule still makes the
    # ring one junction, so SUMO gets one node with a connection from every arm to every other, round the ring.
    from netgen.lanegraph_net import convert_lane_graph, plain_xml
    from test_lanegraph import _roundabout

    graph = _roundabout(())
    assert plain_xml(graph).junctions == 1
    net = convert_lane_graph(graph, tmp_path / "ring.osm", tmp_path / "net", "ring")
    (junction,) = discover_intersections(net)
    inter = read_intersection(net, junction, include_uturns=False)
    assert sorted(g.goal_id for g in inter.goals) == [f"eout{k}" for k in range(4)]
    assert len(inter.lanes) == 12
