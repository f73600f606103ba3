"""Map-matching a recorded track to an intersection: the exit it took, its entrance and its virtual lane.

The goal is the first exit goal line the track crosses in that exit's direction of travel, or, for a
track that ends inside the junction (a sensor view smaller than the junction, a recording's end), the
one goal whose virtual lanes its last frames still fit; the lane is the goal's virtual lane that the
track follows most closely (mean lateral offset and heading error over the junction); the kept frames
run from at most `max_upstream_m` before the junction entry to the first frame past the goal line (or
the track's last). A track that cannot be matched gets a drop reason instead. Given the
source's lane graph, each kept frame also gets the lane it lies on (`frame_lanes`): an entrance lane of
the junction (also on the unbranched segments just before it), a connector of the matched virtual
lane, or its exit lane; None elsewhere (further upstream, off the mapped lanes). The fast paths (pruned
projections, bounding boxes, distance bounds) give the plain measurements' results value for value.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import shapely

from intent.importers.tracks import Track, count
from netgen.geometry import wrap_angle
from netgen.intersection import Intersection, VirtualLane
from netgen.lanegraph import LaneGraph, lane_index_at, unbranched_upstream
from simgen.label import ENDS_ON_LANE_FRAMES, close_pairs, ends_on_lanes

# Drop reasons of map matching (manifest `dropped` keys), in the order a track is checked; those of a
# source's own tracks are in intent.importers.tracks.
OUTSIDE_MAP = "outside_map"
NOT_AT_INTERSECTION = "not_at_intersection"
NO_EXIT_CROSSED = "no_exit_crossed"
STARTS_INSIDE_JUNCTION = "starts_inside_junction"
NO_LANE_FITS = "no_lane_fits"
TOO_SHORT = "too_short"
# The same vehicle under a second track id (overlapping recordings), found after matching (drop_duplicates).
DUPLICATE_TRACK = "duplicate_track"
# How bad a failure is, for a track near several junctions: report the one it got furthest at.
_DEPTH = {NOT_AT_INTERSECTION: 0, NO_EXIT_CROSSED: 1, STARTS_INSIDE_JUNCTION: 2, NO_LANE_FITS: 3, TOO_SHORT: 4}
# The fast paths below decide what the plain measurements would, with bounds: segments per bounding
# circle of the projection's pruning, and the slack of every bound (relative to the coordinates'
# magnitude), far above float64 rounding and far below any map's scale.
_BLOCK = 8
_TOL_M = 1e-9
DECIDED_FRAMES = ENDS_ON_LANE_FRAMES  # a track ending inside the junction is labelled by the goal these last frames fit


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
    keep_started_inside: bool = True
    # A track that ends inside the junction, before any goal line, is kept where its goal is already
    # decided: its last frames end on virtual lanes of one goal only (simgen.label.ends_on_lanes, with
    # that rule's own bounds, as simgen validate applies it). It is labelled by that goal and one of
    # those lanes, its frames kept to its last (also one first seen inside: it validates the same way).
    keep_ended_inside: bool = True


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


@lru_cache(maxsize=64)
def _lane_box(inter: Intersection) -> tuple[np.ndarray, np.ndarray, float]:
    """Lower-left and upper-right corners of the virtual lanes' bounding box, and the slack of distances
    measured near them (_TOL_M relative to the coordinates)."""
    bounds = np.asarray(_lane_lines(inter).bounds, dtype=float)
    return bounds[:2], bounds[2:], _TOL_M * (1.0 + float(np.max(np.abs(bounds))))


def _box(xy_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lower-left and upper-right corners of a track's points (computed once per track)."""
    if not len(xy_m):
        return np.full(2, np.inf), np.full(2, -np.inf)
    return xy_m.min(axis=0), xy_m.max(axis=0)


