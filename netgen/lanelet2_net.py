"""Lanelet2 maps -> SUMO plain XML -> netconvert, so simgen can drive on real Lanelet2 geometry.

Each chain of road lanelets between junctions becomes SUMO edges: lanelets side by side in the same
direction (sharing a bound) form one multi-lane edge (lane 0 = rightmost). Every junction (a cluster
of connector lanelets, as the importers find them) becomes one SUMO node; each connector path becomes
a connection whose internal-lane shape is the connector's centre line. Coordinates stay in the map's
metric frame (offset normalisation off), so the SUMO network overlays the Lanelet2 map model and tracks.
Limits: lanelets that split or merge along a road (lane additions) are kept as separate edges joined
at a plain node, and regulatory elements other than traffic lights are not carried over.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from netgen.lanegraph import LaneGraph, MapLane, cluster_connectors, derive_connectors
from netgen.lanelet2_map import read_lanelet2
from netgen.errors import InputError
from netgen.geometry import arc_length_m
from netgen.sumo_tools import NET_NAME, run_netconvert, stable_header
from netgen.intersection import CLUSTER_JOIN_M, ControlType

NODE_MERGE_M = 1.0  # lanelet end points closer than this share a SUMO node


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


def plain_xml(graph: LaneGraph) -> tuple[str, str, str, int]:
    """(nodes, edges, connections) plain-XML texts and the number of junction nodes."""
    lanes = graph.lanes
    connectors = derive_connectors(graph) if all(v.is_connector is None for v in lanes.values()) else \
        {i for i, v in lanes.items() if v.is_connector}
    clusters = cluster_connectors(graph, connectors, fill_gaps_m=CLUSTER_JOIN_M)
    in_cluster = {c: k for k, g in enumerate(clusters) for c in g}
    road_ids = sorted(i for i in lanes if i not in in_cluster)
    groups = _parallel_groups(graph, road_ids)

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

    node_lines = [f'  <node id="{nid}" x="{p[0]:.2f}" y="{p[1]:.2f}" type="{kind}"/>' for nid, p, kind in nodes]
    node_lines += [f'  <node id="n{j}" x="{p[0]:.2f}" y="{p[1]:.2f}" type="priority"/>' for j, p in enumerate(plain)]
    edge_lines = []
    for e in edges:
        ls = [lanes[i] for i in e.lanes]
        shape = ls[-1].left_xy_m  # spreadType right: lanes lie to the right of the shape
        edge_lines.append(f'  <edge id="{e.edge_id}" from="{e.from_node}" to="{e.to_node}" numLanes="{len(ls)}" '
                          f'speed="13.89" shape="{_fmt(shape)}" spreadType="right">')
        edge_lines += [f'    <lane index="{k}" width="{_width_m(l):.2f}"/>' for k, l in enumerate(ls)]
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
    return wrap("nodes", node_lines), wrap("edges", edge_lines), wrap("connections", con_lines), len(clusters)


def _paths_from(graph: LaneGraph, start: str, in_cluster: dict[str, int], max_depth: int = 12) -> list[list[str]]:
    """Paths start -> (connectors...) -> next road lanelet."""
    lanes = graph.lanes
    out = []

    def walk(path):
        if len(path) > max_depth:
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
    """Lanelet2 .osm -> out_dir/net.net.xml (plain XML sources kept beside it); returns the network path."""
    osm_path, out_dir = Path(osm_path), Path(out_dir)
    m = read_lanelet2(osm_path, projection)
    nodes, edges, cons, n_junctions = plain_xml(m.graph)
    if n_junctions == 0:
        raise InputError(f"{osm_path}: no junction (no lanelets branch or cross) to build a SUMO network around")
    out_dir.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=".lanelet2-", dir=out_dir))
    try:
        for name, text in (("lanelet2.nod.xml", nodes), ("lanelet2.edg.xml", edges), ("lanelet2.con.xml", cons)):
            (work / name).write_text(text)
        run_netconvert(["--node-files", "lanelet2.nod.xml", "--edge-files", "lanelet2.edg.xml",
                        "--connection-files", "lanelet2.con.xml", "--offset.disable-normalization", "true",
                        "--no-turnarounds", "true", "--junctions.corner-detail", "5", "--no-warnings", "true",
                        "--output-file", NET_NAME], osm_path, cwd=work)
        produced = work / NET_NAME
        if not produced.is_file():
            raise InputError(f"{osm_path}: netconvert wrote no network")
        stable_header(produced)
        for name in ("lanelet2.nod.xml", "lanelet2.edg.xml", "lanelet2.con.xml"):
            os.replace(work / name, out_dir / name)
        os.replace(produced, out_dir / NET_NAME)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return out_dir / NET_NAME
