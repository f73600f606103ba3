"""netgen.sumo_net: the road between two joined crossings is an inner road whatever its length when it leads
only between them, even where netconvert splits it at a node of its own (a pass-through node)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import build_net
from netgen.check import check_intersection
from netgen.harvest import HarvestConfig, harvest
from netgen.library import CATALOGUE_JSON
from netgen.sumo_net import discover_intersections, load_net, pass_through_nodes, read_intersection

# A divided east-west road (eastbound carriageway y = -8, westbound y = +8) crossed by a two-way minor road at
# x = 0: the crossings S and N are joined by the minor road's 16 m inner roads. In the median, a U-turn road
# runs from S to N through P (x = 45): 47 m of lane, no side road, split at P into two halves longer than 20 m.
NODES = """
<node id="S" x="0" y="-8" type="priority"/>   <node id="N" x="0" y="8" type="priority"/>
<node id="P" x="45" y="0" type="priority"/>
<node id="EW" x="-150" y="-8" type="dead_end"/> <node id="EE" x="150" y="-8" type="dead_end"/>
<node id="WE" x="150" y="8" type="dead_end"/>   <node id="WW" x="-150" y="8" type="dead_end"/>
<node id="MS" x="0" y="-150" type="dead_end"/>  <node id="MN" x="0" y="150" type="dead_end"/>
"""
EDGES = "\n".join(f'<edge id="{i}" from="{a}" to="{b}" numLanes="1" speed="13.9"/>' for i, a, b in (
    ("east_in", "EW", "S"), ("east_out", "S", "EE"), ("west_in", "WE", "N"), ("west_out", "N", "WW"),
    ("south_in", "MS", "S"), ("south_out", "S", "MS"), ("north_in", "MN", "N"), ("north_out", "N", "MN"),
    ("SN", "S", "N"), ("NS", "N", "S"), ("uturn_a", "S", "P"), ("uturn_b", "P", "N")))
# The same with a driveway leaving P: the U-turn road leads somewhere else, so it is a road of its own.
DRIVEWAY_NODES = NODES + '<node id="D" x="80" y="0" type="dead_end"/>'
DRIVEWAY_EDGES = EDGES + '\n<edge id="drive" from="P" to="D" numLanes="1" speed="13.9"/>'
# A two-way street off N that ends in a turning place at T: it leads back only into N, the way it came.
SPUR_NODES = NODES + '<node id="T" x="-40" y="60" type="priority"/>'
SPUR_EDGES = EDGES + ('\n<edge id="spur_in" from="T" to="N" numLanes="1" speed="13.9"/>'
                      '\n<edge id="spur_out" from="N" to="T" numLanes="1" speed="13.9"/>')


@pytest.fixture(scope="module")
def net(tmp_path_factory) -> Path:
    return build_net(tmp_path_factory.mktemp("pass_through"), "uturn", NODES, EDGES)


def test_a_pass_through_node_between_joined_crossings_joins_them(net):
    assert discover_intersections(net, clusters=True) == ["N,P,S"]
    inter = read_intersection(net, "N,P,S")
    assert {g.goal_id for g in inter.goals} == {"east_out", "west_out", "south_out", "north_out"}
    assert {e.road_id for e in inter.entrances} == {"east_in", "west_in", "south_in", "north_in"}
    # The U-turn is driven through the median road: a virtual lane from eastbound to westbound via P.
    assert any(any(v.startswith("uturn_a") for v in lane.via_ids) for lane in inter.lanes)
    assert check_intersection(inter) == []


def test_a_driveway_off_the_road_keeps_it_a_road_of_its_own(tmp_path):
    net = build_net(tmp_path, "drive", DRIVEWAY_NODES, DRIVEWAY_EDGES)
    assert pass_through_nodes(load_net(net).net, {"N", "S"}) == set()
    assert "N,S" in discover_intersections(net, clusters=True)


def test_a_street_that_turns_round_is_no_inner_road(tmp_path):
    net = build_net(tmp_path, "spur", SPUR_NODES, SPUR_EDGES)
    assert load_net(net).net.getNode("T").getType() != "dead_end"
    assert pass_through_nodes(load_net(net).net, {"N", "S"}) == {"P"}


def test_harvest_cuts_the_crossing_as_one_intersection(net, tmp_path):
    out = tmp_path / "out"
    harvest(net, out, HarvestConfig(exclude_library=()))
    specs = [row["junction"] for row in json.loads((out / CATALOGUE_JSON).read_text())["intersections"]]
    assert specs == ["N,P,S"]
