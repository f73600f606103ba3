"""SUMO networks into the map model: the only module of the project that imports sumolib.

A junction's connections (incoming lane -> internal lanes -> outgoing lane) become virtual lanes,
its outgoing roads become exit goals. Only lanes that admit passenger cars count: sidewalks,
bike lanes and rail are not intentions a driver can have.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely

from netgen.errors import InputError
from netgen.geometry import (
    arc_length_m,
    dedupe_polyline,
    extend_polyline,
    point_at_s,
    polyline_heading_rad,
    resample_polyline,
    wrap_angle,
)
from netgen.intersection import CLUSTER_JOIN_M, ControlType, DrivingSide, Entrance, ExitGoal, Intersection, VirtualLane
from netgen.lanegraph import INNER_ROAD_MAX_M, OUTLINE_CLOSE_M
from netgen.sumo_cluster import inner_edges, near_clusters, resolve_cluster, roundabout_specs
from netgen.safe_read import refuse_entities
from netgen.sumo_xml import check_sumo_net

VEHICLE_CLASS = "passenger"
CENTERLINE_STEP_M = 1.0
UPSTREAM_M = 60.0  # a vehicle 5 s / 60 m before the junction still has a Frenet frame on its lane
DOWNSTREAM_M = 30.0
UTURN_HEADING_DEG = 150.0  # through inner roads, an exit this far from the entrance's heading turns round

_CONTROL = {
    "priority": ControlType.PRIORITY,
    "priority_stop": ControlType.PRIORITY,
    "traffic_light": ControlType.TRAFFIC_LIGHT,
    "traffic_light_unregulated": ControlType.TRAFFIC_LIGHT,
    "traffic_light_right_on_red": ControlType.TRAFFIC_LIGHT,
    "right_before_left": ControlType.RIGHT_BEFORE_LEFT,
    "left_before_right": ControlType.RIGHT_BEFORE_LEFT,
    "allway_stop": ControlType.ALLWAY_STOP,
    "unregulated": ControlType.UNREGULATED,
}


@dataclass(frozen=True)
class _Net:
    net: object  # sumolib.net.Net, kept opaque outside this module
    path: Path
    lefthand: bool


@functools.lru_cache(maxsize=8)
def _load_cached(path: Path, mtime_ns: int) -> _Net:
    import sumolib  # the only sumolib import in the project

    attrs = check_sumo_net(path)
    refuse_entities(path)  # sumolib reads the whole file: bound its size (and entities) first
    try:
        net = sumolib.net.readNet(str(path), withInternal=True)
    except Exception as exc:  # sumolib raises SAX, KeyError, ValueError ... on broken nets
        raise InputError(f"{path}: malformed SUMO network ({type(exc).__name__}: {exc})") from None
    # sumolib makes a node for every end an edge names, but only a <junction> element gives it a
    # position and a type: without one, any use of the node fails deep inside sumolib.
    undeclared = sorted(n.getID() for n in net.getNodes() if n.getType() is None)
    if undeclared:
        raise InputError(f"{path}: malformed SUMO network (edges end at {len(undeclared)} node(s) without a "
                         f"<junction> element, e.g. {undeclared[0]!r})")
    return _Net(net=net, path=path, lefthand=attrs.get("lefthand", "false").lower() == "true")


def load_net(net_path: Path) -> _Net:
    """The parsed network (cached per file and modification time); InputError if it is not a readable SUMO net."""
    path = Path(net_path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    return _load_cached(path.resolve(), path.stat().st_mtime_ns)


def _normal_edges(edges) -> list:
    return [e for e in edges if e.getFunction() == "" and any(l.allows(VEHICLE_CLASS) for l in e.getLanes())]


def _connections(node) -> list:
    """Vehicle connections through `node`: (incoming lane, outgoing lane, sumolib connection)."""
    out = []
    for edge in _normal_edges(node.getIncoming()):
        for lane in edge.getLanes():
            if not lane.allows(VEHICLE_CLASS):
                continue
            for con in lane.getOutgoing():
                to_lane = con.getToLane()
                if to_lane.getEdge().getFunction() != "" or not to_lane.allows(VEHICLE_CLASS):
                    continue
                if to_lane.getEdge().getFromNode() is not node:
                    continue
                out.append((lane, to_lane, con))
    return out


def _via_chain(net, con) -> list:
    """The internal lanes of one connection, in driving order (SUMO may split a connector in two)."""
    chain = []
    via_id = con.getViaLaneID()
    while via_id:
        via = net.getLane(via_id)
        chain.append(via)
        nxt = [c for c in via.getOutgoing() if c.getViaLaneID()]
        via_id = nxt[0].getViaLaneID() if nxt else ""
    return chain


def _exits_per_entrance(node, include_uturns: bool) -> dict[str, set[str]]:
    reach: dict[str, set[str]] = {}
    for lane, to_lane, con in _connections(node):
        if con.getDirection() == "t" and not include_uturns:
            continue
        reach.setdefault(lane.getEdge().getID(), set()).add(to_lane.getEdge().getID())
    return reach


def discover_intersections(net_path: Path, *, clusters: bool = False) -> list[str]:
    """Junction specs of the places where a vehicle has a choice: some entrance reaches >= 2 exits (u-turns aside).

    Plain node ids by default. With `clusters`, the rule of `CLUSTER_JOIN_M` applies: each
    `<roundabout>` is one spec (`roundabout:NODE`), nodes joined by roads shorter than
    CLUSTER_JOIN_M are one (`A,B,...`) with the pass-through nodes of the roads between them
    (`pass_through_nodes`), and their nodes are not listed on their own.
    """
    loaded = load_net(net_path)
    clustered: set[str] = set()
    found = []
    if clusters:
        specs = roundabout_specs(loaded.net)
        for spec in specs:
            clustered |= set(resolve_cluster(loaded.net, spec, str(loaded.path)).node_ids)
        for group in near_clusters(loaded.net, CLUSTER_JOIN_M):
            if not clustered & set(group):
                grown = set(group) | pass_through_nodes(loaded.net, set(group))
                specs.append(",".join(sorted(grown)))
                clustered |= grown
        for spec in specs:
            nodes = resolve_cluster(loaded.net, spec, str(loaded.path)).node_ids
            if _has_choice(_cluster_paths(loaded.net, nodes, include_uturns=False)):
                found.append(spec)
    for node in loaded.net.getNodes():
        if node.getType() in ("internal", "dead_end") or node.getID() in clustered:
            continue
        reach = _exits_per_entrance(node, include_uturns=False)
        if any(len(exits) >= 2 for exits in reach.values()):
            found.append(node.getID())
    return sorted(found)


def _car_road(edge) -> bool:
    return edge.getFunction() == "" and any(lane.allows("passenger") for lane in edge.getLanes())


def pass_through_nodes(net, group: set[str], max_m: float = INNER_ROAD_MAX_M) -> set[str]:
    """The nodes outside `group` on car roads that run from one of its nodes to another within `max_m` and lead
    nowhere else (no side road or driveway): such a road is an inner road whatever its length, the rule of
    lanegraph.inner_roads read node by node (a two-way road's nodes neighbour each other both ways)."""
    def ends(node, outgoing: bool) -> dict[str, float]:
        edges = node.getOutgoing() if outgoing else node.getIncoming()
        near: dict[str, float] = {}
        for e in edges:
            if _car_road(e):
                other = (e.getToNode() if outgoing else e.getFromNode()).getID()
                near[other] = min(near.get(other, np.inf), e.getLength())
        return near

    out: set[str] = set()
    for start in sorted(group):
        for first, length_m in sorted(ends(net.getNode(start), outgoing=True).items()):
            chain = [first]
            while first not in group | out and length_m <= max_m:
                node = net.getNode(chain[-1])
                if node.getType() in ("internal", "dead_end"):
                    break
                succ = ends(node, outgoing=True)
                if set(ends(node, outgoing=False)) - group - set(chain) - set(succ):
                    break  # a side road or driveway joins here
                ahead = set(succ) - group - set(chain)
                if not ahead:
                    # Back into another of the crossings: a dead-end street that turns round is no inner road.
                    if set(succ) & (group - {start}):
                        out.update(chain)
                    break
                if len(ahead) > 1:
                    break
                nxt = ahead.pop()
                length_m += succ[nxt]
                chain.append(nxt)
    return out


@dataclass(frozen=True, eq=False)
class _Path:
    """One way through a cluster: entrance lane -> connectors and inner roads -> exit lane (sumolib lanes)."""

    from_lane: object
    to_lane: object
    via: tuple  # internal lanes and inner-road lanes, in driving order
    shapes: tuple[np.ndarray, ...]  # the connector's pieces, a lane change on an inner road blended in
    inner_edge_ids: tuple[str, ...]
    direction: str  # SUMO's direction of the last connection ("t": turning round)
    lane_changes: int

    @property
    def length_m(self) -> float:
        return float(sum(arc_length_m(s)[-1] for s in self.shapes if len(s) > 1))


MAX_INNER_EDGES = 16  # a path through more inner roads than this is a tour of the cluster, not a way through
# A lane change on an inner road needs this much of it. At lateral speeds of 0.5 to 1.5 m/s a vehicle
# takes 1 to 3 s to cross half a lane; a ring segment between two close arms (0.2 m) or the median
# of a narrow divided road (1.3 m) gives no room, and the paths that changed lanes there were never driven.
LANE_CHANGE_MIN_M = 10.0


def _vehicle_lanes(edge) -> list:
    return [l for l in edge.getLanes() if l.allows(VEHICLE_CLASS)]


def _blend(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """A lane change along an inner road: from lane `a`'s start to lane `b`'s end, by arc-length fraction."""
    n = max(len(a), len(b), 2)
    q = np.linspace(0.0, 1.0, n)

    def at(xy):
        s = arc_length_m(xy)
        f = s / max(s[-1], 1e-9)
        return np.stack([np.interp(q, f, xy[:, 0]), np.interp(q, f, xy[:, 1])], axis=1)

    w = q[:, None]
    return (1.0 - w) * at(a) + w * at(b)


def _cluster_paths(net, node_ids, include_uturns: bool) -> list[_Path]:
    """Every way through the cluster, one per (entrance lane, exit lane, inner roads driven): the one
    with the fewest lane changes (each on an inner road of `LANE_CHANGE_MIN_M` or more), then the
    shortest. A single node gives its connections."""
    inside = set(node_ids)

    def side(edge) -> str:
        a, b = edge.getFromNode().getID() in inside, edge.getToNode().getID() in inside
        return "inner" if a and b else "exit" if a else "entry" if b else "out"

    best: dict[tuple, _Path] = {}

    def walk(start, cur, via, shapes, edges, changes) -> None:
        on_inner = side(cur.getEdge()) == "inner"
        # On an inner road long enough a vehicle may change lanes before its next connection.
        can_change = on_inner and cur.getLength() >= LANE_CHANGE_MIN_M
        for lane in [cur] + ([l for l in _vehicle_lanes(cur.getEdge()) if l is not cur] if can_change else []):
            if not on_inner:
                lane_via, lane_shapes, extra = via, shapes, 0
            elif lane is cur:
                lane_via, lane_shapes, extra = via + (cur,), shapes + (_lane_shape(cur),), 0
            else:
                lane_via, lane_shapes = via + (cur, lane), shapes + (_blend(_lane_shape(cur), _lane_shape(lane)),)
                extra = abs(lane.getIndex() - cur.getIndex())
            for con in lane.getOutgoing():
                to_lane = con.getToLane()
                to_edge = to_lane.getEdge()
                if to_edge.getFunction() != "" or not to_lane.allows(VEHICLE_CLASS):
                    continue
                where = side(to_edge)
                # Turning round at a node inside the cluster is not a way through it.
                if con.getDirection() == "t" and (edges or where == "inner"):
                    continue
                chain = _via_chain(net, con)
                step_via = lane_via + tuple(chain)
                step_shapes = lane_shapes + tuple(_lane_shape(v) for v in chain)
                if where == "exit":
                    path = _Path(start, to_lane, step_via, step_shapes, edges, con.getDirection(), changes + extra)
                    key = (start.getID(), to_lane.getID(), edges)
                    old = best.get(key)
                    if old is None or (path.lane_changes, path.length_m) < (old.lane_changes, old.length_m):
                        best[key] = path
                elif where == "inner" and to_edge.getID() not in edges and len(edges) < MAX_INNER_EDGES:
                    walk(start, to_lane, step_via, step_shapes, edges + (to_edge.getID(),), changes + extra)

    for edge in sorted(_normal_edges(e for n in sorted(inside) for e in net.getNode(n).getIncoming()),
                       key=lambda e: e.getID()):
        if side(edge) != "entry":
            continue
        for lane in _vehicle_lanes(edge):
            walk(lane, lane, (), (), (), 0)
    paths = list(best.values())
    return [p for p in paths if include_uturns or not _is_uturn(p)]


def _is_uturn(path: _Path) -> bool:
    """Turning round: SUMO says so at a single connection; through inner roads, the exit runs back
    beside the entrance (heading reversed)."""
    if not path.inner_edge_ids:
        return path.direction == "t"
    h_in = polyline_heading_rad(_lane_shape(path.from_lane), "end")
    h_out = polyline_heading_rad(_lane_shape(path.to_lane), "start")
    return bool(abs(wrap_angle(h_out - h_in)) > np.deg2rad(UTURN_HEADING_DEG))


def _has_choice(paths: list[_Path]) -> bool:
    reach: dict[str, set[str]] = {}
    for p in paths:
        if not _is_uturn(p):
            reach.setdefault(p.from_lane.getEdge().getID(), set()).add(p.to_lane.getEdge().getID())
    return any(len(exits) >= 2 for exits in reach.values())


def _walk(lane, length_m: float, upstream: bool) -> np.ndarray:
    """Road behind (upstream) or ahead of a lane, following the straightest connection, up to length_m."""
    pieces = []
    total = 0.0
    current = lane
    seen = {lane.getID()}
    while total < length_m:
        if upstream:
            options = list(current.getIncoming())  # lanes with a connection into this one
        else:
            options = [c.getToLane() for c in current.getOutgoing()]
        options = [l for l in options if l.getEdge().getFunction() == "" and l.getID() not in seen
                   and l.allows(VEHICLE_CLASS)]
        if not options:
            break
        ref = np.asarray(current.getShape(), dtype=float)
        ref_heading = polyline_heading_rad(ref, "start" if upstream else "end")

        def bend(l):
            s = np.asarray(l.getShape(), dtype=float)
            return abs(wrap_angle(polyline_heading_rad(s, "end" if upstream else "start") - ref_heading))

        current = min(options, key=lambda l: (bend(l), l.getID()))
        seen.add(current.getID())
        shape = np.asarray(current.getShape(), dtype=float)
        pieces.append(shape)
        total += float(arc_length_m(shape)[-1])
    if not pieces:
        return np.zeros((0, 2))
    if upstream:
        pieces = pieces[::-1]
    return np.concatenate(pieces, axis=0)


def _lane_shape(lane) -> np.ndarray:
    return dedupe_polyline(np.asarray(lane.getShape(), dtype=float))


def _outer_normal(heading_rad: float, lefthand: bool) -> np.ndarray:
    """Unit vector from the road's centre towards its outer boundary (right in right-hand traffic)."""
    right = np.array([np.sin(heading_rad), -np.cos(heading_rad)])
    return -right if lefthand else right


def _cross_line(lanes, at: str, lefthand: bool, shift_m: float = 0.0) -> tuple[np.ndarray, float]:
    """A line across an edge's vehicle lanes at its start or end (moved `shift_m` along the lanes, towards
    the other end): (outer boundary, separator), heading."""
    lanes = sorted(lanes, key=lambda l: l.getIndex())
    idx = 0 if at == "start" else -1

    def shape(lane):
        xy = _lane_shape(lane)
        if shift_m <= 0:
            return xy
        length = float(arc_length_m(xy)[-1])
        return _cut(xy, shift_m, length) if at == "start" else _cut(xy, 0.0, length - shift_m)

    first, last = shape(lanes[0]), shape(lanes[-1])
    h0 = polyline_heading_rad(first, at)
    h1 = polyline_heading_rad(last, at)
    boundary = first[idx] + _outer_normal(h0, lefthand) * lanes[0].getWidth() / 2.0
    separator = last[idx] - _outer_normal(h1, lefthand) * lanes[-1].getWidth() / 2.0
    heading = float(np.arctan2(np.sin(h0) + np.sin(h1), np.cos(h0) + np.cos(h1)))
    return np.stack([boundary, separator]), heading


def read_intersection(net_path: Path, junction_id: str, *, intersection_id: str | None = None,
                      include_uturns: bool = True, source: str | None = None) -> Intersection:
    """One intersection of a `.net.xml(.gz)` (virtual lanes, exit goals, entrances).

    `junction_id` is a node id or a cluster spec (`netgen.sumo_cluster`: `A,B`, `roundabout:A`,
    `around:A:R:D`); a cluster's virtual lanes run from the roads entering it to the roads leaving it.
    """
    loaded = load_net(net_path)
    net = loaded.net
    cluster = resolve_cluster(net, junction_id, str(loaded.path))
    nodes = [net.getNode(n) for n in cluster.node_ids]
    paths = _cluster_paths(net, cluster.node_ids, include_uturns=True)
    if not paths and not cluster.is_single:
        raise InputError(f"{loaded.path}: junction {junction_id!r}: no road both enters and leaves the cluster")
    if not _has_choice(paths):
        raise InputError(f"{loaded.path}: junction {junction_id!r}: no entrance reaches two exits "
                         "(no choice to predict)")
    center, area = _footprint(net, cluster, nodes, paths)  # every connector, u-turns or not
    paths = [p for p in paths if include_uturns or not _is_uturn(p)]
    lefthand = loaded.lefthand

    exit_edges = sorted({p.to_lane.getEdge() for p in paths}, key=lambda e: e.getID())
    entry_edges = sorted({p.from_lane.getEdge() for p in paths}, key=lambda e: e.getID())
    ahead_m = {e.getID(): _mouth_shift_m(_vehicle_lanes(e), "start", area, lefthand) for e in exit_edges}
    back_m = {e.getID(): _mouth_shift_m(_vehicle_lanes(e), "end", area, lefthand) for e in entry_edges}
    moved = [_mouth_piece(_vehicle_lanes(e), at, shift[e.getID()]) for edges, at, shift in
             ((exit_edges, "start", ahead_m), (entry_edges, "end", back_m)) for e in edges if shift[e.getID()] > 0]
    if moved:
        area = _junction_area([area, *moved])
    outline = np.asarray(area.exterior.coords)[:-1]

    def around(xy: np.ndarray) -> float:  # goals and entrances ordered counter-clockwise from east
        d = xy - center
        return float(np.arctan2(d[1], d[0]) % (2 * np.pi))

    goals = []
    for edge in exit_edges:
        lanes = _vehicle_lanes(edge)
        line, heading = _cross_line(lanes, "start", lefthand, ahead_m[edge.getID()])
        goals.append(ExitGoal(goal_id=edge.getID(), road_id=edge.getID(), line_xy_m=line,
                              heading_rad=heading, lane_count=len(lanes)))
    goals.sort(key=lambda g: (around(g.origin_xy_m), g.goal_id))

    entrances = []
    for edge in entry_edges:
        lanes = _vehicle_lanes(edge)
        line, heading = _cross_line(lanes, "end", lefthand, back_m[edge.getID()])
        entrances.append(Entrance(entrance_id=edge.getID(), road_id=edge.getID(), line_xy_m=line,
                                  heading_rad=heading, lane_ids=tuple(l.getID() for l in lanes)))
    entrances.sort(key=lambda e: (around(e.line_xy_m.mean(axis=0)), e.entrance_id))

    lanes = [_virtual_lane(p, lane_id, back_m[p.from_lane.getEdge().getID()], ahead_m[p.to_lane.getEdge().getID()])
             for p, lane_id in zip(paths, _path_ids(paths))]
    goal_order = {g.goal_id: j for j, g in enumerate(goals)}
    entrance_order = {e.entrance_id: k for k, e in enumerate(entrances)}
    lanes.sort(key=lambda v: (goal_order[v.goal_id], entrance_order[v.entrance_id], v.lane_id))

    types = [n.getType() for n in nodes]
    if cluster.is_single:
        meta = {"sumo_type": types[0]}
    else:
        meta = {"cluster": cluster.kind, "sumo_types": sorted(set(types)),
                "inner_edges": [e.getID() for e in inner_edges(net, cluster.node_ids)]}
    controls = sorted((_CONTROL.get(t, ControlType.OTHER) for t in types), key=lambda c: c.value)
    control = max(controls, key=controls.count)  # most nodes' control (a roundabout's ring is all priority)
    return Intersection(
        intersection_id=intersection_id or junction_id,
        source=source or f"sumo:{loaded.path.name}",
        junction_ids=cluster.node_ids,
        control=control,
        driving_side=DrivingSide.LEFT if lefthand else DrivingSide.RIGHT,
        center_xy_m=center,
        outline_xy_m=outline,
        entrances=tuple(entrances),
        goals=tuple(goals),
        lanes=tuple(lanes),
        meta=meta,
    )


def _footprint(net, cluster, nodes, paths: list[_Path]):
    """Centre (2,) and area (a shapely Polygon) of the junction. The area is the one the connectors cover
    (their internal lanes and, in a cluster, its inner roads), the rule of every reader
    (netgen.lanegraph.junction_outline): a node's netconvert shape misses connectors that bulge out of
    it, a cluster's convex hull cuts across its mouths. The centre stays a single node's position, a
    cluster's hull centroid, so the goals keep their order."""
    if cluster.is_single:
        center = np.asarray(nodes[0].getCoord()[:2], dtype=float)
    else:
        pts = [np.asarray(n.getShape() or [n.getCoord()], dtype=float)[:, :2] for n in nodes]
        pts += [_lane_shape(l) for e in inner_edges(net, cluster.node_ids) for l in e.getLanes()]
        hull = shapely.MultiPoint(np.concatenate(pts)).convex_hull
        center = np.array([hull.centroid.x, hull.centroid.y])
    road_areas: dict[str, object] = {}  # each road's lanes, built once
    pieces = [_connector_polygon(p, k, road_areas) for p in paths for k in range(len(p.via))]
    pieces = [g for g in pieces if not g.is_empty]
    if not pieces:  # a network without internal lanes: netconvert's node shape is all it says
        shape = np.asarray(nodes[0].getShape() or [nodes[0].getCoord()], dtype=float)[:, :2]
        area = shapely.Polygon(shape).buffer(0) if len(shape) >= 3 else shapely.Polygon()
        return center, area if area.geom_type == "Polygon" else shapely.Point(center).buffer(0.5)
    return center, _junction_area(pieces)


OUTLINE_SIMPLIFY_M = 0.1  # the round closing's arcs, to a tenth of a metre


def _junction_area(pieces: list):
    """The area the pieces cover, slivers between them narrower than 2 OUTLINE_CLOSE_M filled, holes too
    (the rule of netgen.lanegraph.junction_outline). The closing is round, not mitred: a mitred one grows
    a sharp corner where trimmed connectors meet a mouth into a spike metres long onto the road."""
    area = shapely.union_all(pieces)
    closed = area.buffer(OUTLINE_CLOSE_M).buffer(-OUTLINE_CLOSE_M)
    if closed.geom_type != "Polygon" or closed.is_empty:  # pieces that stay apart (islands between slip lanes)
        closed = area.convex_hull
    if closed.geom_type != "Polygon":
        closed = closed.buffer(0.5)
    return shapely.Polygon(closed.exterior.coords).simplify(OUTLINE_SIMPLIFY_M)


def _lane_polygon(shape: np.ndarray, width_m: float):
    """A lane's area: its shape widened to its width, square at both ends."""
    if len(shape) < 2:
        return shapely.Polygon()
    return shapely.LineString(shape).buffer(width_m / 2.0, cap_style="flat")


def _connector_polygon(path: _Path, k: int, road_areas: dict):
    """The area of the k-th lane a path drives through the junction. SUMO ends an internal lane square to
    its own last segment, which may meet the road at an angle: the part that lies on the road it joins
    (up to a metre of a 3 m lane) is road, not junction."""
    lane = path.via[k]
    area = _lane_polygon(_lane_shape(lane), lane.getWidth())
    ends = ([path.from_lane.getEdge()] if k == 0 else []) + ([path.to_lane.getEdge()] if k == len(path.via) - 1 else [])
    for edge in ends:
        if edge.getID() not in road_areas:
            road_areas[edge.getID()] = shapely.union_all([_lane_polygon(_lane_shape(l), l.getWidth())
                                                          for l in _vehicle_lanes(edge)])
        area = area.difference(road_areas[edge.getID()])
    return area


# SUMO ends each internal lane square to its own last segment, so connectors reach up to about a metre
# over the mouths they meet at an angle (half a 3.2 m lane x tan 30 deg): that much is the road's edge.
MOUTH_SLACK_M = 1.0
MOUTH_CLEAR_M = 0.25  # a line that has to move goes clear of the connector over it, but for rounding
MOUTH_STEP_M = 0.25
MOUTH_SHIFT_MAX_M = 15.0


def _mouth_shift_m(lanes, at: str, area, lefthand: bool) -> float:
    """How far a road's goal line (`at="start"`) moves downstream, or its entrance line (`at="end"`)
    upstream: 0 unless another movement's connector runs more than MOUTH_SLACK_M over the road's
    mouth; then the junction begins before it, where the line clears the junction's area."""
    def runs_into(shift_m: float, core) -> bool:
        line, _ = _cross_line(lanes, at, lefthand, shift_m)
        return shapely.LineString(line).intersection(core).length > 0

    if not runs_into(0.0, area.buffer(-MOUTH_SLACK_M)):
        return 0.0
    clear = area.buffer(-MOUTH_CLEAR_M)
    room_m = min(MOUTH_SHIFT_MAX_M, min(float(arc_length_m(_lane_shape(l))[-1]) for l in lanes) - MOUTH_STEP_M)
    shift = MOUTH_STEP_M
    while shift < room_m and runs_into(shift, clear):
        shift += MOUTH_STEP_M
    return shift


def _mouth_piece(lanes, at: str, shift_m: float):
    """The road between a moved goal or entrance line and the road's end, which becomes junction area."""
    out = []
    for lane in lanes:
        shape = _lane_shape(lane)
        length = float(arc_length_m(shape)[-1])
        cut = _cut(shape, 0.0, shift_m) if at == "start" else _cut(shape, length - shift_m, length)
        out.append(_lane_polygon(cut, lane.getWidth()))
    return shapely.union_all(out)


def _cut(xy_m: np.ndarray, s_from_m: float, s_to_m: float) -> np.ndarray:
    """The polyline between two arc lengths (clamped to its ends), every vertex between kept."""
    s = arc_length_m(xy_m)
    lo, hi = max(s_from_m, 0.0), min(s_to_m, s[-1])
    inner = xy_m[(s > lo) & (s < hi)]
    return dedupe_polyline(np.concatenate([point_at_s(xy_m, lo), inner, point_at_s(xy_m, hi)]))


def _path_ids(paths: list[_Path]) -> list[str]:
    """`FROM>TO`; where inner roads give more than one way between the same two lanes, the shortest
    keeps the plain id and the others get `~2`, `~3` ..."""
    groups: dict[str, list[int]] = {}
    for k, p in enumerate(paths):
        groups.setdefault(f"{p.from_lane.getID()}>{p.to_lane.getID()}", []).append(k)
    ids = [""] * len(paths)
    for base, members in groups.items():
        members.sort(key=lambda k: (paths[k].length_m, paths[k].inner_edge_ids))
        for rank, k in enumerate(members):
            ids[k] = base if rank == 0 else f"{base}~{rank + 1}"
    return ids


def _virtual_lane(path: _Path, lane_id: str, back_m: float = 0.0, ahead_m: float = 0.0) -> VirtualLane:
    """The path as one centreline; its entrance line `back_m` before the incoming lane's end, its goal line
    `ahead_m` after the outgoing lane's start (see _mouth_shift_m)."""
    incoming = _lane_shape(path.from_lane)
    connector = np.concatenate(path.shapes) if path.shapes else np.zeros((0, 2))
    outgoing = _lane_shape(path.to_lane)
    before = _walk(path.from_lane, UPSTREAM_M - arc_length_m(incoming)[-1], upstream=True)
    after = _walk(path.to_lane, DOWNSTREAM_M - arc_length_m(outgoing)[-1], upstream=False)
    raw = dedupe_polyline(np.concatenate([before, incoming, connector, outgoing, after]))
    entry_s = float(arc_length_m(dedupe_polyline(np.concatenate([before, incoming])))[-1]) - back_m
    # The goal line is where the outgoing lane begins: measure the connector on the chained line.
    upto_exit = dedupe_polyline(np.concatenate([before, incoming, connector, outgoing[:1]]))
    exit_s = float(arc_length_m(upto_exit)[-1]) + ahead_m
    centerline = resample_polyline(raw, CENTERLINE_STEP_M)
    # Where the network ends short of DOWNSTREAM_M, prolong straight so crossing the goal is defined.
    tail = DOWNSTREAM_M - (arc_length_m(centerline)[-1] - exit_s)
    if tail > 0:
        centerline = resample_polyline(extend_polyline(centerline, 0.0, tail), CENTERLINE_STEP_M)
    return VirtualLane(
        lane_id=lane_id,
        goal_id=path.to_lane.getEdge().getID(),
        entrance_id=path.from_lane.getEdge().getID(),
        from_lane_id=path.from_lane.getID(),
        to_lane_id=path.to_lane.getID(),
        via_ids=tuple(v.getID() for v in path.via),
        centerline_xy_m=centerline,
        entry_s_m=entry_s,
        exit_s_m=exit_s,
        is_uturn=_is_uturn(path),
    )


def read_network_intersections(net_path: Path, include_uturns: bool = True) -> list[Intersection]:
    """Every intersection of a network (see discover_intersections), in id order."""
    return [read_intersection(net_path, j, include_uturns=include_uturns) for j in discover_intersections(net_path)]


def lane_shapes(net_path: Path, around_xy_m: np.ndarray | None = None,
                radius_m: float = np.inf) -> list[tuple[np.ndarray, float]]:
    """Vehicle lane shapes (P, 2) with their widths in metres, for drawing the road surface near a point."""
    loaded = load_net(net_path)
    out = []
    for edge in loaded.net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            if not lane.allows(VEHICLE_CLASS):
                continue
            shape = np.asarray(lane.getShape(), dtype=float)
            if around_xy_m is not None and np.min(np.linalg.norm(shape - around_xy_m, axis=1)) > radius_m:
                continue
            out.append((shape, float(lane.getWidth())))
    return out

