"""`netgen synth --kind roundabout|split`: intersections of several SUMO nodes, drawn from a seed (same seed, same bytes).

Three layouts, each a plain network (`ClusterSpec`: nodes, one-way or two-way edges with shapes)
drawn by a pure function of a `numpy.random.Generator`, written as SUMO plain XML and built with
netconvert like the single-node junctions of `netgen.synth`:

- `roundabout`: 3 to 6 arms at skewed angles on a ring of radius 12 to 40 m with 1 or 2 lanes,
  circulating counter-clockwise (right-hand traffic), some arms with a right-turn bypass that
  leaves the entrance before the ring and joins the next exit after it;
- `staggered`: a through road and two side roads meeting it at two nodes 20 to 50 m apart, on
  opposite sides (a staggered crossing) or the same side;
- `dual_crossing`: two divided roads crossing: four nodes, one per pair of carriageways.

Two rules keep SUMO's traffic moving through a cluster (without them a quarter of the drawn
virtual lanes of the multi-node library went undriven, lost to gridlocks; with them 14 %, mostly
paths that change lanes on an inner road): the inner lane of a two-lane ring may leave at every
exit (`ring_connections_xml`), and on a divided-road crossing the median segments have the right
of way, so the vehicles between the carriageways clear the box first.

The intersection is the whole cluster: `junction.json` names its nodes (`cluster_nodes`) and the
junction spec (`netgen.sumo_cluster`) that `read_intersection` takes.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from netgen.errors import InputError
from netgen.io import output_dir
from netgen.safe_read import load_json
from netgen.synth import SynthConfig, build_net, junction_rng

CLUSTER_KINDS = ("roundabout", "split")
SPLIT_LAYOUTS = ("staggered", "dual_crossing")
CLUSTER_SYNTH_VERSION = 2  # 2: inner ring lanes exit, dual crossings give the median the right of way
ARM_LENGTH_M = (170.0, 260.0)  # every approach leaves room for the 3 s window at 50 km/h and lane changes
# Seed streams: junction i of kind k draws from (seed, offset + i), apart from the single-node junctions' (seed, i).
_STREAM_OFFSET = {"roundabout": 100_000, "split": 200_000}


@dataclass(frozen=True)
class PlainNode:
    node_id: str
    xy_m: tuple[float, float]
    type: str  # SUMO node type: "priority", "dead_end", ...


@dataclass(frozen=True)
class PlainEdge:
    """One directed SUMO edge; `shape_xy_m` runs from its start to its end."""

    edge_id: str
    from_id: str
    to_id: str
    lanes: int
    shape_xy_m: tuple[tuple[float, float], ...]
    speed_mps: float
    priority: int
    lane_width_m: float
    spread: str = "right"  # "right": lanes right of the shape (two-way roads); "center": on it


@dataclass(frozen=True)
class ClusterSpec:
    """A drawn multi-node intersection: its plain network and which of its nodes form the intersection."""

    name: str
    layout: str  # "roundabout", "staggered" or "dual_crossing"
    nodes: tuple[PlainNode, ...]
    edges: tuple[PlainEdge, ...]
    cluster_nodes: tuple[str, ...]
    ring: tuple[tuple[str, ...], tuple[str, ...]] | None = None  # roundabout: (nodes, ring edges)
    params: dict = field(default_factory=dict)  # what was drawn (radius, arm angles, ...), for junction.json

    @property
    def junction_spec(self) -> str:
        return ",".join(self.cluster_nodes)

    def to_dict(self) -> dict:
        return {"cluster_synth_version": CLUSTER_SYNTH_VERSION, "name": self.name, "layout": self.layout,
                "cluster_nodes": list(self.cluster_nodes), "junction": self.junction_spec, "params": self.params,
                "nodes": [asdict(n) for n in self.nodes], "edges": [asdict(e) for e in self.edges]}


# --- drawing (pure) --------------------------------------------------------------------------------


def _unit(angle_rad: float) -> np.ndarray:
    return np.array([math.cos(angle_rad), math.sin(angle_rad)])


def _pt(xy) -> tuple[float, float]:
    return (round(float(xy[0]), 2), round(float(xy[1]), 2))


def _line(a, b) -> tuple[tuple[float, float], ...]:
    return (_pt(a), _pt(b))


def _spaced_angles(rng: np.random.Generator, n: int, min_sep_deg: float) -> np.ndarray:
    """n directions (radians, sorted) at least min_sep_deg apart; rejection-sampled."""
    for _ in range(500):
        a = np.sort(rng.uniform(0.0, 360.0, size=n))
        gaps = np.diff(np.append(a, a[0] + 360.0))
        if gaps.min() >= min_sep_deg:
            return np.deg2rad(a)
    raise InputError(f"no {n} arms {min_sep_deg} degrees apart in 500 draws")


def _two_way_arm(arm_id: str, at_id: str, at_xy: np.ndarray, angle_rad: float, length_m: float,
                 lanes_in: int, lanes_out: int, width_m: float, speed_mps: float, priority: int,
                 split_in: tuple[str, np.ndarray] | None = None, split_out: tuple[str, np.ndarray] | None = None
                 ) -> tuple[list[PlainNode], list[PlainEdge]]:
    """An arm's far dead end and its edges to and from node `at_id`; `split_in`/`split_out` put a
    node on the incoming/outgoing edge (where a bypass leaves or joins)."""
    far = at_xy + length_m * _unit(angle_rad)
    nodes = [PlainNode(arm_id, _pt(far), "dead_end")]
    edges = []
    if split_in is None:
        edges.append(PlainEdge(f"{arm_id}_in", arm_id, at_id, lanes_in, _line(far, at_xy), speed_mps, priority, width_m))
    else:
        sid, sxy = split_in
        edges += [PlainEdge(f"{arm_id}_in", arm_id, sid, lanes_in, _line(far, sxy), speed_mps, priority, width_m),
                  PlainEdge(f"{arm_id}_in2", sid, at_id, lanes_in, _line(sxy, at_xy), speed_mps, priority, width_m)]
    if split_out is None:
        edges.append(PlainEdge(f"{arm_id}_out", at_id, arm_id, lanes_out, _line(at_xy, far), speed_mps, priority, width_m))
    else:
        sid, sxy = split_out
        edges += [PlainEdge(f"{arm_id}_out0", at_id, sid, lanes_out, _line(at_xy, sxy), speed_mps, priority, width_m),
                  PlainEdge(f"{arm_id}_out", sid, arm_id, lanes_out, _line(sxy, far), speed_mps, priority, width_m)]
    return nodes, edges


def draw_roundabout(rng: np.random.Generator, name: str) -> ClusterSpec:
    radius = float(rng.uniform(12.0, 40.0))
    ring_lanes = int(rng.choice([1, 2], p=[0.6, 0.4]))
    width = float(rng.uniform(3.0, 3.6))
    # Small rings have little room between arms: ring nodes at least 16 m apart along the chord.
    min_sep = max(40.0, math.degrees(2 * math.asin(min(1.0, 8.0 / radius))))
    n_arms = min(int(rng.integers(3, 7)), int(300.0 // min_sep))
    angles = _spaced_angles(rng, n_arms, min(min_sep, 0.6 * 360.0 / n_arms))
    ring_ids = [f"R{k}" for k in range(n_arms)]
    ring_xy = [radius * _unit(a) for a in angles]
    nodes = [PlainNode(i, _pt(xy), "priority") for i, xy in zip(ring_ids, ring_xy)]
    edges: list[PlainEdge] = []
    ring_edges = []
    ring_speed = float(np.clip(math.sqrt(2.0 * radius), 6.0, 12.0))  # ~0.2 g lateral at the ring
    for k in range(n_arms):
        a0, a1 = angles[k], angles[(k + 1) % n_arms]
        if a1 <= a0:
            a1 += 2 * math.pi
        steps = max(2, int(math.ceil(math.degrees(a1 - a0) / 10.0)))
        arc = [radius * _unit(a) for a in np.linspace(a0, a1, steps + 1)]
        eid = f"ring{k}"
        ring_edges.append(eid)
        edges.append(PlainEdge(eid, ring_ids[k], ring_ids[(k + 1) % n_arms], ring_lanes,
                               tuple(_pt(p) for p in arc), ring_speed, 3, width, "center"))
    # Arms: skewed from the radial direction; lanes in/out 1..2; a right-turn bypass to the next arm.
    skews = rng.uniform(-25.0, 25.0, size=n_arms)
    lanes_in = rng.integers(1, ring_lanes + 1, size=n_arms)
    lanes_out = rng.integers(1, 3, size=n_arms)
    lengths = rng.uniform(*ARM_LENGTH_M, size=n_arms)
    bypass = rng.random(n_arms) < (0.3 if rng.random() < 0.5 else 0.0)
    speed = float(rng.uniform(11.0, 16.0))
    arm_dirs = [angles[k] + math.radians(skews[k]) for k in range(n_arms)]
    splits_in, splits_out = {}, {}
    for k in np.flatnonzero(bypass):
        j = (k + 1) % n_arms
        splits_in[k] = (f"B{k}d", ring_xy[k] + 35.0 * _unit(arm_dirs[k]))
        splits_out[j] = (f"B{k}m", ring_xy[j] + 35.0 * _unit(arm_dirs[j]))
    params = {"radius_m": round(radius, 2), "ring_lanes": ring_lanes, "arms": n_arms,
              "arm_angles_deg": [round(math.degrees(a), 1) for a in angles],
              "skews_deg": [round(float(s), 1) for s in skews], "bypass_from_arms": [int(k) for k in np.flatnonzero(bypass)]}
    for k in range(n_arms):
        arm_nodes, arm_edges = _two_way_arm(f"A{k}", ring_ids[k], ring_xy[k], arm_dirs[k], float(lengths[k]),
                                            int(lanes_in[k]), int(lanes_out[k]), width, speed, 1,
                                            splits_in.get(k), splits_out.get(k))
        nodes += arm_nodes
        edges += arm_edges
    cluster = list(ring_ids)
    for k, (sid, sxy) in splits_in.items():
        j = (k + 1) % n_arms
        mid_id, mxy = splits_out[j]
        # Outside the ring, bowing away from it between the two arms.
        mid_angle = math.atan2(*(sxy + mxy)[::-1])
        bow = (radius + 28.0) * _unit(mid_angle)
        nodes += [PlainNode(sid, _pt(sxy), "priority"), PlainNode(mid_id, _pt(mxy), "priority")]
        edges.append(PlainEdge(f"bypass{k}", sid, mid_id, 1, (_pt(sxy), _pt(bow), _pt(mxy)), speed * 0.7, 2, width,
                               "center"))
        cluster += [sid, mid_id]
    return ClusterSpec(name, "roundabout", tuple(nodes), tuple(edges), tuple(sorted(cluster)),
                       (tuple(ring_ids), tuple(ring_edges)), params)


def draw_staggered(rng: np.random.Generator, name: str) -> ClusterSpec:
    gap = float(rng.uniform(20.0, 50.0))
    axis = float(rng.uniform(0.0, 2 * math.pi))
    width = float(rng.uniform(3.0, 3.6))
    same_side = bool(rng.random() < 0.35)
    s1, s2 = -gap / 2 * _unit(axis), gap / 2 * _unit(axis)
    control = str(rng.choice(["priority", "priority", "allway_stop", "right_before_left"]))
    nodes = [PlainNode("S1", _pt(s1), control), PlainNode("S2", _pt(s2), control)]
    main_lanes = int(rng.integers(1, 3))
    main_speed, side_speed = float(rng.uniform(12.0, 16.0)), float(rng.uniform(8.0, 12.0))
    left = axis + math.pi / 2
    side1 = left + math.radians(rng.uniform(-25, 25))
    side2 = (left if same_side else left + math.pi) + math.radians(rng.uniform(-25, 25))
    edges = [PlainEdge("mid_ab", "S1", "S2", main_lanes, _line(s1, s2), main_speed, 3, width),
             PlainEdge("mid_ba", "S2", "S1", main_lanes, _line(s2, s1), main_speed, 3, width)]
    arms = [("W", "S1", s1, axis + math.pi + math.radians(rng.uniform(-15, 15)), main_lanes, main_speed, 3),
            ("E", "S2", s2, axis + math.radians(rng.uniform(-15, 15)), main_lanes, main_speed, 3),
            ("N", "S1", s1, side1, int(rng.integers(1, 3)), side_speed, 1),
            ("S", "S2", s2, side2, int(rng.integers(1, 3)), side_speed, 1)]
    for arm_id, at, at_xy, angle, lanes, speed, prio in arms:
        arm_nodes, arm_edges = _two_way_arm(arm_id, at, at_xy, angle, float(rng.uniform(*ARM_LENGTH_M)),
                                            lanes, lanes, width, speed, prio)
        nodes += arm_nodes
        edges += arm_edges
    params = {"gap_m": round(gap, 2), "same_side": same_side, "control": control, "main_lanes": main_lanes}
    return ClusterSpec(name, "staggered", tuple(nodes), tuple(edges), ("S1", "S2"), None, params)


def draw_dual_crossing(rng: np.random.Generator, name: str) -> ClusterSpec:
    """Two divided roads: carriageway axes offset median/2 + lanes·width/2 from each road's axis."""
    a = float(rng.uniform(0.0, math.pi))
    b = a + math.radians(rng.uniform(65.0, 115.0))
    width = float(rng.uniform(3.0, 3.6))
    # Priority nodes only: four all-way stops around a median wait on each other in a cycle, a
    # deadlock in SUMO from the first few vehicles on (each median segment yields to the next).
    control = "priority"
    lanes = {"A": int(rng.integers(1, 3)), "B": int(rng.integers(1, 3))}
    medians = {"A": float(rng.uniform(8.0, 20.0)), "B": float(rng.uniform(8.0, 20.0))}
    heading = {"A": a, "B": b}
    speed = {"A": float(rng.uniform(13.0, 17.0)), "B": float(rng.uniform(11.0, 15.0))}
    prio = {"A": 3, "B": 2}
    median_prio = 4  # above both roads: a vehicle on a median segment is never held by traffic entering the box

    def carriageway(road: str, sign: int) -> tuple[np.ndarray, np.ndarray]:
        """Point and direction of the carriageway running along +heading (sign 1) or against it (-1)."""
        h = heading[road] if sign > 0 else heading[road] + math.pi
        right = np.array([math.sin(h), -math.cos(h)])
        return (medians[road] / 2 + lanes[road] * width / 2) * right, _unit(h)

    def meet(p, d, q, e) -> np.ndarray:
        t = np.linalg.solve(np.stack([d, -e], axis=1), q - p)
        return p + t[0] * d

    nodes, edges, cluster = [], [], []
    ways = {(r, s): carriageway(r, s) for r in "AB" for s in (1, -1)}
    cross = {}
    for sa in (1, -1):
        for sb in (1, -1):
            nid = f"X{'p' if sa > 0 else 'm'}{'p' if sb > 0 else 'm'}"
            cross[(sa, sb)] = (nid, meet(*ways[("A", sa)], *ways[("B", sb)]))
            nodes.append(PlainNode(nid, _pt(cross[(sa, sb)][1]), control))
            cluster.append(nid)
    for road, other in (("A", "B"), ("B", "A")):
        for s in (1, -1):
            p, d = ways[(road, s)]
            # The two nodes on this carriageway, in driving order.
            on = sorted((cross[(s, t)] if road == "A" else cross[(t, s)] for t in (1, -1)),
                        key=lambda n: float(np.dot(n[1] - p, d)))
            length = float(rng.uniform(*ARM_LENGTH_M))
            start, end = on[0][1] - length * d, on[1][1] + length * d
            tag = f"{road}{'p' if s > 0 else 'm'}"
            nodes += [PlainNode(f"{tag}0", _pt(start), "dead_end"), PlainNode(f"{tag}1", _pt(end), "dead_end")]
            for eid, from_id, to_id, p0, p1, priority in (
                    (f"{tag}_in", f"{tag}0", on[0][0], start, on[0][1], prio[road]),
                    (f"{tag}_mid", on[0][0], on[1][0], on[0][1], on[1][1], median_prio),
                    (f"{tag}_out", on[1][0], f"{tag}1", on[1][1], end, prio[road])):
                edges.append(PlainEdge(eid, from_id, to_id, lanes[road], _line(p0, p1), speed[road], priority, width,
                                       "center"))
    params = {"crossing_deg": round(math.degrees(b - a), 1), "lanes": lanes,
              "medians_m": {k: round(v, 2) for k, v in medians.items()}, "control": control}
    return ClusterSpec(name, "dual_crossing", tuple(nodes), tuple(edges), tuple(sorted(cluster)), None, params)


