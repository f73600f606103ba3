"""Planar polyline geometry shared by the map sources, the simulator labels and the features.

All arrays are in a metric map frame (x east, y north, metres); headings are radians,
counter-clockwise from +x. P is the number of polyline points, N the number of query points.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def wrap_angle(angle_rad: np.ndarray | float) -> np.ndarray | float:
    """Wrap angles into [-pi, pi)."""
    return (np.asarray(angle_rad) + np.pi) % (2.0 * np.pi) - np.pi


def sumo_angle_to_heading_rad(angle_deg: np.ndarray | float) -> np.ndarray | float:
    """SUMO's compass angle (0 = north, clockwise, degrees) to our heading (0 = +x, ccw, radians)."""
    return wrap_angle(np.pi / 2.0 - np.radians(angle_deg))


def arc_length_m(xy_m: np.ndarray) -> np.ndarray:
    """Cumulative arc length at each vertex of a (P, 2) polyline; (P,), starting at 0."""
    seg = np.linalg.norm(np.diff(xy_m, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(seg)])


def dedupe_polyline(xy_m: np.ndarray, tol_m: float = 1e-6) -> np.ndarray:
    """Drop consecutive vertices closer than tol_m (SUMO shapes repeat points at lane joins)."""
    xy_m = np.asarray(xy_m, dtype=float)
    if len(xy_m) < 2:
        return xy_m
    keep = np.concatenate([[True], np.linalg.norm(np.diff(xy_m, axis=0), axis=1) > tol_m])
    return xy_m[keep]


def resample_polyline(xy_m: np.ndarray, step_m: float) -> np.ndarray:
    """Resample a (P, 2) polyline at (about) equal arc-length steps, keeping both end points."""
    xy_m = dedupe_polyline(xy_m)
    s = arc_length_m(xy_m)
    if s[-1] <= 0.0:
        raise ValueError("polyline has zero length")
    n = max(2, int(np.ceil(s[-1] / step_m)) + 1)
    s_new = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(s_new, s, xy_m[:, 0]), np.interp(s_new, s, xy_m[:, 1])], axis=1)


def polyline_heading_rad(xy_m: np.ndarray, at: str) -> float:
    """Heading of the first (`at="start"`) or last (`at="end"`) segment of a polyline."""
    d = xy_m[1] - xy_m[0] if at == "start" else xy_m[-1] - xy_m[-2]
    return float(np.arctan2(d[1], d[0]))


def extend_polyline(xy_m: np.ndarray, before_m: float, after_m: float) -> np.ndarray:
    """Prolong a polyline straight along its end tangents by the given lengths."""
    out = [xy_m]
    if before_m > 0:
        h = polyline_heading_rad(xy_m, "start")
        out.insert(0, xy_m[:1] - before_m * np.array([[np.cos(h), np.sin(h)]]))
    if after_m > 0:
        h = polyline_heading_rad(xy_m, "end")
        out.append(xy_m[-1:] + after_m * np.array([[np.cos(h), np.sin(h)]]))
    return np.concatenate(out, axis=0)


