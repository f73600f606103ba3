"""Map-centric interaction features (paper Sec. III-D), the same code for simulated and real data.

For one trajectory of T frames at an intersection with L virtual lanes and G exit goals:

- lane features `l_i^t` [T, L, 7]: s (arc length relative to the lane's goal-line crossing, so the
  lane frame and the goal frame share the origin O of the paper's Fig. 4), signed d (left > 0),
  sin/cos of the heading relative to the lane tangent, and the per-second changes of s, d and the
  relative heading;
- goal features `g_j^t` [T, G, 9]: (x, y) in the goal frame (origin at the goal line's midpoint,
  x along the exit's travel direction), sin/cos of the heading relative to the exit direction,
  distance to the goal origin, and the per-second changes of x, y, relative heading and distance.

With `FeatureConfig.lane_entry_s` the lane features gain an 8th, `s_entry_m`: s from the lane's
entry line (negative before the junction). Lanes from one source lane share the upstream but not
the connector's length, so without it a lane's s alone does not tell how far the entry is.

With `FeatureConfig.reachability` (the default) the goal features gain two, 1 or 0
(netgen.reachability): whether the lane the vehicle is on leads to that exit, and whether it can
after the lane changes the distance left to the entry allows. From the position, the heading and the
map alone, per frame; an input the model learns to weigh, not a mask: real drivers do change lanes
late. Without them (checkpoints trained before them, `reachability = false`) there are nine.

Changes are taken over one *model step* of `lag` frames (or `FeatureConfig.rate_span_steps` of
them) and divided by the elapsed time from the timestamps, so 10 Hz and 25 Hz data give the same
values (the GRU then steps every `lag` frames, see `model_lag`). The first frames of a trajectory,
which have no frame that far back, get change 0 (causal: a frame never sees the future).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from netgen.config import config_field
from netgen.geometry import wrap_angle
from netgen.intersection import Intersection
from netgen.reachability import ReachabilityMap, reachable_from_projection
from netgen.config import Range, check_fields

FEATURE_SET_VERSION = 1
LANE_FEATURES = ("s_m", "d_m", "sin_rel_heading", "cos_rel_heading", "ds_mps", "dd_mps", "drel_heading_radps")
LANE_ENTRY_FEATURE = "s_entry_m"
GOAL_FEATURES = ("x_m", "y_m", "sin_rel_heading", "cos_rel_heading", "dist_m",
                 "dx_mps", "dy_mps", "drel_heading_radps", "ddist_mps")
GOAL_REACH_FEATURES = ("reach_on_lane", "reach_by_lane_change")
_CHUNK_FRAMES = 1024  # bounds the [T, L, S] projection temporaries to a few tens of MB
# Segments whose squared distance to a point is within this of the smallest are tied: the earliest wins.
TIE_REL, TIE_ABS_M2 = 1e-9, 1e-12


@dataclass(frozen=True)
class FeatureConfig:
    """How features are computed; saved in every checkpoint (a mismatch is refused at load)."""

    model_rate_hz: float = config_field(5.0, "the GRU's step rate [Hz]: 25 Hz data steps every 5 frames, 10 Hz every 2")
    # Changes are taken over this many model steps: white position noise of sigma gives rates of
    # about sigma * sqrt(2) / span, so a longer span averages tracker noise out (the paper: 1).
    rate_span_steps: int = config_field(1, "model steps the change features are taken over", experimental=True)
    lane_entry_s: bool = config_field(False, "add s from the lane's entry line as an 8th lane feature",
                                      experimental=True)
    reachability: bool = config_field(True, "two goal features: whether the vehicle's lane, and the lane changes "
                                      "the distance left allows, lead to each exit (netgen.reachability)")

    def __post_init__(self) -> None:
        check_fields(self, {"model_rate_hz": Range(0.5, 100.0),  # below, a step spans 2 s and more: few in a track
                            "rate_span_steps": Range(1, 100, integer=True)})


def lane_feature_names(config: FeatureConfig) -> tuple[str, ...]:
    """The lane feature columns a configuration computes, in order."""
    return LANE_FEATURES + ((LANE_ENTRY_FEATURE,) if config.lane_entry_s else ())


def goal_feature_names(config: FeatureConfig) -> tuple[str, ...]:
    """The goal feature columns a configuration computes, in order."""
    return GOAL_FEATURES + (GOAL_REACH_FEATURES if config.reachability else ())


def model_lag(step_length_s: float, config: FeatureConfig) -> int:
    """Frames per model step for data recorded every `step_length_s` seconds (at least 1)."""
    return max(1, int(round(1.0 / (step_length_s * config.model_rate_hz))))


@dataclass(frozen=True, eq=False)
class Segments:
    """The segments of L padded polylines with what every projection onto them reuses ([M = L*S] arrays)."""

    n_lines: int
    n_seg: int
    ref: np.ndarray  # [2] centre coordinates: map frames can be UTM (1e6 m)
    n_real: np.ndarray  # [L] real segments of each line (padding only at the end)
    # float32 copies and sums of the segment-choosing products, [M]: a segment starts (about ref),
    # seg its vector, lo..hi the clip range of the projection parameter (each line's ends extend to
    # infinity); len2_safe is 1 where a segment has length 0, a_sq inf on padding (its distance is inf)
    two_a32: np.ndarray  # [M, 2] 2 a: the doubled product 2 x . a is exact
    seg32: np.ndarray  # [M, 2]
    a_dot_seg32: np.ndarray
    a_sq32: np.ndarray
    len2_safe32: np.ndarray
    len2_32: np.ndarray
    lo32: np.ndarray
    hi32: np.ndarray
    # [M, 9] in float64, what the refinement of the chosen segment reads: a, seg, len2_safe, lo, hi,
    # the arc length at the segment's start, len2
    pack64: np.ndarray

    @classmethod
    def of(cls, lines_xy_m: np.ndarray, seg_valid: np.ndarray) -> "Segments":
        n_lines, n_seg = seg_valid.shape
        ref = lines_xy_m[:, 0].mean(axis=0)
        a = (lines_xy_m[:, :-1] - ref).reshape(-1, 2)
        seg = np.diff(lines_xy_m, axis=1).reshape(-1, 2)
        seg_len2 = np.sum(seg**2, axis=1)
        seg_len2_safe = np.where(seg_len2 > 0, seg_len2, 1.0)
        lo = np.zeros((n_lines, n_seg))
        hi = np.ones((n_lines, n_seg))
        lo[:, 0] = -np.inf
        hi[np.arange(n_lines), seg_valid.sum(axis=1) - 1] = np.inf
        lo, hi = lo.reshape(-1), hi.reshape(-1)
        seg_len = np.sqrt(seg_len2)
        s0 = np.concatenate([np.zeros((n_lines, 1)), np.cumsum(seg_len.reshape(n_lines, n_seg), axis=1)[:, :-1]],
                            axis=1).reshape(-1)
        a32, seg32 = a.astype(np.float32), seg.astype(np.float32)
        return cls(n_lines, n_seg, ref, seg_valid.sum(axis=1), 2 * a32, seg32, np.sum(a32 * seg32, axis=1),
                   np.where(seg_valid.reshape(-1), np.sum(a32**2, axis=1), np.float32(np.inf)),
                   seg_len2_safe.astype(np.float32), seg_len2.astype(np.float32), lo.astype(np.float32),
                   hi.astype(np.float32), np.column_stack([a, seg, seg_len2_safe, lo, hi, s0, seg_len2]))


def project_to_polylines(xy_m: np.ndarray, lines_xy_m: np.ndarray, seg_valid: np.ndarray
                         ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frenet (s, d, tangent heading) of (T, 2) points on L padded polylines (L, P, 2) at once.

    `seg_valid` (L, P-1) marks real segments (padding only at the end). Like
    netgen.geometry.project_to_polyline, each line's first and last real segments extend to
    infinity. Returns three (T, L) arrays.
    """
    return project_to_segments(xy_m, Segments.of(lines_xy_m, seg_valid))


