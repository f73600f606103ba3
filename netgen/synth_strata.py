"""Simulated junctions of the classes the real junctions lose most on (issue 38 §5), drawn from a seed.

Three layouts, each a plain network drawn by a pure function of a `numpy.random.Generator` (same seed,
same bytes), written as SUMO plain XML and built with netconvert like `netgen.synth_cluster`'s:

- `long_dual_crossing`: a divided road crossed by a road that is undivided (two nodes) or divided too
  (four nodes); the inner roads between the carriageways are 20 to 60 m long (built length), where the
  multi-node library's `dual_crossing` medians are 8 to 20 m;
- `large_signalised`: one traffic-light node with 3 or 4 arms of 2 to 4 lanes, stop lines set back 36
  to 45 m from the centre: every straight and left-turn connector is 60 to 90 m long;
- `close_exits`: two exits a few metres apart on one side, either a right-turn slip road that leaves
  the approach 45 to 70 m before the junction and runs out beside the right exit as a road of its own
  (`slip_lane`), or an exit road that forks 8 to 15 m after the junction (`fork`).

A draw whose built net misses its class's property (`strata_problems`) is drawn again from the same
stream. On the crossings the inner roads have the right of way, the rule of `netgen.synth_cluster`
that keeps vehicles between the carriageways from waiting on each other in a cycle. The
intersection is the whole cluster: `junction.json` names its nodes, as the multi-node library's do.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from shapely.geometry import LineString

from netgen.errors import InputError
from netgen.intersection import Intersection
from netgen.synth import ArmSpec, SynthConfig, _draw_turn_layout, junction_rng
from netgen.synth_cluster import (ARM_LENGTH_M, ClusterSpec, PlainEdge, PlainNode, _line, _pt, _unit,
                                  build_drawn_junction, cluster_problems)

STRATA_LAYOUTS = ("long_dual_crossing", "large_signalised", "close_exits")
STRATA_SYNTH_VERSION = 1
INNER_ROAD_M = (20.0, 60.0)   # long_dual_crossing: built length of every inner road
CONNECTOR_M = (60.0, 90.0)    # large_signalised: every straight and left-turn connector
CLOSE_EXIT_M = 6.0            # close_exits: the two exits' goal lines at most this far apart
# Junction i of layout L draws from (seed, offset + i), apart from netgen synth's (seed, i) and the
# multi-node library's (seed, 100_000 + i), (seed, 200_000 + i).
_STREAM_OFFSET = {"long_dual_crossing": 300_000, "large_signalised": 400_000, "close_exits": 500_000}
_FOLDER = {"long_dual_crossing": "dualx", "large_signalised": "signal", "close_exits": "slip"}
MAX_DRAWS = 20
MEDIAN_PRIORITY = 4  # above every road: the vehicles between the carriageways clear the box first


@dataclass(frozen=True)
class PlainConnection:
    """One lane-to-lane connection; an edge named in any of them has only the ones listed."""

    from_edge: str
    to_edge: str
    from_lane: int
    to_lane: int


@dataclass(frozen=True)
class StrataSpec(ClusterSpec):
    """A drawn junction of one stratum: a ClusterSpec, with connections where netconvert's guess is not
    what the layout needs."""

    connections: tuple[PlainConnection, ...] = ()

    def to_dict(self) -> dict:
        data = super().to_dict()
        del data["cluster_synth_version"]
        return {"strata_synth_version": STRATA_SYNTH_VERSION, **data,
                "connections": [[c.from_edge, c.to_edge, c.from_lane, c.to_lane] for c in self.connections]}


def _right(angle_rad: float) -> np.ndarray:
    """Unit vector to the right of the direction angle_rad."""
    return np.array([math.sin(angle_rad), -math.cos(angle_rad)])


# --- long_dual_crossing (pure) ---------------------------------------------------------------------


def draw_long_dual_crossing(rng: np.random.Generator, name: str) -> StrataSpec:
    """Road A divided; road B undivided (nodes XA, XB... two) or divided (four); inner roads 20 to 60 m."""
    a = float(rng.uniform(0.0, math.pi))
    cross_deg = float(rng.uniform(70.0, 110.0))
    b = a + math.radians(cross_deg)
    sin_c = abs(math.sin(math.radians(cross_deg)))
    width = float(rng.uniform(3.0, 3.6))
    lanes = {"A": int(rng.integers(1, 4)), "B": int(rng.integers(1, 3))}
    divided_b = bool(rng.random() < 0.5)
    heading = {"A": a, "B": b}
    speed = {"A": float(rng.uniform(13.0, 17.0)), "B": float(rng.uniform(11.0, 15.0))}
    prio = {"A": 3, "B": 2}
    # The built inner road is the node spacing less about the crossing carriageway's width (netconvert
    # cuts each node's shape off it); the spacing is the carriageways' axis distance over sin(angle).
    inner_target = {r: float(rng.uniform(24.0, 56.0)) for r in "AB"}
    spacing = {r: inner_target[r] + lanes[o] * width / sin_c + 2.0 for r, o in (("A", "B"), ("B", "A"))}
    # Median of road R sets the spacing along the other road: axis distance = median + lanes * width.
    medians = {"A": spacing["B"] * sin_c - lanes["A"] * width,
               "B": spacing["A"] * sin_c - lanes["B"] * width if divided_b else 0.0}

    def axis_offset(road: str) -> float:
        return medians[road] / 2 + lanes[road] * width / 2

    def meet(p, d, q, e) -> np.ndarray:
        t = np.linalg.solve(np.stack([d, -e], axis=1), q - p)
        return p + t[0] * d

    # Carriageways: (road, sign) -> (point, direction); sign 1 runs along +heading.
    ways = {}
    for road in "AB":
        for s in (1, -1):
            h = heading[road] if s > 0 else heading[road] + math.pi
            off = axis_offset(road) if road == "A" or divided_b else 0.0
            ways[(road, s)] = (off * _right(h), _unit(h))
    b_signs = (1, -1) if divided_b else (1,)
    nodes, edges, cross = [], [], {}
    for sa in (1, -1):
        for sb in b_signs:
            nid = f"X{'p' if sa > 0 else 'm'}{'p' if sb > 0 else 'm'}" if divided_b else f"X{'p' if sa > 0 else 'm'}"
            cross[(sa, sb)] = (nid, meet(*ways[("A", sa)], *ways[("B", sb)]))
            nodes.append(PlainNode(nid, _pt(cross[(sa, sb)][1]), "priority"))
    cluster = sorted(n.node_id for n in nodes)

    def one_way(tag: str, road: str, on: list, p, d) -> None:
        """A carriageway through its crossing nodes `on` (driving order): in, inner roads, out."""
        length = float(rng.uniform(*ARM_LENGTH_M))
        start, end = on[0][1] - length * d, on[-1][1] + length * d
        nodes.extend([PlainNode(f"{tag}0", _pt(start), "dead_end"), PlainNode(f"{tag}1", _pt(end), "dead_end")])
        chain = [(f"{tag}0", start), *on, (f"{tag}1", end)]
        for k in range(len(chain) - 1):
            (u, pu), (v, pv) = chain[k], chain[k + 1]
            eid = f"{tag}_in" if k == 0 else f"{tag}_out" if k == len(chain) - 2 else f"{tag}_mid{k}"
            priority = prio[road] if k in (0, len(chain) - 2) else MEDIAN_PRIORITY
            edges.append(PlainEdge(eid, u, v, lanes[road], _line(pu, pv), speed[road], priority, width, "center"))

    def order(nodes_on, p, d):
        return sorted(nodes_on, key=lambda n: float(np.dot(n[1] - p, d)))

    for s in (1, -1):
        p, d = ways[("A", s)]
        one_way(f"A{'p' if s > 0 else 'm'}", "A", order([cross[(s, t)] for t in b_signs], p, d), p, d)
    if divided_b:
        for s in (1, -1):
            p, d = ways[("B", s)]
            one_way(f"B{'p' if s > 0 else 'm'}", "B", order([cross[(t, s)] for t in (1, -1)], p, d), p, d)
    else:
        # Road B is two-way on one axis: each direction an edge pair between the same nodes (spread right).
        p, d = ways[("B", 1)]
        on = order([cross[(t, 1)] for t in (1, -1)], p, d)
        length0, length1 = float(rng.uniform(*ARM_LENGTH_M)), float(rng.uniform(*ARM_LENGTH_M))
        start, end = on[0][1] - length0 * d, on[1][1] + length1 * d
        nodes += [PlainNode("B0", _pt(start), "dead_end"), PlainNode("B1", _pt(end), "dead_end")]
        (n0, p0), (n1, p1) = on
        for eid, u, v, pu, pv, priority in (
                ("B0_in", "B0", n0, start, p0, prio["B"]), ("B0_out", n0, "B0", p0, start, prio["B"]),
                ("B_mid_f", n0, n1, p0, p1, MEDIAN_PRIORITY), ("B_mid_b", n1, n0, p1, p0, MEDIAN_PRIORITY),
                ("B1_in", "B1", n1, end, p1, prio["B"]), ("B1_out", n1, "B1", p1, end, prio["B"])):
            edges.append(PlainEdge(eid, u, v, lanes["B"], _line(pu, pv), speed["B"], priority, width, "right"))
    params = {"crossing_deg": round(cross_deg, 1), "lanes": lanes, "divided_b": divided_b,
              "medians_m": {k: round(v, 2) for k, v in medians.items()},
              "inner_target_m": {k: round(v, 2) for k, v in inner_target.items() if k == "B" or divided_b},
              "control": "priority"}
    return StrataSpec(name, "long_dual_crossing", tuple(nodes), tuple(edges), tuple(cluster), None, params)


# --- large_signalised (pure) -----------------------------------------------------------------------


def _arm_specs(angles_deg: np.ndarray, lanes_in, lanes_out, width_m: float, speed_mps: float) -> tuple[ArmSpec, ...]:
    """netgen.synth's arms for its turn layout (only angles and lane counts matter to it)."""
    return tuple(ArmSpec(f"A{k}", k, round(float(angles_deg[k]), 2), 200.0, int(lanes_in[k]), int(lanes_out[k]),
                         width_m, speed_mps, 2) for k in range(len(angles_deg)))


