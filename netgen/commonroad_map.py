"""CommonRoad scenario XML (plain or `.xml.xz`) -> lane graph -> map-model intersections.

Lanelets carry their bounds oriented along travel and name their successors and predecessors.
Each `<intersection>` element lists, per incoming road, the incoming lanelets and the lanelets that
continue from them left, straight and right: those successors are the junction's connectors, so
every intersection element is built on its own (a crop of Peachtree Street holds up to four). The
scenario's dynamic obstacles are read by `intent.importers.commonroad` from the same parsed file.
"""

from __future__ import annotations

import hashlib
import unicodedata
import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import shapely

from netgen.errors import InputError
from netgen.safe_read import open_xml
from netgen.intersection import ControlType, Intersection
from netgen.lanegraph import (BuildConfig, LaneGraph, MapLane, build_cluster, centerline_from_bounds, cluster_connectors,
                              derive_connectors,
                              with_links_both_ways)

# Lanelet types cars do not drive on (CommonRoad 2020a laneletType values).
NON_VEHICLE_LANELET_TYPES = frozenset({"sidewalk", "crosswalk", "bicycleLane", "busStop", "driveWay"})
SUCCESSOR_TAGS = ("successorsLeft", "successorsStraight", "successorsRight")


@dataclass(frozen=True)
class CommonRoadMap:
    """A scenario's lane graph and its intersection elements: id -> the connector lanelets it names."""

    path: Path
    benchmark_id: str
    step_s: float
    graph: LaneGraph
    intersections: dict[str, frozenset[str]]


def parse_scenario(path: Path) -> ET.Element:
    """The `<commonRoad>` root of a scenario file; `.xz` files are decompressed on the fly."""
    path = Path(path)
    try:
        # Bounded: an .xz that expands to GiBs is refused, not parsed.
        with open_xml(path, what="a CommonRoad XML file") as f:
            root = ET.parse(f).getroot()
    except ET.ParseError as exc:
        raise InputError(f"{path}: not a readable CommonRoad XML file ({exc})") from None
    if root.tag != "commonRoad":
        raise InputError(f"{path}: root element <{root.tag}>, a CommonRoad scenario has <commonRoad>")
    return root