def project_to_segments(xy_m: np.ndarray, g: Segments) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """project_to_polylines with the polylines' segment arrays computed once (Segments.of)."""
    x = xy_m - g.ref  # [T, 2]
    # Choosing the segment: |x - a - t*seg|^2 expanded into float32 matrix products over all
    # [T, M] pairs (no [T, L, S, 2] temporaries); the chosen segment is then redone in float64.
    # In place where it keeps the values: a stream projects a few points at a time, and then these
    # passes over the [T, M] arrays are most of its feature work. np.clip with array bounds takes
    # several times as long as maximum and minimum.
    x32 = x.astype(np.float32)
    x_seg = x32 @ g.seg32.T
    x_seg -= g.a_dot_seg32  # [T, M] = (x - a) . seg
    t = x_seg / g.len2_safe32
    np.minimum(np.maximum(t, g.lo32, out=t), g.hi32, out=t)
    dist2 = x32 @ g.two_a32.T  # 2 x . a, exactly twice x . a
    np.subtract(np.sum(x32**2, axis=1)[:, None], dist2, out=dist2)
    dist2 += g.a_sq32  # [T, M] |x - a|^2, inf on padding
    x_seg *= 2.0
    w = t * g.len2_32
    w -= x_seg
    w *= t
    dist2 += w  # + t (t |seg|^2 - 2 (x - a) . seg)
    k = np.argmin(dist2.reshape(len(x), g.n_lines, g.n_seg), axis=2)  # [T, L]
    # float32 can only confuse near-tied neighbours: pick among k-1, k, k+1 again in float64
    cand = np.minimum(np.maximum(k[..., None] + np.array([-1, 0, 1]), 0), (g.n_real - 1)[None, :, None])  # [T, L, 3]
    p = g.pack64[np.arange(g.n_lines)[None, :, None] * g.n_seg + cand]  # [T, L, 3, 9] (Segments.pack64)
    a, seg = p[..., 0:2], p[..., 2:4]
    rel_c = x[:, None, None, :] - a  # [T, L, 3, 2]
    t_c = np.minimum(np.maximum(np.sum(rel_c * seg, axis=3) / p[..., 4], p[..., 5]), p[..., 6])
    dist2_c = np.sum((rel_c - t_c[..., None] * seg) ** 2, axis=3)  # [T, L, 3]
    # Off the convex side of a vertex both its segments have the vertex as foot: a tie that rounding
    # would break either way (d and the tangent differ). The earlier segment wins (docs/onnx.md).
    best = np.argmax(dist2_c <= dist2_c.min(axis=2, keepdims=True) * (1.0 + TIE_REL) + TIE_ABS_M2, axis=2)  # [T, L]
    rows, lines = np.arange(len(x))[:, None], np.arange(g.n_lines)[None, :]
    q, tk = p[rows, lines, best], t_c[rows, lines, best]  # [T, L, 9] the chosen segment, [T, L]
    s_m = q[..., 7] + tk * np.sqrt(q[..., 8])
    tangent = q[..., 2:4] / np.sqrt(q[..., 4])[..., None]  # [T, L, 2]
    r = x[:, None, :] - q[..., 0:2] - tk[..., None] * q[..., 2:4]
    d_m = tangent[..., 0] * r[..., 1] - tangent[..., 1] * r[..., 0]
    return s_m, d_m, np.arctan2(tangent[..., 1], tangent[..., 0])


