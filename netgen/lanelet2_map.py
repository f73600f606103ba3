"""Lanelet2 `.osm` maps -> lane graph -> map-model intersections (parsed directly with xml.etree).

Lanelets are directed by their bounds; succession is read from shared bound end points. Maps whose
nodes sit around lat/lon (0, 0) (INTERACTION, SinD) are projected with UTM at origin (0, 0), which gives
the x/y of INTERACTION track files; georeferenced maps are projected about their own centroid.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from netgen.lanegraph import BuildConfig, LaneGraph, MapLane, build_intersections, centerline_from_bounds
from netgen.projection import Projection, TransverseMercator
from netgen.errors import InputError
from netgen.safe_read import open_xml
from netgen.intersection import ControlType, Intersection

# Lanelet subtypes cars do not drive on.
NON_VEHICLE_SUBTYPES = frozenset({"crosswalk", "walkway", "stairs", "bicycle_lane", "shared_walkway", "exit"})
LOCAL_ORIGIN_LIMIT_DEG = 1.0  # maps with every node this close to (0, 0) use UTM at origin (0, 0)
JOIN_TOL_M = 0.3              # bound end points this close count as shared
_CONTROL_OF_REGULATORY = {"traffic_light": ControlType.TRAFFIC_LIGHT, "right_of_way": ControlType.PRIORITY,
                          "all_way_stop": ControlType.ALLWAY_STOP, "traffic_sign": ControlType.PRIORITY}


@dataclass(frozen=True)
class Lanelet2Map:
    """A parsed map: its lane graph and how lat/lon were projected."""

    path: Path
    graph: LaneGraph
    projection: Projection
    lanelet_count: int
    extent_xy_m: np.ndarray  # (2, 2): min and max corner of all nodes


def _tags(elem: ET.Element) -> dict[str, str]:
    return {t.get("k"): t.get("v") for t in elem.findall("tag")}


def choose_projection(lat_deg: np.ndarray, lon_deg: np.ndarray, projection: str | Projection) -> Projection:
    """'utm0': UTM at origin (0, 0); 'local': about the centroid; 'auto': utm0 for maps placed around (0, 0);
    a projection object (the frame a track source names): itself."""
    if not isinstance(projection, str):
        return projection
    if projection == "auto":
        near_zero = np.all(np.abs(lat_deg) < LOCAL_ORIGIN_LIMIT_DEG) and np.all(np.abs(lon_deg) < LOCAL_ORIGIN_LIMIT_DEG)
        projection = "utm0" if near_zero else "local"
    if projection == "utm0":
        return TransverseMercator.utm_at(0.0, 0.0)
    if projection == "local":
        return TransverseMercator.local_at(float(np.mean(lat_deg)), float(np.mean(lon_deg)))
    raise InputError(f"unknown projection {projection!r}; choose auto, utm0 or local")


def read_lanelet2(path: Path, projection: str | Projection = "auto") -> Lanelet2Map:
    """Parse a Lanelet2 .osm file into a directed lane graph in metres."""
    path = Path(path)
    try:
        with open_xml(path) as fh:  # bounded, entities refused
            root = ET.parse(fh).getroot()
    except (ET.ParseError, OSError) as exc:
        raise InputError(f"{path}: not a readable OSM XML file ({exc})") from None
    node_ids, lat, lon = [], [], []
    for n in root.iter("node"):
        try:
            node_ids.append(n.get("id"))
            lat.append(float(n.get("lat")))
            lon.append(float(n.get("lon")))
        except (TypeError, ValueError):
            raise InputError(f"{path}: node {n.get('id')} lacks a numeric lat/lon") from None
    if not node_ids:
        raise InputError(f"{path}: no nodes: not a Lanelet2 map")
    proj = choose_projection(np.array(lat), np.array(lon), projection)
    xy = proj.forward(np.array(lat), np.array(lon))
    node_xy = dict(zip(node_ids, xy))
    ways = {w.get("id"): [r.get("ref") for r in w.findall("nd")] for w in root.iter("way")}
    regulatory = {r.get("id"): _tags(r).get("subtype") for r in root.iter("relation") if _tags(r).get("type") == "regulatory_element"}
    raw: list[tuple[str, np.ndarray, np.ndarray, bool, ControlType | None, dict]] = []
    n_lanelets = 0
    for rel in root.iter("relation"):
        tags = _tags(rel)
        if tags.get("type") != "lanelet":
            continue
        n_lanelets += 1
        if tags.get("subtype") in NON_VEHICLE_SUBTYPES or tags.get("participant:vehicle") == "no":
            continue
        members = {m.get("role"): m.get("ref") for m in rel.findall("member") if m.get("type") == "way"}
        if "left" not in members or "right" not in members:
            continue
        try:
            left = np.array([node_xy[r] for r in ways[members["left"]]])
            right = np.array([node_xy[r] for r in ways[members["right"]]])
        except KeyError:
            continue  # a bound that references a way or node outside the file (cut maps)
        if len(left) < 2 or len(right) < 2:
            continue
        controls = [_CONTROL_OF_REGULATORY.get(regulatory.get(m.get("ref"))) for m in rel.findall("member")
                    if m.get("role") == "regulatory_element"]
        control = ControlType.TRAFFIC_LIGHT if ControlType.TRAFFIC_LIGHT in controls else next((c for c in controls if c), None)
        left, right = _orient(left, right)
        raw.append((rel.get("id"), left, right, tags.get("one_way", "yes") == "no", control, tags))
    if n_lanelets == 0:
        raise InputError(f"{path}: no type=lanelet relations: not a Lanelet2 map")
    if not raw:
        raise InputError(f"{path}: {n_lanelets} lanelets but none a vehicle can drive on")
    graph = _graph(raw)
    return Lanelet2Map(path=path, graph=graph, projection=proj, lanelet_count=n_lanelets,
                       extent_xy_m=np.stack([xy.min(axis=0), xy.max(axis=0)]))


def _orient(left: np.ndarray, right: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Point both bounds the same way, and along travel (the left bound lies left of the right one)."""
    if np.linalg.norm(left[0] - right[0]) + np.linalg.norm(left[-1] - right[-1]) > \
            np.linalg.norm(left[0] - right[-1]) + np.linalg.norm(left[-1] - right[0]):
        left = left[::-1]
    direction = (left[-1] + right[-1]) - (left[0] + right[0])
    across = left.mean(axis=0) - right.mean(axis=0)
    if direction[0] * across[1] - direction[1] * across[0] < 0:
        left, right = left[::-1], right[::-1]
    return left, right


