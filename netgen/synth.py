"""`netgen synth`: diverse single-junction SUMO networks drawn from a seed (same seed, same bytes).

A junction is drawn as a plain `JunctionSpec` (arms with angle, length, lanes per direction, one-way
flag, curved approach, median, lateral stagger, and an explicit lane-to-lane turn layout) by a pure
function of a `numpy.random.Generator`; it is then written as SUMO plain XML (`net.nod.xml`,
`net.edg.xml`, `net.con.xml`) and built with netconvert into `net.net.xml`. The central node is
always `C`; the far ends of the arms are dead-end nodes.

Angles are our heading convention: degrees counter-clockwise from +x (east), pointing from the
junction centre outwards along the arm. Driving is on the right; lane index 0 is the rightmost lane.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path

import numpy as np
from tqdm import tqdm

from netgen.config import config_field
from netgen.errors import InputError
from netgen.geometry import offset_polyline, wrap_angle
from netgen.io import output_dir
from netgen.safe_read import load_json
from netgen.sumo_tools import run_netconvert, stable_header

CONTROL_TYPES = ("priority", "traffic_light", "right_before_left", "allway_stop")
# Drawn layout families; "irregular" spreads 3..6 arms with a minimum separation.
LAYOUTS = ("fork", "t", "y", "cross", "staggered", "irregular")
CENTER_NODE_ID = "C"
SYNTH_VERSION = 1


@dataclass(frozen=True)
class SynthConfig:
    """Everything `netgen synth` draws from; junction i depends only on (seed, i) and these knobs."""

    count: int = config_field(20, "number of junctions to build")
    seed: int = config_field(0, "random seed; the same seed gives the same bytes")
    out: Path = config_field(Path("networks/synth"), "output directory; junction i goes to OUT/synth_<seed>_<i:03d>/")
    min_arm_length_m: float = config_field(150.0, "every built approach and exit edge is at least this long")
    max_arm_length_m: float = config_field(300.0, "longest drawn arm, along its axis")
    # The built edge is shorter than the drawn arm by the junction's radius; this margin covers it.
    junction_margin_m: float = config_field(45.0, "drawn arms are at least min-arm-length-m plus this")
    min_separation_deg: float = config_field(35.0, "least angle between the directions of two arms at the junction")
    max_lanes: int = config_field(4, "most lanes per direction of an arm (2..4)")
    lane_width_min_m: float = config_field(3.0, "narrowest lane width drawn per arm")
    lane_width_max_m: float = config_field(3.6, "widest lane width drawn per arm")
    p_oneway: float = config_field(0.15, "probability that an arm (of a junction with >= 3 arms) is one-way")
    p_median: float = config_field(0.25, "probability that a two-way arm has a median between its directions")
    p_curve: float = config_field(0.35, "probability that an arm's approach bends")
    max_bend_deg: float = config_field(40.0, "largest heading change of a bent approach")
    p_uturn: float = config_field(0.4, "probability that a two-way entrance's leftmost lane may also turn around")
    p_shared: float = config_field(0.5, "probability that an entrance shares boundary lanes between movements")
    clearance_m: float = config_field(1.5, "least gap between two arms' footprints away from the junction")

    def __post_init__(self) -> None:
        if self.count < 1:
            raise InputError(f"--count: must be at least 1, got {self.count}")
        if not 2 <= self.max_lanes <= 4:
            raise InputError(f"--max-lanes: must be 2..4 (a fork needs 2 entrance lanes), got {self.max_lanes}")
        if self.min_arm_length_m + self.junction_margin_m >= self.max_arm_length_m:
            raise InputError("--max-arm-length-m: must exceed --min-arm-length-m plus --junction-margin-m")
        if not 0 < self.lane_width_min_m <= self.lane_width_max_m:
            raise InputError("--lane-width-min-m/--lane-width-max-m: need 0 < min <= max")
        for name in ("p_oneway", "p_median", "p_curve", "p_uturn", "p_shared"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                flag = f"--{name.replace('_', '-')}"
                raise InputError(f"{flag}: must be a probability in [0, 1], got {getattr(self, name)}")
        if not 0 < self.min_separation_deg <= 60:
            raise InputError(f"--min-separation-deg: must be in (0, 60], got {self.min_separation_deg}")


@dataclass(frozen=True)
class ArmSpec:
    """One road leaving the junction; `lanes_in` drive towards C, `lanes_out` away (0 = one-way)."""

    arm_id: str
    road: int  # arms of the same road share it (the two branches of a fork)
    angle_deg: float
    length_m: float
    lanes_in: int
    lanes_out: int
    lane_width_m: float
    speed_mps: float
    priority: int
    median_m: float = 0.0  # gap between the two directions (two one-way edges, separate end nodes)
    stagger_m: float = 0.0  # lateral offset of the arm's axis from C, to the left of its direction
    bend_start_m: float = 0.0  # straight run from the junction before the approach bends
    bend_length_m: float = 0.0
    bend_deg: float = 0.0  # total heading change of the bend, ccw positive (0 = straight arm)

    @property
    def in_edge_id(self) -> str:
        return f"{self.arm_id}_in"

    @property
    def out_edge_id(self) -> str:
        return f"{self.arm_id}_out"


@dataclass(frozen=True)
class ConnectionSpec:
    """One explicit lane-to-lane movement through C."""

    from_arm: str
    from_lane: int
    to_arm: str
    to_lane: int


@dataclass(frozen=True)
class JunctionSpec:
    """A drawn single-junction network: layout family, control type, arms and the turn layout."""

    name: str
    layout: str
    control: str
    arms: tuple[ArmSpec, ...]
    connections: tuple[ConnectionSpec, ...]
    turn_layout: dict = field(default_factory=dict)  # entrance arm id -> "dedicated" | "shared"

    @property
    def road_count(self) -> int:
        return len({a.road for a in self.arms})

    def arm(self, arm_id: str) -> ArmSpec:
        return next(a for a in self.arms if a.arm_id == arm_id)

    def to_dict(self) -> dict:
        data = asdict(self)
        for arm, arm_dict in zip(self.arms, data["arms"]):
            # The SUMO edge ids of the arm (None where it is one-way), for consumers of junction.json.
            arm_dict["in_edge"] = arm.in_edge_id if arm.lanes_in else None
            arm_dict["out_edge"] = arm.out_edge_id if arm.lanes_out else None
        return {"synth_version": SYNTH_VERSION, "central_node": CENTER_NODE_ID, "road_count": self.road_count, **data}


# --- drawing a spec (pure) -------------------------------------------------------------------------


def draw_junction_spec(rng: np.random.Generator, config: SynthConfig, name: str = "junction") -> JunctionSpec:
    """Draw one valid junction; rejection-samples until the arms are separated and connected."""
    for _ in range(200):
        spec = _try_draw(rng, config, name)
        if spec is not None:
            return spec
    raise InputError(f"{name}: no valid junction in 200 draws; the synth options are too tight")


def junction_rng(seed: int, index: int) -> np.random.Generator:
    """Junction `index` of `seed` has its own stream, so it does not depend on how many are built."""
    return np.random.default_rng(np.random.SeedSequence([int(seed), int(index)]))


def _try_draw(rng: np.random.Generator, cfg: SynthConfig, name: str) -> JunctionSpec | None:
    layout = str(rng.choice(LAYOUTS, p=[0.1, 0.2, 0.15, 0.2, 0.1, 0.25]))
    angles, staggers = _draw_directions(rng, layout, cfg)
    if angles is None:
        return None
    # A fork's branches may diverge by less than the separation; the footprint check keeps them apart.
    if layout != "fork" and _min_separation_deg(angles) < cfg.min_separation_deg - 1e-9:
        return None
    n = len(angles)
    fork = layout == "fork"
    lane_p = np.array([0.35, 0.35, 0.2, 0.1])[: cfg.max_lanes]
    lane_p = lane_p / lane_p.sum()
    lanes = rng.choice(np.arange(1, cfg.max_lanes + 1), size=(n, 2), p=lane_p)  # [arm, (in, out)]
    if fork:
        lanes[0] = (rng.integers(2, cfg.max_lanes + 1), 0)
        lanes[1:, 0] = 0
        lanes[1:, 1] = rng.integers(1, min(3, cfg.max_lanes) + 1, size=n - 1)
    else:
        oneway = rng.random(n) < cfg.p_oneway
        direction = rng.integers(0, 2, size=n)  # 0: in only, 1: out only
        for k in np.flatnonzero(oneway):
            lanes[k, 1 - direction[k]] = 0
    if not _connected(lanes):
        return None
    main = _main_road(angles)
    arms = []
    for k in range(n):
        two_way = bool(lanes[k, 0] and lanes[k, 1])
        curved = rng.random() < cfg.p_curve
        median = two_way and rng.random() < cfg.p_median
        is_main = k in main
        arms.append(ArmSpec(
            arm_id=f"A{k}",
            road=min(k, 1) if fork else k,
            angle_deg=round(float(angles[k]), 2),
            length_m=round(float(rng.uniform(cfg.min_arm_length_m + cfg.junction_margin_m, cfg.max_arm_length_m)), 1),
            lanes_in=int(lanes[k, 0]),
            lanes_out=int(lanes[k, 1]),
            lane_width_m=round(float(rng.uniform(cfg.lane_width_min_m, cfg.lane_width_max_m)), 2),
            speed_mps=round(float(rng.uniform(13.9, 16.7) if is_main else rng.uniform(8.3, 13.9)), 2),
            priority=3 if is_main else 1,
            median_m=round(float(rng.uniform(1.5, 6.0)), 2) if median else 0.0,
            stagger_m=round(float(staggers[k]), 2),
            bend_start_m=round(float(rng.uniform(25.0, 60.0)), 1) if curved else 0.0,
            bend_length_m=round(float(rng.uniform(30.0, 80.0)), 1) if curved else 0.0,
            bend_deg=round(float(rng.choice([-1, 1]) * rng.uniform(10.0, cfg.max_bend_deg)), 1) if curved else 0.0,
        ))
    arms = tuple(arms)
    if not _footprints_clear(arms, cfg.clearance_m):
        return None
    connections, turn_layout = _draw_turn_layout(rng, arms, cfg)
    control = "priority" if fork else str(rng.choice(CONTROL_TYPES))
    return JunctionSpec(name=name, layout=layout, control=control, arms=arms, connections=connections,
                        turn_layout=turn_layout)


def _draw_directions(rng: np.random.Generator, layout: str, cfg: SynthConfig):
    """Arm angles (deg) and lateral staggers (m) of a layout family."""
    rot = rng.uniform(0.0, 360.0)
    if layout == "fork":
        # One entrance and, roughly opposite, two exit branches diverging by 25..50 deg.
        split = rng.uniform(25.0, 50.0)
        centre = rot + 180.0 + rng.uniform(-15.0, 15.0)
        off = rng.uniform(-0.3, 0.3) * split
        angles = np.array([rot, centre - split / 2 + off, centre + split / 2 + off])
        return angles % 360.0, np.zeros(3)
    if layout == "t":
        # A through road, slightly kinked, and a side road skewed up to 50 deg off perpendicular.
        side = rng.choice([-1.0, 1.0]) * (90.0 + rng.uniform(-50.0, 50.0))
        angles = np.array([rot, rot + 180.0 + rng.uniform(-15.0, 15.0), rot + side])
    elif layout == "y":
        angles = rot + np.array([0.0, 120.0, 240.0]) + rng.uniform(-25.0, 25.0, size=3)
    elif layout == "cross":
        angles = rot + np.array([0.0, 90.0, 180.0, 270.0]) + rng.uniform(-20.0, 20.0, size=4)
    elif layout == "staggered":
        # Main road through C; the two side arms nearly opposite each other but offset along the
        # main road in opposite directions (same sign in each arm's own frame), close enough that
        # netconvert still builds one junction.
        side = rot + 90.0 + rng.uniform(-20.0, 20.0)
        angles = np.array([rot, side, rot + 180.0 + rng.uniform(-8.0, 8.0), side + 180.0 + rng.uniform(-10.0, 10.0)])
        stagger = rng.uniform(5.0, 12.0) * rng.choice([-1.0, 1.0])
        return angles % 360.0, np.array([0.0, stagger, 0.0, stagger])
    else:  # irregular: 3..6 arms, gaps = minimum separation + a Dirichlet share of the slack
        n = int(rng.integers(3, 7))
        slack = 360.0 - n * cfg.min_separation_deg
        if slack <= 0:
            return None, None
        gaps = cfg.min_separation_deg + slack * rng.dirichlet(np.full(n, 1.5))
        angles = rot + np.concatenate([[0.0], np.cumsum(gaps[:-1])])
    return angles % 360.0, np.zeros(len(angles))


def _min_separation_deg(angles_deg: np.ndarray) -> float:
    diff = np.abs(wrap_angle(np.deg2rad(angles_deg[:, None] - angles_deg[None, :])))  # [n, n]
    diff[np.diag_indices(len(angles_deg))] = np.inf
    return float(np.rad2deg(diff.min()))


def _connected(lanes: np.ndarray) -> bool:
    """>= 1 entrance, >= 2 exits, every exit reachable, every entrance with an exit, some with a choice."""
    has_in, has_out = lanes[:, 0] > 0, lanes[:, 1] > 0
    if has_in.sum() < 1 or has_out.sum() < 2:
        return False
    other_exits = has_out.sum() - has_out.astype(int)  # [arm] exits an entrance can reach (no U-turn)
    if np.any(has_in & (other_exits < 1)):
        return False
    other_entrances = has_in.sum() - has_in.astype(int)
    if np.any(has_out & (other_entrances < 1)):
        return False
    return bool(np.any(has_in & (other_exits >= 2)))


def _main_road(angles_deg: np.ndarray) -> set[int]:
    """The pair of arms closest to a straight line through C carries the priority road."""
    n = len(angles_deg)
    best, pair = np.inf, (0, 1)
    for i in range(n):
        for j in range(i + 1, n):
            dev = abs(180.0 - abs(float(np.rad2deg(wrap_angle(np.deg2rad(angles_deg[i] - angles_deg[j]))))))
            if dev < best:
                best, pair = dev, (i, j)
    return set(pair)


# --- arm geometry (pure) -------------------------------------------------------------------------


def arm_centerline_xy_m(arm: ArmSpec, step_m: float = 5.0) -> np.ndarray:
    """(P, 2) the arm's axis from the junction outwards: straight, a circular bend, straight again."""
    heading = math.radians(arm.angle_deg)
    s = np.arange(0.0, arm.length_m, step_m)
    s = np.append(s, arm.length_m)  # [P]
    if arm.bend_deg and arm.bend_length_m > 0:
        b0, b1 = arm.bend_start_m, arm.bend_start_m + arm.bend_length_m
        s = np.union1d(s, [b0, b1])
        # Heading along the arm rises linearly through the bend; integrate it for the positions.
        frac = np.clip((s - b0) / arm.bend_length_m, 0.0, 1.0)
        theta = heading + math.radians(arm.bend_deg) * frac  # [P]
        ds = np.diff(s)
        mid = 0.5 * (theta[1:] + theta[:-1])
        # Exact chord of a circular arc on each step: length 2 sin(dθ/2)/dθ · ds, at the mean heading.
        dtheta = theta[1:] - theta[:-1]
        chord = ds * np.sinc(dtheta / (2 * np.pi))
        steps = np.stack([chord * np.cos(mid), chord * np.sin(mid)], axis=1)  # [P-1, 2]
        xy = np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])
    else:
        s = np.array([0.0, arm.length_m])
        xy = np.stack([s * math.cos(heading), s * math.sin(heading)], axis=1)
    left = np.array([-math.sin(heading), math.cos(heading)])
    return xy + arm.stagger_m * left