def _points(bound: ET.Element | None, path: Path, lanelet_id: str) -> np.ndarray:
    pts = [] if bound is None else bound.findall("point")
    try:
        xy = np.array([[float(p.findtext("x")), float(p.findtext("y"))] for p in pts], dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{path}: lanelet {lanelet_id}: a bound point lacks a numeric x or y") from None
    if len(xy) < 2 or not np.all(np.isfinite(xy)):
        raise InputError(f"{path}: lanelet {lanelet_id}: a bound needs at least two finite points")
    return xy


def read_commonroad_map(path: Path, root: ET.Element | None = None) -> CommonRoadMap:
    """The lanelet network and intersection elements of one scenario (`root`: the file already parsed)."""
    path = Path(path)
    root = parse_scenario(path) if root is None else root
    try:
        step_s = float(root.get("timeStepSize", "0.1"))
    except ValueError:
        raise InputError(f"{path}: timeStepSize {root.get('timeStepSize')!r} is not a number") from None
    if not (np.isfinite(step_s) and step_s > 0):
        raise InputError(f"{path}: timeStepSize must be a positive number, got {step_s}")
    lights = {e.get("id") for e in root.iter("trafficLight")}  # a signal is referenced from its incoming lanelet
    raw = {}
    for el in root.findall("lanelet"):
        lid = el.get("id")
        if lid is None:
            raise InputError(f"{path}: a <lanelet> without an id")
        types = {t.text for t in el.findall("laneletType")}
        if types and types <= NON_VEHICLE_LANELET_TYPES:
            continue
        left, right = _points(el.find("leftBound"), path, lid), _points(el.find("rightBound"), path, lid)
        lit = any(r.get("ref") in lights for r in el.findall("trafficLightRef"))
        raw[lid] = (left, right, [s.get("ref") for s in el.findall("successor")],
                    [p.get("ref") for p in el.findall("predecessor")], lit)
    if not raw:
        raise InputError(f"{path}: no drivable <lanelet> elements")
    lanes = {
        lid: MapLane(lane_id=lid, centerline_xy_m=centerline_from_bounds(left, right), left_xy_m=left, right_xy_m=right,
                     successors=tuple(s for s in succ if s in raw), predecessors=tuple(p for p in pred if p in raw),
                     is_connector=None, control=ControlType.TRAFFIC_LIGHT if lit else None)
        for lid, (left, right, succ, pred, lit) in raw.items()}
    lanes = with_links_both_ways(lanes)
    inside = derive_connectors(LaneGraph(lanes=lanes))
    incoming = {r.get("ref") for r in root.iter("incomingLanelet")} & set(raw)
    intersections = {}
    for el in root.findall("intersection"):
        named = {r.get("ref") for inc in el.findall("incoming") for tag in SUCCESSOR_TAGS for r in inc.findall(tag)}
        entries = {r.get("ref") for r in el.iter("incomingLanelet")} & set(raw)
        if named & set(raw):
            intersections[str(el.get("id"))] = _junction_lanelets(lanes, named & set(raw), inside, incoming,
                                                                  _stop_line_area(lanes, entries))
    connector_ids = set().union(*intersections.values()) if intersections else set()
    graph = LaneGraph(lanes={k: replace(v, is_connector=k in connector_ids) for k, v in lanes.items()},
                      meta={"source": "commonroad"})
    benchmark = root.get("benchmarkID") or path.name.split(".")[0]
    return CommonRoadMap(path=path, benchmark_id=benchmark, step_s=step_s, graph=graph, intersections=intersections)


def _stop_line_area(lanes: dict[str, MapLane], entries: set[str], margin_m: float = 1.5):
    """The area between a junction's stop lines (the ends of its incoming lanelets), `margin_m` in from them."""
    ends = [p for e in entries for p in (lanes[e].left_xy_m[-1], lanes[e].right_xy_m[-1])]
    return shapely.MultiPoint(ends).convex_hull.buffer(-margin_m) if len(ends) >= 3 else shapely.Polygon()


def _junction_lanelets(lanes: dict[str, MapLane], named: set[str], inside: set[str], incoming: set[str],
                       area) -> frozenset[str]:
    """The lanelets of one junction: those the element names, and the chain after them up to the exit
    lanelets through lanelets that cross or fork from others, or that start between the stop lines.

    CommonRoad 2020a names only the first lanelet after each incoming one; the pieces through the
    junction's middle are plain successors.
    """
    out, todo = set(named), list(named)
    while todo:
        for s in lanes[todo.pop()].successors:
            if s in out or s in incoming:
                continue
            if s in inside or area.contains(shapely.Point(lanes[s].centerline_xy_m[0])):
                out.add(s)
                todo.append(s)
    return frozenset(out)


def file_safe_id(text: str) -> str:
    """`text` as an id that can name a dataset file: accents dropped, any other character outside
    A-Z a-z 0-9 _ . - as '_', and where a non-ASCII character was changed, 8 hex digits of its sha256
    appended, so that ids differing only there stay apart (the same text always gives the same id)."""
    folded = "".join(c for c in unicodedata.normalize("NFKD", text) if not unicodedata.combining(c))
    safe = "".join(c if c.isascii() and (c.isalnum() or c in "_.-") else "_" for c in folded)
    return safe if text.isascii() else f"{safe}_{hashlib.sha256(text.encode()).hexdigest()[:8]}"


def commonroad_intersections(m: CommonRoadMap, cfg: BuildConfig = BuildConfig()) -> list[Intersection]:
    """One map-model intersection per `<intersection>` element (id `cr_<benchmark>_<element id>`) that
    reaches >= 2 exits from an entrance; elements joined by lanelets shorter than `cfg.fill_gaps_m`
    (the rule of every map source, netgen.intersection.CLUSTER_JOIN_M) are one (`<id>-<id>`)."""
    owner = {lanelet: e for e, lanelets in m.intersections.items() for lanelet in lanelets}
    groups = cluster_connectors(m.graph, set(owner), cfg.fill_gaps_m)
    # Elements that share a group are one intersection: its lanelets, theirs and the gap lanelets between.
    joined = {e: {e} for e in m.intersections}
    for group in groups:
        members = set().union(*(joined[owner[c]] for c in group if c in owner))
        for e in members:
            joined[e] = members
    out = []
    for members in {tuple(sorted(v, key=lambda k: (len(k), k))) for v in joined.values()}:
        named = set().union(*(m.intersections[e] for e in members))
        lanelets = named | {c for g in groups if named.intersection(g) for c in g if c not in owner}
        name = "-".join(members)
        inter = build_cluster(m.graph, lanelets, source=f"commonroad:{m.path.name}#{name}",
                              intersection_id=file_safe_id(f"cr_{m.benchmark_id}_{name}"), cfg=cfg,
                              parts=len(members))
        if inter is not None:
            out.append(inter)
    return sorted(out, key=lambda i: (len(i.intersection_id), i.intersection_id))