def _graph(raw) -> LaneGraph:
    pieces = []  # (lane_id, left, right, control, flagged connector or None)
    any_turn_tag = any("turn_direction" in r[5] for r in raw)
    for lane_id, left, right, both_ways, control, tags in raw:
        flag = ("turn_direction" in tags) if any_turn_tag else None
        pieces.append((lane_id, left, right, control, flag))
        if both_ways:
            pieces.append((f"{lane_id}r", right[::-1], left[::-1], control, flag))
    ids = [p[0] for p in pieces]
    starts = np.array([np.concatenate([p[1][0], p[2][0]]) for p in pieces])  # [N, 4] left/right start
    ends = np.array([np.concatenate([p[1][-1], p[2][-1]]) for p in pieces])
    gap = np.maximum(np.linalg.norm(ends[:, None, :2] - starts[None, :, :2], axis=2),
                     np.linalg.norm(ends[:, None, 2:] - starts[None, :, 2:], axis=2))  # [N, N]
    follows = gap < JOIN_TOL_M
    np.fill_diagonal(follows, False)
    # A bidirectional lanelet must not follow its own reverse.
    for i, a in enumerate(ids):
        for j in np.flatnonzero(follows[i]):
            if ids[j] == f"{a}r" or a == f"{ids[j]}r":
                follows[i, j] = False
    lanes = {}
    for i, (lane_id, left, right, control, flag) in enumerate(pieces):
        lanes[lane_id] = MapLane(
            lane_id=lane_id, centerline_xy_m=centerline_from_bounds(left, right), left_xy_m=left, right_xy_m=right,
            successors=tuple(ids[j] for j in np.flatnonzero(follows[i])),
            predecessors=tuple(ids[j] for j in np.flatnonzero(follows[:, i])),
            is_connector=flag, control=control)
    return LaneGraph(lanes=lanes)


def lanelet2_intersections(path: Path, *, projection: str = "auto", cfg: BuildConfig = BuildConfig(),
                           id_prefix: str | None = None) -> list[Intersection]:
    """Every junction of a Lanelet2 map (lanelets branching to >= 2 exit roads), as map-model intersections."""
    m = read_lanelet2(path, projection)
    prefix = id_prefix or _safe(Path(path).stem)
    return build_intersections(m.graph, source=f"lanelet2:{Path(path).name}", id_prefix=prefix, cfg=cfg)


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "_.-" else "_" for c in name)
