"""Intersections of several nodes: a hand-built roundabout read as one intersection, cluster specs,
bad clusters, drawn roundabouts and split junctions, labels through a ring, simulated end to end."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from conftest import build_net
from netgen.cli import main as netgen_main
from netgen.errors import InputError
from netgen.intersection import CLUSTER_JOIN_M, VirtualLane, intersections_equal
from netgen.lanegraph import LaneGraph, MapLane, build_intersections, cluster_kind
from netgen.sumo_net import discover_intersections, read_intersection
from netgen.synth import SynthConfig
from netgen.synth_cluster import build_cluster_junction
from simgen.cli import main as simgen_main
from simgen.dataset import read_map, trajectories
from simgen.demand import changes_lanes_inside
from simgen.label import PathMatcher

RING_R_M = 20.0
ARMS = {"E": 0.0, "N": 90.0, "W": 180.0, "S": 270.0}  # ring node R<arm> at this angle, arm outwards
ORDER = ["E", "N", "W", "S"]  # counter-clockwise: the ring runs E -> N -> W -> S -> E


def _ring_net(tmp: Path, arms=ORDER, exits=ORDER) -> Path:
    """A one-lane roundabout of radius 20 m: ring edges r<A><B> counter-clockwise, arm <A> 150 m long
    with edges <A>_in (to the ring) and <A>_out (away), out only for the arms in `exits`."""
    nodes, edges = [], []
    for a in ORDER:
        t = math.radians(ARMS[a])
        nodes.append(f'<node id="R{a}" x="{RING_R_M * math.cos(t):.2f}" y="{RING_R_M * math.sin(t):.2f}" type="priority"/>')
    for k, a in enumerate(ORDER):
        b = ORDER[(k + 1) % 4]
        t0, t1 = math.radians(ARMS[a]), math.radians(ARMS[a] + 90.0)
        arc = " ".join(f"{RING_R_M * math.cos(t):.2f},{RING_R_M * math.sin(t):.2f}" for t in np.linspace(t0, t1, 10))
        edges.append(f'<edge id="r{a}{b}" from="R{a}" to="R{b}" numLanes="1" speed="8" priority="3" shape="{arc}"/>')
    for a in arms:
        t = math.radians(ARMS[a])
        x, y = (RING_R_M + 150.0) * math.cos(t), (RING_R_M + 150.0) * math.sin(t)
        nodes.append(f'<node id="{a}" x="{x:.2f}" y="{y:.2f}" type="dead_end"/>')
        edges.append(f'<edge id="{a}_in" from="{a}" to="R{a}" numLanes="1" speed="13.9" priority="1"/>')
        if a in exits:
            edges.append(f'<edge id="{a}_out" from="R{a}" to="{a}" numLanes="1" speed="13.9" priority="1"/>')
    edges.append(f'<roundabout nodes="{" ".join("R" + a for a in ORDER)}" '
                 f'edges="{" ".join("r" + a + ORDER[(k + 1) % 4] for k, a in enumerate(ORDER))}"/>')
    return build_net(tmp, "ring", "\n".join(nodes), "\n".join(edges), ["--no-turnarounds", "true"])


@pytest.fixture(scope="module")
def ring_net(tmp_path_factory) -> Path:
    return _ring_net(tmp_path_factory.mktemp("ring"))


def test_a_roundabout_is_one_intersection_with_its_exits_where_roads_leave_the_ring(ring_net):
    it = read_intersection(ring_net, "roundabout:RS")
    assert it.junction_ids == ("RE", "RN", "RS", "RW")
    assert {g.goal_id for g in it.goals} == {"E_out", "N_out", "W_out", "S_out"}
    assert {e.entrance_id for e in it.entrances} == {"E_in", "N_in", "W_in", "S_in"}
    assert it.meta["cluster"] == "roundabout" and sorted(it.meta["inner_edges"]) == ["rEN", "rNW", "rSE", "rWS"]
    # Every entrance reaches every exit, its own by the full circle (a u-turn): 4 x 4 ways.
    assert len(it.lanes) == 16 and sum(v.is_uturn for v in it.lanes) == 4
    from_south = {v.goal_id: v for v in it.lanes if v.entrance_id == "S_in"}
    ring = lambda v: [p for p in v.via_ids if not p.startswith(":")]  # noqa: E731
    # Right-hand traffic, counter-clockwise: the first exit is the right turn, one ring edge on.
    assert ring(from_south["E_out"]) == ["rSE_0"]
    assert ring(from_south["N_out"]) == ["rSE_0", "rEN_0"]
    assert ring(from_south["W_out"]) == ["rSE_0", "rEN_0", "rNW_0"]
    assert ring(from_south["S_out"]) == ["rSE_0", "rEN_0", "rNW_0", "rWS_0"] and from_south["S_out"].is_uturn
    # Each quarter of the ring adds its arc (pi/2 * 20 m) to the connector.
    conn = [from_south[g].exit_s_m - from_south[g].entry_s_m for g in ("E_out", "N_out", "W_out", "S_out")]
    assert np.diff(conn) == pytest.approx([np.pi / 2 * RING_R_M] * 3, abs=4.0)
    without = read_intersection(ring_net, "roundabout:RS", include_uturns=False)
    assert len(without.lanes) == 12 and not any(v.is_uturn for v in without.lanes)


def test_the_three_ways_to_name_a_cluster_give_the_same_intersection(ring_net):
    by_ring = read_intersection(ring_net, "roundabout:RN", intersection_id="x")
    by_list = read_intersection(ring_net, "RW,RS,RN,RE", intersection_id="x")
    near = read_intersection(ring_net, "around:RN:40:50", intersection_id="x")
    assert intersections_equal(by_list, near)
    # A list of the ring's nodes is the roundabout too.
    assert by_ring.meta["cluster"] == by_list.meta["cluster"] == "roundabout"
    assert intersections_equal(by_ring, by_list)
    # A near cluster stops at long roads: the arm ends, 150 m out, stay outside.
    assert read_intersection(ring_net, "around:RN:200:50").junction_ids == ("RE", "RN", "RS", "RW")
    # Discovery lists the roundabout once, not its nodes.
    assert discover_intersections(ring_net, clusters=True) == ["roundabout:RE"]
    # One ring node alone is a junction too (of its entrance, the ring and its exit).
    assert read_intersection(ring_net, "RS").junction_ids == ("RS",)


@pytest.mark.parametrize("spec, message", [
    ("RN,XX", "no junction 'XX'"),
    ("RN,RS", "not connected"),
    ("around:RN:40", "must read around:NODE:RADIUS_M:MAX_EDGE_M"),
    ("roundabout:E", "no <roundabout> holds junction 'E'"),
    ("RN,,RS", "empty node id"),
])
def test_a_bad_cluster_is_one_clear_error(ring_net, spec, message):
    with pytest.raises(InputError, match=message):
        read_intersection(ring_net, spec)


def test_a_ring_without_exits_or_a_net_without_roundabouts_is_refused(tmp_path, four_arm_net):
    closed = _ring_net(tmp_path / "closed", exits=[])
    with pytest.raises(InputError, match="no road both enters and leaves"):
        read_intersection(closed, "roundabout:RN")
    with pytest.raises(InputError, match="has no <roundabout> element"):
        read_intersection(four_arm_net, "roundabout:C")


def test_a_roundabout_element_naming_a_node_the_network_lacks_is_refused(ring_net, tmp_path):
    text = ring_net.read_text()
    broken = tmp_path / "broken.net.xml"
    broken.write_text(text.replace('<roundabout nodes="RE RN RS RW"', '<roundabout nodes="RE RN RS RX"'))
    with pytest.raises(InputError, match="names no junction 'RX'"):
        read_intersection(broken, "roundabout:RN")


def test_netgen_show_names_a_bad_cluster_in_one_line_with_exit_2(ring_net, tmp_path, capsys):
    assert netgen_main(["show", str(ring_net), "--junction", "RN,RS", "--out", str(tmp_path / "x.png")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "not connected" in err and str(ring_net) in err
    assert netgen_main(["show", str(ring_net), "--out", str(tmp_path / "ring.png")]) == 0  # found by itself
    assert (tmp_path / "ring.png").stat().st_size > 10_000


def test_a_vehicle_that_circles_twice_is_labelled_by_where_it_leaves(ring_net):
    it = read_intersection(ring_net, "roundabout:RS")
    matcher = PathMatcher.of(it)
    right = next(v for v in it.lanes if v.entrance_id == "S_in" and v.goal_id == "E_out")
    inner = [p for p in right.via_ids]
    circle = [p for p in next(v for v in it.lanes if v.entrance_id == "S_in" and v.goal_id == "S_out").via_ids]
    # Round once (to the entry node again), then on to the first exit.
    twice = ["S_in_0", *circle, *inner[1:], "E_out_0"]
    assert matcher.match(twice) is right
    assert matcher.match(["S_in_0", *inner, "E_out_0"]) is right
    # Seen only inside, or never leaving: no label.
    assert matcher.match([*inner, "E_out_0"]) is None
    assert matcher.match(["S_in_0", *inner]) is None


def _bytes(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


@pytest.mark.parametrize("kind", ["roundabout", "split"])
def test_drawn_clusters_are_byte_identical_per_seed_and_read_as_one_intersection(kind, tmp_path):
    cfg = SynthConfig(seed=3)
    a = build_cluster_junction(kind, 1, tmp_path / "a", cfg)
    b = build_cluster_junction(kind, 1, tmp_path / "b", cfg)
    assert _bytes(a) == _bytes(b)
    assert _bytes(build_cluster_junction(kind, 2, tmp_path / "c", cfg)) != _bytes(a)
    meta = json.loads((a / "junction.json").read_text())
    it = read_intersection(a / "net.net.xml", meta["junction"])
    assert len(it.junction_ids) >= 2 and len(it.goals) >= 3
    arms_out = {e["edge_id"] for e in meta["edges"] if e["from_id"] in meta["cluster_nodes"]
                and e["to_id"] not in meta["cluster_nodes"]}
    assert {g.goal_id for g in it.goals} == arms_out  # exits only where roads leave the cluster


@pytest.mark.slow
def test_simulated_traffic_through_a_roundabout_is_labelled_by_the_exit_it_took(ring_net, tmp_path):
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "ring.net.xml").write_bytes(ring_net.read_bytes())
    (lib / "catalogue.json").write_text(json.dumps([
        {"id": "ring", "net": "ring.net.xml", "junction": "roundabout:RE", "split": "train"}]))
    out = tmp_path / "data"
    assert simgen_main(["run", "--networks", str(lib), "--out", str(out), "--preset", "small",
                        "--trajectories-train", "16", "--min-per-intersection", "16", "--sim-time-cap-s", "300"]) == 0
    assert simgen_main(["validate", str(out)]) == 0
    it = read_map(out, "ring")
    table = pq.read_table(out / "frames" / "ring.parquet").sort_by([("trajectory_id", "ascending"), ("frame", "ascending")])
    cols = table.to_pydict()
    trajs = trajectories(table)
    assert len(trajs) >= 16 and len({t.goal_id for t in trajs}) == 4
    inner = set(it.meta["inner_edges"])
    for t in trajs:
        seen = list(dict.fromkeys(x for x, tid in zip(cols["source_lane_id"], cols["trajectory_id"])
                                  if tid == t.trajectory_id))
        inside = [k for k, x in enumerate(seen) if x.startswith(":") or x.rsplit("_", 1)[0] in inner]
        # The lane after the last one inside is on the labelled exit.
        assert seen[inside[-1] + 1].rsplit("_", 1)[0] == t.goal_id


# --- lane graphs (Lanelet2, Argoverse 2, CommonRoad): the same rule ------------------------------------


def _lane(lane_id: str, pts, succ=(), pred=(), connector=False) -> MapLane:
    """A lane along the polyline `pts`, 3.5 m wide."""
    xy = np.asarray(pts, dtype=float)
    d = np.diff(xy, axis=0)
    n = np.stack([-d[:, 1], d[:, 0]], axis=1) / np.linalg.norm(d, axis=1, keepdims=True)
    n = np.vstack([n, n[-1:]])
    return MapLane(lane_id, xy, xy + 1.75 * n, xy - 1.75 * n, tuple(succ), tuple(pred), connector)


def _two_junctions(gap_m: float) -> LaneGraph:
    """A through road with a right turn at x = 0 and a left turn `gap_m` further on, joined by lane g."""
    x2 = 10.0 + gap_m
    lanes = [_lane("A", [(-100, 0), (0, 0)], succ=("c1", "c1r")),
             _lane("c1", [(0, 0), (10, 0)], succ=("g",), pred=("A",), connector=True),
             _lane("c1r", [(0, 0), (6, -4), (8, -10)], succ=("R",), pred=("A",), connector=True),
             _lane("R", [(8, -10), (8, -100)], pred=("c1r",)),
             _lane("g", [(10, 0), (x2, 0)], succ=("c2", "c2l"), pred=("c1",)),
             _lane("c2", [(x2, 0), (x2 + 10, 0)], succ=("B",), pred=("g",), connector=True),
             _lane("c2l", [(x2, 0), (x2 + 6, 4), (x2 + 8, 10)], succ=("L",), pred=("g",), connector=True),
             _lane("B", [(x2 + 10, 0), (x2 + 100, 0)], pred=("c2",)),
             _lane("L", [(x2 + 8, 10), (x2 + 8, 100)], pred=("c2l",))]
    return LaneGraph(lanes={v.lane_id: v for v in lanes})


def test_in_a_lane_graph_junctions_closer_than_20_m_are_one_intersection():
    close = build_intersections(_two_junctions(12.0), source="t", id_prefix="t")
    assert len(close) == 1 and close[0].meta["cluster"] == "nodes"
    assert {g.goal_id for g in close[0].goals} == {"xR", "xB", "xL"}  # not the road between them
    apart = build_intersections(_two_junctions(30.0), source="t", id_prefix="t")
    assert len(apart) == 2 and not any("cluster" in i.meta for i in apart)
    assert CLUSTER_JOIN_M == 20.0


def test_a_ring_of_connector_lanes_is_a_roundabout():
    ring = {f"r{k}": _lane(f"r{k}", [(10 * np.cos(a), 10 * np.sin(a)) for a in np.linspace(k, k + 1, 4) * np.pi / 2],
                           succ=(f"r{(k + 1) % 4}",), pred=(f"r{(k - 1) % 4}",), connector=True) for k in range(4)}
    graph = LaneGraph(lanes=ring)
    assert cluster_kind(graph, set(ring), parts=1) == "roundabout"
    assert cluster_kind(graph, {"r0", "r1"}, parts=1) is None
    assert cluster_kind(graph, {"r0", "r1"}, parts=2) == "nodes"


def test_a_cluster_entrance_gets_one_movement_s_rate_per_lane(ring_net):
    from simgen.demand import cluster_entrance_scale

    it = read_intersection(ring_net, "roundabout:RS")
    # One entering lane and four ways out of it (the full circle too): a quarter of the rate each.
    assert cluster_entrance_scale(it, it.lanes) == {e: 0.25 for e in ("E_in", "N_in", "S_in", "W_in")}
    assert cluster_entrance_scale(read_intersection(ring_net, "RS"), ()) == {}  # a single node: unchanged


def _twin_tees(tmp: Path, link_allow: str) -> Path:
    """Two tees 15 m apart (A west, B east), each with car arms north and south and one outwards; the
    road between them allows `link_allow` only."""
    nodes = ['<node id="A" x="0" y="0" type="priority"/>', '<node id="B" x="15" y="0" type="priority"/>']
    edges = [f'<edge id="ab" from="A" to="B" numLanes="1" speed="13.9" allow="{link_allow}"/>',
             f'<edge id="ba" from="B" to="A" numLanes="1" speed="13.9" allow="{link_allow}"/>']
    for node, x, out in (("A", 0.0, -150.0), ("B", 15.0, 165.0)):
        for arm, (ax, ay) in {"N": (x, 150.0), "S": (x, -150.0), "O": (out, 0.0)}.items():
            nodes.append(f'<node id="{node}{arm}" x="{ax}" y="{ay}" type="dead_end"/>')
            edges.append(f'<edge id="{node}{arm}_in" from="{node}{arm}" to="{node}" numLanes="1" speed="13.9"/>')
            edges.append(f'<edge id="{node}{arm}_out" from="{node}" to="{node}{arm}" numLanes="1" speed="13.9"/>')
    return build_net(tmp, f"twin_{link_allow}", "\n".join(nodes), "\n".join(edges), ["--no-turnarounds", "true"])


def test_only_a_car_road_joins_two_junctions_into_one_intersection(tmp_path):
    assert discover_intersections(_twin_tees(tmp_path, "passenger"), clusters=True) == ["A,B"]
    assert discover_intersections(_twin_tees(tmp_path, "pedestrian"), clusters=True) == ["A", "B"]


def _connections(net: Path) -> set[tuple[str, str, int]]:
    import xml.etree.ElementTree as ET

    return {(c.get("from"), c.get("to"), int(c.get("fromLane"))) for c in ET.parse(net).getroot().iter("connection")}


def test_on_a_drawn_two_lane_ring_both_lanes_leave_at_every_exit(tmp_path):
    # roundabout_0_004 of the library (seed 0): two ring lanes, ring segments a few metres long.
    folder = build_cluster_junction("roundabout", 4, tmp_path, SynthConfig(seed=0))
    meta = json.loads((folder / "junction.json").read_text())
    assert meta["params"]["ring_lanes"] == 2
    ring = {e["edge_id"] for e in meta["edges"] if e["edge_id"].startswith("ring")}
    conns = _connections(folder / "net.net.xml")
    exits = {(a, b) for a, b, _ in conns if a in ring and b not in ring}
    assert exits and all((a, b, 0) in conns and (a, b, 1) in conns for a, b in exits)
    # The ring itself still runs on in both lanes.
    assert all((a, b, lane) in conns for a, b, _ in conns if a in ring and b in ring for lane in (0, 1))


def test_on_a_drawn_divided_road_crossing_the_median_has_the_right_of_way(tmp_path):
    folder = build_cluster_junction("split", 0, tmp_path, SynthConfig(seed=0))  # split_0_000 of the library
    meta = json.loads((folder / "junction.json").read_text())
    assert meta["layout"] == "dual_crossing"
    prio = {e["edge_id"]: e["priority"] for e in meta["edges"]}
    medians = [p for e, p in prio.items() if e.endswith("_mid")]
    assert len(medians) == 4 and min(medians) > max(p for e, p in prio.items() if not e.endswith("_mid"))
    assert {n["type"] for n in meta["nodes"] if n["node_id"] in meta["cluster_nodes"]} == {"priority"}


# --- driving the paths that change lanes on an inner road ----------------------------------------


def _path(*pieces: str) -> VirtualLane:
    return VirtualLane("p", "X_out", "A_in", "A_in_1", "X_out_0", tuple(pieces), np.zeros((2, 2)), 0.0, 1.0)


def test_a_path_that_changes_lanes_late_on_a_ring_is_asked_for_its_lane_from_the_first_ring_road():
    from simgen.simulate import inner_lane_targets

    # Ring roads r1 -> r2 -> r3, two lanes each, lane k running on into lane k.
    def ring(lane_id):
        road, k = lane_id.rsplit("_", 1)
        nxt = {"r1": "r2", "r2": "r3"}.get(road)
        return {f"{nxt}_{k}"} if nxt else set()

    late = _path(":n1_0_0", "r1_1", ":n2_0_0", "r2_1", ":n3_0_0", "r3_1", "r3_0", ":n4_0_0")
    assert inner_lane_targets(late, ring) == {"r1": 0, "r2": 0, "r3": 0}

    # Where r1's outer lane does not run on into r2's, the change cannot come before r2.
    def broken(lane_id):
        return set() if lane_id == "r1_0" else ring(lane_id)

    assert inner_lane_targets(late, broken) == {"r1": 1, "r2": 0, "r3": 0}


def test_a_path_that_keeps_its_lane_or_crosses_one_node_is_left_to_the_drivers():
    from simgen.simulate import inner_lane_targets

    assert inner_lane_targets(_path(":n1_0_0", "r1_1", ":n2_0_0", "r2_1", ":n3_0_0"), lambda lane: set()) == {}
    assert inner_lane_targets(_path(":c_3_0", ":c_3_1"), lambda lane: set()) == {}


@pytest.mark.slow
def test_every_path_that_changes_lanes_between_two_staggered_nodes_is_driven(tmp_path):
    # split_0_001 of the library (seed 0): two nodes joined by a two-lane road 13 m long.
    folder = build_cluster_junction("split", 1, tmp_path / "net", SynthConfig(seed=0))
    meta = json.loads((folder / "junction.json").read_text())
    assert meta["layout"] == "staggered"
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "catalogue.json").write_text(json.dumps([
        {"id": "st", "net": str(folder / "net.net.xml"), "junction": meta["junction"], "split": "train"}]))
    out = tmp_path / "data"
    assert simgen_main(["run", "--networks", str(lib), "--out", str(out), "--preset", "small",
                        "--trajectories-train", "24", "--sim-time-cap-s", "600"]) == 0
    it = read_map(out, "st")
    changing = {vl.lane_id for vl in it.lanes if changes_lanes_inside(vl.via_ids)}
    assert len(changing) >= 8
    driven = set(pq.read_table(out / "frames" / "st.parquet", columns=["lane_label_id"]).column(0).to_pylist())
    assert changing <= driven
