"""netgen.lanegraph: which lane a point lies on, and the pieces of a lane a map splits into segments."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from netgen.lanegraph import LaneGraph, MapLane, lane_index_at, unbranched_upstream, with_links_both_ways

W_M = 3.5


def lane_at(graph: LaneGraph, xy_m, lane_ids) -> np.ndarray:
    """The ids lane_index_at points to; None where no lane holds the point."""
    return np.array([*lane_ids, None], dtype=object)[lane_index_at(graph, np.asarray(xy_m), lane_ids)]


def _lane(lane_id: str, x0: float, x1: float, y: float, succ=(), pred=(), connector=False) -> MapLane:
    """A straight lane along +x from x0 to x1, centred on y."""
    xs = np.array([x0, x1])
    return MapLane(lane_id, np.stack([xs, [y, y]], 1), np.stack([xs, [y + W_M / 2] * 2], 1),
                   np.stack([xs, [y - W_M / 2] * 2], 1), tuple(succ), tuple(pred), connector)


def _graph() -> LaneGraph:
    # Two lanes side by side (r right, l left) at x 0..20. Before r: r1 (-10..0) and r0 (-30..-10), a
    # lane cut into segments; before r0 a connector of the junction upstream. Before l: m, which also
    # leads to the lane beside it, so it is a branch of its own.
    lanes = [_lane("r", 0, 20, 0, pred=("r1",)), _lane("l", 0, 20, W_M, pred=("m",)),
             _lane("r1", -10, 0, 0, succ=("r",), pred=("r0",)), _lane("r0", -30, -10, 0, succ=("r1",), pred=("c",)),
             _lane("c", -40, -30, 0, succ=("r0",), connector=True),
             _lane("m", -10, 0, W_M, succ=("l", "x"), pred=())]
    return LaneGraph(lanes={v.lane_id: v for v in lanes})


def test_a_point_gets_the_lane_whose_area_holds_it():
    pts = np.array([[10.0, 0.3], [10.0, W_M - 0.2], [10.0, 1.6], [10.0, 9.0], [25.0, 0.0]])
    assert list(lane_at(_graph(), pts, ["r", "l"])) == ["r", "l", "r", None, None]


def test_where_areas_overlap_the_nearest_centreline_wins():
    g = _graph()
    g.lanes["o"] = _lane("o", 0, 20, 2.5)  # overlaps r between y 0.75 and 1.75
    pts = np.array([[10.0, 1.0], [10.0, 1.5], [10.0, 2.0]])
    assert list(lane_at(g, pts, ["r", "o"])) == ["r", "o", "o"]


def test_only_the_candidate_lanes_count_and_unknown_ids_never_match():
    pts = np.array([[10.0, 0.0], [-5.0, 0.0]])
    assert list(lane_at(_graph(), pts, ["l", "r^"])) == [None, None]
    assert list(lane_at(_graph(), pts, ["r1", "r"])) == ["r", "r1"]
    assert lane_at(_graph(), np.zeros((0, 2)), ["r"]).shape == (0,)


def test_the_pieces_before_a_lane_that_lead_only_to_it():
    g = _graph()
    assert unbranched_upstream(g, "r", 100.0) == ["r1", "r0"]  # the connector before r0 ends the walk
    assert unbranched_upstream(g, "r", 25.0) == ["r1"]        # r (20 m) and r1 (10 m) reach 25 m back
    assert unbranched_upstream(g, "r", 15.0) == []            # r alone does
    assert unbranched_upstream(g, "l", 100.0) == []           # m branches to another lane too
    assert unbranched_upstream(g, "r^", 100.0) == []          # a stub the graph does not hold


def test_where_the_source_flags_no_connectors_a_fork_or_a_merge_ends_the_walk():
    # Unflagged (Lanelet2 without turn tags): c forks off q beside c2, so c is the junction upstream.
    lanes = [_lane("r", 0, 20, 0, pred=("r1",)), _lane("r1", -10, 0, 0, succ=("r",), pred=("r0",)),
             _lane("r0", -30, -10, 0, succ=("r1",), pred=("c",)), _lane("c", -40, -30, 0, succ=("r0",), pred=("q",)),
             _lane("c2", -40, -30, 5, succ=(), pred=("q",)), _lane("q", -60, -40, 0, succ=("c", "c2"))]
    g = LaneGraph(lanes={v.lane_id: replace(v, is_connector=None) for v in lanes})
    assert unbranched_upstream(g, "r", 100.0) == ["r1", "r0"]
    g.lanes["r0"] = replace(g.lanes["r0"], predecessors=("c", "m"))  # two roads merge into r0
    assert unbranched_upstream(g, "r", 100.0) == ["r1", "r0"]
    g.lanes["r1"] = replace(g.lanes["r1"], predecessors=("r0", "m"))
    assert unbranched_upstream(g, "r", 100.0) == ["r1"]


def test_a_point_on_a_shared_bound_is_on_a_lane():
    # on the bound between r and l, and on the seam between r1 and r
    got = lane_at(_graph(), np.array([[10.0, W_M / 2], [0.0, 0.0]]), ["r", "l", "r1"])
    assert got[0] in ("r", "l") and got[1] in ("r", "r1")


def test_a_link_listed_on_one_end_only_counts_on_both():
    # a names c as successor, c names no predecessor; c names b as successor, b already names c back.
    lanes = {v.lane_id: v for v in [_lane("a", -10, 0, 0, succ=("c",)), _lane("c", 0, 10, 0, succ=("b",), connector=True),
                                     _lane("b", 10, 20, 0, pred=("c",)), _lane("d", 10, 20, 5, pred=("c",))]}
    out = with_links_both_ways(lanes)
    assert out["c"].predecessors == ("a",)
    assert out["c"].successors == ("b", "d")   # d named c only from its own end
    assert out["b"].predecessors == ("c",)     # no link counted twice
    assert out["a"].successors == ("c",) and out["a"].predecessors == ()
    assert out["c"].is_connector and out["c"] is not lanes["c"] and lanes["c"].predecessors == ()


def _along(lane_id: str, center_xy, succ=(), pred=(), connector=False) -> MapLane:
    """A lane along a (P, 2) centreline, its bounds W_M / 2 to either side."""
    from netgen.geometry import offset_polyline

    c = np.asarray(center_xy, dtype=float)
    return MapLane(lane_id, c, offset_polyline(c, W_M / 2), offset_polyline(c, -W_M / 2), tuple(succ), tuple(pred),
                   connector)


def test_the_outline_follows_the_connectors_so_a_long_one_swallows_no_entrance():
    # From the west, "in" (ending at x=0) goes straight on (c1) or left (c2). From the east, "inE" turns into a
    # connector drawn 60 m long (c3, x 20 -> -40) beside "in": the convex hull of the connectors would hold the
    # end of "in", its entrance line and the 3 m before it.
    from netgen.check import check_intersection
    from netgen.lanegraph import build_intersections
    from shapely.geometry import LineString, Polygon

    lanes = [_along("in", [(-60, -1.75), (0, -1.75)], succ=("c1", "c2")),
             _along("c1", [(0, -1.75), (20, -1.75)], succ=("outE",), pred=("in",), connector=True),
             _along("c2", [(0, -1.75), (6, -1.75), (8.25, 2), (8.25, 10)], succ=("outN",), pred=("in",), connector=True),
             _along("outE", [(20, -1.75), (60, -1.75)], pred=("c1",)),
             _along("outN", [(8.25, 10), (8.25, 50)], pred=("c2",)),
             _along("inE", [(60, 1.75), (20, 1.75)], succ=("c3",)),
             _along("c3", [(20, 1.75), (-40, 1.75)], succ=("outW",), pred=("inE",), connector=True),
             _along("outW", [(-40, 1.75), (-80, 1.75)], pred=("c3",))]
    (inter,) = build_intersections(LaneGraph(lanes={v.lane_id: v for v in lanes}), source="test", id_prefix="t")
    entrance = next(e for e in inter.entrances if e.entrance_id == "ein")
    outline = Polygon(inter.outline_xy_m)
    assert LineString(entrance.line_xy_m).intersection(outline.buffer(-0.1)).length == 0
    assert outline.exterior.distance(LineString(entrance.line_xy_m)) < 0.1
    assert check_intersection(inter) == []


def _two_crossings_joined() -> LaneGraph:
    """Crossings A (x 0..10) and B (x 20..30) on an east-west road; A has an arm north, B one south. Eastbound
    between them one 10 m lane r1 (so the two are one intersection), westbound the same 10 m drawn as three
    pieces w1, w2, w3: a road between the crossings that leads nowhere else."""
    c = True
    lanes = [_along("aW", [(-50, -1.75), (0, -1.75)], succ=("a1", "a2")),
             _along("a1", [(0, -1.75), (10, -1.75)], succ=("r1",), pred=("aW",), connector=c),
             _along("a2", [(0, -1.75), (5, -1.75), (6.75, 3), (6.75, 10)], succ=("aN",), pred=("aW",), connector=c),
             _along("a3", [(10, 1.75), (0, 1.75)], succ=("outW",), pred=("w3",), connector=c),
             _along("a4", [(10, 1.75), (8, 2.5), (6.75, 5), (6.75, 10)], succ=("aN",), pred=("w3",), connector=c),
             _along("outW", [(0, 1.75), (-50, 1.75)], pred=("a3",)),
             _along("aN", [(6.75, 10), (6.75, 50)], pred=("a2", "a4")),
             _along("r1", [(10, -1.75), (20, -1.75)], succ=("b1", "b2"), pred=("a1",)),
             _along("w1", [(20, 1.75), (17, 1.75)], succ=("w2",), pred=("b3",)),
             _along("w2", [(17, 1.75), (13, 1.75)], succ=("w3",), pred=("w1",)),
             _along("w3", [(13, 1.75), (10, 1.75)], succ=("a3", "a4"), pred=("w2",)),
             _along("b1", [(20, -1.75), (30, -1.75)], succ=("outE",), pred=("r1",), connector=c),
             _along("b2", [(20, -1.75), (22, -2.5), (23.25, -5), (23.25, -10)], succ=("bS",), pred=("r1",), connector=c),
             _along("b3", [(30, 1.75), (20, 1.75)], succ=("w1",), pred=("bE",), connector=c),
             _along("b4", [(30, 1.75), (25, 1.75), (23.25, -3), (23.25, -10)], succ=("bS",), pred=("bE",), connector=c),
             _along("outE", [(30, -1.75), (70, -1.75)], pred=("b1",)),
             _along("bE", [(70, 1.75), (30, 1.75)], succ=("b3", "b4")),
             _along("bS", [(23.25, -10), (23.25, -50)], pred=("b2", "b4"))]
    return LaneGraph(lanes={v.lane_id: replace(v, is_connector=bool(v.is_connector)) for v in lanes})


def test_a_road_between_two_joined_crossings_is_inner_however_it_is_cut():
    from netgen.check import check_intersection
    from netgen.lanegraph import build_intersections

    (inter,) = build_intersections(_two_crossings_joined(), source="test", id_prefix="t")
    assert {"w1", "w2", "w3", "r1"} <= set(inter.junction_ids)
    assert sorted(g.goal_id for g in inter.goals) == ["xaN", "xbS", "xoutE", "xoutW"]
    assert sorted(e.entrance_id for e in inter.entrances) == ["eaW", "ebE"]
    assert check_intersection(inter) == []


def test_an_entrance_whose_lanes_end_staggered_is_a_line_where_the_first_ends():
    # Eastbound, in0 (right) ends at x=0, in1 (left) 6 m further in; both go on into out0, in1 also turns left.
    # A line from end to end would cut across the connector after in0.
    from netgen.check import check_intersection
    from netgen.lanegraph import build_intersections

    lanes = [_along("in0", [(-50, -5.25), (0, -5.25)], succ=("c0",)),
             _along("in1", [(-50, -1.75), (6, -1.75)], succ=("c1", "c2")),
             _along("c0", [(0, -5.25), (20, -5.25)], succ=("out0",), pred=("in0",), connector=True),
             _along("c1", [(6, -1.75), (12, -1.75), (20, -5.25)], succ=("out0",), pred=("in1",), connector=True),
             _along("c2", [(6, -1.75), (12, -1.75), (14.25, 3), (14.25, 10)], succ=("outN",), pred=("in1",),
                    connector=True),
             _along("out0", [(20, -5.25), (60, -5.25)], pred=("c0", "c1")),
             _along("outN", [(14.25, 10), (14.25, 50)], pred=("c2",))]
    (inter,) = build_intersections(LaneGraph(lanes={v.lane_id: v for v in lanes}), source="test", id_prefix="t")
    (entrance,) = inter.entrances
    assert entrance.lane_ids == ("in0", "in1")
    np.testing.assert_allclose(entrance.line_xy_m, [(0.0, -7.0), (0.0, 0.0)], atol=1e-9)
    assert check_intersection(inter) == []


# --- rings ---------------------------------------------------------------------------------------

R_M = 15.0  # the ring's centreline radius; arms k = 0..3 leave at 90 k degrees, the ring driven anticlockwise


def _at(r_m: float, deg: float, side_m: float = 0.0) -> tuple[float, float]:
    """The point r_m out along the direction deg, moved side_m anticlockwise across it."""
    a = np.radians(deg)
    return (r_m * np.cos(a) - side_m * np.sin(a), r_m * np.sin(a) + side_m * np.cos(a))


def _arc(deg0: float, deg1: float, r_m: float = R_M) -> list:
    return [_at(r_m, d) for d in np.linspace(deg0, deg1, 9)]


def _roundabout(tagged_mouths=(0, 1, 2, 3), taper: bool = False, tee_road_m: float | None = None,
                tee_connectors: bool = False) -> LaneGraph:
    """A single-lane ring of radius R_M with four two-way arms. At arm k the ring piece p_k runs past the mouth
    (90 k -/+ 25 deg), the ordinary ring lanelet r_k on to the next arm; the arm's entering lane in_k turns in
    through connector e_k, the exit connector x_k leaves for out_k. `tagged_mouths`: the arms whose p_k is a
    connector (the others are ordinary lanelets). `taper`: r_1 runs out into x_2 only, and p_2 has no
    predecessor: it starts on r_1's inner bound with no width (a lane added from a node of r_1's bound).
    `tee_road_m`: arm 0 (in_0 now a0, out_0 b0) meets a T junction (a side road north, the arm going on east)
    whose box begins tee_road_m out from the ring's centreline; a0 and b0 link straight to the ring (e_0 and
    x_0 part of them), or with `tee_connectors` through e_0 and x_0."""
    lanes = []
    for k in range(4):
        th = 90.0 * k
        p_pred = () if taper and k == 2 else (f"r{(k - 1) % 4}",)
        lanes += [_along(f"p{k}", _arc(th - 25, th + 25), succ=(f"r{k}",), pred=p_pred, connector=k in tagged_mouths),
                  _along(f"r{k}", _arc(th + 25, th + 65), pred=(f"p{k}", f"e{k}"),
                         succ=(f"x{(k + 1) % 4}",) if taper and k == 1 else (f"p{(k + 1) % 4}", f"x{(k + 1) % 4}"))]
        far = R_M + 40 if k or tee_road_m is None else R_M + tee_road_m
        lanes += [_along(f"in{k}", [_at(far, th, 1.75), _at(R_M + 10, th, 1.75)], succ=(f"e{k}",)),
                  _along(f"e{k}", [_at(R_M + 10, th, 1.75), _at(R_M + 4, th + 12), _at(R_M, th + 25)],
                         succ=(f"r{k}",), pred=(f"in{k}",), connector=True),
                  _along(f"x{k}", [_at(R_M, th - 25), _at(R_M + 4, th - 12), _at(R_M + 10, th, -1.75)],
                         succ=(f"out{k}",), pred=(f"r{(k - 1) % 4}",), connector=True),
                  _along(f"out{k}", [_at(R_M + 10, th, -1.75), _at(far, th, -1.75)], pred=(f"x{k}",))]
    if taper:
        p2 = next(v for v in lanes if v.lane_id == "p2")
        c = np.array([_at(R_M - 1.75, 150.0), _at(R_M, 165.0), *_arc(175, 205)])
        p2 = _along("p2", c, succ=p2.successors, connector=p2.is_connector)
        left, right = p2.left_xy_m.copy(), p2.right_xy_m.copy()
        left[0] = right[0] = c[0]  # no width where it starts
        lanes = [v for v in lanes if v.lane_id != "p2"] + [replace(p2, left_xy_m=left, right_xy_m=right)]
    if tee_road_m is not None:
        x0 = R_M + tee_road_m  # the T's box: x0 .. x0 + 10, the side road leaving north at x0 + 5
        by_id = {v.lane_id: v for v in lanes}
        a0, b0 = by_id.pop("in0"), by_id.pop("out0")
        if tee_connectors:
            a0, b0 = replace(a0, lane_id="a0", predecessors=("t1", "t5")), replace(b0, lane_id="b0", successors=("t3", "t4"))
            by_id["e0"] = replace(by_id["e0"], predecessors=("a0",))
            by_id["x0"] = replace(by_id["x0"], successors=("b0",))
        else:
            e0, x0_ = by_id.pop("e0"), by_id.pop("x0")
            a0 = _along("a0", [*a0.centerline_xy_m[:-1], *e0.centerline_xy_m], succ=("r0",), pred=("t1", "t5"))
            b0 = _along("b0", [*x0_.centerline_xy_m, *b0.centerline_xy_m[1:]], succ=("t3", "t4"), pred=("r3",))
            by_id["r0"] = replace(by_id["r0"], predecessors=("p0", "a0"))
            by_id["r3"] = replace(by_id["r3"], successors=("p0", "b0"))
        lanes = [*by_id.values(), a0, b0,
                 _along("inE", [(x0 + 50, 1.75), (x0 + 10, 1.75)], succ=("t1", "t2")),
                 _along("outE", [(x0 + 10, -1.75), (x0 + 50, -1.75)], pred=("t3", "t6")),
                 _along("inN", [(x0 + 3.25, 45), (x0 + 3.25, 5)], succ=("t5", "t6")),
                 _along("outN", [(x0 + 6.75, 5), (x0 + 6.75, 45)], pred=("t2", "t4")),
                 _along("t1", [(x0 + 10, 1.75), (x0, 1.75)], succ=("a0",), pred=("inE",), connector=True),
                 _along("t2", [(x0 + 10, 1.75), (x0 + 7.5, 2.5), (x0 + 6.75, 5)], succ=("outN",), pred=("inE",),
                        connector=True),
                 _along("t3", [(x0, -1.75), (x0 + 10, -1.75)], succ=("outE",), pred=("b0",), connector=True),
                 _along("t4", [(x0, -1.75), (x0 + 5, -1.0), (x0 + 6.75, 5)], succ=("outN",), pred=("b0",),
                        connector=True),
                 _along("t5", [(x0 + 3.25, 5), (x0 + 2.5, 2.5), (x0, 1.75)], succ=("a0",), pred=("inN",),
                        connector=True),
                 _along("t6", [(x0 + 3.25, 5), (x0 + 5, -1.0), (x0 + 10, -1.75)], succ=("outE",), pred=("inN",),
                        connector=True)]
    return LaneGraph(lanes={v.lane_id: replace(v, is_connector=bool(v.is_connector)) for v in lanes})


def _one_roundabout(graph: LaneGraph):
    from netgen.check import check_map
    from netgen.lanegraph import build_intersections

    inters = build_intersections(graph, source="test", id_prefix="t")
    assert check_map(inters) == []
    (inter,) = [i for i in inters if i.meta.get("cluster") == "roundabout"]
    assert {f"p{k}" for k in range(4)} | {f"r{k}" for k in range(4)} <= set(inter.junction_ids)
    return inters, inter


@pytest.mark.parametrize("tagged_mouths", [(), (1, 2, 3)])
def test_a_ring_of_ordinary_lanelets_is_one_roundabout(tagged_mouths):
    # Only the arms' connectors are tagged: the old rule found no junction in the ring (none tagged), or
    # one of "nodes" with a goal line on the ring (r3, the lanelet past the untagged mouth, was its exit).
    inters, inter = _one_roundabout(_roundabout(tagged_mouths))
    assert len(inters) == 1
    assert sorted(g.goal_id for g in inter.goals) == [f"xout{k}" for k in range(4)]
    assert sorted(e.entrance_id for e in inter.entrances) == [f"ein{k}" for k in range(4)]
    assert {(v.from_lane_id, v.to_lane_id) for v in inter.lanes} == {(f"in{a}", f"out{b}") for a in range(4)
                                                                    for b in range(4)}


def test_chains_that_close_a_ring_only_across_a_lane_added_from_a_bound_are_one_roundabout():
    # r1 runs out into arm 2 only; p2, the ring on past arm 2, has no predecessor: it starts on r1's inner bound.
    # No successor chain closes: the old rule read the ring as "nodes", with an entrance (a stub) inside it.
    inters, inter = _one_roundabout(_roundabout(taper=True))
    assert len(inters) == 1
    assert sorted(e.entrance_id for e in inter.entrances) == [f"ein{k}" for k in range(4)]
    assert not any(v.from_lane_id == "p2^" for v in inter.lanes)


def test_a_junction_within_one_queue_of_a_ring_is_part_of_it():
    # Arm 0's lanes a0 and b0 link the ring's ordinary lanelets, straight or through connectors, to a T junction:
    # 15 m out from the ring's centreline (a0 and b0 17 m long, straight, or 5 m after the connectors), the old
    # rule read the T on its own with an exit (a0) into the ring, or the T and arm 0's connectors as "nodes"
    # with exit r0 and entrance r3 on the ring.
    for tee_connectors in (False, True):
        inters, inter = _one_roundabout(_roundabout((), tee_road_m=15.0, tee_connectors=tee_connectors))
        assert len(inters) == 1
        assert {"a0", "b0", "t1", "t6"} <= set(inter.junction_ids)
        assert sorted(g.goal_id for g in inter.goals) == ["xout1", "xout2", "xout3", "xoutE", "xoutN"]
        assert sorted(e.entrance_id for e in inter.entrances) == ["ein1", "ein2", "ein3", "einE", "einN"]
    # 30 m of road between the T and the ring's connectors is more than a queue (CLUSTER_JOIN_M): two junctions.
    inters, inter = _one_roundabout(_roundabout((), tee_road_m=40.0, tee_connectors=True))
    (tee,) = [i for i in inters if i is not inter]
    assert "ea0" in {e.entrance_id for e in inter.entrances} and "xa0" in {g.goal_id for g in tee.goals}


def test_a_loop_round_a_block_or_along_a_divided_road_is_no_ring():
    from netgen.lanegraph import ring_lanes

    # Two-way streets round a 60 m block, left turns at its corners: the loop of left turns holds the far
    # half of every street. A divided road 80 m long with a u-turn at either end: a loop round no centre.
    block = []
    for k in range(4):  # side k of the square, corner b_k to b_(k+1), driven anticlockwise (d), n into the block
        a, b = np.array(_at(42.4, 45 + 90 * k)), np.array(_at(42.4, 135 + 90 * k))
        d = (b - a) / np.linalg.norm(b - a)
        n = np.array([-d[1], d[0]])
        block += [_along(f"s{k}", [a + 8 * d - 1.75 * n, b - 8 * d - 1.75 * n], succ=(f"l{k}",), pred=(f"l{(k - 1) % 4}",)),
                  _along(f"o{k}", [b - 8 * d + 1.75 * n, a + 8 * d + 1.75 * n]),  # the street's other half
                  _along(f"l{k}", [b - 8 * d - 1.75 * n, b + 1.75 * d - 1.75 * n, b + 8 * n + 1.75 * d],
                         succ=(f"s{(k + 1) % 4}",), pred=(f"s{k}",), connector=True)]
    assert ring_lanes(LaneGraph(lanes={v.lane_id: v for v in block})) == []
    road = [_along("east", [(0, -4), (80, -4)], succ=("u1",), pred=("u0",)),
            _along("u1", [(80, -4), (86, 0), (80, 4)], succ=("west",), pred=("east",), connector=True),
            _along("west", [(80, 4), (0, 4)], succ=("u0",), pred=("u1",)),
            _along("u0", [(0, 4), (-6, 0), (0, -4)], succ=("east",), pred=("west",), connector=True)]
    assert ring_lanes(LaneGraph(lanes={v.lane_id: v for v in road})) == []
    ring = _roundabout()
    assert ring_lanes(ring) == [{f"p{k}" for k in range(4)} | {f"r{k}" for k in range(4)}]