def project_to_polyline(xy_m: np.ndarray, line_xy_m: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frenet coordinates of (N, 2) points on a (P, 2) polyline.

    Returns s_m (N,) arc length of the closest point, d_m (N,) signed lateral offset (left of the
    travel direction is positive) and tangent_heading_rad (N,) of the segment it falls on. Points
    beyond either end are projected onto the prolonged end segment, so s can be < 0 or > length.
    """
    xy_m = np.atleast_2d(np.asarray(xy_m, dtype=float))
    a = line_xy_m[:-1]  # [S, 2] segment starts
    seg = np.diff(line_xy_m, axis=0)  # [S, 2]
    seg_len = np.linalg.norm(seg, axis=1)
    seg_len_safe = np.where(seg_len > 0, seg_len, 1.0)
    s0 = np.concatenate([[0.0], np.cumsum(seg_len)[:-1]])
    rel = xy_m[:, None, :] - a[None, :, :]  # [N, S, 2]
    t = np.einsum("nsk,sk->ns", rel, seg) / seg_len_safe**2
    n_seg = len(seg)
    lo = np.zeros(n_seg)
    hi = np.ones(n_seg)
    lo[0] = -np.inf  # the first and last segments extend to infinity
    hi[-1] = np.inf
    t_clip = np.clip(t, lo, hi)
    foot = a[None] + t_clip[..., None] * seg[None]
    dist2 = np.sum((xy_m[:, None, :] - foot) ** 2, axis=2)
    k = np.argmin(dist2, axis=1)  # [N]
    idx = np.arange(len(xy_m))
    tk = t_clip[idx, k]
    s_m = s0[k] + tk * seg_len[k]
    tangent = seg[k] / seg_len_safe[k][:, None]
    r = xy_m - foot[idx, k]
    d_m = tangent[:, 0] * r[:, 1] - tangent[:, 1] * r[:, 0]
    return s_m, d_m, np.arctan2(tangent[:, 1], tangent[:, 0])


def point_at_s(line_xy_m: np.ndarray, s_m: np.ndarray | float) -> np.ndarray:
    """Points at arc lengths s_m along a polyline (clamped to its ends); (N, 2)."""
    s = arc_length_m(line_xy_m)
    s_q = np.clip(np.atleast_1d(s_m), 0.0, s[-1])
    return np.stack([np.interp(s_q, s, line_xy_m[:, 0]), np.interp(s_q, s, line_xy_m[:, 1])], axis=1)


def segments_cross(p_xy_m: np.ndarray, q_xy_m: np.ndarray) -> np.ndarray:
    """Which consecutive steps of a (N, 2) path cross the segment q (2, 2); (N-1,) bool."""
    a, b = p_xy_m[:-1], p_xy_m[1:]
    c, d = q_xy_m[0], q_xy_m[1]

    def orient(p, q, r):
        return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])

    o1 = orient(a, b, c)
    o2 = orient(a, b, d)
    o3 = orient(c[None], d[None], a)
    o4 = orient(c[None], d[None], b)
    return (o1 * o2 <= 0) & (o3 * o4 <= 0) & ~((o1 == 0) & (o2 == 0))


def offset_polyline(xy_m: np.ndarray, offset_m: float) -> np.ndarray:
    """(P, 2) the polyline moved `offset_m` to its left (negative: right), mitred at vertices."""
    seg = np.diff(xy_m, axis=0)
    seg = seg / np.linalg.norm(seg, axis=1, keepdims=True)  # [P-1, 2]
    normals = np.stack([-seg[:, 1], seg[:, 0]], axis=1)
    vert = np.vstack([normals[:1], normals[:-1] + normals[1:], normals[-1:]])  # [P, 2]
    vert = vert / np.linalg.norm(vert, axis=1, keepdims=True)
    # Mitre: scale by 1/cos of half the turn so parallel segments stay offset_m apart.
    cos_half = np.ones(len(xy_m))
    cos_half[1:-1] = np.clip(np.sum(vert[1:-1] * normals[:-1], axis=1), 0.5, 1.0)
    return xy_m + offset_m * vert / cos_half[:, None]


def road_polygons(lane_shapes: Sequence[tuple[np.ndarray, float]]) -> list[np.ndarray]:
    """Lane centre lines with widths -> (P, 2) outlines of the lane surfaces (flat ends)."""
    from shapely.geometry import LineString

    polys = []
    for shape, width_m in lane_shapes:
        shape = np.asarray(shape, dtype=float)[:, :2]
        if len(shape) < 2 or arc_length_m(shape)[-1] <= 0:
            continue
        area = LineString(shape).buffer(width_m / 2.0, cap_style="flat")
        for part in getattr(area, "geoms", [area]):
            if not part.is_empty:
                polys.append(np.asarray(part.exterior.coords))
    return polys