def draw_large_signalised(rng: np.random.Generator, name: str) -> StrataSpec:
    """One traffic-light node C, 3 or 4 wide arms whose stop lines are set back 36 to 45 m from C."""
    n_arms = int(rng.choice([3, 4], p=[0.25, 0.75]))
    rot = float(rng.uniform(0.0, 360.0))
    base = np.array([0.0, 90.0, 180.0, 270.0][:n_arms])
    angles = (rot + base + rng.uniform(-10.0, 10.0, size=n_arms)) % 360.0
    width = float(rng.uniform(3.2, 3.6))
    speed = float(rng.uniform(13.9, 19.4))  # 50 to 70 km/h arterials
    lanes_in = rng.integers(2, 5, size=n_arms)
    lanes_out = rng.integers(2, 4, size=n_arms)
    medians = np.where(rng.random(n_arms) < 0.5, rng.uniform(2.0, 6.0, size=n_arms), 0.0)
    setback = rng.uniform(36.0, 45.0, size=n_arms)
    lengths = rng.uniform(*ARM_LENGTH_M, size=n_arms)
    arms = _arm_specs(angles, lanes_in, lanes_out, width, speed)
    # Turn lanes: contiguous blocks right to left, some shared (netgen.synth's rule), no U-turns.
    turns, _ = _draw_turn_layout(rng, arms, SynthConfig(p_uturn=0.0, p_shared=0.4))
    nodes = [PlainNode("C", (0.0, 0.0), "traffic_light")]
    edges = []
    for k in range(n_arms):
        h = math.radians(float(angles[k]))
        u, r = _unit(h), _right(h)
        near, far = setback[k] * u, (setback[k] + lengths[k]) * u
        half = medians[k] / 2
        # Out edge right of the axis, in edge left of it (spread "right" of each one's own direction).
        out_a, out_b = near + half * r, far + half * r
        in_a, in_b = far - half * r, near - half * r
        if medians[k] > 0:
            nodes += [PlainNode(f"A{k}o", _pt(out_b), "dead_end"), PlainNode(f"A{k}i", _pt(in_a), "dead_end")]
            out_end, in_end = f"A{k}o", f"A{k}i"
        else:
            nodes.append(PlainNode(f"A{k}", _pt(far), "dead_end"))
            out_end = in_end = f"A{k}"
        edges += [PlainEdge(f"A{k}_in", in_end, "C", int(lanes_in[k]), _line(in_a, in_b), speed, 2, width),
                  PlainEdge(f"A{k}_out", "C", out_end, int(lanes_out[k]), _line(out_a, out_b), speed, 2, width)]
    connections = tuple(PlainConnection(f"{c.from_arm}_in", f"{c.to_arm}_out", c.from_lane, c.to_lane)
                        for c in turns)
    params = {"arms": n_arms, "arm_angles_deg": [round(float(x), 1) for x in angles],
              "lanes_in": [int(x) for x in lanes_in], "lanes_out": [int(x) for x in lanes_out],
              "medians_m": [round(float(x), 2) for x in medians], "setback_m": [round(float(x), 2) for x in setback],
              "control": "traffic_light"}
    return StrataSpec(name, "large_signalised", tuple(nodes), tuple(edges), ("C",), None, params, connections)