def arm_half_width_m(arm: ArmSpec) -> float:
    """Half the width of the arm's widest side from its axis (conservative, for overlap checks)."""
    if arm.lanes_in and arm.lanes_out:
        return arm.median_m / 2 + max(arm.lanes_in, arm.lanes_out) * arm.lane_width_m
    return (arm.lanes_in + arm.lanes_out) * arm.lane_width_m / 2


def _footprints_clear(arms: tuple[ArmSpec, ...], clearance_m: float) -> bool:
    """No two arms come within clearance_m of each other outside the junction area."""
    import shapely

    radius_m = 12.0 + max(abs(a.stagger_m) + arm_half_width_m(a) for a in arms)
    hub = shapely.Point(0.0, 0.0).buffer(2.0 * radius_m)
    prints = [shapely.LineString(arm_centerline_xy_m(a)).buffer(arm_half_width_m(a)).difference(hub) for a in arms]
    for i in range(len(arms)):
        for j in range(i + 1, len(arms)):
            if prints[i].distance(prints[j]) < clearance_m:
                return False
    return True


# --- turn layout (pure) ---------------------------------------------------------------------------


def _turn_rad(entry: ArmSpec, exit_: ArmSpec) -> float:
    """Signed turn from entering along `entry` to leaving along `exit_`; negative = right."""
    return float(wrap_angle(math.radians(exit_.angle_deg) - math.radians(entry.angle_deg + 180.0)))


