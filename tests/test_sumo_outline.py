"""netgen.sumo_net: a SUMO junction's outline is the area its connectors cover (the rule of every reader),
so no goal or entrance line lies inside it and no connector outside it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import LineString, Point, Polygon

from conftest import build_net
from netgen.check import check_intersection
from netgen.sumo_net import load_net, read_intersection

ROOT = Path(__file__).resolve().parents[1]
SYNTH = ROOT / "networks" / "synth"

# Two divided roads crossing at 55 degrees: A's carriageways (two lanes each) run along y = -5 (eastbound)
# and y = +5 (westbound), B's (one lane each) 10 m apart; the four crossings are one intersection. The
# convex hull of the crossings and inner roads cuts across A's skewed mouths.
DUAL_NODES = """
<node id="Xpp" x="-9.60" y="-5.00" type="priority"/>  <node id="Xpm" x="2.60" y="-5.00" type="priority"/>
<node id="Xmp" x="-2.60" y="5.00" type="priority"/>   <node id="Xmm" x="9.60" y="5.00" type="priority"/>
<node id="Ap0" x="-89.60" y="-5.00" type="dead_end"/> <node id="Ap1" x="82.60" y="-5.00" type="dead_end"/>
<node id="Am0" x="89.60" y="5.00" type="dead_end"/>   <node id="Am1" x="-82.60" y="5.00" type="dead_end"/>
<node id="Bp0" x="-55.49" y="-70.53" type="dead_end"/> <node id="Bp1" x="43.28" y="70.53" type="dead_end"/>
<node id="Bm0" x="55.49" y="70.53" type="dead_end"/>  <node id="Bm1" x="-43.28" y="-70.53" type="dead_end"/>
"""
DUAL_EDGES = "\n".join(
    f'<edge id="{road}_{part}" from="{a}" to="{b}" numLanes="{lanes}" speed="13.9" spreadType="center"/>'
    for road, lanes, chain in (("Ap", 2, ("Ap0", "Xpp", "Xpm", "Ap1")), ("Am", 2, ("Am0", "Xmm", "Xmp", "Am1")),
                               ("Bp", 1, ("Bp0", "Xpp", "Xmp", "Bp1")), ("Bm", 1, ("Bm0", "Xmm", "Xpm", "Bm1")))
    for part, a, b in zip(("in", "mid", "out"), chain, chain[1:]))


def _outline(inter) -> Polygon:
    return Polygon(inter.outline_xy_m)


def test_a_divided_road_crossings_outline_follows_its_mouths(tmp_path):
    net = build_net(tmp_path, "dual", DUAL_NODES, DUAL_EDGES)
    inter = read_intersection(net, "Xmm,Xmp,Xpm,Xpp")
    assert {g.goal_id for g in inter.goals} == {"Ap_out", "Am_out", "Bp_out", "Bm_out"}
    outline = _outline(inter)
    for line in [g.line_xy_m for g in inter.goals] + [e.line_xy_m for e in inter.entrances]:
        # Each line lies on the outline's edge: none of it runs more than half a metre inside.
        assert LineString(line).intersection(outline.buffer(-0.5)).length == 0
        assert LineString(line).distance(outline.exterior) < 0.1
    assert check_intersection(inter) == []


def _node_shape(net_path: Path, node_id: str) -> Polygon:
    return Polygon(np.asarray(load_net(net_path).net.getNode(node_id).getShape(), dtype=float)[:, :2])


def _junction_part(lane) -> LineString:
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(lane.centerline_xy_m, axis=0), axis=1))])
    return LineString(lane.centerline_xy_m[(s >= lane.entry_s_m) & (s <= lane.exit_s_m)])


@pytest.mark.skipif(not (SYNTH / "synth_0_039").is_dir(), reason="the shipped library networks/synth is absent")
def test_a_connector_that_bulges_out_of_the_node_shape_lies_inside_the_outline():
    # netconvert's node shape of synth_0_039 leaves out 10 m of the connector A1_in_1 -> A3_out_0.
    net = SYNTH / "synth_0_039" / "net.net.xml"
    inter = read_intersection(net, "C")
    (lane,) = [v for v in inter.lanes if v.lane_id == "A1_in_1>A3_out_0"]
    part = _junction_part(lane)
    assert part.difference(_node_shape(net, "C").buffer(1.0)).length > 8.0
    assert part.difference(_outline(inter).buffer(0.1)).length == 0
    assert check_intersection(inter) == []


@pytest.mark.skipif(not (SYNTH / "synth_0_004").is_dir(), reason="the shipped library networks/synth is absent")
def test_an_entrance_under_another_movements_connector_begins_before_it():
    # In synth_0_004 the connector A2_in_0 -> A4_out_0 runs across the mouth of arm A3, over 6 m of the stop
    # line of A3_in: the junction begins before it, so A3_in's entrance line lies 2.5 m up its lanes.
    net = SYNTH / "synth_0_004" / "net.net.xml"
    inter = read_intersection(net, "C")
    road = load_net(net).net.getEdge("A3_in")
    lane_ends = {lane.getID(): np.asarray(lane.getShape(), dtype=float)[-1] for lane in road.getLanes()}
    (entrance,) = [e for e in inter.entrances if e.entrance_id == "A3_in"]
    for lane in [v for v in inter.lanes if v.entrance_id == "A3_in"]:
        at_line = LineString(lane.centerline_xy_m).interpolate(lane.entry_s_m)
        assert at_line.distance(Point(lane_ends[lane.from_lane_id])) == pytest.approx(2.5, abs=0.05)
        assert LineString(entrance.line_xy_m).distance(at_line) < 0.05
    (over,) = [v for v in inter.lanes if v.lane_id == "A2_in_0>A4_out_0"]
    assert not _junction_part(over).intersects(LineString(entrance.line_xy_m))
    # Every other entrance stays where its road ends, every goal where its road begins.
    edge = load_net(net).net.getEdge
    for line, road, at in [(e.line_xy_m, e.road_id, -1) for e in inter.entrances if e.entrance_id != "A3_in"] + \
            [(g.line_xy_m, g.road_id, 0) for g in inter.goals]:
        ends = [Point(np.asarray(lane.getShape(), dtype=float)[at]) for lane in edge(road).getLanes()]
        assert min(LineString(line).distance(p) for p in ends) < 0.05, road
    assert check_intersection(inter) == []


def test_the_outline_does_not_depend_on_whether_u_turns_are_read(tmp_path):
    net = build_net(tmp_path, "dual", DUAL_NODES, DUAL_EDGES)
    with_u = read_intersection(net, "Xmm,Xmp,Xpm,Xpp")
    without_u = read_intersection(net, "Xmm,Xmp,Xpm,Xpp", include_uturns=False)
    assert len(without_u.lanes) < len(with_u.lanes)  # turning round through the inner roads
    np.testing.assert_array_equal(with_u.outline_xy_m, without_u.outline_xy_m)
