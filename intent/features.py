"""Map-centric interaction features (paper Sec. III-D), the same code for simulated and real data.

For one trajectory of T frames at an intersection with L virtual lanes and G exit goals:

- lane features `l_i^t` [T, L, 7]: s (arc length relative to the lane's goal-line crossing, so the
  lane frame and the goal frame share the origin O of the paper's Fig. 4), signed d (left > 0),
  sin/cos of the heading relative to the lane tangent, and the per-second changes of s, d and the
  relative heading;
- goal features `g_j^t` [T, G, 9]: (x, y) in the goal frame (origin at the goal line's midpoint,
  x along the exit's travel direction), sin/cos of the heading relative to the exit direction,
  distance to the goal origin, and the per-second changes of x, y, relative heading and distance.

Changes are taken over one *model step* of `lag` frames and divided by the elapsed time from the
timestamps, so 10 Hz and 25 Hz data give the same values (the GRU then steps every `lag` frames,
see `model_lag`). The first `lag` frames of a trajectory, which have no earlier frame, get change 0
(causal: a frame never sees the future).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from netgen.geometry import wrap_angle
from netgen.intersection import Intersection

FEATURE_SET_VERSION = 1
LANE_FEATURES = ("s_m", "d_m", "sin_rel_heading", "cos_rel_heading", "ds_mps", "dd_mps", "drel_heading_radps")
GOAL_FEATURES = ("x_m", "y_m", "sin_rel_heading", "cos_rel_heading", "dist_m",
                 "dx_mps", "dy_mps", "drel_heading_radps", "ddist_mps")
_CHUNK_FRAMES = 1024  # bounds the [T, L, S] projection temporaries to a few tens of MB


@dataclass(frozen=True)
class FeatureConfig:
    """How features are computed; saved in every checkpoint (a mismatch is refused at load)."""

    model_rate_hz: float = 12.5  # the GRU's step rate: 25 Hz data steps every 2 frames, 10 Hz every frame


def model_lag(step_length_s: float, config: FeatureConfig) -> int:
    """Frames per model step for data recorded every `step_length_s` seconds (at least 1)."""
    return max(1, int(round(1.0 / (step_length_s * config.model_rate_hz))))


def project_to_polylines(xy_m: np.ndarray, lines_xy_m: np.ndarray, seg_valid: np.ndarray
                         ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frenet (s, d, tangent heading) of (T, 2) points on L padded polylines (L, P, 2) at once.

    `seg_valid` (L, P-1) marks real segments (padding only at the end). Like
    netgen.geometry.project_to_polyline, each line's first and last real segments extend to
    infinity. Returns three (T, L) arrays.
    """
    a = lines_xy_m[:, :-1]  # [L, S, 2]
    seg = np.diff(lines_xy_m, axis=1)  # [L, S, 2]
    seg_len = np.linalg.norm(seg, axis=2)  # [L, S]
    seg_len_safe = np.where(seg_len > 0, seg_len, 1.0)
    s0 = np.concatenate([np.zeros((len(a), 1)), np.cumsum(seg_len, axis=1)[:, :-1]], axis=1)  # [L, S]
    n_real = seg_valid.sum(axis=1)  # [L]
    lo = np.zeros_like(seg_len)
    hi = np.ones_like(seg_len)
    lo[:, 0] = -np.inf
    hi[np.arange(len(a)), n_real - 1] = np.inf
    rel = xy_m[:, None, None, :] - a[None]  # [T, L, S, 2]
    t = np.einsum("tlsk,lsk->tls", rel, seg) / seg_len_safe[None] ** 2
    t = np.clip(t, lo[None], hi[None])
    foot = a[None] + t[..., None] * seg[None]  # [T, L, S, 2]
    dist2 = np.sum((xy_m[:, None, None, :] - foot) ** 2, axis=3)
    dist2 = np.where(seg_valid[None], dist2, np.inf)
    k = np.argmin(dist2, axis=2)  # [T, L]
    ti, li = np.indices(k.shape)
    s_m = s0[li, k] + t[ti, li, k] * seg_len[li, k]
    tangent = seg[li, k] / seg_len_safe[li, k][..., None]  # [T, L, 2]
    r = xy_m[:, None, :] - foot[ti, li, k]
    d_m = tangent[..., 0] * r[..., 1] - tangent[..., 1] * r[..., 0]
    return s_m, d_m, np.arctan2(tangent[..., 1], tangent[..., 0])


