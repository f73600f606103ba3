"""A source-neutral lane graph (Lanelet2 lanelets, Argoverse 2 lane segments) and the map model built from it.

A junction is a cluster of connector lanes. Every path entrance lane -> connector lanes -> exit lane
becomes a virtual lane, chained `extend_m` upstream and downstream through predecessors/successors
(straight beyond the map's end) and resampled by arc length. Exit lanes that leave the junction side
by side in the same direction form one exit road and one goal, whose line runs from the road boundary
(the right bound of the outermost lane, right-hand traffic) to the direction separator.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np
import shapely
from shapely.geometry import Polygon

from netgen.geometry import (arc_length_m, dedupe_polyline, point_at_s, polyline_heading_rad, project_to_polyline,
                             resample_polyline, wrap_angle)
from netgen.intersection import CLUSTER_JOIN_M, ControlType, DrivingSide, Entrance, ExitGoal, Intersection, VirtualLane


@dataclass(frozen=True, eq=False)
class MapLane:
    """One directed lane piece; polylines (P, 2) in metres, all oriented along travel."""

    lane_id: str
    centerline_xy_m: np.ndarray
    left_xy_m: np.ndarray
    right_xy_m: np.ndarray
    successors: tuple[str, ...]
    predecessors: tuple[str, ...]
    is_connector: bool | None = None  # None: the source does not say (derive it from the geometry)
    control: ControlType | None = None

    @property
    def length_m(self) -> float:
        return float(arc_length_m(self.centerline_xy_m)[-1])

    @cached_property
    def polygon(self) -> Polygon:
        """The lane's area, built once per lane (map matching asks for it once per track)."""
        return shapely.make_valid(Polygon(np.concatenate([self.left_xy_m, self.right_xy_m[::-1]])))


@dataclass(frozen=True)
class BuildConfig:
    """How virtual lanes and goals are made from a lane graph."""

    extend_m: float = 50.0           # virtual lanes reach this far up- and downstream of the connector
    step_m: float = 0.5              # arc-length resampling step of virtual lane centerlines
    same_road_heading_deg: float = 30.0  # exit lanes closer than this in heading may share a road
    same_road_gap_m: float = 8.0     # ... if their facing bounds are at most this far apart (islands)
    min_goals_per_entrance: int = 2  # a junction needs an entrance that reaches this many exits
    uturn_heading_deg: float = 150.0
    # Short lanes between connectors join them, whatever the source: junctions that close are one
    # intersection (netgen.intersection.CLUSTER_JOIN_M, the rule of every map source).
    fill_gaps_m: float = CLUSTER_JOIN_M


@dataclass
class LaneGraph:
    lanes: dict[str, MapLane]
    driving_side: DrivingSide = DrivingSide.RIGHT
    meta: dict = field(default_factory=dict)


def with_links_both_ways(lanes: dict[str, MapLane]) -> dict[str, MapLane]:
    """The lanes with every link listed on both of its ends: B follows A if A names B or B names A."""
    succ = {k: list(v.successors) for k, v in lanes.items()}
    pred = {k: list(v.predecessors) for k, v in lanes.items()}
    for k, v in lanes.items():
        for s in v.successors:
            if s in pred and k not in pred[s]:
                pred[s].append(k)
        for p in v.predecessors:
            if p in succ and k not in succ[p]:
                succ[p].append(k)
    return {k: replace(v, successors=tuple(succ[k]), predecessors=tuple(pred[k])) for k, v in lanes.items()}


def centerline_from_bounds(left_xy_m: np.ndarray, right_xy_m: np.ndarray, step_m: float = 0.5) -> np.ndarray:
    """Mid-line of two oriented bounds, paired by normalised arc length; (P, 2)."""
    n = max(2, int(np.ceil(max(arc_length_m(left_xy_m)[-1], arc_length_m(right_xy_m)[-1]) / step_m)) + 1)
    return 0.5 * (_at_fraction(left_xy_m, n) + _at_fraction(right_xy_m, n))


def _at_fraction(xy_m: np.ndarray, n: int) -> np.ndarray:
    xy_m = dedupe_polyline(xy_m)
    s = arc_length_m(xy_m)
    q = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(q, s, xy_m[:, 0]), np.interp(q, s, xy_m[:, 1])], axis=1)


def unbranched_upstream(graph: LaneGraph, lane_id: str, max_m: float) -> list[str]:
    """The pieces before `lane_id` that are the same lane cut into segments (as AV2 maps cut lanes),
    nearest first, until they reach `max_m` back from the end of `lane_id`.

    A piece belongs when it is the only predecessor and leads only onward; a merge, a connector, or
    (where the source flags no connectors) a piece that forks off a sibling ends the walk: that is
    the junction upstream.
    """
    lanes = graph.lanes
    if lane_id not in lanes:
        return []
    out, cur, back_m = [], lane_id, lanes[lane_id].length_m
    while back_m < max_m and len(lanes[cur].predecessors) == 1:
        p = lanes[cur].predecessors[0]
        piece = lanes.get(p)
        if piece is None or piece.is_connector or piece.successors != (cur,) or p == lane_id or p in out:
            break
        if piece.is_connector is None and any(lanes[q].successors != (p,) for q in piece.predecessors if q in lanes):
            break
        out.append(p)
        back_m += piece.length_m
        cur = p
    return out


