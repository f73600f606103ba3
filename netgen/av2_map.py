"""Argoverse 2 map archives (`log_map_archive_*.json`) -> lane graph: the one reader, for `netgen` and the importer.

Lane segments with `is_intersection` are the connectors; their non-intersection predecessors are the
entrance lanes and successors the exit lanes (netgen.lanegraph builds goals and virtual lanes from them).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from netgen.errors import InputError
from netgen.intersection import Intersection
from netgen.lanegraph import (BuildConfig, LaneGraph, MapLane, build_intersections, centerline_from_bounds,
                              with_links_both_ways)
from netgen.safe_read import load_json

DRIVABLE_LANE_TYPES = frozenset({"VEHICLE", "BUS"})


def read_av2_map(path: Path) -> LaneGraph:
    """A log_map_archive JSON -> lane graph of the lanes cars drive on (connectors = is_intersection)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such Argoverse 2 map archive")
    doc = load_json(path, what="a map file")  # bounded, UTF-8, nesting checked
    segments = doc.get("lane_segments") if isinstance(doc, dict) else None
    if not isinstance(segments, dict):
        raise InputError(f"{path}: not an Argoverse 2 map archive (no \"lane_segments\" object of id -> segment)")
    for k, v in segments.items():
        if not isinstance(v, dict):
            raise InputError(f"{path}: lane segment {k} is not an object")
    keep = {str(k): v for k, v in segments.items()
            if isinstance(v.get("lane_type"), str) and v["lane_type"] in DRIVABLE_LANE_TYPES}
    if not keep:
        raise InputError(f"{path}: no vehicle lane segments")
    lanes = {k: _lane_of_segment(path, k, v, keep) for k, v in keep.items()}
    # Log archives often list a link on one side only (A names B as successor, B lists no predecessor);
    # taken as written, a connector would get a stub entrance beside its real one.
    return LaneGraph(lanes=with_links_both_ways(lanes))


def _polyline(path: Path, lane_id: str, key: str, points) -> np.ndarray:
    """(P, 2) x/y of a segment's `key` list of {"x", "y"} points; InputError unless >= 2 finite ones."""
    if not isinstance(points, list) or not all(isinstance(p, dict) for p in points):
        raise InputError(f"{path}: lane segment {lane_id}: {key} must be a list of {{\"x\", \"y\"}} points")
    try:
        xy = np.array([[p["x"], p["y"]] for p in points], dtype=float)
    except KeyError as exc:
        raise InputError(f"{path}: lane segment {lane_id}: a point of {key} lacks {exc}") from None
    except (TypeError, ValueError):
        raise InputError(f"{path}: lane segment {lane_id}: a point of {key} has a non-numeric x or y") from None
    if len(xy) < 2 or not np.all(np.isfinite(xy)):
        raise InputError(f"{path}: lane segment {lane_id}: {key} needs at least two finite points")
    return xy


def _links(path: Path, lane_id: str, key: str, value, keep: dict) -> tuple[str, ...]:
    if value is None:
        return ()
    if not isinstance(value, list) or not all(isinstance(x, (int, str)) for x in value):
        raise InputError(f"{path}: lane segment {lane_id}: {key} must be a list of lane segment ids")
    return tuple(str(x) for x in value if str(x) in keep)


def _lane_of_segment(path: Path, lane_id: str, v: dict, keep: dict) -> MapLane:
    for key in ("left_lane_boundary", "right_lane_boundary"):
        if key not in v:
            raise InputError(f"{path}: lane segment {lane_id} lacks '{key}'")
    left = _polyline(path, lane_id, "left_lane_boundary", v["left_lane_boundary"])
    right = _polyline(path, lane_id, "right_lane_boundary", v["right_lane_boundary"])
    # Sensor-log archives carry no centerline: interpolate it from the bounds, as av2-api does.
    center = _polyline(path, lane_id, "centerline", v["centerline"]) if "centerline" in v else \
        centerline_from_bounds(left, right)
    if not isinstance(v.get("is_intersection", False), bool):
        raise InputError(f"{path}: lane segment {lane_id}: is_intersection must be true or false")
    return MapLane(lane_id=lane_id, centerline_xy_m=center, left_xy_m=left, right_xy_m=right,
                   successors=_links(path, lane_id, "successors", v.get("successors"), keep),
                   predecessors=_links(path, lane_id, "predecessors", v.get("predecessors"), keep),
                   is_connector=bool(v.get("is_intersection")))


def av2_map_intersections(graph: LaneGraph, log_id: str, build: BuildConfig = BuildConfig()) -> list[Intersection]:
    """The intersections of a log's lane graph, named as `intent import av2` names them (av2_<log id>_...)."""
    return build_intersections(graph, source=f"av2:{log_id}", id_prefix=f"av2_{log_id}", cfg=build)