def draw_cluster_spec(rng: np.random.Generator, kind: str, name: str) -> ClusterSpec:
    if kind == "roundabout":
        return draw_roundabout(rng, name)
    if kind == "split":
        layout = str(rng.choice(SPLIT_LAYOUTS, p=[0.55, 0.45]))
        return draw_staggered(rng, name) if layout == "staggered" else draw_dual_crossing(rng, name)
    raise InputError(f"--kind: {kind!r} is not one of single, {', '.join(CLUSTER_KINDS)}")


# --- plain XML and netconvert ----------------------------------------------------------------------


def plain_xml(spec: ClusterSpec) -> dict[str, str]:
    """The plain-XML sources of a spec: file name -> text (nodes, edges with the roundabout element)."""
    head = f"<!-- netgen synth {spec.name}: {spec.layout}, nodes {spec.junction_spec} -->\n"
    nodes = [f'    <node id="{n.node_id}" x="{n.xy_m[0]:.2f}" y="{n.xy_m[1]:.2f}" type="{n.type}"/>' for n in spec.nodes]
    edges = [f'    <edge id="{e.edge_id}" from="{e.from_id}" to="{e.to_id}" numLanes="{e.lanes}" '
             f'speed="{e.speed_mps:.2f}" priority="{e.priority}" width="{e.lane_width_m:.2f}" spreadType="{e.spread}" '
             f'shape="{" ".join(f"{x:.2f},{y:.2f}" for x, y in e.shape_xy_m)}"/>' for e in spec.edges]
    if spec.ring is not None:
        edges.append(f'    <roundabout nodes="{" ".join(spec.ring[0])}" edges="{" ".join(spec.ring[1])}"/>')
    return {"net.nod.xml": head + "<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n",
            "net.edg.xml": head + "<edges>\n" + "\n".join(edges) + "\n</edges>\n"}