def lane_index_at(graph: LaneGraph, xy_m: np.ndarray, lane_ids) -> np.ndarray:
    """Per point of (T, 2), the index into `lane_ids` of the lane it lies on; (T,) int, -1 where none holds it.

    Where lane areas overlap (shared bounds, connectors fanning out), the lane with the nearest
    centerline wins. Ids the graph does not hold (stubs for cropped lanes) never match.
    """
    xy_m = np.asarray(xy_m, dtype=float).reshape(-1, 2)
    out = np.full(len(xy_m), -1, dtype=np.int64)
    known = [k for k, lane_id in enumerate(lane_ids) if lane_id in graph.lanes]
    if not known or not len(xy_m):
        return out
    polygons = [graph.lanes[lane_ids[k]].polygon for k in known]
    bounds = shapely.bounds(polygons)  # [K, 4]: a point outside a lane's box is outside the lane
    in_box = np.all((xy_m[None] >= bounds[:, None, :2]) & (xy_m[None] <= bounds[:, None, 2:]), axis=2)  # [K, T]
    lane, pt = np.nonzero(in_box)
    inside = np.zeros_like(in_box)
    # a point on a bound counts
    inside[lane, pt] = shapely.intersects_xy(np.asarray(polygons, dtype=object)[lane], xy_m[pt, 0], xy_m[pt, 1])
    held = inside.sum(axis=0)
    out[held == 1] = np.asarray(known)[np.argmax(inside[:, held == 1], axis=0)]
    # Only points inside several lanes need the centerlines: the nearest wins, the first on a tie.
    shared = np.flatnonzero(held > 1)
    if len(shared):
        offset = np.full((len(known), len(shared)), np.inf)  # [K, T'] |d| from each centerline, inf outside the lane
        for i in np.flatnonzero(inside[:, shared].any(axis=1)):
            cols = np.flatnonzero(inside[i, shared])
            line = graph.lanes[lane_ids[known[i]]].centerline_xy_m
            offset[i, cols] = np.abs(project_to_polyline(xy_m[shared[cols]], line)[1])
        out[shared] = np.asarray(known)[offset.argmin(axis=0)]
    return out


def derive_connectors(graph: LaneGraph, min_overlap_m2: float = 0.5) -> set[str]:
    """Lanes inside a junction, for sources that do not flag them: lanes that diverge from or merge into a
    sibling (shared predecessor / successor), or whose area crosses a lane they are not linked to."""
    lanes = graph.lanes
    out: set[str] = set()
    for lane in lanes.values():
        siblings = {s for p in lane.predecessors if p in lanes for s in lanes[p].successors} - {lane.lane_id}
        siblings |= {p for s in lane.successors if s in lanes for p in lanes[s].predecessors} - {lane.lane_id}
        if siblings:
            out.add(lane.lane_id)
    # A lane linked to no other (a slip lane drawn without shared end nodes, a stray piece) cannot be
    # driven through the graph: its overlap with a road is no sign of a junction there.
    ids = [i for i, v in lanes.items() if v.predecessors or v.successors]
    if not ids:
        return out
    polys = [lanes[i].polygon for i in ids]
    tree = shapely.STRtree(polys)
    a_idx, b_idx = tree.query(polys, predicate="intersects")
    for a, b in zip(a_idx, b_idx):
        if a >= b:
            continue
        la, lb = lanes[ids[a]], lanes[ids[b]]
        if _linked(la, lb) or _side_by_side(la, lb):
            continue
        if polys[a].intersection(polys[b]).area >= min_overlap_m2:
            out.update((ids[a], ids[b]))
    return out


def _linked(a: MapLane, b: MapLane) -> bool:
    return b.lane_id in a.successors or b.lane_id in a.predecessors or a.lane_id in b.successors or a.lane_id in b.predecessors


def _side_by_side(a: MapLane, b: MapLane, tol_m: float = 0.3) -> bool:
    """Neighbours sharing a bound touch along it without crossing (either direction of travel)."""
    for pa in (a.left_xy_m, a.right_xy_m):
        for pb in (b.left_xy_m, b.right_xy_m, b.left_xy_m[::-1], b.right_xy_m[::-1]):
            if np.linalg.norm(pa[0] - pb[0]) < tol_m and np.linalg.norm(pa[-1] - pb[-1]) < tol_m:
                return True
    return False


class _UnionFind:
    def __init__(self, items):
        self.parent = {i: i for i in items}

    def find(self, i):
        while self.parent[i] != i:
            self.parent[i] = self.parent[self.parent[i]]
            i = self.parent[i]
        return i

    def union(self, a, b):
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[max(ra, rb)] = min(ra, rb)

    def groups(self) -> list[list]:
        out: dict = {}
        for i in self.parent:
            out.setdefault(self.find(i), []).append(i)
        return sorted((sorted(g) for g in out.values()), key=lambda g: g[0])