# --- close_exits (pure) ----------------------------------------------------------------------------


def draw_close_exits(rng: np.random.Generator, name: str) -> StrataSpec:
    """A 3- or 4-arm node C; arm j (the right turn from arm k) gets a second exit beside its own."""
    variant = str(rng.choice(["slip_lane", "fork"]))
    n_arms = int(rng.choice([3, 4], p=[0.35, 0.65]))
    rot = float(rng.uniform(0.0, 360.0))
    angles = (rot + np.array([0.0, 90.0, 180.0, 270.0][:n_arms]) + rng.uniform(-12.0, 12.0, size=n_arms)) % 360.0
    width = float(rng.uniform(3.0, 3.6))
    speed = float(rng.uniform(12.0, 16.0))
    lanes = rng.integers(1, 3, size=n_arms)
    lengths = rng.uniform(*ARM_LENGTH_M, size=n_arms)
    control = str(rng.choice(["priority", "traffic_light"]))
    k = int(rng.integers(0, n_arms))
    j = (k + 1) % n_arms  # counter-clockwise next: the right turn from arm k (right-hand traffic)
    nodes = [PlainNode("C", (0.0, 0.0), control)]
    edges: list[PlainEdge] = []
    cluster = ["C"]
    connections: list[PlainConnection] = []
    # Medians keep what forks off arm j's exit clear of its entrance, and arm k's exit clear of the
    # approach between D and C (an inner road: an exit along it would run through the outline).
    median_j, median_k = 3.0, 4.0 if variant == "slip_lane" else 0.0
    params: dict = {"variant": variant, "arms": n_arms, "arm_angles_deg": [round(float(x), 1) for x in angles],
                    "lanes": [int(x) for x in lanes], "control": control, "from_arm": k, "to_arm": j}
    for m in range(n_arms):
        h = math.radians(float(angles[m]))
        u, r = _unit(h), _right(h)
        far = lengths[m] * u
        half = {j: median_j / 2, k: median_k / 2}.get(m, 0.0)
        prio = 3 if m % 2 == 0 else 2
        in_id, out_id = f"A{m}_in", f"A{m}_out"
        if half:
            in_end, out_end = f"A{m}i", f"A{m}o"
            nodes += [PlainNode(in_end, _pt(far - half * r), "dead_end")]
        else:
            in_end = out_end = f"A{m}"
            nodes.append(PlainNode(in_end, _pt(far), "dead_end"))
        if m == k and variant == "slip_lane":
            d_m = float(rng.uniform(45.0, 70.0))
            d_xy = d_m * u - half * r
            nodes.append(PlainNode("D", _pt(d_xy), "priority"))
            cluster.append("D")
            edges += [PlainEdge(in_id, in_end, "D", int(lanes[m]), _line(far - half * r, d_xy), speed, prio, width),
                      PlainEdge(f"A{m}_in2", "D", "C", int(lanes[m]), _line(d_xy, -half * r), speed, prio, width)]
            params["slip_leaves_m"] = round(d_m, 2)
        else:
            edges.append(PlainEdge(in_id, in_end, "C", int(lanes[m]), _line(far - half * r, -half * r), speed, prio,
                                   width))
        if m == j and variant == "fork":
            f_m = float(rng.uniform(8.0, 15.0)) + 3.6 * int(lanes.max()) + 4.0  # past C's shape
            f_xy = f_m * u + half * r
            bend = math.radians(float(rng.uniform(20.0, 35.0)))
            nodes += [PlainNode("F", _pt(f_xy), "priority"), PlainNode(f"A{m}o", _pt(far + half * r), "dead_end")]
            branch_end = f_xy + (lengths[m] - f_m) * _unit(h - bend)
            nodes.append(PlainNode(f"A{m}f", _pt(branch_end), "dead_end"))
            cluster.append("F")
            # One lane to the fork, which leads on to both branches: on an inner road of 10 to 15 m, paths that
            # changed lanes between two lanes each leading to one branch stalled (and jumped) in SUMO.
            edges += [PlainEdge(out_id, "C", "F", 1, _line(half * r, f_xy), speed, prio, width),
                      PlainEdge(f"A{m}_out1", "F", f"A{m}o", 1, _line(f_xy, far + half * r), speed, prio, width),
                      PlainEdge(f"A{m}_out2", "F", f"A{m}f", 1, _line(f_xy, branch_end), speed, prio, width)]
            connections += [PlainConnection(out_id, f"A{m}_out1", 0, 0), PlainConnection(out_id, f"A{m}_out2", 0, 0)]
            params.update(fork_at_m=round(f_m, 2), fork_deg=round(math.degrees(bend), 1))
        else:
            if half:
                nodes.append(PlainNode(out_end, _pt(far + half * r), "dead_end"))
            edges.append(PlainEdge(out_id, "C", out_end, int(lanes[m]), _line(half * r, far + half * r), speed, prio,
                                   width))
    if variant == "slip_lane":
        # The slip road: from the approach's right edge at D, round an island, to node M beside arm j's
        # exit, then on as a one-lane road of its own, `gap_m` to the right of that exit.
        hk, hj = math.radians(float(angles[k])), math.radians(float(angles[j]))
        gap_m = float(rng.uniform(1.0, 3.0))
        side = median_j / 2 + int(lanes[j]) * width + gap_m + width / 2  # slip axis from arm j's axis
        m_at = float(rng.uniform(2.0, 5.0)) + 3.6 * int(lanes.max()) + 4.0  # M's distance along arm j
        d_xy = params["slip_leaves_m"] * _unit(hk) - median_k / 2 * _right(hk)
        # Beside the inbound lanes (to their right), a few metres on from D.
        start = d_xy - 6.0 * _unit(hk) + (int(lanes[k]) * width + width / 2) * _right(hk + math.pi)
        m_xy = m_at * _unit(hj) + side * _right(hj)
        # The island's corner: where the line the slip leaves along (inbound on k) meets the one it joins (along j).
        t = np.linalg.solve(np.stack([-_unit(hk), -_unit(hj)], axis=1), m_xy - start)
        corner = start - t[0] * _unit(hk)
        # A cubic tangent to both lines whose handles reach halfway to the corner: it cuts the corner.
        p1, p2 = start + 0.5 * (corner - start), m_xy + 0.5 * (corner - m_xy)
        curve = [(1 - f) ** 3 * start + 3 * f * (1 - f) ** 2 * p1 + 3 * f ** 2 * (1 - f) * p2 + f ** 3 * m_xy
                 for f in np.linspace(0.0, 0.9, 10)]
        slip_far = m_xy + (lengths[j] - m_at) * _unit(hj)
        nodes += [PlainNode("M", _pt(m_xy), "priority"), PlainNode("SL", _pt(slip_far), "dead_end")]
        cluster.append("M")
        shape = (_pt(d_xy), *[_pt(p) for p in curve], _pt(m_xy))
        edges += [PlainEdge("slip", "D", "M", 1, shape, speed * 0.7, 1, width, "center"),
                  PlainEdge("slip_out", "M", "SL", 1, _line(m_xy, slip_far), speed * 0.7, 1, width, "center")]
        # At D every lane runs on; the rightmost may also take the slip road.
        n_k = int(lanes[k])
        connections += [PlainConnection(f"A{k}_in", f"A{k}_in2", i, i) for i in range(n_k)]
        connections.append(PlainConnection(f"A{k}_in", "slip", 0, 0))
        params.update(slip_gap_m=round(gap_m, 2), slip_joins_m=round(m_at, 2))
    return StrataSpec(name, "close_exits", tuple(nodes), tuple(edges), tuple(sorted(cluster)), None, params,
                      tuple(connections))