def _draw_turn_layout(rng: np.random.Generator, arms: tuple[ArmSpec, ...], cfg: SynthConfig):
    """Explicit lane-to-lane connections of every entrance, and each entrance's layout label.

    Lanes (right to left) take contiguous, non-crossing blocks of the exits (right turn to left
    turn); with `p_shared` the lane on a block boundary also serves the neighbouring movement.
    """
    connections: list[ConnectionSpec] = []
    labels: dict[str, str] = {}
    for entry in arms:
        if not entry.lanes_in:
            continue
        exits = sorted((a for a in arms if a.lanes_out and a.arm_id != entry.arm_id), key=lambda a: _turn_rad(entry, a))
        n, m = entry.lanes_in, len(exits)
        served: list[list[int]] = []  # per lane (right to left): indices into `exits`
        if n >= m:
            counts = _composition(rng, n, m)
            served = [[e] for e in range(m) for _ in range(counts[e])]
        else:
            counts = _composition(rng, m, n)
            bounds = np.concatenate([[0], np.cumsum(counts)])
            served = [list(range(bounds[i], bounds[i + 1])) for i in range(n)]
        if rng.random() < cfg.p_shared:
            for i in range(n - 1):
                # Let the boundary lane take its left neighbour's rightmost movement (or vice versa).
                if served[i][-1] != served[i + 1][0]:
                    if rng.random() < 0.5:
                        served[i].append(served[i + 1][0])
                    else:
                        served[i + 1].insert(0, served[i][-1])
        labels[entry.arm_id] = "shared" if any(len(s) > 1 for s in served) else "dedicated"
        for e, exit_ in enumerate(exits):
            from_lanes = [i for i in range(n) if e in served[i]]
            for i, to_lane in zip(from_lanes, _target_lanes(len(from_lanes), exit_.lanes_out, _turn_rad(entry, exit_))):
                connections.append(ConnectionSpec(entry.arm_id, i, exit_.arm_id, to_lane))
        if entry.lanes_out and rng.random() < cfg.p_uturn:
            connections.append(ConnectionSpec(entry.arm_id, n - 1, entry.arm_id, entry.lanes_out - 1))
    return tuple(_fill_exit_lanes(connections, arms)), labels


