"""Map-matching a recorded track to an intersection: the exit it took, its entrance and its virtual lane.

The goal is the first exit goal line the track crosses in that exit's direction of travel; the lane
is the goal's virtual lane that the track follows most closely (mean lateral offset and heading error
over the junction); the kept frames run from at most `max_upstream_m` before the junction entry to the
first frame past the goal line. A track that cannot be matched gets a drop reason instead. Given the
source's lane graph, each kept frame also gets the lane it lies on (`frame_lanes`): an entrance lane of
the junction (also on the unbranched segments just before it), a connector of the matched virtual
lane, or its exit lane; None elsewhere (further upstream, off the mapped lanes).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import shapely

from intent.importers.tracks import Track, count
from netgen.geometry import project_to_polyline, segments_cross, wrap_angle
from netgen.intersection import Intersection, VirtualLane
from netgen.lanegraph import LaneGraph, lane_index_at, unbranched_upstream

# Drop reasons of map matching (manifest `dropped` keys), in the order a track is checked; those of a
# source's own tracks are in intent.importers.tracks.
OUTSIDE_MAP = "outside_map"
NOT_AT_INTERSECTION = "not_at_intersection"
NO_EXIT_CROSSED = "no_exit_crossed"
STARTS_INSIDE_JUNCTION = "starts_inside_junction"
NO_LANE_FITS = "no_lane_fits"
TOO_SHORT = "too_short"
# How bad a failure is, for a track near several junctions: report the one it got furthest at.
_DEPTH = {NOT_AT_INTERSECTION: 0, NO_EXIT_CROSSED: 1, STARTS_INSIDE_JUNCTION: 2, NO_LANE_FITS: 3, TOO_SHORT: 4}


@dataclass(frozen=True)
class MatchConfig:
    """Thresholds of the map matching."""

    near_m: float = 4.0                 # a track passes a junction if it comes this close to a virtual lane
    max_lateral_m: float = 2.5          # largest mean |d| from the chosen virtual lane inside the junction
    max_heading_err_deg: float = 45.0   # largest mean heading error from it
    goal_line_margin_m: float = 1.5     # goal lines are prolonged this much at both ends for the crossing test
    max_upstream_m: float = 60.0        # frames further than this before the junction entry are cut
    min_frames_before_entry: int = 5    # a trajectory must be seen this many frames before it enters
    min_frames: int = 10
    # Real tracks start anywhere (short recordings, occlusions). With this on, a track first seen
    # inside the junction is kept where its label is still known: it crosses an exit's goal line, so
    # the goal is what it did, and its virtual lane is the one it follows (the same fit as above).
    # Its entry time is taken back along the lane at its first speed (at least 1 m/s).
    keep_started_inside: bool = False


@dataclass(frozen=True, eq=False)
class Match:
    """A track matched to one intersection, cut to the frames kept; arrays (T,) over those frames."""

    track: Track
    intersection_id: str
    goal_id: str
    lane_id: str
    entrance_id: str
    dist_to_entry_m: np.ndarray
    time_to_entry_s: np.ndarray
    lateral_error_m: float
    # (T,) object: the lane under each frame, an entrance lane (also on its segments further up), a
    # matched connector or the exit lane; None where unknown
    source_lane_ids: np.ndarray


def _closest_approach_m(xy_m: np.ndarray, inter: Intersection) -> float:
    """Smallest distance from any track point to any virtual lane centerline."""
    lines = _lane_lines(inter)
    lo, hi = lines.bounds[:2], lines.bounds[2:]
    near = np.all((xy_m >= np.subtract(lo, 50.0)) & (xy_m <= np.add(hi, 50.0)), axis=1)
    if not near.any():
        return float("inf")
    return float(shapely.distance(lines, shapely.multipoints(xy_m[near])))


@lru_cache(maxsize=64)
def _lane_lines(inter: Intersection) -> shapely.MultiLineString:
    """The intersection's virtual lanes as one prepared geometry (built once per intersection, not per track)."""
    lines = shapely.MultiLineString([v.centerline_xy_m for v in inter.lanes])
    shapely.prepare(lines)
    return lines


def _goal_crossing(xy_m: np.ndarray, inter: Intersection, margin_m: float) -> tuple[int, str] | None:
    """(step k: between frames k and k+1, goal id) of the first goal line crossed along its heading."""
    best: tuple[int, str] | None = None
    step = np.diff(xy_m, axis=0)  # [T-1, 2]
    for g in inter.goals:
        a, b = g.line_xy_m
        u = (b - a) / max(np.linalg.norm(b - a), 1e-9)
        line = np.stack([a - margin_m * u, b + margin_m * u])
        along = step @ np.array([np.cos(g.heading_rad), np.sin(g.heading_rad)]) > 0
        hits = np.flatnonzero(segments_cross(xy_m, line) & along)
        if len(hits) and (best is None or hits[0] < best[0]):
            best = (int(hits[0]), g.goal_id)
    return best


def _lane_fit(track: Track, end: int, lane: VirtualLane) -> tuple[float, float, np.ndarray, np.ndarray]:
    """Mean |d| and mean heading error inside the junction, and s, d over frames [0, end)."""
    s, d, tangent = project_to_polyline(track.xy_m[:end], lane.centerline_xy_m)
    inside = (s >= lane.entry_s_m) & (s <= lane.exit_s_m)
    if not inside.any():
        inside = np.abs(s - 0.5 * (lane.entry_s_m + lane.exit_s_m)) == np.min(np.abs(s - 0.5 * (lane.entry_s_m + lane.exit_s_m)))
    lateral = float(np.mean(np.abs(d[inside])))
    heading_err = float(np.mean(np.abs(wrap_angle(track.heading_rad[:end][inside] - tangent[inside]))))
    return lateral, heading_err, s, d