def _passes(xy_m: np.ndarray, inter: Intersection, near_m: float, box: tuple[np.ndarray, np.ndarray]) -> bool:
    """Whether `_closest_approach_m(xy_m, inter) <= near_m`, measured only where the answer is close."""
    # Distances are decided with a margin far above their rounding (and far below any track's
    # noise); only a track within that margin of near_m takes the full measurement.
    lo, hi, margin = _lane_box(inter)
    if near_m + margin >= 50.0:  # _closest_approach_m looks no further out
        return _closest_approach_m(xy_m, inter) <= near_m
    lo, hi = lo - (near_m + margin), hi + (near_m + margin)
    if box[0][0] > hi[0] or box[0][1] > hi[1] or box[1][0] < lo[0] or box[1][1] < lo[1]:
        return False
    pts = xy_m[np.all((xy_m >= lo) & (xy_m <= hi), axis=1)]
    if not len(pts):
        return False
    lines = _lane_lines(inter)
    # A track that passes usually does so along many frames: a few of them settle it.
    if shapely.dwithin(lines, shapely.points(pts[::8]), near_m - margin).any():
        return True
    points = shapely.points(pts)
    if shapely.dwithin(lines, points, near_m - margin).any():
        return True
    if not shapely.dwithin(lines, points, near_m + margin).any():
        return False
    return _closest_approach_m(xy_m, inter) <= near_m


@lru_cache(maxsize=64)
def _goal_lines(inter: Intersection, margin_m: float) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """([G, 2, 2] goal lines prolonged by margin_m at both ends, [G, 2] exit directions, goal ids)."""
    lines, heads = [], []
    for g in inter.goals:
        a, b = g.line_xy_m
        u = (b - a) / max(np.linalg.norm(b - a), 1e-9)
        lines.append(np.stack([a - margin_m * u, b + margin_m * u]))
        heads.append(np.array([np.cos(g.heading_rad), np.sin(g.heading_rad)]))
    return np.array(lines).reshape(-1, 2, 2), np.array(heads).reshape(-1, 2), tuple(g.goal_id for g in inter.goals)


def _goal_crossing(xy_m: np.ndarray, inter: Intersection, margin_m: float,
                   box: tuple[np.ndarray, np.ndarray] | None = None) -> tuple[int, str] | None:
    """(step k: between frames k and k+1, goal id) of the first goal line crossed along its heading."""
    lines, heads, ids = _goal_lines(inter, margin_m)
    lo, hi = box or _box(xy_m)
    # A step can cross only a line whose box meets the track's (1 m spare is far beyond rounding).
    near = np.flatnonzero(np.all((lines.min(axis=1) <= hi + 1.0) & (lines.max(axis=1) >= lo - 1.0), axis=1))
    if not len(near) or len(xy_m) < 2:
        return None
    step = np.diff(xy_m, axis=0)  # [T-1, 2]
    # One matrix product per goal, as a [T-1, G] product can round a step's sign otherwise.
    along = np.stack([step @ heads[g] > 0 for g in near], axis=1)
    # netgen.geometry.segments_cross for all goals at once, with the same operations: orient(p, q, r)
    # = (q - p) x (r - p), and (r - p) = -(p - r) exactly.
    c0, c1, d0, d1 = lines[near, 0, 0], lines[near, 0, 1], lines[near, 1, 0], lines[near, 1, 1]
    e0, e1 = xy_m[:, 0, None] - c0, xy_m[:, 1, None] - c1  # [T, G'] p - c
    f0, f1 = xy_m[:-1, 0, None] - d0, xy_m[:-1, 1, None] - d1  # [T-1, G'] a - d
    s0, s1 = step[:, 0, None], step[:, 1, None]
    o1 = s1 * e0[:-1] - s0 * e1[:-1]  # orient(a, b, c)
    o2 = s1 * f0 - s0 * f1  # orient(a, b, d)
    o34 = (d0 - c0) * e1 - (d1 - c1) * e0  # orient(c, d, p) for every point p
    o3, o4 = o34[:-1], o34[1:]
    hits = (o1 * o2 <= 0) & (o3 * o4 <= 0) & ~((o1 == 0) & (o2 == 0)) & along  # [T-1, G']
    first = np.where(hits.any(axis=0), np.argmax(hits, axis=0), len(step))
    g = int(np.argmin(first))  # the earliest step; the first goal of the map where two share it
    return (int(first[g]), ids[near[g]]) if first[g] < len(step) else None