def ring_connections_xml(net_path: Path, spec: ClusterSpec) -> str | None:
    """Plain connections for every ring edge of a built two-lane roundabout: netconvert's, plus one from
    the inner lane to each exit (None: no ring, or a one-lane ring).

    netconvert lets only the outer lane leave; the ring segments between arms are a few metres long,
    so a vehicle on the inner lane cannot change lanes before its exit, stops, and locks the ring.
    A connection file replaces all of an edge's guessed connections, so the guessed ones are repeated.
    """
    import xml.etree.ElementTree as ET

    if spec.ring is None or spec.params.get("ring_lanes", 1) < 2:
        return None
    ring = set(spec.ring[1])
    root = ET.parse(net_path).getroot()
    lanes = {e.get("id"): len(e.findall("lane")) for e in root.iter("edge") if e.get("function") != "internal"}
    rows = {(c.get("from"), c.get("to"), int(c.get("fromLane")), int(c.get("toLane")))
            for c in root.iter("connection") if c.get("from") in ring}
    inner = spec.params["ring_lanes"] - 1
    rows |= {(a, b, inner, lanes[b] - 1) for a, b, from_lane, _ in rows if b not in ring and from_lane == 0}
    lines = [f'    <connection from="{a}" to="{b}" fromLane="{fl}" toLane="{tl}"/>' for a, b, fl, tl in sorted(rows)]
    return "<connections>\n" + "\n".join(lines) + "\n</connections>\n"