def frame_lanes(graph: LaneGraph, inter: Intersection, lane: VirtualLane, xy_m: np.ndarray, upstream_m: float) -> np.ndarray:
    """(T,) object: the lane under each frame of a track matched to `lane`; None where none of them."""
    # A vehicle may change lanes on the approach, so every entrance lane is a candidate, and so are the
    # unbranched pieces before it (AV2 cuts lanes into short segments): they are the same lane of
    # the driver's, leading to the same exits. Inside the junction only the connectors it was matched
    # to are candidates, as overlapping connectors would be a guess.
    name = {e: e for e in sorted({v.from_lane_id for v in inter.lanes})}
    for entrance in list(name):
        name.update({p: entrance for p in unbranched_upstream(graph, entrance, upstream_m) if p not in name})
    name.update({p: p for p in (*lane.via_ids, lane.to_lane_id)})
    pieces = list(name)
    return np.array([*(name[p] for p in pieces), None], dtype=object)[lane_index_at(graph, xy_m, pieces)]


def match_track(track: Track, inter: Intersection, cfg: MatchConfig, graph: LaneGraph | None = None) -> Match | str:
    """Match one track to one intersection, or say why it cannot be (a drop reason); `graph` (the map the
    intersection was built from) gives each frame its lane, else every frame's lane is None."""
    if _closest_approach_m(track.xy_m, inter) > cfg.near_m:
        return NOT_AT_INTERSECTION
    crossing = _goal_crossing(track.xy_m, inter, cfg.goal_line_margin_m)
    if crossing is None:
        return NO_EXIT_CROSSED
    k_exit, goal_id = crossing
    end = k_exit + 2  # keep the first frame past the goal line
    fits = []
    for lane in inter.lanes_of(goal_id):
        lateral, heading_err, s, d = _lane_fit(track, end, lane)
        fits.append((lateral + 2.0 * heading_err, lateral, heading_err, lane, s))
    fits.sort(key=lambda f: (f[0], f[3].lane_id))
    ok = [f for f in fits if f[1] <= cfg.max_lateral_m and f[2] <= np.radians(cfg.max_heading_err_deg)]
    if not ok:
        return NO_LANE_FITS
    _, lateral, _, lane, s = ok[0]
    dist_to_entry = lane.entry_s_m - s
    before = np.flatnonzero(dist_to_entry > 0)
    if (dist_to_entry[0] <= 0 or len(before) < cfg.min_frames_before_entry) and not cfg.keep_started_inside:
        return STARTS_INSIDE_JUNCTION
    start = int(np.argmax(dist_to_entry <= cfg.max_upstream_m))
    if end - start < cfg.min_frames:
        return TOO_SHORT
    t = track.timestamp_s
    # Entry time: the first frame at or past the entry point, interpolated back to the crossing.
    i = int(np.argmax(dist_to_entry <= 0)) if (dist_to_entry <= 0).any() else end - 1
    if i > 0 and dist_to_entry[i] <= 0 < dist_to_entry[i - 1]:
        frac = dist_to_entry[i - 1] / (dist_to_entry[i - 1] - dist_to_entry[i])
        t_entry = t[i - 1] + frac * (t[i] - t[i - 1])
    elif i == 0:  # first seen inside: back along the lane at its first speed
        t_entry = t[0] + dist_to_entry[0] / max(float(track.speed_mps[0]), 1.0)
    else:
        t_entry = t[i]
    cut = slice(start, end)
    kept = Track(track_id=track.track_id, agent_type=track.agent_type, vehicle_class=track.vehicle_class,
                 timestamp_s=t[cut], xy_m=track.xy_m[cut], heading_rad=track.heading_rad[cut], speed_mps=track.speed_mps[cut])
    source = frame_lanes(graph, inter, lane, kept.xy_m, cfg.max_upstream_m) if graph is not None else \
        np.full(len(kept.xy_m), None, dtype=object)
    return Match(track=kept, intersection_id=inter.intersection_id, goal_id=goal_id, lane_id=lane.lane_id,
                 entrance_id=lane.entrance_id, dist_to_entry_m=dist_to_entry[cut], time_to_entry_s=t_entry - t[cut],
                 lateral_error_m=lateral, source_lane_ids=source)


def match_all(tracks: list[Track], intersections: list[Intersection], cfg: MatchConfig,
              graph: LaneGraph | None = None) -> tuple[list[Match], dict[str, int]]:
    """Match every track to every intersection it passes (all built from `graph`); tracks matched nowhere
    are counted by reason."""
    matches: list[Match] = []
    dropped: dict[str, int] = {}
    for track in tracks:
        reasons = []
        found = False
        for inter in intersections:
            result = match_track(track, inter, cfg, graph)
            if isinstance(result, Match):
                matches.append(result)
                found = True
            else:
                reasons.append(result)
        if not found:
            reason = max(reasons, key=lambda r: _DEPTH[r]) if reasons else NOT_AT_INTERSECTION
            count(dropped, reason)
    return matches, dropped
