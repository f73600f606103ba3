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

from netgen.errors import InputError
from netgen.geometry import (
    arc_length_m,
    dedupe_polyline,
    extend_polyline,
    polyline_heading_rad,
    resample_polyline,
    wrap_angle,
)
from netgen.intersection import ControlType, DrivingSide, Entrance, ExitGoal, Intersection, VirtualLane
from netgen.sumo_xml import check_sumo_net

VEHICLE_CLASS = "passenger"
CENTERLINE_STEP_M = 1.0
UPSTREAM_M = 60.0  # a vehicle 5 s / 60 m before the junction still has a Frenet frame on its lane
DOWNSTREAM_M = 30.0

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


def discover_intersections(net_path: Path) -> list[str]:
    """Ids of the junctions where a vehicle has a choice: some entrance reaches >= 2 exits (u-turns aside)."""
    loaded = load_net(net_path)
    found = []
    for node in loaded.net.getNodes():
        if node.getType() in ("internal", "dead_end"):
            continue
        reach = _exits_per_entrance(node, include_uturns=False)
        if any(len(exits) >= 2 for exits in reach.values()):
            found.append(node.getID())
    return sorted(found)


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


def _cross_line(lanes, at: str, lefthand: bool) -> tuple[np.ndarray, float]:
    """A line across an edge's vehicle lanes at its start or end: (outer boundary, separator), heading."""
    lanes = sorted(lanes, key=lambda l: l.getIndex())
    idx = 0 if at == "start" else -1
    first, last = _lane_shape(lanes[0]), _lane_shape(lanes[-1])
    h0 = polyline_heading_rad(first, at)
    h1 = polyline_heading_rad(last, at)
    boundary = first[idx] + _outer_normal(h0, lefthand) * lanes[0].getWidth() / 2.0
    separator = last[idx] - _outer_normal(h1, lefthand) * lanes[-1].getWidth() / 2.0
    heading = float(np.arctan2(np.sin(h0) + np.sin(h1), np.cos(h0) + np.cos(h1)))
    return np.stack([boundary, separator]), heading


def read_intersection(net_path: Path, junction_id: str, *, intersection_id: str | None = None,
                      include_uturns: bool = True, source: str | None = None) -> Intersection:
    """One junction of a `.net.xml(.gz)` as an Intersection (virtual lanes, exit goals, entrances)."""
    loaded = load_net(net_path)
    net = loaded.net
    if not net.hasNode(junction_id):
        raise InputError(f"{loaded.path}: no junction {junction_id!r}")
    node = net.getNode(junction_id)
    reach = _exits_per_entrance(node, include_uturns=False)
    if not any(len(exits) >= 2 for exits in reach.values()):
        raise InputError(f"{loaded.path}: junction {junction_id!r}: no entrance reaches two exits "
                         "(no choice to predict)")
    lefthand = loaded.lefthand
    center = np.asarray(node.getCoord()[:2], dtype=float)

    connections = [(a, b, c) for a, b, c in _connections(node) if include_uturns or c.getDirection() != "t"]
    exit_edges = sorted({b.getEdge() for _, b, _ in connections}, key=lambda e: e.getID())
    entry_edges = sorted({a.getEdge() for a, _, _ in connections}, key=lambda e: e.getID())

    def around(xy: np.ndarray) -> float:  # goals and entrances ordered counter-clockwise from east
        d = xy - center
        return float(np.arctan2(d[1], d[0]) % (2 * np.pi))

    goals = []
    for edge in exit_edges:
        lanes = [l for l in edge.getLanes() if l.allows(VEHICLE_CLASS)]
        line, heading = _cross_line(lanes, "start", lefthand)
        goals.append(ExitGoal(goal_id=edge.getID(), road_id=edge.getID(), line_xy_m=line,
                              heading_rad=heading, lane_count=len(lanes)))
    goals.sort(key=lambda g: (around(g.origin_xy_m), g.goal_id))

    entrances = []
    for edge in entry_edges:
        lanes = [l for l in edge.getLanes() if l.allows(VEHICLE_CLASS)]
        line, heading = _cross_line(lanes, "end", lefthand)
        entrances.append(Entrance(entrance_id=edge.getID(), road_id=edge.getID(), line_xy_m=line,
                                  heading_rad=heading, lane_ids=tuple(l.getID() for l in lanes)))
    entrances.sort(key=lambda e: (around(e.line_xy_m.mean(axis=0)), e.entrance_id))

    lanes = []
    for from_lane, to_lane, con in connections:
        via = _via_chain(net, con)
        incoming = _lane_shape(from_lane)
        connector = np.concatenate([_lane_shape(v) for v in via]) if via else np.zeros((0, 2))
        outgoing = _lane_shape(to_lane)
        before = _walk(from_lane, UPSTREAM_M - arc_length_m(incoming)[-1], upstream=True)
        after = _walk(to_lane, DOWNSTREAM_M - arc_length_m(outgoing)[-1], upstream=False)
        raw = dedupe_polyline(np.concatenate([before, incoming, connector, outgoing, after]))
        entry_s = float(arc_length_m(dedupe_polyline(np.concatenate([before, incoming])))[-1])
        # The goal line is where the outgoing lane begins: measure the connector on the chained line.
        upto_exit = dedupe_polyline(np.concatenate([before, incoming, connector, outgoing[:1]]))
        exit_s = float(arc_length_m(upto_exit)[-1])
        centerline = resample_polyline(raw, CENTERLINE_STEP_M)
        # Where the network ends short of DOWNSTREAM_M, prolong straight so crossing the goal is defined.
        tail = DOWNSTREAM_M - (arc_length_m(centerline)[-1] - exit_s)
        if tail > 0:
            centerline = resample_polyline(extend_polyline(centerline, 0.0, tail), CENTERLINE_STEP_M)
        lanes.append(VirtualLane(
            lane_id=f"{from_lane.getID()}>{to_lane.getID()}",
            goal_id=to_lane.getEdge().getID(),
            entrance_id=from_lane.getEdge().getID(),
            from_lane_id=from_lane.getID(),
            to_lane_id=to_lane.getID(),
            via_ids=tuple(v.getID() for v in via),
            centerline_xy_m=centerline,
            entry_s_m=entry_s,
            exit_s_m=exit_s,
            is_uturn=con.getDirection() == "t",
        ))
    goal_order = {g.goal_id: j for j, g in enumerate(goals)}
    entrance_order = {e.entrance_id: k for k, e in enumerate(entrances)}
    lanes.sort(key=lambda v: (goal_order[v.goal_id], entrance_order[v.entrance_id], v.lane_id))

    outline = np.asarray(node.getShape(), dtype=float)[:, :2] if node.getShape() else center[None]
    return Intersection(
        intersection_id=intersection_id or junction_id,
        source=source or f"sumo:{loaded.path.name}",
        junction_ids=(junction_id,),
        control=_CONTROL.get(node.getType(), ControlType.OTHER),
        driving_side=DrivingSide.LEFT if lefthand else DrivingSide.RIGHT,
        center_xy_m=center,
        outline_xy_m=outline,
        entrances=tuple(entrances),
        goals=tuple(goals),
        lanes=tuple(lanes),
        meta={"sumo_type": node.getType()},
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