@dataclass(frozen=True, eq=False)
class _Lines:
    """netgen.geometry.project_to_polyline's per-segment arrays of L polylines, end to end ([M], one
    array per coordinate for fast gathers), and circles around each line's inner segments in runs of
    _BLOCK ([L, B], padded: `has`); built once per intersection."""

    ax: np.ndarray  # segment starts
    ay: np.ndarray
    sx: np.ndarray  # segment vectors
    sy: np.ndarray
    seg_len: np.ndarray
    seg_len_safe: np.ndarray
    seg_len_safe2: np.ndarray
    s0: np.ndarray  # arc length at each segment's start, along its own line
    head: np.ndarray  # [L] each line's first segment
    tail: np.ndarray  # [L] its last
    first: np.ndarray  # [L, B] first segment of each run
    stop: np.ndarray  # [L, B] one past its last
    cx: np.ndarray  # [L, B] circle centres
    cy: np.ndarray
    radius: np.ndarray  # [L, B], inf on padding
    has: np.ndarray  # [L, B] real runs
    tol_m: np.ndarray  # [L]
    finite: bool  # all coordinates finite (else nothing is pruned)

    @classmethod
    def of(cls, lines_xy_m: list[np.ndarray]) -> "_Lines":
        cols, runs, head, tol = [], [], [], []
        offset = 0
        for line in lines_xy_m:
            seg = np.diff(line, axis=0)
            seg_len = np.linalg.norm(seg, axis=1)
            seg_len_safe = np.where(seg_len > 0, seg_len, 1.0)
            cols.append((line[:-1, 0], line[:-1, 1], seg[:, 0], seg[:, 1], seg_len, seg_len_safe, seg_len_safe**2,
                         np.concatenate([[0.0], np.cumsum(seg_len)[:-1]])))
            tol.append(_TOL_M * (1.0 + float(np.max(np.abs(line)))))
            # The end segments (they extend to infinity) are always candidates; the inner ones by run.
            first = np.arange(1, len(seg) - 1, _BLOCK)
            stop = np.minimum(first + _BLOCK, len(seg) - 1)
            centre, radius = np.zeros((0, 2)), np.zeros(0)
            if len(first):  # a run's vertices: first..stop, the last shared with the next run
                ends = line[stop]
                body = line[first[0]:stop[-1]]
                at = first - first[0]
                lo = np.minimum(np.minimum.reduceat(body, at, axis=0), ends)
                hi = np.maximum(np.maximum.reduceat(body, at, axis=0), ends)
                centre = 0.5 * (lo + hi)
                dist = np.linalg.norm(body - np.repeat(centre, stop - first, axis=0), axis=1)
                radius = np.maximum(np.maximum.reduceat(dist, at), np.linalg.norm(ends - centre, axis=1)) + tol[-1]
            runs.append((first + offset, stop + offset, centre, radius))
            head.append(offset)
            offset += len(seg)
        n_runs = max(1, max(len(r[0]) for r in runs))
        table = np.zeros((5, len(runs), n_runs))
        table[3] = np.inf
        has = np.zeros((len(runs), n_runs), dtype=bool)
        for i, (first, stop, centre, radius) in enumerate(runs):
            b = len(first)
            table[:, i, :b] = first, stop, centre[:, 0], centre[:, 1], radius
            has[i, :b] = True
        head = np.array(head, dtype=np.int64)
        tail = head + np.array([len(c[0]) for c in cols]) - 1
        flat = [np.concatenate([c[k] for c in cols]) for k in range(8)]
        return cls(*flat, head, tail, table[0].astype(np.int64), table[1].astype(np.int64), table[2], table[3],
                   table[4], has, np.array(tol), bool(all(np.isfinite(line).all() for line in lines_xy_m)))

    def windows(self, xy_m: np.ndarray, sel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """[N, L'] start and stop of the inner segments of each line in `sel` that can hold a point's
        nearest segment (with the end segments); any other segment is further away by more than tol_m."""
        if not (self.finite and np.isfinite(xy_m).all()):  # no bounds hold: every segment is a candidate
            return np.broadcast_to(self.head[sel] + 1, (len(xy_m), len(sel))), np.broadcast_to(
                np.maximum(self.tail[sel], self.head[sel] + 1), (len(xy_m), len(sel)))
        dx, dy = xy_m[:, 0, None, None] - self.cx[sel], xy_m[:, 1, None, None] - self.cy[sel]
        dc = np.sqrt(dx * dx + dy * dy)  # [N, L', B] (np.hypot takes several times as long)
        # Each circle holds a vertex, so the line comes within min(dc + r) of the point; a run whose
        # circle lies further away than that cannot hold its nearest segment.
        radius = self.radius[sel]
        reach = np.min(dc + radius, axis=2)
        cand = (dc - radius <= (reach + self.tol_m[sel])[..., None]) & self.has[sel]
        lo, hi = np.argmax(cand, axis=2), cand.shape[2] - 1 - np.argmax(cand[..., ::-1], axis=2)
        line = np.arange(len(sel))
        start = self.first[sel][line, lo]
        return start, np.where(cand.any(axis=2), self.stop[sel][line, hi], start)


def _project(xy_m: np.ndarray, g: _Lines, sel: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """netgen.geometry.project_to_polyline (s, d, tangent heading) of (N, 2) points on each line in
    `sel`, [N, L'] each, value for value; evaluated on the candidate segments only (_Lines.windows)."""
    x = np.atleast_2d(np.asarray(xy_m, dtype=float)).reshape(-1, 2)
    n, n_lines = len(x), len(sel)
    if not n * n_lines:
        return np.zeros((3, n, n_lines))
    start, stop = g.windows(x, sel)
    # One run per point and line, end to end: its first segment, its window, its last segment.
    size = (stop - start).ravel() + 2
    ends = np.cumsum(size)
    begins = ends - size
    j = np.repeat(start.ravel() - 1 - begins, size) + np.arange(ends[-1])
    j[begins] = np.tile(g.head[sel], n)
    j[ends - 1] = np.tile(g.tail[sel], n)
    x0, x1 = np.repeat(np.repeat(x[:, 0], n_lines), size), np.repeat(np.repeat(x[:, 1], n_lines), size)
    ax, ay, sx, sy = np.take(g.ax, j), np.take(g.ay, j), np.take(g.sx, j), np.take(g.sy, j)
    # The float64 operations of project_to_polyline, so that every value comes out the same.
    t = ((x0 - ax) * sx + (x1 - ay) * sy) / np.take(g.seg_len_safe2, j)
    first, last = t[begins], t[ends - 1]
    np.minimum(np.maximum(t, 0.0, out=t), 1.0, out=t)
    # The first and last segments extend to infinity (a one-segment line both ways).
    several = np.tile(g.tail[sel] > g.head[sel], n)
    t[begins] = np.where(several, np.minimum(first, 1.0), first)
    t[ends - 1] = np.where(several, np.maximum(last, 0.0), last)
    foot0, foot1 = ax + t * sx, ay + t * sy
    dist2 = (x0 - foot0) ** 2 + (x1 - foot1) ** 2
    if not (g.finite and np.isfinite(x).all()):
        dist2[np.isnan(dist2)] = -np.inf  # argmin takes the first NaN
    # The first nearest of each run (runs ascend by segment, as argmin takes the lowest on a tie).
    hit = np.flatnonzero(dist2 == np.repeat(np.minimum.reduceat(dist2, begins), size))
    c = hit[np.searchsorted(hit, begins)]
    k, tk = j[c], t[c]
    s_m = np.take(g.s0, k) + tk * np.take(g.seg_len, k)
    safe = np.take(g.seg_len_safe, k)
    tan0, tan1 = np.take(g.sx, k) / safe, np.take(g.sy, k) / safe
    r0, r1 = x0[c] - foot0[c], x1[c] - foot1[c]
    shape = (n, n_lines)
    return (s_m.reshape(shape), (tan0 * r1 - tan1 * r0).reshape(shape), np.arctan2(tan1, tan0).reshape(shape))


@lru_cache(maxsize=64)
def _lane_segments(inter: Intersection) -> tuple[_Lines, dict[str, np.ndarray]]:
    """The virtual lanes' _Lines, and goal id -> the indices of its lanes (in inter.lanes order)."""
    lines = _Lines.of([np.asarray(v.centerline_xy_m, dtype=float) for v in inter.lanes])
    of_goal: dict[str, list[int]] = {}
    for i, v in enumerate(inter.lanes):
        of_goal.setdefault(v.goal_id, []).append(i)
    return lines, {g: np.array(ix, dtype=np.int64) for g, ix in of_goal.items()}


def _lane_fits(track: Track, end: int, inter: Intersection, goal_id: str
               ) -> list[tuple[float, float, VirtualLane, np.ndarray]]:
    """Per virtual lane of the goal (inter.lanes_of order): mean |d| and mean heading error inside the
    junction, and s over frames [0, end)."""
    lines, of_goal = _lane_segments(inter)
    sel = of_goal.get(goal_id, np.zeros(0, dtype=np.int64))
    if not len(sel):
        return []
    s, d, tangent = (np.ascontiguousarray(a.T) for a in _project(track.xy_m[:end], lines, sel))  # [L', N]
    lanes = [inter.lanes[i] for i in sel]
    entry, exit_ = np.array([[v.entry_s_m] for v in lanes]), np.array([[v.exit_s_m] for v in lanes])
    inside = (s >= entry) & (s <= exit_)
    lateral, heading_err = np.abs(d), np.abs(wrap_angle(track.heading_rad[:end] - tangent))
    out = []
    for col, lane in enumerate(lanes):
        mask = inside[col]
        if not mask.any():
            mid = np.abs(s[col] - 0.5 * (lane.entry_s_m + lane.exit_s_m))
            mask = mid == np.min(mid)
        # Means of the selected frames one lane at a time: a mean over a masked [L', N] array would
        # add in another order.
        out.append((float(np.mean(lateral[col][mask])), float(np.mean(heading_err[col][mask])), lane, s[col]))
    return out


def approach_names(graph: LaneGraph, inter: Intersection, upstream_m: float) -> dict[str, str]:
    """Each entrance lane of the junction, and each unbranched piece up to upstream_m before it -> that
    entrance lane (the part of frame_lanes that is the same for every track)."""
    name = {e: e for e in sorted({v.from_lane_id for v in inter.lanes})}
    for entrance in list(name):
        name.update({p: entrance for p in unbranched_upstream(graph, entrance, upstream_m) if p not in name})
    return name


def frame_lanes(graph: LaneGraph, inter: Intersection, lane: VirtualLane, xy_m: np.ndarray, upstream_m: float,
                approach: dict[str, str] | None = None) -> np.ndarray:
    """(T,) object: the lane under each frame of a track matched to `lane`; None where none of them.
    `approach`: approach_names(graph, inter, upstream_m), where the caller keeps it."""
    # A vehicle may change lanes on the approach, so every entrance lane is a candidate, and so are the
    # unbranched pieces before it (AV2 cuts lanes into short segments): they are the same lane of
    # the driver's, leading to the same exits. Inside the junction only the connectors it was matched
    # to are candidates, as overlapping connectors would be a guess.
    name = dict(approach_names(graph, inter, upstream_m) if approach is None else approach)
    name.update({p: p for p in (*lane.via_ids, lane.to_lane_id)})
    pieces = list(name)
    return np.array([*(name[p] for p in pieces), None], dtype=object)[lane_index_at(graph, xy_m, pieces)]


def match_track(track: Track, inter: Intersection, cfg: MatchConfig, graph: LaneGraph | None = None,
                approach: dict[str, str] | None = None, box: tuple[np.ndarray, np.ndarray] | None = None) -> Match | str:
    """Match one track to one intersection, or say why it cannot be (a drop reason); `graph` (the map the
    intersection was built from) gives each frame its lane, else every frame's lane is None. A caller may
    keep `approach` (approach_names(graph, inter, cfg.max_upstream_m)) and `box` (_box(track.xy_m))."""
    box = box or _box(track.xy_m)
    if not _passes(track.xy_m, inter, cfg.near_m, box):
        return NOT_AT_INTERSECTION
    crossing = _goal_crossing(track.xy_m, inter, cfg.goal_line_margin_m, box)
    if crossing is not None:
        k_exit, goal_id = crossing
        end = k_exit + 2  # keep the first frame past the goal line
        ended_on = None
    else:
        decided = _decided(track, inter) if cfg.keep_ended_inside else None
        if decided is None:
            return NO_EXIT_CROSSED
        goal_id, ended_on = decided
        end = len(track.timestamp_s)
    fits = [(lateral + 2.0 * heading_err, lateral, heading_err, lane, s)
            for lateral, heading_err, lane, s in _lane_fits(track, end, inter, goal_id)
            if ended_on is None or lane.lane_id in ended_on]  # its label must be a lane it ends on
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
    source = frame_lanes(graph, inter, lane, kept.xy_m, cfg.max_upstream_m, approach) if graph is not None else \
        np.full(len(kept.xy_m), None, dtype=object)
    return Match(track=kept, intersection_id=inter.intersection_id, goal_id=goal_id, lane_id=lane.lane_id,
                 entrance_id=lane.entrance_id, dist_to_entry_m=dist_to_entry[cut], time_to_entry_s=t_entry - t[cut],
                 lateral_error_m=lateral, source_lane_ids=source)


def decided_goal(track: Track, inter: Intersection) -> str | None:
    """The goal of a track that crosses no goal line, where it ends inside the junction on virtual lanes
    of exactly one goal (simgen.label.ends_on_lanes); else None."""
    decided = _decided(track, inter)
    return decided[0] if decided else None


def _decided(track: Track, inter: Intersection) -> tuple[str, set[str]] | None:
    """(goal id, ids of the lanes the track ends on) where those lanes lead to one goal; else None."""
    on = ends_on_lanes(track.xy_m, track.heading_rad, list(inter.lanes))
    lanes = [inter.lanes[i] for i in np.flatnonzero(on)]
    goals = {v.goal_id for v in lanes}
    return (goals.pop(), {v.lane_id for v in lanes}) if len(goals) == 1 else None


def drop_duplicates(matches: list[Match]) -> tuple[list[Match], int]:
    """The matches less each one that another of its intersection, kept, comes within
    simgen.label.COLLISION_DISTANCE_M of at some instant (one vehicle under two ids: simgen validate's
    collision check); the longer track is kept (then the lower id). Returns (kept in input order, dropped)."""
    by_inter: dict[str, list[int]] = {}
    for k, m in enumerate(matches):
        by_inter.setdefault(m.intersection_id, []).append(k)
    gone: set[int] = set()
    for ix in by_inter.values():
        frames = [len(matches[k].track.timestamp_s) for k in ix]
        owner = np.repeat(np.arange(len(ix)), frames)
        t = np.concatenate([matches[k].track.timestamp_s for k in ix])
        xy = np.concatenate([matches[k].track.xy_m for k in ix]).reshape(-1, 2)
        pairs = close_pairs(t, xy[:, 0], xy[:, 1], owner)
        near: dict[int, set[int]] = {}
        for i, j in owner[pairs].reshape(-1, 2).tolist():
            near.setdefault(i, set()).add(j)
            near.setdefault(j, set()).add(i)
        kept: set[int] = set()
        for i in sorted(near, key=lambda i: (-frames[i], matches[ix[i]].track.track_id)):
            if near[i] & kept:
                gone.add(ix[i])
            else:
                kept.add(i)
    return [m for k, m in enumerate(matches) if k not in gone], len(gone)


def match_all(tracks: list[Track], intersections: list[Intersection], cfg: MatchConfig,
              graph: LaneGraph | None = None) -> tuple[list[Match], dict[str, int]]:
    """Match every track to every intersection it passes (all built from `graph`); tracks matched nowhere
    are counted by reason."""
    matches: list[Match] = []
    dropped: dict[str, int] = {}
    approach: dict[int, dict[str, str]] = {}  # per intersection, once per call rather than per match
    for track in tracks:
        reasons = []
        found = False
        box = _box(track.xy_m)
        for k, inter in enumerate(intersections):
            if graph is not None and k not in approach:
                approach[k] = approach_names(graph, inter, cfg.max_upstream_m)
            result = match_track(track, inter, cfg, graph, approach.get(k), box)
            if isinstance(result, Match):
                matches.append(result)
                found = True
            else:
                reasons.append(result)
        if not found:
            reason = max(reasons, key=lambda r: _DEPTH[r]) if reasons else NOT_AT_INTERSECTION
            count(dropped, reason)
    return matches, dropped