# The spatial index of the centerlines (LaneIndex): each lane's real segments in runs of INDEX_RUN_SEGMENTS,
# every run bounded by the capsule around its chord; a query evaluates the INDEX_RUNS runs nearest by that
# bound and certifies that no other run can hold a nearer segment (else that lane is searched whole).
INDEX_RUN_SEGMENTS = 16
INDEX_RUNS = 2


@dataclass(frozen=True, eq=False)
class LaneIndex:
    """The segments of Segments grouped per lane into C runs: chord capsules for the bound, and the runs'
    segments padded to S each ([L, C, S] arrays) for the exact pass. A lane's first and last segments,
    which extend to infinity, are runs of their own whose chord is that ray."""

    chord_a: np.ndarray  # [L, C, 2] chord start (about Segments.ref)
    chord_seg: np.ndarray  # [L, C, 2]
    chord_len2_safe: np.ndarray  # [L, C]
    chord_lo: np.ndarray  # [L, C] clip range of the chord parameter (rays: -inf or inf)
    chord_hi: np.ndarray
    lb_slack_m: np.ndarray  # [L, C] the farthest vertex of the run from its chord; -inf on padding runs
    ub_slack_m: np.ndarray  # [L, C] the same; inf on padding runs
    run_seg: np.ndarray  # [L, C, S] index of each segment in its lane; padded with the run's first
    run_valid: np.ndarray  # [L, C, S] real entries
    run_cols: tuple[np.ndarray, ...]  # 7 [L, C, S] arrays: Segments.pack64 columns 0..6 of each entry

    @classmethod
    def of(cls, g: Segments, run_segments: int = INDEX_RUN_SEGMENTS) -> "LaneIndex":
        pack = g.pack64.reshape(g.n_lines, g.n_seg, 9)
        runs_per_lane = []
        for n in g.n_real:
            inner = list(range(1, n - 1))
            runs_per_lane.append([[0]] + [inner[i:i + run_segments] for i in range(0, len(inner), run_segments)]
                                 + ([[n - 1]] if n > 1 else []))
        c_max = max(len(r) for r in runs_per_lane)
        shape = (g.n_lines, c_max)
        chord_a, chord_seg = np.zeros(shape + (2,)), np.zeros(shape + (2,))
        chord_lo, chord_hi = np.zeros(shape), np.ones(shape)
        slack = np.full(shape, np.nan)
        run_seg = np.zeros(shape + (run_segments,), dtype=np.int64)
        run_valid = np.zeros(shape + (run_segments,), dtype=bool)
        for lane, runs in enumerate(runs_per_lane):
            p = pack[lane]
            for c, segs in enumerate(runs):
                first, last = segs[0], segs[-1]
                a, b = p[first, 0:2], p[last, 0:2] + p[last, 2:4]
                chord_a[lane, c], chord_seg[lane, c] = a, b - a
                chord_lo[lane, c], chord_hi[lane, c] = (p[first, 5], p[first, 6]) if len(segs) == 1 else (0.0, 1.0)
                vertices = np.concatenate([p[segs, 0:2], b[None]])
                slack[lane, c] = 0.0 if len(segs) == 1 else np.max(_point_segment_m(vertices, a, b - a))
                run_seg[lane, c, :len(segs)], run_seg[lane, c, len(segs):] = segs, first
                run_valid[lane, c, :len(segs)] = True
        len2 = np.sum(chord_seg**2, axis=2)
        real = ~np.isnan(slack)
        return cls(chord_a, chord_seg, np.where(len2 > 0, len2, 1.0), chord_lo, chord_hi,
                   np.where(real, slack, -np.inf), np.where(real, slack, np.inf), run_seg, run_valid,
                   tuple(np.ascontiguousarray(pack[np.arange(g.n_lines)[:, None, None], run_seg, col])
                         for col in range(7)))