def _fill_exit_lanes(connections: list[ConnectionSpec], arms: tuple[ArmSpec, ...]) -> list[ConnectionSpec]:
    """Feed every exit lane: an unreached one gets a branch from the movement ending nearest to it."""
    out = list(connections)
    for exit_ in arms:
        into = [c for c in connections if c.to_arm == exit_.arm_id and c.from_arm != exit_.arm_id]
        reached = {c.to_lane for c in into}
        for lane in range(exit_.lanes_out):
            if lane not in reached and into:
                src = min(into, key=lambda c: (abs(c.to_lane - lane), c.from_arm, c.from_lane))
                out.append(ConnectionSpec(src.from_arm, src.from_lane, exit_.arm_id, lane))
    return out


def _composition(rng: np.random.Generator, total: int, parts: int) -> list[int]:
    """A random split of `total` into `parts` positive integers."""
    cuts = np.sort(rng.choice(np.arange(1, total), size=parts - 1, replace=False)) if parts > 1 else np.array([], int)
    return np.diff(np.concatenate([[0], cuts, [total]])).astype(int).tolist()


def _target_lanes(k: int, lanes_out: int, turn_rad: float) -> list[int]:
    """Exit lanes for k from-lanes (right to left): right turns keep right, left turns keep left."""
    if k >= lanes_out:
        return [i * lanes_out // k for i in range(k)]
    if turn_rad < -math.radians(30):
        first = 0
    elif turn_rad > math.radians(30):
        first = lanes_out - k
    else:
        first = (lanes_out - k) // 2
    return list(range(first, first + k))


# --- plain XML -----------------------------------------------------------------------------------


def _fmt_shape(xy_m: np.ndarray) -> str:
    return " ".join(f"{x:.2f},{y:.2f}" for x, y in xy_m)


def _fmt_num(v: float) -> str:
    return f"{v:.2f}"


def plain_xml(spec: JunctionSpec) -> dict[str, str]:
    """The plain-XML sources of a spec: file name -> text (nodes, edges, connections)."""
    nodes = [f'    <node id="{CENTER_NODE_ID}" x="0.00" y="0.00" type="{spec.control}"/>']
    edges = []
    for arm in spec.arms:
        axis = arm_centerline_xy_m(arm)  # [P, 2] from the junction outwards
        common = (f'speed="{_fmt_num(arm.speed_mps)}" priority="{arm.priority}" width="{_fmt_num(arm.lane_width_m)}"')
        two_way = arm.lanes_in > 0 and arm.lanes_out > 0
        if two_way and arm.median_m == 0.0:
            # Opposite edges between the same nodes: SUMO's default spreadType "right" puts each
            # direction to the right of the shared axis.
            end = arm.arm_id
            nodes.append(_dead_end(end, axis[-1]))
            in_shape, out_shape, spread, in_end, out_end = axis[::-1], axis, "right", end, end
        elif two_way:
            # A median: two one-way edges whose inner borders lie median_m/2 either side of the axis,
            # each with its own dead end so netconvert does not pair them into one road.
            in_axis, out_axis = offset_polyline(axis, arm.median_m / 2), offset_polyline(axis, -arm.median_m / 2)
            in_end, out_end = f"{arm.arm_id}i", f"{arm.arm_id}o"
            nodes += [_dead_end(in_end, in_axis[-1]), _dead_end(out_end, out_axis[-1])]
            in_shape, out_shape, spread = in_axis[::-1], out_axis, "right"
        else:
            # One-way: the road is centred on the axis.
            in_end = out_end = arm.arm_id
            nodes.append(_dead_end(in_end, axis[-1]))
            in_shape, out_shape, spread = axis[::-1], axis, "center"
        if arm.lanes_in:
            edges.append(f'    <edge id="{arm.in_edge_id}" from="{in_end}" to="{CENTER_NODE_ID}" '
                         f'numLanes="{arm.lanes_in}" {common} spreadType="{spread}" shape="{_fmt_shape(in_shape)}"/>')
        if arm.lanes_out:
            edges.append(f'    <edge id="{arm.out_edge_id}" from="{CENTER_NODE_ID}" to="{out_end}" '
                         f'numLanes="{arm.lanes_out}" {common} spreadType="{spread}" shape="{_fmt_shape(out_shape)}"/>')
    arm_by_id = {a.arm_id: a for a in spec.arms}
    cons = [f'    <connection from="{arm_by_id[c.from_arm].in_edge_id}" to="{arm_by_id[c.to_arm].out_edge_id}" '
            f'fromLane="{c.from_lane}" toLane="{c.to_lane}"/>' for c in spec.connections]
    head = f"<!-- netgen synth {spec.name}: layout {spec.layout}, control {spec.control} -->\n"
    files = {
        "net.nod.xml": head + "<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n",
        "net.edg.xml": head + "<edges>\n" + "\n".join(edges) + "\n</edges>\n",
    }
    if cons:
        files["net.con.xml"] = head + "<connections>\n" + "\n".join(cons) + "\n</connections>\n"
    return files


def _dead_end(node_id: str, xy_m: np.ndarray) -> str:
    return f'    <node id="{node_id}" x="{xy_m[0]:.2f}" y="{xy_m[1]:.2f}" type="dead_end"/>'


# --- netconvert ----------------------------------------------------------------------------------


# Chosen deliberately (the rest are SUMO 1.28 defaults, which we rely on being stable per release):
NETCONVERT_OPTIONS = (
    # Keep our coordinates: C stays at the origin so junction.json and the net share one frame.
    "--offset.disable-normalization", "true",
    # Every movement through C is in net.con.xml (U-turns included, drawn per entrance); guessed
    # turnarounds would add U-turns we did not draw, and loops at the arms' dead ends.
    "--no-turnarounds", "true",
    # Node types are set explicitly (control is drawn), so no signal guessing or junction joining;
    # a staggered junction stays the single node C.
    "--tls.guess", "false", "--tls.guess-signals", "false", "--junctions.join", "false",
    # Rounded kerbs and smooth internal lanes: the internal lanes become the virtual-lane centrelines.
    "--junctions.corner-detail", "5", "--junctions.internal-link-detail", "8",
    "--default.lanewidth", "3.2",
    # No pedestrians or bikes in these datasets; keep the plain geometry we drew.
    "--sidewalks.guess", "false", "--crossings.guess", "false", "--geometry.remove", "false",
    "--output.original-names", "false", "--xml-validation", "never", "--no-warnings", "true",
)


def build_net(src_dir: Path, subject: Path | None = None) -> Path:
    """netconvert `src_dir`'s plain XML into `src_dir/net.net.xml`, byte-stable; InputError naming `subject`."""
    src_dir = Path(src_dir)
    subject = subject or src_dir
    args = ["--node-files", "net.nod.xml", "--edge-files", "net.edg.xml"]
    if (src_dir / "net.con.xml").exists():
        args += ["--connection-files", "net.con.xml"]
    args += ["--output-file", "net.net.xml", *NETCONVERT_OPTIONS]
    # Relative paths in cwd: netconvert echoes its options into the header, which must not vary.
    run_netconvert(args, subject, cwd=src_dir)
    net = src_dir / "net.net.xml"
    if not net.exists():
        raise InputError(f"{subject}: netconvert wrote no network")
    stable_header(net)
    return net


class RejectedGeometry(InputError):
    """netconvert built the junction, but its geometry fails the sanity checks of `net_problems`."""


def _parse_shape(text: str) -> np.ndarray:
    return np.array([[float(v) for v in p.split(",")[:2]] for p in text.split()])  # [P, 2]


def net_problems(net_path: Path, min_edge_length_m: float) -> list[str]:
    """Why a built single-junction net is absurd (empty: fine): a self-intersecting or tiny junction
    outline, lanes of different arms overlapping, or an arm edge shorter than min_edge_length_m."""
    import shapely

    root = ET.parse(net_path).getroot()
    problems = []
    centre = root.find(f"junction[@id='{CENTER_NODE_ID}']")
    outline = shapely.Polygon(_parse_shape(centre.get("shape", ""))) if centre is not None else None
    if outline is None or not outline.is_valid or outline.area < 20.0:
        problems.append(f"junction {CENTER_NODE_ID}: degenerate outline")
    lanes = []  # (arm id, lane id, footprint)
    for edge in root.iter("edge"):
        if edge.get("function"):
            continue
        for lane in edge.iter("lane"):
            if float(lane.get("length")) < min_edge_length_m:
                problems.append(f"{lane.get('id')}: {lane.get('length')} m long")
            # Shrunk a little so that the two directions of one road, which touch, may also touch here.
            half = float(lane.get("width", 3.2)) / 2 - 0.2
            lanes.append((edge.get("id").split("_")[0], lane.get("id"),
                          shapely.LineString(_parse_shape(lane.get("shape"))).buffer(half, cap_style="flat")))
    feet = [foot for _, _, foot in lanes]
    pairs = shapely.STRtree(feet).query(feet, predicate="intersects")  # [2, K] indices into lanes
    for i, j in pairs.T:
        if i < j and lanes[i][0] != lanes[j][0]:
            problems.append(f"lanes {lanes[i][1]} and {lanes[j][1]} overlap")
    return problems


def build_junction(spec: JunctionSpec, out_dir: Path, config: SynthConfig | None = None) -> Path:
    """Write `out_dir/<spec.name>/` (plain XML, net.net.xml, junction.json) via a temp dir and a rename.

    Raises InputError when netconvert fails, RejectedGeometry when the built net fails `net_problems`.
    """
    config = config or SynthConfig()
    with output_dir(out_dir) as out_dir:
        return _build_junction_in(spec, out_dir, config)


def _build_junction_in(spec: JunctionSpec, out_dir: Path, config: SynthConfig) -> Path:
    final = out_dir / spec.name
    tmp = Path(tempfile.mkdtemp(prefix=f".{spec.name}.", dir=out_dir))
    try:
        for fname, text in plain_xml(spec).items():
            (tmp / fname).write_text(text)
        net = build_net(tmp, subject=final)
        problems = net_problems(net, config.min_arm_length_m)
        if problems:
            raise RejectedGeometry(f"{final}: {problems[0]}")
        meta = spec.to_dict()
        meta["config"] = _config_dict(config)
        (tmp / "junction.json").write_text(json.dumps(meta, indent=1) + "\n")
        if final.exists():
            trash = Path(tempfile.mkdtemp(prefix=f".{spec.name}.old.", dir=out_dir))
            os.replace(final, trash / spec.name)
            os.replace(tmp, final)
            shutil.rmtree(trash)
        else:
            os.replace(tmp, final)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp)
    return final


