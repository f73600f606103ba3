"""Lane-graph maps (Lanelet2, CommonRoad) -> SUMO plain XML -> netconvert, so simgen can drive on real geometry.

Each chain of road lanelets between junctions becomes SUMO edges: lanelets side by side in the same
direction (sharing a bound, or with a strip of at most GAP_JOIN_M between them) form one multi-lane
edge (lane 0 = rightmost), each lane with its lanelet's centre line as its shape. Every junction (a
cluster of connector lanelets, as the importers find them; for CommonRoad, each intersection of the
map model) becomes one SUMO node whose shape is the connectors' area, so netconvert cuts no road back
and SUMO's entries and goal lines lie where the map model's do; each connector path becomes a
connection whose internal-lane shape is the connector's centre line. Coordinates stay in the map's
metric frame (offset normalisation off), so the SUMO network overlays the map model and tracks.
Limits: lanelets that split or merge along a road (lane additions) are kept as separate edges joined
at a plain node, and regulatory elements other than traffic lights are not carried over.
Beside the network, `lane_ids.json` names the map lane of every SUMO road lane (`e12_1` -> `13`), so
that labels on the SUMO network can be compared with labels on the map (intent.studies.roundtrip).
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np
import shapely

from netgen.commonroad_map import commonroad_intersections, read_commonroad_map
from netgen.lanegraph import LaneGraph, MapLane, cluster_connectors, derive_connectors
from netgen.lanelet2_map import read_lanelet2
from netgen.errors import InputError
from netgen.geometry import arc_length_m
from netgen.safe_read import load_json
from netgen.sumo_tools import NET_NAME, run_netconvert, stable_header
from netgen.intersection import CLUSTER_JOIN_M, ControlType

NODE_MERGE_M = 1.0  # lanelet end points closer than this share a SUMO node
# Lanes of one direction with an unmapped strip between them (a channelising island, a lane the map
# leaves out) are one road if the strip is at most this wide along their whole length: one SUMO edge
# whose lanes keep their own shapes, so that SUMO sees the exits the map model sees.
GAP_JOIN_M = 4.0
LANE_IDS_NAME = "lane_ids.json"


@dataclass(frozen=True)
class _Edge:
    edge_id: str
    lanes: tuple[str, ...]  # lanelet ids, rightmost first
    from_node: str
    to_node: str


def is_lanelet2(path: Path) -> bool:
    """Whether an .osm file holds Lanelet2 `type=lanelet` relations (and not plain OSM roads)."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(4_000_000)
    except OSError:
        return False
    return b'v="lanelet"' in head or b"v='lanelet'" in head


def _fmt(xy: np.ndarray) -> str:
    return " ".join(f"{x:.2f},{y:.2f}" for x, y in xy)


def _width_m(lane: MapLane) -> float:
    n = 11
    s_l, s_r = arc_length_m(lane.left_xy_m), arc_length_m(lane.right_xy_m)
    q = np.linspace(0, 1, n)
    left = np.stack([np.interp(q * s_l[-1], s_l, lane.left_xy_m[:, k]) for k in range(2)], axis=1)
    right = np.stack([np.interp(q * s_r[-1], s_r, lane.right_xy_m[:, k]) for k in range(2)], axis=1)
    return float(np.clip(np.median(np.linalg.norm(left - right, axis=1)), 2.0, 6.0))


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    """The same bound polyline (one lanelet's left is its neighbour's right)."""
    return a.shape == b.shape and bool(np.allclose(a, b, atol=0.05))


def _parallel_groups(graph: LaneGraph, road_ids: list[str]) -> list[list[str]]:
    """Road lanelets that share a bound in the same direction (a's left is b's right) form one edge."""
    lanes = graph.lanes
    parent = {i: i for i in road_ids}

    def find(i):
        while parent[i] != i:
            i = parent[i]
        return i

    for a in road_ids:
        for b in road_ids:
            if a >= b:
                continue
            la, lb = lanes[a], lanes[b]
            for x, y in ((la, lb), (lb, la)):
                if _same(x.left_xy_m, y.right_xy_m):
                    parent[find(a)] = find(b)
    groups: dict[str, list[str]] = {}
    for i in road_ids:
        groups.setdefault(find(i), []).append(i)
    out = []
    for g in groups.values():
        # Rightmost first: a lane whose right bound is nobody's left bound in the group.
        order = []
        rest = set(g)
        cur = next((i for i in g if not any(_same(lanes[i].right_xy_m, lanes[j].left_xy_m) for j in g if j != i)), g[0])
        while cur is not None:
            order.append(cur)
            rest.discard(cur)
            cur = next((j for j in rest if _same(lanes[cur].left_xy_m, lanes[j].right_xy_m)), None)
        out.append(order + sorted(rest))
    return sorted(out)