def cluster_connectors(graph: LaneGraph, connectors: set[str], fill_gaps_m: float = 0.0) -> list[list[str]]:
    """Group connector lanes into junctions: linked, sharing an entrance or exit lane, or overlapping.

    With fill_gaps_m > 0 (the joining rule), the lanes of every ring are connectors too (`ring_lanes`: a
    roundabout is one junction, whatever its lanes are called), and lanes shorter than fill_gaps_m with
    every predecessor and successor a connector are connector pieces: two junctions that close are one
    intersection, and so is a junction within one queue of a ring.
    """
    lanes = graph.lanes
    connectors = set(connectors)
    if fill_gaps_m > 0:
        connectors.update(*ring_lanes(graph))
    changed = fill_gaps_m > 0
    while changed:
        changed = False
        for lane in lanes.values():
            if lane.lane_id in connectors or not lane.predecessors or not lane.successors or lane.length_m > fill_gaps_m:
                continue
            if all(p in connectors for p in lane.predecessors) and all(s in connectors for s in lane.successors):
                connectors.add(lane.lane_id)
                changed = True
    ids = sorted(connectors)
    if not ids:
        return []
    uf = _UnionFind(ids)
    for i in ids:
        lane = lanes[i]
        for j in (*lane.successors, *lane.predecessors):
            if j in connectors:
                uf.union(i, j)
        for p in lane.predecessors:
            for j in lanes[p].successors if p in lanes else ():
                if j in connectors:
                    uf.union(i, j)
        for s in lane.successors:
            for j in lanes[s].predecessors if s in lanes else ():
                if j in connectors:
                    uf.union(i, j)
    polys = [lanes[i].polygon for i in ids]
    tree = shapely.STRtree(polys)
    a_idx, b_idx = tree.query(polys, predicate="intersects")
    for a, b in zip(a_idx, b_idx):
        if a < b and polys[a].intersection(polys[b]).area > 0.5:
            uf.union(ids[a], ids[b])
    groups = uf.groups()
    return [sorted(set(g) | inner_roads(graph, set(g))) for g in groups] if fill_gaps_m > 0 else groups


ON_LANE_M = 0.3           # a lane end this close to another lane's area lies on it (a node of its bound)
JOIN_HEADING_DEG = 45.0   # ... and drives on from (into) it where their headings there differ by less
RING_ROUNDNESS = 1.0 / 3.0  # a ring's nearest point to its centre is at least this share of its farthest


def flow_joins(graph: LaneGraph, within: set[str] | None = None) -> list[tuple[str, str]]:
    """(a, b): lanes a vehicle drives from a into b without a link: b has no predecessor and starts on a
    (a lane added beside a from a node of its bound), or a has no successor and ends on b (a lane that
    tapers into b), heading the same way there. `within`: only lanes of this set."""
    lanes = graph.lanes
    ids = sorted(lanes if within is None else within & set(lanes))
    if not ids:
        return []
    tree = shapely.STRtree([lanes[i].polygon for i in ids])
    out = set()

    def hosts(lane_id: str, xy_m: np.ndarray, heading_rad: float):
        for k in tree.query(shapely.Point(xy_m).buffer(ON_LANE_M), predicate="intersects"):
            host = lanes[ids[k]]
            if host.lane_id == lane_id or _linked(host, lanes[lane_id]):
                continue
            _, _, tangent = project_to_polyline(xy_m[None], host.centerline_xy_m)
            if abs(wrap_angle(tangent[0] - heading_rad)) < np.radians(JOIN_HEADING_DEG):
                yield host.lane_id

    for i in ids:
        line = dedupe_polyline(lanes[i].centerline_xy_m)
        if len(line) < 2:
            continue
        if not lanes[i].predecessors:
            out.update((h, i) for h in hosts(i, line[0], polyline_heading_rad(line, "start")))
        if not lanes[i].successors:
            out.update((i, h) for h in hosts(i, line[-1], polyline_heading_rad(line, "end")))
    return sorted(out)


