"""A small Lanelet2 four-way intersection with INTERACTION-format tracks, built in code with known answers.

Four arms (east, north, west, south), one lane each way, right-hand traffic, 3.5 m lanes; every
entrance connects to the three other arms (right, straight, left). Nodes are written as lat/lon
around (0, 0) through UTM at origin (0, 0), as INTERACTION maps are, so the importer must project
them back to the x/y of the tracks. Vehicles follow the designed connector centre lines, with noise.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from netgen.projection import TransverseMercator

LANE_W_M = 3.5
JUNCTION_R_M = 10.0   # roads start this far from the centre
ARM_LEN_M = 70.0
CENTER_XY_M = np.array([1020.0, 985.0])
ARMS = ("E", "N", "W", "S")
SPEED_MPS = 8.0
STEP_S = 0.1


def _u(arm: str) -> np.ndarray:
    a = np.radians({"E": 0.0, "N": 90.0, "W": 180.0, "S": 270.0}[arm])
    return np.array([np.cos(a), np.sin(a)])


def _n(arm: str) -> np.ndarray:
    u = _u(arm)
    return np.array([-u[1], u[0]])


def in_lanelet_id(arm: str) -> int:
    return 1000 + ARMS.index(arm)


def out_lanelet_id(arm: str) -> int:
    return 2000 + ARMS.index(arm)


def connector_lanelet_id(a: str, b: str) -> int:
    return 3000 + 10 * ARMS.index(a) + ARMS.index(b)


def _bezier(p0, t0, p1, t1, n: int = 25) -> np.ndarray:
    """Cubic Bézier from p0 (leaving along t0) to p1 (arriving along t1)."""
    k = 0.5 * np.linalg.norm(p1 - p0)
    c0, c1 = p0 + k * t0, p1 - k * t1
    s = np.linspace(0.0, 1.0, n)[:, None]
    return (1 - s) ** 3 * p0 + 3 * (1 - s) ** 2 * s * c0 + 3 * (1 - s) * s**2 * c1 + s**3 * p1


@dataclass(frozen=True)
class FixtureLanelet:
    lanelet_id: int
    left_xy_m: np.ndarray
    right_xy_m: np.ndarray
    left_reversed_in_file: bool = False  # the file shares the road axis way and stores it the other way


def build_lanelets() -> list[FixtureLanelet]:
    c = CENTER_XY_M
    out = []
    for arm in ARMS:
        u, n = _u(arm), _n(arm)
        near, far = c + JUNCTION_R_M * u, c + ARM_LEN_M * u
        axis_out = np.stack([near, far])                       # the road axis, outward
        # Exit lane: travels outward (+u), right-hand traffic puts it on the -n side.
        out.append(FixtureLanelet(out_lanelet_id(arm), axis_out, axis_out - LANE_W_M * n))
        # Entrance lane: travels inward (-u) on the +n side; its left bound is the axis, stored outward.
        out.append(FixtureLanelet(in_lanelet_id(arm), axis_out[::-1], axis_out[::-1] + LANE_W_M * n, True))
    for a in ARMS:
        for b in ARMS:
            if a == b:
                continue
            ua, na, ub, nb = _u(a), _n(a), _u(b), _n(b)
            pa, pb = c + JUNCTION_R_M * ua, c + JUNCTION_R_M * ub
            left = _bezier(pa, -ua, pb, ub)
            right = _bezier(pa + LANE_W_M * na, -ua, pb - LANE_W_M * nb, ub)
            out.append(FixtureLanelet(connector_lanelet_id(a, b), left, right))
    return out


def centerline(a: str, b: str) -> np.ndarray:
    """The designed path of a vehicle from arm a to arm b: entrance, connector, exit centre lines."""
    lanelets = {l.lanelet_id: l for l in build_lanelets()}
    parts = [lanelets[in_lanelet_id(a)], lanelets[connector_lanelet_id(a, b)], lanelets[out_lanelet_id(b)]]
    pts = []
    for l in parts:
        k = max(len(l.left_xy_m), len(l.right_xy_m), 30)
        s = np.linspace(0, 1, k)
        pts.append(0.5 * (_interp(l.left_xy_m, s) + _interp(l.right_xy_m, s)))
    return np.concatenate(pts)


def _interp(xy: np.ndarray, frac: np.ndarray) -> np.ndarray:
    s = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
    return np.stack([np.interp(frac * s[-1], s, xy[:, 0]), np.interp(frac * s[-1], s, xy[:, 1])], axis=1)


def write_osm(path: Path, drop_lanelets: tuple[int, ...] = (), only_roads: bool = False) -> None:
    """The map as a Lanelet2 .osm with lat/lon around (0, 0); bound end points are shared nodes."""
    proj = TransverseMercator.utm_at(0.0, 0.0)
    nodes: dict[tuple[float, float], int] = {}
    ways: list[tuple[int, list[int]]] = []
    relations = []

    def node(p) -> int:
        key = (round(float(p[0]), 3), round(float(p[1]), 3))
        if key not in nodes:
            nodes[key] = -(len(nodes) + 1)
        return nodes[key]

    def way(xy) -> int:
        wid = 100000 + len(ways)
        ways.append((wid, [node(p) for p in xy]))
        return wid

    for l in build_lanelets():
        if l.lanelet_id in drop_lanelets or (only_roads and l.lanelet_id >= 3000):
            continue
        left = way(l.left_xy_m[::-1] if l.left_reversed_in_file else l.left_xy_m)
        relations.append((l.lanelet_id, left, way(l.right_xy_m)))
    xy = np.array(list(nodes.keys()))
    lat, lon = proj.inverse(xy)
    lines = ['<?xml version="1.0"?>', '<osm version="0.6" generator="lanelet2">']
    for (key, nid), la, lo in zip(nodes.items(), lat, lon):
        lines.append(f'  <node id="{nid}" visible="true" version="1" lat="{la:.11f}" lon="{lo:.11f}" />')
    for wid, refs in ways:
        lines.append(f'  <way id="{wid}" visible="true" version="1">')
        lines += [f'    <nd ref="{r}" />' for r in refs]
        lines += ['    <tag k="type" v="line_thin" />', '    <tag k="subtype" v="solid" />', "  </way>"]
    for rid, left, right in relations:
        lines += [f'  <relation id="{rid}" visible="true" version="1">',
                  f'    <member type="way" ref="{left}" role="left" />', f'    <member type="way" ref="{right}" role="right" />',
                  '    <tag k="type" v="lanelet" />', '    <tag k="subtype" v="road" />', '    <tag k="one_way" v="yes" />',
                  '    <tag k="location" v="urban" />', "  </relation>"]
    lines.append("</osm>")
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text("\n".join(lines) + "\n")


@dataclass(frozen=True)
class FixtureTrack:
    track_id: int
    agent_type: str
    xy_m: np.ndarray
    frame0: int
    entrance_arm: str | None = None
    exit_arm: str | None = None


def _drive(path_xy: np.ndarray, s_from_m: float, s_to_m: float, rng, noise_m: float) -> np.ndarray:
    s = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(path_xy, axis=0), axis=1))])
    q = np.arange(s_from_m, min(s_to_m, s[-1]), SPEED_MPS * STEP_S)
    xy = np.stack([np.interp(q, s, path_xy[:, 0]), np.interp(q, s, path_xy[:, 1])], axis=1)
    return xy + rng.normal(0.0, noise_m, xy.shape)


def build_tracks(seed: int = 0, noise_m: float = 0.15) -> list[FixtureTrack]:
    """Every movement twice, plus tracks the importer must drop (with known reasons)."""
    rng = np.random.default_rng(seed)
    out: list[FixtureTrack] = []
    tid = 1
    for a in ARMS:
        for b in ARMS:
            if a == b:
                continue
            path = centerline(a, b)
            for k in range(2):
                out.append(FixtureTrack(tid, "car" if k == 0 else "truck", _drive(path, 15.0, 125.0, rng, noise_m),
                                        frame0=1 + 7 * tid, entrance_arm=a, exit_arm=b))
                tid += 1
    path = centerline("S", "N")
    out.append(FixtureTrack(tid, "pedestrian/bicycle", _drive(path, 20.0, 120.0, rng, noise_m), 5)); tid += 1
    out.append(FixtureTrack(tid, "hovercraft", _drive(path, 20.0, 120.0, rng, noise_m), 5)); tid += 1
    out.append(FixtureTrack(tid, "car", _drive(path, 10.0, 55.0, rng, noise_m), 5)); tid += 1  # stops before the junction
    out.append(FixtureTrack(tid, "car", _drive(path, 20.0, 120.0, rng, noise_m) + 5000.0, 5)); tid += 1  # off the map
    return out


BAD_ORDER_TRACK_ID = 999  # written with its timestamps running backwards


def write_tracks_csv(path: Path, tracks: list[FixtureTrack], with_bad_order: bool = True, drop_column: str | None = None) -> None:
    rows = []
    for t in tracks:
        d = np.gradient(t.xy_m, axis=0) / STEP_S
        psi = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        for i, (p, v, h) in enumerate(zip(t.xy_m, d, psi)):
            f = t.frame0 + i
            rows.append([t.track_id, f, 100 * f, t.agent_type, p[0], p[1], v[0], v[1], h, 4.5, 1.8])
    if with_bad_order:
        xy = _drive(centerline("E", "W"), 15.0, 125.0, np.random.default_rng(1), 0.1)
        for i, p in enumerate(xy):
            rows.append([BAD_ORDER_TRACK_ID, 1 + i, 100 * (len(xy) - i), "car", p[0], p[1], -8.0, 0.0, np.pi, 4.5, 1.8])
    header = ["track_id", "frame_id", "timestamp_ms", "agent_type", "x", "y", "vx", "vy", "psi_rad", "length", "width"]
    keep = [i for i, h in enumerate(header) if h != drop_column]
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow([header[i] for i in keep])
        for r in rows:
            w.writerow([f"{r[i]:.4f}" if isinstance(r[i], float) else r[i] for i in keep])


def write_scenario(root: Path, name: str = "DR_TEST_Intersection_FX", **kw) -> tuple[Path, Path, list[FixtureTrack]]:
    """root/maps/<name>.osm and root/recorded_trackfiles/<name>/vehicle_tracks_000.csv; returns (maps, tracks, truth)."""
    tracks = build_tracks()
    write_osm(root / "maps" / f"{name}.osm")
    write_tracks_csv(root / "recorded_trackfiles" / name / "vehicle_tracks_000.csv", tracks, **kw)
    return root / "maps", root / "recorded_trackfiles", tracks