@dataclass(frozen=True)
class PlainNetwork:
    """A lane graph as SUMO plain XML: the three file texts, the junction count and the lane names."""

    nodes: str
    edges: str
    connections: str
    junctions: int
    lane_ids: dict[str, str]  # SUMO road lane id -> the map lane it was built from


def _side_gap_m(right: MapLane, left: MapLane, n: int = 11) -> float | None:
    """Largest distance from `right`'s left bound to `left`'s right bound at n points along both, if
    `left` runs beside it on its left in the same direction; None if it does not."""
    def at(xy: np.ndarray) -> np.ndarray:
        s = arc_length_m(xy)
        q = np.linspace(0.0, s[-1], n)
        return np.stack([np.interp(q, s, xy[:, k]) for k in range(2)], axis=1)  # [n, 2]

    a, b = at(right.left_xy_m), at(left.right_xy_m)
    ta, tb = np.gradient(a, axis=0), np.gradient(b, axis=0)
    if np.any(np.sum(ta * tb, axis=1) <= np.cos(np.radians(20.0)) * np.linalg.norm(ta, axis=1) * np.linalg.norm(tb, axis=1)):
        return None
    normal = np.stack([-ta[:, 1], ta[:, 0]], axis=1) / np.linalg.norm(ta, axis=1, keepdims=True)  # [n, 2] to the left
    if np.any(np.sum((b - a) * normal, axis=1) < -0.05):
        return None
    return float(np.max(np.linalg.norm(b - a, axis=1)))


def _area(graph: LaneGraph, cluster: list[str]) -> np.ndarray:
    """The junction's outline (P, 2): the outer ring of its connector lanelets' union, so that SUMO's
    junction covers what the map's does and edges begin and end where its lanelets do."""
    area = shapely.union_all([graph.lanes[c].polygon for c in cluster]).buffer(0.05)
    if area.geom_type != "Polygon":
        area = area.convex_hull
    return np.asarray(area.simplify(0.2).exterior.coords)[:-1]


def _join_across_gaps(graph: LaneGraph, groups: list[list[str]], in_cluster: dict[str, int]) -> list[list[str]]:
    """Groups of one direction side by side with a strip of at most GAP_JOIN_M between them, leaving and
    reaching the same junctions, become one group (rightmost lane first)."""
    lanes = graph.lanes

    def ends(g: list[str]) -> tuple:
        r = lanes[g[0]]
        return (tuple(sorted({in_cluster[p] for p in r.predecessors if p in in_cluster})),
                tuple(sorted({in_cluster[q] for q in r.successors if q in in_cluster})))

    groups = [list(g) for g in groups]
    joined = True
    while joined:
        joined = False
        for i, a in enumerate(groups):
            for j, b in enumerate(groups):
                if i == j or ends(a) != ends(b) or ends(a) == ((), ()):
                    continue
                gap = _side_gap_m(lanes[a[-1]], lanes[b[0]])
                if gap is not None and gap <= GAP_JOIN_M:
                    groups[i] = a + b
                    del groups[j]
                    joined = True
                    break
            if joined:
                break
    return groups