def junction_name(seed: int, index: int) -> str:
    return f"synth_{seed}_{index:03d}"


MAX_BUILD_ATTEMPTS = 20


def draw_library_specs(config: SynthConfig) -> list[JunctionSpec]:
    """The first drawn spec of junctions 0..count-1 of config.seed (pure; no netconvert)."""
    return [draw_junction_spec(junction_rng(config.seed, i), config, junction_name(config.seed, i))
            for i in range(config.count)]


def build_library_junction(index: int, out_dir: Path, config: SynthConfig) -> Path:
    """Junction `index` of config.seed: draw, build, and redraw from the same stream while the
    built net fails the geometry checks (netconvert now and then folds a junction onto itself)."""
    rng = junction_rng(config.seed, index)
    name = junction_name(config.seed, index)
    last = ""
    for _ in range(MAX_BUILD_ATTEMPTS):
        try:
            return build_junction(draw_junction_spec(rng, config, name), out_dir, config)
        except RejectedGeometry as exc:
            last = str(exc)
    raise InputError(f"{Path(out_dir) / name}: no draw passed the geometry checks in {MAX_BUILD_ATTEMPTS} "
                     f"tries (last: {last}); widen the SynthConfig ranges")


def build_synth_library(count: int, seed: int, out_dir: Path, config: SynthConfig | None = None,
                        progress: bool = True) -> list[Path]:
    """Build junctions 0..count-1 of `seed` under out_dir; returns their directories in order."""
    config = replace(config or SynthConfig(), count=count, seed=seed, out=Path(out_dir))
    with output_dir(out_dir) as out_dir:
        return [build_library_junction(i, out_dir, config)
                for i in tqdm(range(count), desc="netgen synth", unit="junction", disable=not progress)]