DRAW = {"long_dual_crossing": draw_long_dual_crossing, "large_signalised": draw_large_signalised,
        "close_exits": draw_close_exits}


def draw_strata_spec(rng: np.random.Generator, layout: str, name: str) -> StrataSpec:
    if layout not in DRAW:
        raise InputError(f"layout {layout!r} is not one of {', '.join(STRATA_LAYOUTS)}")
    return DRAW[layout](rng, name)


# --- plain XML and netconvert ----------------------------------------------------------------------


def plain_xml(spec: StrataSpec) -> dict[str, str]:
    """The plain-XML sources of a spec: file name -> text (nodes, edges, and connections where drawn)."""
    head = f"<!-- netgen strata {spec.name}: {spec.layout}, nodes {spec.junction_spec} -->\n"
    nodes = [f'    <node id="{n.node_id}" x="{n.xy_m[0]:.2f}" y="{n.xy_m[1]:.2f}" type="{n.type}"/>'
             for n in spec.nodes]
    edges = [f'    <edge id="{e.edge_id}" from="{e.from_id}" to="{e.to_id}" numLanes="{e.lanes}" '
             f'speed="{e.speed_mps:.2f}" priority="{e.priority}" width="{e.lane_width_m:.2f}" spreadType="{e.spread}" '
             f'shape="{" ".join(f"{x:.2f},{y:.2f}" for x, y in e.shape_xy_m)}"/>' for e in spec.edges]
    files = {"net.nod.xml": head + "<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n",
             "net.edg.xml": head + "<edges>\n" + "\n".join(edges) + "\n</edges>\n"}
    if spec.connections:
        cons = [f'    <connection from="{c.from_edge}" to="{c.to_edge}" fromLane="{c.from_lane}" toLane="{c.to_lane}"/>'
                for c in spec.connections]
        files["net.con.xml"] = head + "<connections>\n" + "\n".join(cons) + "\n</connections>\n"
    return files