def plain_xml(graph: LaneGraph, clusters: list[set[str]] | None = None) -> PlainNetwork:
    """The plain-XML network of a lane graph: one SUMO node per junction (`clusters`: the connector
    lanelets of each, by default the lane-graph rule's clusters), one edge per road."""
    lanes = graph.lanes
    if clusters is None:
        connectors = derive_connectors(graph) if all(v.is_connector is None for v in lanes.values()) else \
            {i for i, v in lanes.items() if v.is_connector}
        clusters = cluster_connectors(graph, connectors, fill_gaps_m=CLUSTER_JOIN_M)
    clusters = [sorted(c) for c in clusters]
    in_cluster = {c: k for k, g in enumerate(clusters) for c in g}
    road_ids = sorted(i for i in lanes if i not in in_cluster)
    groups = _join_across_gaps(graph, _parallel_groups(graph, road_ids), in_cluster)

    nodes: list[tuple[str, np.ndarray, str]] = []
    for k, g in enumerate(clusters):
        pts = np.concatenate([lanes[c].centerline_xy_m for c in g])
        controls = {lanes[c].control for c in g}
        kind = "traffic_light" if ControlType.TRAFFIC_LIGHT in controls else "priority"
        nodes.append((f"J{k}", pts.mean(axis=0), kind))
    plain: list[np.ndarray] = []  # free end points (dead ends and road-to-road joins)

    def plain_node(p: np.ndarray) -> str:
        for j, q in enumerate(plain):
            if np.linalg.norm(p - q) < NODE_MERGE_M:
                return f"n{j}"
        plain.append(p)
        return f"n{len(plain) - 1}"

    edges: list[_Edge] = []
    lane_edge: dict[str, tuple[str, int]] = {}
    for g in groups:
        right = lanes[g[0]]

        def end_node(at: str) -> str:
            nbrs = right.successors if at == "end" else right.predecessors
            hit = [in_cluster[n] for n in nbrs if n in in_cluster]
            if hit:
                return f"J{hit[0]}"
            p = 0.5 * (lanes[g[-1]].left_xy_m[-1 if at == "end" else 0] + right.right_xy_m[-1 if at == "end" else 0])
            return plain_node(p)

        e = _Edge(f"e{g[0]}", tuple(g), end_node("start"), end_node("end"))
        if e.from_node == e.to_node:
            continue  # a lanelet that starts and ends at the same node (tiny loop): netconvert rejects it
        edges.append(e)
        for k, lid in enumerate(g):
            lane_edge[lid] = (e.edge_id, k)

    node_lines = [f'  <node id="{nid}" x="{p[0]:.2f}" y="{p[1]:.2f}" type="{kind}" shape="{_fmt(_area(graph, g))}"/>'
                  for (nid, p, kind), g in zip(nodes, clusters)]
    node_lines += [f'  <node id="n{j}" x="{p[0]:.2f}" y="{p[1]:.2f}" type="priority"/>' for j, p in enumerate(plain)]
    edge_lines = []
    for e in edges:
        ls = [lanes[i] for i in e.lanes]
        shape = ls[-1].left_xy_m  # spreadType right: lanes lie to the right of the shape
        edge_lines.append(f'  <edge id="{e.edge_id}" from="{e.from_node}" to="{e.to_node}" numLanes="{len(ls)}" '
                          f'speed="13.89" shape="{_fmt(shape)}" spreadType="right">')
        # Every lane keeps its lanelet's centre line: spread from the edge shape, a lane across a strip, or
        # one of a lanelet that widens, would not lie where the map's lane does.
        edge_lines += [f'    <lane index="{k}" width="{_width_m(l):.2f}" shape="{_fmt(l.centerline_xy_m)}"/>'
                       for k, l in enumerate(ls)]
        edge_lines.append("  </edge>")
    con_lines = []
    seen = set()
    edge_nodes = {e.edge_id: (e.from_node, e.to_node) for e in edges}
    for a in road_ids:
        if a not in lane_edge:
            continue
        for path in _paths_from(graph, a, in_cluster):
            b = path[-1]
            if b not in lane_edge or (a, b) in seen:
                continue
            seen.add((a, b))
            (ea, ka), (eb, kb) = lane_edge[a], lane_edge[b]
            if ea == eb or edge_nodes[ea][1] != edge_nodes[eb][0]:
                continue  # the two edges do not meet at one node (a lane split inside a road): netconvert guesses
            attrs = f'from="{ea}" to="{eb}" fromLane="{ka}" toLane="{kb}"'
            if len(path) > 2:
                mid = np.concatenate([lanes[c].centerline_xy_m for c in path[1:-1]])
                attrs += f" shape={quoteattr(_fmt(mid))}"
            con_lines.append(f"  <connection {attrs}/>")
    wrap = lambda tag, body: f"<{tag}>\n" + "\n".join(body) + f"\n</{tag}>\n"
    return PlainNetwork(wrap("nodes", node_lines), wrap("edges", edge_lines), wrap("connections", con_lines),
                        len(clusters), {f"{e}_{k}": lid for lid, (e, k) in sorted(lane_edge.items())})