def cluster_problems(net_path: Path, spec: ClusterSpec) -> list[str]:
    """Why a built cluster is unusable (empty: fine): it does not read as one intersection with a choice."""
    from netgen.sumo_net import read_intersection

    try:
        inter = read_intersection(net_path, spec.junction_spec)
    except InputError as exc:
        return [str(exc)]
    exits = {g.goal_id for g in inter.goals}
    arms = {e.edge_id for e in spec.edges if e.to_id not in spec.cluster_nodes and e.from_id in spec.cluster_nodes}
    return [] if exits == arms else [f"exits {sorted(exits)} are not the drawn arms {sorted(arms)}"]


def build_drawn_junction(out_dir: Path, name: str, draw, problems, *, tries: int, failure: str,
                         connections=lambda net, spec: None, plain=None) -> Path:
    """Draw a spec (`draw()`) until its net built with netconvert has no `problems(net, spec)`, and write it
    into out_dir/<name>/ via a temporary folder. `plain(spec)`: its plain XML files (default plain_xml);
    `connections(net, spec)`: a net.con.xml to build it again with, or None. InputError naming `failure`
    after `tries` draws."""
    plain = plain or plain_xml
    last = ""
    with output_dir(out_dir) as out_dir:
        for _ in range(tries):
            spec = draw()
            final = out_dir / name
            tmp = Path(tempfile.mkdtemp(prefix=f".{name}.", dir=out_dir))
            try:
                for fname, text in plain(spec).items():
                    (tmp / fname).write_text(text)
                net = build_net(tmp, subject=final)
                extra = connections(net, spec)
                if extra is not None:
                    (tmp / "net.con.xml").write_text(extra)
                    net = build_net(tmp, subject=final)
                found = problems(net, spec)
                if found:
                    last = found[0]
                    continue
                (tmp / "junction.json").write_text(json.dumps(spec.to_dict(), indent=1) + "\n")
                if final.exists():
                    shutil.rmtree(final)
                os.replace(tmp, final)
                return final
            finally:
                if tmp.exists():
                    shutil.rmtree(tmp)
    raise InputError(f"{Path(out_dir) / name}: {failure} in {tries} tries (last: {last})")


def build_cluster_junction(kind: str, index: int, out_dir: Path, config: SynthConfig) -> Path:
    """Cluster junction `index` of `kind` and config.seed, built into out_dir/<name>/ via a temp dir."""
    name = cluster_junction_name(kind, config.seed, index)
    rng = junction_rng(config.seed, _STREAM_OFFSET[kind] + index)
    return build_drawn_junction(out_dir, name, lambda: draw_cluster_spec(rng, kind, name), cluster_problems,
                                tries=20, failure="no draw built as one intersection",
                                connections=ring_connections_xml)


def synth_cluster_junction(net_path: Path) -> str | None:
    """The cluster spec a multi-node `netgen synth` junction records beside its net, if any."""
    meta = Path(net_path).parent / "junction.json"
    try:
        spec = load_json(meta, what="a junction.json").get("junction") if meta.is_file() else None
    except (OSError, InputError, AttributeError):  # unreadable, too large or deep, not JSON, not an object
        return None
    return str(spec) if spec else None


def cluster_junction_name(kind: str, seed: int, index: int) -> str:
    return f"{kind}_{seed}_{index:03d}"