def inner_road_lengths_m(net_path: Path, cluster_nodes) -> dict[str, float]:
    """Built length of every normal edge between two of the cluster's nodes (its first lane's)."""
    inside = set(cluster_nodes)
    out = {}
    for e in ET.parse(net_path).getroot().iter("edge"):
        if e.get("function") is None and e.get("from") in inside and e.get("to") in inside:
            out[e.get("id")] = float(e.find("lane").get("length"))
    return out


def turn_deg(v) -> float:
    """How far a virtual lane's connector turns, entry to goal line (positive: left)."""
    from netgen.geometry import point_at_s, wrap_angle

    a = point_at_s(v.centerline_xy_m, np.array([v.entry_s_m - 2.0, v.entry_s_m]))
    b = point_at_s(v.centerline_xy_m, np.array([v.exit_s_m, v.exit_s_m + 2.0]))
    h0, h1 = math.atan2(*(a[1] - a[0])[::-1]), math.atan2(*(b[1] - b[0])[::-1])
    return math.degrees(float(wrap_angle(h1 - h0)))


def closest_exits_m(inter: Intersection) -> float:
    """The least distance between two exits' goal lines."""
    lines = [LineString(g.line_xy_m) for g in inter.goals]
    return min(lines[i].distance(lines[j]) for i in range(len(lines)) for j in range(i + 1, len(lines)))