def _point_segment_m(xy: np.ndarray, a: np.ndarray, seg: np.ndarray) -> np.ndarray:
    """[N] distance of N points to the segment from a along seg."""
    len2 = float(seg @ seg)
    t = np.clip((xy - a) @ seg / len2, 0.0, 1.0) if len2 > 0 else np.zeros(len(xy))
    return np.linalg.norm(xy - a - t[:, None] * seg, axis=1)


def project_indexed(xy_m: np.ndarray, g: Segments, index: LaneIndex, wanted: np.ndarray | None = None
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """project_to_segments through the spatial index: the same segments and values, three [T, L] arrays,
    for the (point, lane) pairs `wanted` marks ([T, L] bool; None: all), NaN elsewhere."""
    out = [np.full((len(xy_m), g.n_lines), np.nan) for _ in range(3)]
    if wanted is None:
        groups = [(np.arange(len(xy_m)), np.arange(g.n_lines))]
    else:  # points that want the same lanes go together (a stream's vehicles at one entrance)
        sets, which = np.unique(wanted, axis=0, return_inverse=True)
        groups = [(np.flatnonzero(which.reshape(-1) == k), np.flatnonzero(row)) for k, row in enumerate(sets)]
    for rows, lanes in groups:
        if len(rows) and len(lanes):
            values = _project_group(xy_m[rows] - g.ref, lanes, g, index)
            for o, v in zip(out, values):
                o[rows[:, None], lanes] = v
    return out[0], out[1], out[2]


def _project_group(x: np.ndarray, lanes: np.ndarray, g: Segments, index: LaneIndex
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """[T, U] s, d, tangent heading of T points (about g.ref) on the U lanes `lanes`."""
    n_t, u, n_runs = len(x), len(lanes), index.chord_a.shape[1]
    # The bound: the distance to every run's chord, as matrix products (float64: the expansion loses at most
    # about 1e-16 of |x|^2 + |a|^2, which err2 covers)
    ca, cs = index.chord_a[lanes].reshape(-1, 2), index.chord_seg[lanes].reshape(-1, 2)  # [U*C, 2]
    x_seg = x @ cs.T - np.sum(ca * cs, axis=1)  # [T, U*C] (x - a) . seg
    t = np.minimum(np.maximum(x_seg / index.chord_len2_safe[lanes].reshape(-1), index.chord_lo[lanes].reshape(-1)),
                   index.chord_hi[lanes].reshape(-1))
    x_sq, a_sq = np.sum(x**2, axis=1)[:, None], np.sum(ca**2, axis=1)
    dist2 = x_sq - 2.0 * (x @ ca.T) + a_sq + t * (t * np.sum(cs**2, axis=1) - 2.0 * x_seg)
    err2 = 1e-12 * (x_sq + a_sq + 1.0)
    lower = (np.sqrt(np.maximum(dist2 - err2, 0.0)).reshape(n_t * u, n_runs)
             - np.broadcast_to(index.lb_slack_m[lanes], (n_t, u, n_runs)).reshape(n_t * u, n_runs))  # [P, C]
    upper = np.min((np.sqrt(dist2 + err2).reshape(n_t, u, n_runs) + index.ub_slack_m[lanes]).reshape(n_t * u, n_runs),
                   axis=1)  # [P] no point of the lane is farther; P = T * U pairs
    rows, pair_lanes = np.repeat(np.arange(n_t), u), np.tile(lanes, n_t)
    k = min(INDEX_RUNS, n_runs)
    if k < n_runs:
        part = np.argpartition(lower, k, axis=1)
        runs = np.sort(part[:, :k], axis=1)  # [P, K] in lane order: ties go to the earlier segment
        certain = np.take_along_axis(lower, part[:, k:k + 1], axis=1)[:, 0] > upper
    else:
        runs, certain = np.broadcast_to(np.arange(n_runs), (n_t * u, n_runs)), np.ones(n_t * u, dtype=bool)
    xp = x[rows]
    s_m, d_m, heading = _refine_runs(xp, pair_lanes, runs, g, index)
    if not certain.all():  # more runs than K may hold the nearest segment: every run the bound leaves
        bad = np.flatnonzero(~certain)
        m = int(np.max(np.sum(lower[bad] <= upper[bad, None], axis=1)))
        runs = np.sort(np.argsort(lower[bad], axis=1)[:, :m], axis=1)
        s_m[bad], d_m[bad], heading[bad] = _refine_runs(xp[bad], pair_lanes[bad], runs, g, index)
    return s_m.reshape(n_t, u), d_m.reshape(n_t, u), heading.reshape(n_t, u)


def _refine_runs(xp: np.ndarray, lanes: np.ndarray, runs: np.ndarray, g: Segments, index: LaneIndex
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """[P] s, d, tangent heading on the nearest segment among `runs` [P, K] of each pair's lane, in the
    float64 arithmetic and tie rule of project_to_segments (column by column: the same values)."""
    n = len(xp)
    ax, ay, sx, sy, len2, lo, hi = (c[lanes[:, None], runs].reshape(n, -1) for c in index.run_cols)  # [P, K*S]
    rx, ry = xp[:, 0:1] - ax, xp[:, 1:2] - ay
    t_c = np.minimum(np.maximum((rx * sx + ry * sy) / len2, lo), hi)
    ex, ey = rx - t_c * sx, ry - t_c * sy
    dist2_c = ex**2 + ey**2
    dist2_c[~index.run_valid[lanes[:, None], runs].reshape(n, -1)] = np.inf
    best = np.argmax(dist2_c <= dist2_c.min(axis=1, keepdims=True) * (1.0 + TIE_REL) + TIE_ABS_M2, axis=1)  # [P]
    pick = np.arange(n)
    seg_id = index.run_seg[lanes[:, None], runs].reshape(n, -1)[pick, best]
    q, tk = g.pack64[lanes * g.n_seg + seg_id], t_c[pick, best]  # [P, 9], [P]
    s_m = q[..., 7] + tk * np.sqrt(q[..., 8])
    tangent = q[..., 2:4] / np.sqrt(q[..., 4])[..., None]  # [P, 2]
    r = xp - q[..., 0:2] - tk[..., None] * q[..., 2:4]
    d_m = tangent[..., 0] * r[..., 1] - tangent[..., 1] * r[..., 0]
    return s_m, d_m, np.arctan2(tangent[..., 1], tangent[..., 0])

@dataclass(frozen=True, eq=False)
class JunctionArrays:
    """An intersection's geometry as the feature code reads it, computed once per junction."""

    lines_xy_m: np.ndarray  # [L, P, 2] virtual lane centerlines, padded with zero-length segments
    seg_valid: np.ndarray  # [L, P-1] real segments
    exit_s_m: np.ndarray  # [L] arc length of each lane's goal-line crossing
    connector_m: np.ndarray  # [L] each connector's length, entry line to goal line
    goal_origin_xy_m: np.ndarray  # [G, 2]
    goal_heading_rad: np.ndarray  # [G]
    segments: Segments  # the centerlines' segments, for project_to_segments

    @classmethod
    def of(cls, intersection: Intersection) -> "JunctionArrays":
        lines = [v.centerline_xy_m for v in intersection.lanes]
        p = max(len(x) for x in lines)
        out = np.zeros((len(lines), p, 2))
        seg_valid = np.zeros((len(lines), p - 1), dtype=bool)
        for i, x in enumerate(lines):
            out[i, :len(x)] = x
            out[i, len(x):] = x[-1]  # zero-length padding segments, masked out by seg_valid
            seg_valid[i, :len(x) - 1] = True
        return cls(out, seg_valid, np.array([v.exit_s_m for v in intersection.lanes]),
                   np.array([v.connector_m for v in intersection.lanes]),
                   np.stack([g.origin_xy_m for g in intersection.goals]),
                   np.array([g.heading_rad for g in intersection.goals]), Segments.of(out, seg_valid))


# The per-frame quantities whose per-second changes complete the features; which of them are angles.
LANE_STATE = ("s_m", "d_m", "rel_heading_rad")
GOAL_STATE = ("x_m", "y_m", "rel_heading_rad", "dist_m")
LANE_STATE_ANGLES = np.array([False, False, True])
GOAL_STATE_ANGLES = np.array([False, False, True, False])


def project_to_lanes(j: JunctionArrays, xy_m: np.ndarray, chunk_frames: int = _CHUNK_FRAMES
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frenet (s along the centerline, d, tangent heading) of T points on every virtual lane; three [T, L].

    The points go `chunk_frames` at a time (the same values for any chunk size)."""
    parts = [project_to_segments(xy_m[i:i + chunk_frames], j.segments)
             for i in range(0, max(len(xy_m), 1), chunk_frames)]
    return parts[0] if len(parts) == 1 else tuple(np.concatenate([p[k] for p in parts]) for k in range(3))


def lane_state(j: JunctionArrays, xy_m: np.ndarray, heading_rad: np.ndarray,
               projected: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """[T, L, 3] (LANE_STATE) of T points on every virtual lane: Frenet s from the goal line, d, heading to the lane.

    `projected`: project_to_lanes(j, xy_m), where the caller has it already."""
    s_m, d_m, tangent = project_to_lanes(j, xy_m) if projected is None else projected
    # Filled in place rather than stacked here and in the functions below: a stream calls them for a
    # few points, where np.stack's own overhead is most of the cost.
    out = np.empty(s_m.shape + (len(LANE_STATE),))
    out[..., 0], out[..., 1] = s_m - j.exit_s_m[None], d_m
    out[..., 2] = wrap_angle(heading_rad[:, None] - tangent)
    return out


def goal_state(j: JunctionArrays, xy_m: np.ndarray, heading_rad: np.ndarray) -> np.ndarray:
    """[T, G, 4] (GOAL_STATE) of T points in every goal frame."""
    cos_g, sin_g = np.cos(j.goal_heading_rad), np.sin(j.goal_heading_rad)
    rel_xy = xy_m[:, None, :] - j.goal_origin_xy_m[None]  # [T, G, 2]
    x_m = rel_xy[..., 0] * cos_g + rel_xy[..., 1] * sin_g  # [T, G]
    y_m = -rel_xy[..., 0] * sin_g + rel_xy[..., 1] * cos_g
    out = np.empty(x_m.shape + (len(GOAL_STATE),))
    out[..., 0], out[..., 1] = x_m, y_m
    out[..., 2] = wrap_angle(heading_rad[:, None] - j.goal_heading_rad[None])
    out[..., 3] = np.hypot(x_m, y_m)
    return out


def state_change_per_s(now: np.ndarray, before: np.ndarray, dt_s, angles: np.ndarray) -> np.ndarray:
    """(now - before) / dt over the last axis' quantities, angles wrapped; `dt_s` broadcasts over the first axes."""
    dv = now - before
    dv[..., angles] = wrap_angle(dv[..., angles])
    return dv / dt_s


def lane_vectors(state: np.ndarray, change: np.ndarray, connector_m: np.ndarray | None = None) -> np.ndarray:
    """[..., L, 7] LANE_FEATURES from LANE_STATE and its per-second change; [..., L, 8] with s_entry_m
    where the lanes' `connector_m` [L] is given."""
    n = len(LANE_FEATURES) + (connector_m is not None)
    out = np.empty(state.shape[:-1] + (n,), dtype=np.result_type(state, change))
    out[..., 0:2] = state[..., 0:2]
    out[..., 2], out[..., 3] = np.sin(state[..., 2]), np.cos(state[..., 2])
    out[..., 4:7] = change
    if connector_m is not None:
        out[..., 7] = state[..., 0] + connector_m  # s from the goal line plus the connector: s from the entry
    return out


def goal_vectors(state: np.ndarray, change: np.ndarray, reach: np.ndarray | None = None) -> np.ndarray:
    """[..., G, 9] GOAL_FEATURES from GOAL_STATE and its per-second change; [..., G, 11] with the
    reachability features where `reach` [..., G, 2] (goal_reach) is given."""
    n = len(GOAL_FEATURES) + (0 if reach is None else len(GOAL_REACH_FEATURES))
    out = np.empty(state.shape[:-1] + (n,), dtype=np.result_type(state, change))
    out[..., 0:2] = state[..., 0:2]
    out[..., 2], out[..., 3], out[..., 4] = np.sin(state[..., 2]), np.cos(state[..., 2]), state[..., 3]
    out[..., 5:9] = change
    if reach is not None:
        out[..., 9:11] = reach
    return out


def goal_reach(rm: ReachabilityMap, projected: tuple[np.ndarray, np.ndarray, np.ndarray],
               heading_rad: np.ndarray) -> np.ndarray:
    """[T, G, 2] GOAL_REACH_FEATURES (1.0 or 0.0) of T frames from their projection on every lane (project_to_lanes)."""
    on_lane, by_change = reachable_from_projection(rm, *projected, heading_rad)
    out = np.empty(on_lane.shape + (2,))  # filled, not stacked: a stream calls it for a few points
    out[..., 0], out[..., 1] = on_lane, by_change
    return out


def _changes_per_s(values: np.ndarray, timestamp_s: np.ndarray, lag: int, traj_key: np.ndarray,
                   angles: np.ndarray) -> np.ndarray:
    """[T, K, Q] changes of a state over `lag` frames; 0 where frame t-lag is in another trajectory."""
    out = np.zeros_like(values)
    if len(values) > lag:
        same = traj_key[lag:] == traj_key[:-lag]
        dt = np.where(same, timestamp_s[lag:] - timestamp_s[:-lag], 1.0)[:, None, None]
        change = state_change_per_s(values[lag:], values[:-lag], dt, angles)
        out[lag:] = np.where(same[:, None, None], change, 0.0)
    return out


def _trajectory_key(n: int, trajectory_start: np.ndarray | None) -> np.ndarray:
    """(T,) index of the trajectory each frame belongs to (frames of several trajectories may be stacked)."""
    if trajectory_start is None:
        return np.zeros(n, dtype=np.int64)
    key = np.zeros(n, dtype=np.int64)
    key[np.asarray(trajectory_start)[1:-1]] = 1
    return np.cumsum(key)


def trajectory_features(intersection: Intersection, xy_m: np.ndarray, heading_rad: np.ndarray,
                        timestamp_s: np.ndarray, lag: int, trajectory_start: np.ndarray | None = None, *,
                        entry_s: bool = False, reachability: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(lane_features, goal_features) of one trajectory (or stacked ones) from one projection on the lanes."""
    j = JunctionArrays.of(intersection)
    projected = project_to_lanes(j, xy_m)
    key = _trajectory_key(len(xy_m), trajectory_start)
    lane = lane_state(j, xy_m, heading_rad, projected)
    lane_x = lane_vectors(lane, _changes_per_s(lane, timestamp_s, lag, key, LANE_STATE_ANGLES),
                          j.connector_m if entry_s else None)
    goal = goal_state(j, xy_m, heading_rad)
    reach = goal_reach(ReachabilityMap.of(intersection), projected, heading_rad) if reachability else None
    return lane_x, goal_vectors(goal, _changes_per_s(goal, timestamp_s, lag, key, GOAL_STATE_ANGLES), reach)


def lane_features(intersection: Intersection, xy_m: np.ndarray, heading_rad: np.ndarray,
                  timestamp_s: np.ndarray, lag: int, trajectory_start: np.ndarray | None = None, *,
                  entry_s: bool = False) -> np.ndarray:
    """Lane interaction features [T, L, 7] (LANE_FEATURES; 8 with `entry_s`) of one trajectory.

    Frames of several trajectories may be stacked: `trajectory_start` (n+1,) are their offsets.
    """
    j = JunctionArrays.of(intersection)
    state = lane_state(j, xy_m, heading_rad)
    change = _changes_per_s(state, timestamp_s, lag, _trajectory_key(len(xy_m), trajectory_start), LANE_STATE_ANGLES)
    return lane_vectors(state, change, j.connector_m if entry_s else None)


def goal_features(intersection: Intersection, xy_m: np.ndarray, heading_rad: np.ndarray,
                  timestamp_s: np.ndarray, lag: int, trajectory_start: np.ndarray | None = None, *,
                  reachability: bool = False) -> np.ndarray:
    """Goal interaction features [T, G, 9] (GOAL_FEATURES; 11 with `reachability`) of one trajectory
    (or stacked ones)."""
    j = JunctionArrays.of(intersection)
    state = goal_state(j, xy_m, heading_rad)
    change = _changes_per_s(state, timestamp_s, lag, _trajectory_key(len(xy_m), trajectory_start), GOAL_STATE_ANGLES)
    reach = (goal_reach(ReachabilityMap.of(intersection), project_to_lanes(j, xy_m), heading_rad)
             if reachability else None)
    return goal_vectors(state, change, reach)