# A junction folder's name (synth_<seed>_<i>, roundabout_..., split_...) and the temporary folders beside it
# (".<name>.<random>", ".<name>.old.<random>") that a killed build leaves.
_JUNCTION_NAME = r"(synth|roundabout|split)_\d+_\d{3,}"
_LEFTOVER = re.compile(rf"\.{_JUNCTION_NAME}\..+")


def is_synth_junction(folder: Path) -> bool:
    """Whether a folder is a junction `netgen synth` built: its junction.json names it, its plain XML is ours."""
    folder = Path(folder)
    if not re.fullmatch(_JUNCTION_NAME, folder.name) or folder.is_symlink() or not folder.is_dir():
        return False
    try:
        with open(folder / "net.nod.xml", "rb") as f:
            if not f.read(64).startswith(f"<!-- netgen synth {folder.name}: ".encode()):
                return False
        meta = load_json(folder / "junction.json", what="a junction.json")
    except (OSError, InputError):
        return False
    return isinstance(meta, dict) and meta.get("name") == folder.name and \
        ("synth_version" in meta or "cluster_synth_version" in meta)


def is_synth_output(folder: Path) -> bool:
    """Whether a folder holds nothing but junctions of `netgen synth` (and what a killed build left)."""
    entries = list(Path(folder).iterdir())
    return bool(entries) and all(is_synth_junction(e) or _LEFTOVER.fullmatch(e.name) and e.is_dir()
                                 for e in entries)


def _config_dict(config: SynthConfig) -> dict:
    """The knobs a junction depends on (not count or out, so its bytes do not depend on them)."""
    return {f.name: getattr(config, f.name) for f in fields(config) if f.name not in ("count", "out")}