def strata_problems(net_path: Path, spec: StrataSpec) -> list[str]:
    """Why a built junction misses its class (empty: it has it) or is not one intersection with a choice."""
    from netgen.sumo_net import read_intersection

    problems = cluster_problems(net_path, spec)
    if problems:
        return problems
    inter = read_intersection(net_path, spec.junction_spec)
    if spec.layout == "long_dual_crossing":
        lengths = inner_road_lengths_m(net_path, spec.cluster_nodes)
        bad = {e: round(x, 1) for e, x in lengths.items() if not INNER_ROAD_M[0] <= x <= INNER_ROAD_M[1]}
        return [f"inner roads {bad} outside {INNER_ROAD_M} m"] if bad or not lengths else []
    if spec.layout == "large_signalised":
        long = [round(v.connector_m, 1) for v in inter.lanes if turn_deg(v) > -45.0]
        bad = [x for x in long if not CONNECTOR_M[0] <= x <= CONNECTOR_M[1]]
        return [f"straight or left connectors {bad} outside {CONNECTOR_M} m"] if bad or not long else []
    gap = closest_exits_m(inter)
    return [f"closest exits {gap:.1f} m apart, not within {CLOSE_EXIT_M} m"] if gap > CLOSE_EXIT_M else []


def strata_junction_name(layout: str, seed: int, index: int) -> str:
    return f"{_FOLDER[layout]}_{seed}_{index:03d}"


def build_strata_junction(layout: str, index: int, out_dir: Path, seed: int) -> Path:
    """Junction `index` of `layout` and `seed`, built into out_dir/<name>/ via a temporary folder."""
    name = strata_junction_name(layout, seed, index)
    rng = junction_rng(seed, _STREAM_OFFSET[layout] + index)
    return build_drawn_junction(out_dir, name, lambda: draw_strata_spec(rng, layout, name), strata_problems,
                                tries=MAX_DRAWS, failure=f"no draw had the {layout} class's property",
                                plain=plain_xml)