def _cyclic_components(flow: dict[str, list[str]]) -> list[list[str]]:
    """The strongly connected components of a lane flow graph that hold a cycle (Tarjan, without recursion)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out = []
    for root in sorted(flow):
        if root in index:
            continue
        work = [(root, iter(flow[root]))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, it = work[-1]
            nxt = next(it, None)
            if nxt is not None:
                if nxt not in index:
                    index[nxt] = low[nxt] = len(index)
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(flow[nxt])))
                elif nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                comp = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.append(w)
                    if w == node:
                        break
                if len(comp) > 1 or node in flow[node]:
                    out.append(sorted(comp))
    return out


def _shortest_cycle(graph: LaneGraph, flow: dict[str, list[str]], start: str, allowed: set[str]) -> list[str] | None:
    """The shortest cycle of lanes (by length) from `start` back to it through `allowed`, in driving order."""
    import heapq

    lanes = graph.lanes
    dist = {start: 0.0}
    prev: dict[str, str] = {}
    heap = [(0.0, start)]
    while heap:
        d, node = heapq.heappop(heap)
        if d > dist.get(node, np.inf):
            continue
        for nxt in flow[node]:
            if nxt not in allowed:
                continue
            if nxt == start:
                cycle = [node]
                while cycle[-1] != start:
                    cycle.append(prev[cycle[-1]])
                return cycle[::-1]
            nd = d + lanes[nxt].length_m
            if nd < dist.get(nxt, np.inf):
                dist[nxt], prev[nxt] = nd, node
                heapq.heappush(heap, (nd, nxt))
    return None


def _winds_round_a_centre(graph: LaneGraph, cycle: list[str], tree: shapely.STRtree, tree_ids: list[str]) -> bool:
    """Whether a cycle of lanes is a ring: it turns once round, the way a roundabout is driven (to the left
    in right-hand traffic); its centre lies well inside it (an oval, not the two sides of one road joined
    by u-turns); and no lane inside it runs against it (an island, not the far half of a two-way street
    inside a loop round a block)."""
    lanes = graph.lanes
    lines = [dedupe_polyline(lanes[i].centerline_xy_m) for i in cycle]
    if any(len(line) < 2 for line in lines):
        return False
    turn_rad = 0.0
    for k, line in enumerate(lines):
        heading = np.arctan2(np.diff(line[:, 1]), np.diff(line[:, 0]))
        after = lines[(k + 1) % len(lines)]
        turn_rad += float(np.sum(wrap_angle(np.diff(heading)))) + float(
            wrap_angle(polyline_heading_rad(after, "start") - heading[-1]))
    sign = 1.0 if graph.driving_side == DrivingSide.RIGHT else -1.0
    if abs(turn_rad - sign * 2.0 * np.pi) > np.pi / 2.0:
        return False
    ring_xy = np.concatenate([resample_polyline(line, 1.0) for line in lines])
    centre = ring_xy.mean(axis=0)
    r = np.linalg.norm(ring_xy - centre, axis=1)
    if r.min() < RING_ROUNDNESS * r.max():
        return False
    island = shapely.make_valid(Polygon(ring_xy))
    ring_line = np.concatenate([ring_xy, ring_xy[:1]])
    on_ring = set(cycle)
    for k in tree.query(island, predicate="intersects"):
        lane_id, lane = tree_ids[k], lanes[tree_ids[k]]
        if lane_id in on_ring:
            continue
        mid = point_at_s(lane.centerline_xy_m, 0.5 * lane.length_m)[0]
        if not island.contains(shapely.Point(mid)):
            continue
        _, _, ring_heading = project_to_polyline(mid[None], ring_line)
        _, _, lane_heading = project_to_polyline(mid[None], lane.centerline_xy_m)
        if abs(wrap_angle(lane_heading[0] - ring_heading[0])) > np.pi / 2.0:
            return False
    return True


def ring_lanes(graph: LaneGraph, within: set[str] | None = None) -> list[set[str]]:
    """The rings of a lane graph, whatever their lanes are called: lanes whose successor chains close a cycle
    round a centre (`_winds_round_a_centre`), also where the chains only close across a lane added from, or
    tapering into, another (`flow_joins`). Rings sharing a lane are one. `within`: only lanes of this set."""
    lanes = graph.lanes
    ids = set(lanes) if within is None else within & set(lanes)
    flow = {i: [s for s in lanes[i].successors if s in ids] for i in sorted(ids)}
    for a, b in flow_joins(graph, within):
        flow[a].append(b)
    found: list[set[str]] = []
    comps = _cyclic_components(flow)
    tree_ids = sorted(lanes) if comps else []
    tree = shapely.STRtree([lanes[i].polygon for i in tree_ids])  # what lies inside a ring
    for comp in comps:
        allowed = set(comp)
        seen: set[str] = set()
        for start in comp:
            cycle = _shortest_cycle(graph, flow, start, allowed)
            if cycle is None or frozenset(cycle) in seen:
                continue
            seen.add(frozenset(cycle))
            if _winds_round_a_centre(graph, cycle, tree, tree_ids):
                found.append(set(cycle))
    uf = _UnionFind(range(len(found)))
    for a in range(len(found)):
        for b in range(a + 1, len(found)):
            if found[a] & found[b]:
                uf.union(a, b)
    return [set().union(*(found[k] for k in g)) for g in uf.groups()]


INNER_ROAD_MAX_M = 100.0  # a longer road that comes back to the same junction is a road of its own (a loop)


def inner_roads(graph: LaneGraph, group: set[str], max_m: float = INNER_ROAD_MAX_M) -> set[str]:
    """The lanes of roads that run from the junction `group` back into it and lead nowhere else: the roads
    between crossings that are joined into one intersection (by a short road beside them) are inner roads
    whatever their length, so no exit or entrance sits between the crossings."""
    lanes = graph.lanes
    out: set[str] = set()
    starts = sorted({s for c in group for s in lanes[c].successors if s in lanes and s not in group})
    for start in starts:
        chain, prev, length = [start], None, 0.0
        while True:
            lane = lanes[chain[-1]]
            length += lane.length_m
            if length > max_m or any(p not in group and p != prev for p in lane.predecessors):
                break
            if lane.successors and all(s in group for s in lane.successors):
                out.update(chain)
                break
            nxt = lane.successors[0] if len(lane.successors) == 1 else None
            if nxt is None or nxt not in lanes or nxt in chain or nxt in group:
                break
            prev = chain[-1]
            chain.append(nxt)
    return out


@dataclass(frozen=True)
class _Path:
    entry: str
    via: tuple[str, ...]
    exit: str


def _paths(graph: LaneGraph, cluster: set[str], max_depth: int = 12) -> list[_Path]:
    lanes = graph.lanes
    max_depth = max(max_depth, len(cluster))  # once round a ring of many pieces
    entries = sorted({p for c in cluster for p in lanes[c].predecessors if p in lanes and p not in cluster})
    out: list[_Path] = []

    def walk(entry: str, via: tuple[str, ...]) -> None:
        if len(via) > max_depth:
            return
        for s in lanes[via[-1]].successors:
            if s not in lanes or s in via:
                continue
            if s in cluster:
                walk(entry, (*via, s))
            else:
                out.append(_Path(entry, via, s))

    for e in entries:
        for c in lanes[e].successors:
            if c in cluster:
                walk(e, (c,))
    return out


def _group_side_by_side(graph: LaneGraph, lane_ids: list[str], at: str, cfg: BuildConfig) -> list[list[str]]:
    """Lanes that start (at="start") or end side by side in the same direction: one road each group."""
    lanes = graph.lanes
    idx = 0 if at == "start" else -1
    uf = _UnionFind(lane_ids)
    for i, a in enumerate(lane_ids):
        for b in lane_ids[i + 1:]:
            la, lb = lanes[a], lanes[b]
            ha = polyline_heading_rad(la.centerline_xy_m, at)
            hb = polyline_heading_rad(lb.centerline_xy_m, at)
            if abs(wrap_angle(ha - hb)) > np.radians(cfg.same_road_heading_deg):
                continue
            gap = min(np.linalg.norm(la.left_xy_m[idx] - lb.right_xy_m[idx]),
                      np.linalg.norm(la.right_xy_m[idx] - lb.left_xy_m[idx]))
            if gap <= cfg.same_road_gap_m:
                uf.union(a, b)
    return uf.groups()


def _order_right_to_left(graph: LaneGraph, lane_ids: list[str], at: str) -> list[str]:
    lanes = graph.lanes
    idx = 0 if at == "start" else -1
    h = _mean_heading([polyline_heading_rad(lanes[i].centerline_xy_m, at) for i in lane_ids])
    left = np.array([-np.sin(h), np.cos(h)])
    return sorted(lane_ids, key=lambda i: float(lanes[i].centerline_xy_m[idx] @ left))


def _road_cross_section(graph: LaneGraph, road: list[str], heading_rad: float, cluster: set[str],
                        half_width_m: float = 30.0, join_gap_m: float = 1.0) -> np.ndarray:
    """Goal line (2, 2) across an exit road where it leaves the junction: from the road boundary to the
    direction separator, over the exit lanes and every same-direction lane side by side with them
    (lanes no connector leads into still belong to the road's width)."""
    lanes = graph.lanes
    p0 = np.mean([lanes[i].centerline_xy_m[0] for i in road], axis=0)
    n = np.array([-np.sin(heading_rad), np.cos(heading_rad)])  # left normal
    # Cut a little downstream: exactly at the start the exit lanes' polygons only touch the cut.
    pc = p0 + 1.0 * np.array([np.cos(heading_rad), np.sin(heading_rad)])
    cut = shapely.LineString([pc - half_width_m * n, pc + half_width_m * n])
    intervals = {}
    for lane_id, lane in lanes.items():
        if lane_id in cluster:
            continue
        poly = lane.polygon
        if not poly.intersects(cut):
            continue
        piece = poly.intersection(cut)
        if piece.is_empty:
            continue
        pts = np.asarray(shapely.get_coordinates(piece))
        off = (pts - pc) @ n
        mid = pc + 0.5 * (off.min() + off.max()) * n
        _, _, tangent = project_to_polyline(mid[None], lane.centerline_xy_m)
        if abs(wrap_angle(tangent[0] - heading_rad)) <= np.radians(45.0):
            intervals[lane_id] = (float(off.min()), float(off.max()))
    seeds = [intervals[i] for i in road if i in intervals]
    if not seeds:  # the cut misses the lanes' own polygons (degenerate geometry): use their start bounds
        lo = min(float((lanes[i].right_xy_m[0] - p0) @ n) for i in road)
        hi = max(float((lanes[i].left_xy_m[0] - p0) @ n) for i in road)
    else:
        lo, hi = min(a for a, _ in seeds), max(b for _, b in seeds)
        grown = True
        while grown:
            grown = False
            for a, b in intervals.values():
                if (a < lo and b >= lo - join_gap_m) or (b > hi and a <= hi + join_gap_m):
                    lo, hi, grown = min(lo, a), max(hi, b), True
    right, left = p0 + lo * n, p0 + hi * n
    return np.stack([right, left]) if graph.driving_side == DrivingSide.RIGHT else np.stack([left, right])


def _entrance_line(graph: LaneGraph, order: list[str], heading_rad: float) -> np.ndarray:
    """Entrance line (2, 2) across an entering road, right bound of its rightmost lane to left bound of its
    leftmost, square to the road where its first lane ends: where the lanes end staggered (stop lines
    set back lane by lane), a line from end to end would cut across the connectors of the earlier lanes."""
    lanes = graph.lanes
    along = np.array([np.cos(heading_rad), np.sin(heading_rad)])
    right, left = lanes[order[0]].right_xy_m[-1], lanes[order[-1]].left_xy_m[-1]
    ends = np.array([p for i in order for p in (lanes[i].right_xy_m[-1], lanes[i].left_xy_m[-1])])
    first = float(np.min((ends - right) @ along))  # <= 0: how far before the rightmost end the first lane ends
    return np.stack([right + first * along, left + (first - float((left - right) @ along)) * along])


def _mean_heading(headings: list[float]) -> float:
    return float(np.arctan2(np.mean(np.sin(headings)), np.mean(np.cos(headings))))


def _chain(graph: LaneGraph, start: str, length_m: float, direction: str, avoid: set[str]) -> np.ndarray:
    """Centerline from `start` onward (direction="down") or backward ("up") until length_m is covered."""
    lanes = graph.lanes
    pieces = [lanes[start].centerline_xy_m]
    total = lanes[start].length_m
    current, seen = start, {start}
    while total < length_m:
        nxt = lanes[current].successors if direction == "down" else lanes[current].predecessors
        cands = [n for n in nxt if n in lanes and n not in seen and n not in avoid]
        if not cands:
            break
        # Keep going as straight as the map allows.
        here = polyline_heading_rad(lanes[current].centerline_xy_m, "end" if direction == "down" else "start")
        cur = min(cands, key=lambda n: (abs(wrap_angle(polyline_heading_rad(
            lanes[n].centerline_xy_m, "start" if direction == "down" else "end") - here)), n))
        pieces.append(lanes[cur].centerline_xy_m)
        total += lanes[cur].length_m
        seen.add(cur)
        current = cur
    if direction == "up":
        pieces = pieces[::-1]
    return dedupe_polyline(np.concatenate(pieces, axis=0), tol_m=1e-3)


def _trim(xy_m: np.ndarray, s_from_m: float, s_to_m: float) -> np.ndarray:
    """The piece of a polyline between two arc lengths."""
    s = arc_length_m(xy_m)
    inner = xy_m[(s > s_from_m) & (s < s_to_m)]
    ends = np.stack([np.interp([s_from_m, s_to_m], s, xy_m[:, 0]), np.interp([s_from_m, s_to_m], s, xy_m[:, 1])], axis=1)
    return np.concatenate([ends[:1], inner, ends[1:]], axis=0)


def _virtual_lane_line(graph: LaneGraph, path: _Path, cluster: set[str], cfg: BuildConfig) -> tuple[np.ndarray, float, float]:
    lanes = graph.lanes
    up = _chain(graph, path.entry, cfg.extend_m, "up", cluster)
    down = _chain(graph, path.exit, cfg.extend_m, "down", cluster)
    mid = dedupe_polyline(np.concatenate([lanes[v].centerline_xy_m for v in path.via], axis=0), tol_m=1e-3)
    up_len = float(arc_length_m(up)[-1])
    mid_len = float(arc_length_m(mid)[-1])
    down_len = float(arc_length_m(down)[-1])
    line = dedupe_polyline(np.concatenate([up, mid, down], axis=0), tol_m=1e-3)
    line = _extend(line, max(0.0, cfg.extend_m - up_len), max(0.0, cfg.extend_m - down_len))
    entry_raw = max(cfg.extend_m, up_len) + _gap(up[-1], mid[0])
    exit_raw = entry_raw + mid_len + _gap(mid[-1], down[0])
    line = _trim(line, entry_raw - cfg.extend_m, exit_raw + cfg.extend_m)
    line = resample_polyline(line, cfg.step_m)
    # Resampling shortens corners a little: map raw arc lengths onto the resampled line by ratio.
    ratio = float(arc_length_m(line)[-1]) / (exit_raw - entry_raw + 2 * cfg.extend_m)
    return line, cfg.extend_m * ratio, (exit_raw - entry_raw + cfg.extend_m) * ratio


def _extend(xy_m: np.ndarray, before_m: float, after_m: float, span_m: float = 5.0) -> np.ndarray:
    """Prolong straight along the chord of the last span_m at each end (a lanelet's final centerline
    segment can be skewed where its two bounds end at different places)."""
    s = arc_length_m(xy_m)
    span = min(span_m, s[-1])
    a = np.array([np.interp(span, s, xy_m[:, 0]), np.interp(span, s, xy_m[:, 1])])
    b = np.array([np.interp(s[-1] - span, s, xy_m[:, 0]), np.interp(s[-1] - span, s, xy_m[:, 1])])
    out = [xy_m]
    if before_m > 0:
        d = (a - xy_m[0]) / np.linalg.norm(a - xy_m[0])
        out.insert(0, xy_m[:1] - before_m * d[None])
    if after_m > 0:
        d = (xy_m[-1] - b) / np.linalg.norm(xy_m[-1] - b)
        out.append(xy_m[-1:] + after_m * d[None])
    return np.concatenate(out, axis=0)


def _gap(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(b - a))


STUB_LENGTH_M = 1.0


def _with_stubs(graph: LaneGraph, connectors: set[str], ring: set[str] = frozenset()) -> LaneGraph:
    """Maps cropped around a route (AV2 log maps) lose some connectors' incoming or outgoing lanes: give
    those connectors a short straight stub lane ("<id>^" before, "<id>$" after) to stand for the cut lane.
    A lane of a `ring` added beside another, or tapering into one, is cut off from nothing (`flow_joins`)."""
    lanes = dict(graph.lanes)
    joins = flow_joins(graph, within=set(connectors) & set(ring)) if ring else []
    added, tapering = {b for _, b in joins}, {a for a, _ in joins}
    for c in sorted(connectors):
        lane = lanes[c]
        if not lane.predecessors and c not in added:
            h = polyline_heading_rad(lane.centerline_xy_m, "start")
            back = -STUB_LENGTH_M * np.array([np.cos(h), np.sin(h)])
            stub = f"{c}^"
            lanes[stub] = MapLane(stub, np.stack([lane.centerline_xy_m[0] + back, lane.centerline_xy_m[0]]),
                                  np.stack([lane.left_xy_m[0] + back, lane.left_xy_m[0]]),
                                  np.stack([lane.right_xy_m[0] + back, lane.right_xy_m[0]]), (c,), (), False, lane.control)
            lane = lanes[c] = replace(lane, predecessors=(stub,))
        if not lane.successors and c not in tapering:
            h = polyline_heading_rad(lane.centerline_xy_m, "end")
            ahead = STUB_LENGTH_M * np.array([np.cos(h), np.sin(h)])
            stub = f"{c}$"
            lanes[stub] = MapLane(stub, np.stack([lane.centerline_xy_m[-1], lane.centerline_xy_m[-1] + ahead]),
                                  np.stack([lane.left_xy_m[-1], lane.left_xy_m[-1] + ahead]),
                                  np.stack([lane.right_xy_m[-1], lane.right_xy_m[-1] + ahead]), (), (c,), False, lane.control)
            lanes[c] = replace(lane, successors=(stub,))
    return LaneGraph(lanes=lanes, driving_side=graph.driving_side, meta=graph.meta)


def build_intersections(graph: LaneGraph, *, source: str, id_prefix: str, cfg: BuildConfig = BuildConfig(),
                        connectors: set[str] | None = None) -> list[Intersection]:
    """All junctions of a lane graph as map-model intersections (those with an entrance reaching >= 2 exits)."""
    lanes = graph.lanes
    flagged = connectors is not None or any(v.is_connector is not None for v in lanes.values())
    if connectors is None:
        connectors = {i for i, v in lanes.items() if v.is_connector} if flagged else derive_connectors(graph)
    groups = cluster_connectors(graph, connectors, cfg.fill_gaps_m)
    separate = {c: k for k, g in enumerate(cluster_connectors(graph, connectors, 0.0)) for c in g}  # before joining
    if flagged:  # the source's own connectors (AV2 maps are cropped around the route); derived ones are never cut off
        graph = _with_stubs(graph, {c for g in groups for c in g}, set().union(*ring_lanes(graph)))
    out: list[Intersection] = []
    for group in groups:
        inter = _build_one(graph, set(group), source=source, intersection_id=f"{id_prefix}_j{len(out)}", cfg=cfg,
                           parts=len({separate[c] for c in group if c in separate}))
        if inter is not None:
            out.append(inter)
    return out


def build_cluster(graph: LaneGraph, cluster: set[str], *, source: str, intersection_id: str,
                  cfg: BuildConfig = BuildConfig(), parts: int = 1) -> Intersection | None:
    """One intersection from the connector lanes a source names as one junction (or `parts` junctions
    joined; no re-clustering); None when no entrance of it reaches `cfg.min_goals_per_entrance` exits."""
    ring = set().union(*ring_lanes(graph, within=set(cluster)))
    return _build_one(_with_stubs(graph, set(cluster), ring), set(cluster), source=source, intersection_id=intersection_id,
                      cfg=cfg, parts=parts)


def cluster_kind(graph: LaneGraph, cluster: set[str], parts: int) -> str | None:
    """"roundabout" where the cluster's lanes hold a ring (`ring_lanes`), "nodes" where the intersection
    joins `parts` > 1 junctions, else None (one junction): the map model's `meta["cluster"]`."""
    if ring_lanes(graph, within=set(cluster)):
        return "roundabout"
    return "nodes" if parts > 1 else None


OUTLINE_CLOSE_M = 1.5  # slivers between neighbouring connectors narrower than twice this are junction area


def junction_outline(connector_polygons: list) -> Polygon:
    """The area the connectors cover, slivers between them filled: the outline follows the junction's
    mouths, so each goal line and entrance lies on its edge (a convex hull would cut across skewed
    arms and swallow them). Connectors that stay apart even so (islands between slip lanes) get the hull."""
    area = shapely.union_all(connector_polygons)
    closed = area.buffer(OUTLINE_CLOSE_M, join_style="mitre").buffer(-OUTLINE_CLOSE_M, join_style="mitre")
    if closed.geom_type != "Polygon" or closed.is_empty:
        closed = area.convex_hull
    if closed.geom_type != "Polygon":  # connectors of no width (degenerate bounds)
        closed = closed.buffer(0.5)
    return Polygon(closed.exterior.coords)  # holes (an island in the middle) are junction area too


def _build_one(graph: LaneGraph, cluster: set[str], *, source: str, intersection_id: str, cfg: BuildConfig,
               parts: int = 1) -> Intersection | None:
    lanes = graph.lanes
    paths = _paths(graph, cluster)
    if not paths:
        return None
    exit_lanes = sorted({p.exit for p in paths})
    entry_lanes = sorted({p.entry for p in paths})
    goal_of_lane: dict[str, str] = {}
    goals: list[ExitGoal] = []
    for road in _group_side_by_side(graph, exit_lanes, "start", cfg):
        order = _order_right_to_left(graph, road, "start")
        heading = _mean_heading([polyline_heading_rad(lanes[i].centerline_xy_m, "start") for i in order])
        line = _road_cross_section(graph, order, heading, cluster)
        goal_id = f"x{order[0]}"
        goals.append(ExitGoal(goal_id=goal_id, road_id=",".join(order), line_xy_m=line, heading_rad=heading, lane_count=len(order)))
        goal_of_lane.update({i: goal_id for i in order})
    entrance_of_lane: dict[str, str] = {}
    entrances: list[Entrance] = []
    for road in _group_side_by_side(graph, entry_lanes, "end", cfg):
        order = _order_right_to_left(graph, road, "end")
        heading = _mean_heading([polyline_heading_rad(lanes[i].centerline_xy_m, "end") for i in order])
        line = _entrance_line(graph, order, heading)
        entrance_id = f"e{order[0]}"
        entrances.append(Entrance(entrance_id=entrance_id, road_id=",".join(order), line_xy_m=line, heading_rad=heading,
                                  lane_ids=tuple(order)))
        entrance_of_lane.update({i: entrance_id for i in order})
    reach: dict[str, set[str]] = {}
    for p in paths:
        reach.setdefault(entrance_of_lane[p.entry], set()).add(goal_of_lane[p.exit])
    if max(len(v) for v in reach.values()) < cfg.min_goals_per_entrance:
        return None
    vlanes: list[VirtualLane] = []
    seen_ids: set[str] = set()
    for p in sorted(paths, key=lambda p: (p.entry, p.exit, p.via)):
        line, entry_s, exit_s = _virtual_lane_line(graph, p, cluster, cfg)
        lane_id = f"{p.entry}>{p.exit}"
        if lane_id in seen_ids:
            lane_id = f"{lane_id}~{'+'.join(p.via)}"
        seen_ids.add(lane_id)
        turn = wrap_angle(polyline_heading_rad(lanes[p.exit].centerline_xy_m, "start")
                          - polyline_heading_rad(lanes[p.entry].centerline_xy_m, "end"))
        vlanes.append(VirtualLane(lane_id=lane_id, goal_id=goal_of_lane[p.exit], entrance_id=entrance_of_lane[p.entry],
                                  from_lane_id=p.entry, to_lane_id=p.exit, via_ids=p.via, centerline_xy_m=line,
                                  entry_s_m=float(entry_s), exit_s_m=float(exit_s),
                                  is_uturn=bool(abs(turn) > np.radians(cfg.uturn_heading_deg))))
    used = {v.goal_id for v in vlanes}
    outline = junction_outline([lanes[c].polygon for c in sorted(cluster)])
    hull = outline.convex_hull  # the centre stays the hull's, as before the outline followed the connectors
    controls = {lanes[c].control for c in cluster} | {lanes[e].control for e in entry_lanes}
    controls.discard(None)
    control = ControlType.TRAFFIC_LIGHT if ControlType.TRAFFIC_LIGHT in controls else (
        next(iter(controls)) if len(controls) == 1 else ControlType.OTHER)
    return Intersection(
        intersection_id=intersection_id, source=source, junction_ids=tuple(sorted(cluster)), control=control,
        driving_side=graph.driving_side, center_xy_m=np.array([hull.centroid.x, hull.centroid.y]),
        outline_xy_m=np.asarray(outline.exterior.coords)[:-1],
        entrances=tuple(entrances), goals=tuple(g for g in goals if g.goal_id in used), lanes=tuple(vlanes),
        meta={"connector_count": len(cluster), **({"cluster": kind} if (kind := cluster_kind(graph, cluster, parts)) else {})})