def _padded_centerlines(intersection: Intersection) -> tuple[np.ndarray, np.ndarray]:
    lines = [v.centerline_xy_m for v in intersection.lanes]
    p = max(len(x) for x in lines)
    out = np.zeros((len(lines), p, 2))
    seg_valid = np.zeros((len(lines), p - 1), dtype=bool)
    for i, x in enumerate(lines):
        out[i, :len(x)] = x
        out[i, len(x):] = x[-1]  # zero-length padding segments, masked out by seg_valid
        seg_valid[i, :len(x) - 1] = True
    return out, seg_valid


def _changes_per_s(values: np.ndarray, timestamp_s: np.ndarray, lag: int, angle: np.ndarray | None = None
                   ) -> np.ndarray:
    """(v[t] - v[t-lag]) / (ts[t] - ts[t-lag]) along axis 0; 0 for the first `lag` frames."""
    out = np.zeros_like(values)
    if len(values) > lag:
        dv = values[lag:] - values[:-lag]
        if angle is not None:
            dv = wrap_angle(dv)
        dt = (timestamp_s[lag:] - timestamp_s[:-lag]).reshape((-1,) + (1,) * (values.ndim - 1))
        out[lag:] = dv / dt
    return out


def lane_features(intersection: Intersection, xy_m: np.ndarray, heading_rad: np.ndarray,
                  timestamp_s: np.ndarray, lag: int) -> np.ndarray:
    """Lane interaction features [T, L, 7] (LANE_FEATURES) of one trajectory."""
    lines, seg_valid = _padded_centerlines(intersection)
    exit_s = np.array([v.exit_s_m for v in intersection.lanes])  # [L]
    parts = [project_to_polylines(xy_m[i:i + _CHUNK_FRAMES], lines, seg_valid)
             for i in range(0, len(xy_m), _CHUNK_FRAMES)]
    s_m = np.concatenate([p[0] for p in parts]) - exit_s[None]  # [T, L]
    d_m = np.concatenate([p[1] for p in parts])
    rel = wrap_angle(heading_rad[:, None] - np.concatenate([p[2] for p in parts]))  # [T, L]
    ds = _changes_per_s(s_m, timestamp_s, lag)
    dd = _changes_per_s(d_m, timestamp_s, lag)
    dh = _changes_per_s(rel, timestamp_s, lag, angle=rel)
    return np.stack([s_m, d_m, np.sin(rel), np.cos(rel), ds, dd, dh], axis=-1)


def goal_features(intersection: Intersection, xy_m: np.ndarray, heading_rad: np.ndarray,
                  timestamp_s: np.ndarray, lag: int) -> np.ndarray:
    """Goal interaction features [T, G, 9] (GOAL_FEATURES) of one trajectory."""
    origin = np.stack([g.origin_xy_m for g in intersection.goals])  # [G, 2]
    goal_heading = np.array([g.heading_rad for g in intersection.goals])  # [G]
    cos_g, sin_g = np.cos(goal_heading), np.sin(goal_heading)
    rel_xy = xy_m[:, None, :] - origin[None]  # [T, G, 2]
    x_m = rel_xy[..., 0] * cos_g + rel_xy[..., 1] * sin_g  # [T, G]
    y_m = -rel_xy[..., 0] * sin_g + rel_xy[..., 1] * cos_g
    rel = wrap_angle(heading_rad[:, None] - goal_heading[None])
    dist = np.hypot(x_m, y_m)
    changes = [_changes_per_s(v, timestamp_s, lag) for v in (x_m, y_m)]
    changes.append(_changes_per_s(rel, timestamp_s, lag, angle=rel))
    changes.append(_changes_per_s(dist, timestamp_s, lag))
    return np.stack([x_m, y_m, np.sin(rel), np.cos(rel), dist, *changes], axis=-1)