def _paths_from(graph: LaneGraph, start: str, in_cluster: dict[str, int], max_depth: int = 12) -> list[list[str]]:
    """Paths start -> (connectors...) -> next road lanelet."""
    lanes = graph.lanes
    out = []
    sizes: dict[int, int] = {}
    for k in in_cluster.values():
        sizes[k] = sizes.get(k, 0) + 1

    def walk(path):
        if len(path) > max(max_depth, sizes.get(in_cluster.get(path[-1]), 0) + 1):  # once round a ring of many pieces
            return
        for s in lanes[path[-1]].successors:
            if s in path:
                continue
            if s in in_cluster:
                walk([*path, s])
            else:
                out.append([*path, s])

    walk([start])
    return out


def convert_lanelet2(osm_path: Path, out_dir: Path, projection: str = "auto") -> Path:
    """Lanelet2 .osm -> out_dir/net.net.xml (plain XML sources and lane_ids.json beside it); returns its path."""
    return convert_lane_graph(read_lanelet2(osm_path, projection).graph, osm_path, out_dir, "lanelet2")


def convert_commonroad(scenario_path: Path, out_dir: Path) -> Path:
    """CommonRoad scenario (.xml, .xml.xz) -> out_dir/net.net.xml: its lanelet network, as convert_lanelet2,
    with one SUMO node per intersection of the map model (its `<intersection>` elements, joined by the
    common rule), so that the SUMO junctions are the importer's intersections."""
    m = read_commonroad_map(scenario_path)
    clusters = [set(i.junction_ids) for i in commonroad_intersections(m)]
    return convert_lane_graph(m.graph, scenario_path, out_dir, "commonroad", clusters)


def convert_lane_graph(graph: LaneGraph, subject: Path, out_dir: Path, prefix: str,
                       clusters: list[set[str]] | None = None) -> Path:
    """A map's lane graph -> out_dir/net.net.xml through netconvert; `subject` (the map file) names errors."""
    subject, out_dir = Path(subject), Path(out_dir)
    plain = plain_xml(graph, clusters)
    if plain.junctions == 0:
        raise InputError(f"{subject}: no junction (no lanelets branch or cross) to build a SUMO network around")
    out_dir.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{prefix}-", dir=out_dir))
    sources = {f"{prefix}.nod.xml": plain.nodes, f"{prefix}.edg.xml": plain.edges, f"{prefix}.con.xml": plain.connections,
               LANE_IDS_NAME: json.dumps(plain.lane_ids, indent=1) + "\n"}
    try:
        for name, text in sources.items():
            (work / name).write_text(text)
        run_netconvert(["--node-files", f"{prefix}.nod.xml", "--edge-files", f"{prefix}.edg.xml",
                        "--connection-files", f"{prefix}.con.xml", "--offset.disable-normalization", "true",
                        "--no-turnarounds", "true", "--junctions.corner-detail", "5", "--no-warnings", "true",
                        "--output-file", NET_NAME], subject, cwd=work)
        produced = work / NET_NAME
        if not produced.is_file():
            raise InputError(f"{subject}: netconvert wrote no network")
        stable_header(produced)
        for name in sources:
            os.replace(work / name, out_dir / name)
        os.replace(produced, out_dir / NET_NAME)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return out_dir / NET_NAME


def read_lane_ids(net_dir: Path) -> dict[str, str]:
    """The SUMO lane -> map lane names a conversion wrote beside its network; {} where there are none."""
    path = Path(net_dir) / LANE_IDS_NAME
    if not path.is_file():
        return {}
    names = load_json(path, what="a lane_ids.json")  # bounded, UTF-8, nesting checked
    if not isinstance(names, dict):
        raise InputError(f"{path}: unreadable lane names (a JSON {type(names).__name__}, expected an object)")
    return names
