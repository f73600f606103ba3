"""Leave or stay at every exit of a roundabout (issue 37 §1), as Vogl et al. 2020 score it.

At every exit a vehicle reaches on the ring it either leaves there or stays on; the prediction is
"leave here" where that exit's probability is above LEAVE_PROB. The diverge point is where that
exit's connector leaves the ring lane the vehicle is on, found from the virtual lanes alone: two
paths that share a stretch part where one's centerline leaves the other's (by DIVERGE_TOL_M); the
branch that turns outward over the next AHEAD_M (right where traffic keeps right) is the one that
leaves. A parting is on the ring where paths from at least two entrances run on it or beside it
(within a lane's width, the same way), so a bypass or a lane choice on an approach is no exit on
the ring. A path that no other follows past where it leaves (the inner lane at its last exit)
leaves where it last runs beside the ring's paths. A vehicle's path is the virtual lane of its exit
that its positions stay closest to.

Per pass (one exit, one vehicle), leave and stay apart: accuracy by distance before the diverge
point, and the distance from which the prediction is right and stays right up to it (a pass
wrong at its last frame before the diverge counts 0 m). The position reference is uniform over the
exits of the vehicle's current lanes: the virtual lanes whose centerline it is on within half the
lane's width (its exit's goal line width over its lane count), from the position and the map alone,
no recorded lane; where it is on none, the nearest lanes' exits. Ties split evenly.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from intent.features import LANE_FEATURES, JunctionArrays, project_to_lanes
from netgen.geometry import arc_length_m, wrap_angle
from netgen.intersection import DrivingSide, Intersection

LEAVE_PROB = 0.5
DIVERGE_TOL_M = 0.5  # two centerlines within this are one lane
SAME_DIRECTION_RAD = np.radians(30.0)  # and run the same way (an inbound lane beside an outbound one does not)
MIN_SHARED_M = 3.0  # a shorter common stretch is a crossing, not a shared lane
AHEAD_M = 5.0  # how far past a parting each branch's turn is measured
SETTLED_M = 10.0  # the share of passes right from at least this far before the diverge point
DIVERGE_DIST_EDGES_M = (0.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 60.0, np.inf)
P_FLOOR = 1e-12  # the floor of a probability in an NLL, as intent.metrics.calibration


@dataclass(frozen=True)
class Pass:
    """One exit a vehicle reaches on the ring: whether it leaves there, and where the exit's connector parts."""

    trajectory: int  # index into the trajectories given
    goal_index: int
    leave: bool
    diverge_s_m: float  # arc length along the vehicle's path (its virtual lane's centerline)


def lane_diverges(intersection: Intersection, lane_index: int, j: JunctionArrays | None = None) -> dict[int, float]:
    """{goal index: arc length along lane `lane_index` where that exit's connector leaves it on the ring},
    its own exit included (where it leaves the paths that stay on). The last such point per exit."""
    j = JunctionArrays.of(intersection) if j is None else j
    lanes = intersection.lanes
    d_lane = lanes[lane_index]
    # from just before the entry on: a parting upstream would not count, and the approach is most of the points
    s_full = arc_length_m(d_lane.centerline_xy_m)
    first = max(0, int(np.searchsorted(s_full, d_lane.entry_s_m - 2 * MIN_SHARED_M)) - 1)
    line = d_lane.centerline_xy_m[first:]  # (P, 2)
    s_line = s_full[first:]
    heading = np.arctan2(*np.diff(line, axis=0).T[::-1])  # (P-1,)
    heading = np.r_[heading, heading[-1]]
    s_m, d_m, tangent = project_to_lanes(j, line)  # [P, L]
    length_m = np.array([arc_length_m(v.centerline_xy_m)[-1] for v in lanes])
    on = ((np.abs(d_m) < DIVERGE_TOL_M) & (s_m >= -DIVERGE_TOL_M) & (s_m <= length_m[None] + DIVERGE_TOL_M)
          & (np.abs(wrap_angle(heading[:, None] - tangent)) < SAME_DIRECTION_RAD))
    # a ring lane runs beside (within a lane's width) or on paths from more than one entrance
    near = ((np.abs(d_m) < 2 * half_width_m(intersection)[None]) & (s_m >= 0) & (s_m <= length_m[None])
            & (np.abs(wrap_angle(heading[:, None] - tangent)) < SAME_DIRECTION_RAD))
    entrance = np.array([v.entrance_id for v in lanes], dtype=object)
    goal = intersection.lane_goal_index
    out: dict[int, float] = {}
    for q, other in enumerate(lanes):
        if goal[q] == goal[lane_index]:
            continue
        k = _last_parting(on[:, q], s_line)
        if k is None or not d_lane.entry_s_m <= s_line[k] < d_lane.exit_s_m:
            continue
        if len(set(entrance[near[k]])) < 2:  # an approach or a bypass, not the ring
            continue
        # the branch that leaves turns outward (right where traffic keeps right, the ring turning left)
        turn_d = _turn_rad(line, s_line, float(s_line[k]))
        turn_q = _turn_rad(other.centerline_xy_m, None, float(s_m[k, q]))
        left_here = turn_q < turn_d if intersection.driving_side is DrivingSide.RIGHT else turn_q > turn_d
        g = int(goal[q]) if left_here else int(goal[lane_index])
        out[g] = max(out.get(g, -np.inf), float(s_line[k]))
    own = int(goal[lane_index])
    if own not in out:
        # no path goes on where this one leaves (the inner lane of a ring at its last exit): it leaves where
        # it last runs beside paths of other exits from more than one entrance
        inside = (s_line >= d_lane.entry_s_m) & (s_line < d_lane.exit_s_m)
        other_goal = near & (goal != own)[None]
        ring = inside & np.array([len(set(entrance[row])) >= 2 for row in other_goal])
        if ring.any():
            out[own] = float(s_line[np.flatnonzero(ring)[-1]])
    return out


def _turn_rad(line_xy_m: np.ndarray, s_line: np.ndarray | None, at_s_m: float) -> float:
    """Heading change of a polyline from arc length `at_s_m` to AHEAD_M further on (counterclockwise positive)."""
    s_line = arc_length_m(line_xy_m) if s_line is None else s_line

    def heading(at: float) -> float:
        k = int(np.clip(np.searchsorted(s_line, at), 1, len(line_xy_m) - 1))
        d = line_xy_m[k] - line_xy_m[k - 1]
        return float(np.arctan2(d[1], d[0]))

    return float(wrap_angle(heading(min(at_s_m + AHEAD_M, float(s_line[-1]))) - heading(at_s_m)))


def _last_parting(on: np.ndarray, s_line: np.ndarray) -> int | None:
    """Index of the last point of the last shared run (at least MIN_SHARED_M long) that ends before the line does."""
    ends = np.flatnonzero(on[:-1] & ~on[1:])
    for k in ends[::-1]:
        start = k
        while start > 0 and on[start - 1]:
            start -= 1
        if s_line[k] - s_line[start] >= MIN_SHARED_M:
            return int(k)
    return None


def driven_lane(intersection: Intersection, goal_index: int, d_m: np.ndarray, s_m: np.ndarray) -> int | None:
    """The virtual lane of exit `goal_index` whose centerline a track's frames stay closest to (median |d|).

    d_m, s_m: [T, L] the frames' Frenet coordinates on every lane."""
    length_m = np.array([arc_length_m(v.centerline_xy_m)[-1] for v in intersection.lanes])
    best, best_d = None, np.inf
    for q in np.flatnonzero(intersection.lane_goal_index == goal_index):
        inside = (s_m[:, q] >= 0) & (s_m[:, q] <= length_m[q])
        if inside.any():
            med = float(np.median(np.abs(d_m[inside, q])))
            if med < best_d:
                best, best_d = int(q), med
    return best


def half_width_m(intersection: Intersection) -> np.ndarray:
    """(L,) half of each virtual lane's width: its exit's goal line width over the exit's lane count, halved."""
    return np.array([0.5 * g.width_m / max(1, g.lane_count) for g in intersection.goals])[intersection.lane_goal_index]


def current_lanes(intersection: Intersection, d_m: np.ndarray, s_m: np.ndarray) -> np.ndarray:
    """[T, L] the virtual lanes each frame is on: within half the lane's width of its centerline, between
    its ends; where a frame is on none, the nearest lanes (those within DIVERGE_TOL_M of the nearest)."""
    half_m = half_width_m(intersection)
    length_m = np.array([arc_length_m(v.centerline_xy_m)[-1] for v in intersection.lanes])
    between = (s_m >= 0) & (s_m <= length_m[None])
    on = between & (np.abs(d_m) <= half_m[None])
    none = ~on.any(axis=1) & between.any(axis=1)
    far_m = np.where(between, np.abs(d_m), np.inf)
    # the nearest lanes: every one as near as the nearest (shared stretches), so ties split evenly
    on[none] = far_m[none] <= far_m[none].min(axis=1, keepdims=True) + DIVERGE_TOL_M
    return on


def position_reference(intersection: Intersection, d_m: np.ndarray, s_m: np.ndarray) -> np.ndarray:
    """[T, G] uniform over the exits the current lanes lead to (uniform over all exits where there are none)."""
    on = current_lanes(intersection, d_m, s_m)
    n_goals = len(intersection.goals)
    reach = np.zeros((len(on), n_goals), dtype=bool)
    for q, g in enumerate(intersection.lane_goal_index):
        reach[:, g] |= on[:, q]
    reach[~reach.any(axis=1)] = True
    return reach / reach.sum(axis=1, keepdims=True)


@dataclass(frozen=True, eq=False)
class RoundaboutFrames:
    """The passes of one roundabout's trajectories and the frames that count for each."""

    passes: list[Pass]
    frame_pass: np.ndarray  # [M] index into passes of each counted frame (time order within a pass)
    frame_row: np.ndarray  # [M] its row in the frames given
    frame_dist_m: np.ndarray  # [M] distance before the pass's diverge point, > 0
    frame_ok: np.ndarray  # [M] the leave-or-stay prediction is right
    p_model: np.ndarray  # [N] the model's probability of the true exit, every frame
    p_reference: np.ndarray  # [N] the position reference's


def roundabout_frames(intersection: Intersection, xy_m: np.ndarray, goal_prob: np.ndarray,
                      traj_start: np.ndarray, goal_label: np.ndarray,
                      projected: tuple[np.ndarray, np.ndarray] | None = None) -> RoundaboutFrames:
    """Passes and per-frame outcomes of the trajectories of one roundabout.

    xy_m: [N, 2] positions; goal_prob: [N, G]; traj_start: [n+1] frame offsets (frames in time order);
    goal_label: [n] each trajectory's exit; `projected`: (s_m, d_m) [N, L] of xy_m on every lane where
    the caller has them (the lane features), else computed here."""
    j = JunctionArrays.of(intersection)
    s_m, d_m = project_to_lanes(j, np.asarray(xy_m, dtype=float))[:2] if projected is None else projected
    reference = position_reference(intersection, d_m, s_m)
    rows = np.arange(len(xy_m))
    truth = np.repeat(goal_label, np.diff(traj_start))
    diverges: dict[int, dict[int, float]] = {}
    length_m = np.array([arc_length_m(v.centerline_xy_m)[-1] for v in intersection.lanes])
    passes, frame_pass, frame_row, frame_dist, frame_ok = [], [], [], [], []
    for t, (a, b) in enumerate(zip(traj_start[:-1], traj_start[1:])):
        lane = driven_lane(intersection, int(goal_label[t]), d_m[a:b], s_m[a:b])
        if lane is None:
            continue
        if lane not in diverges:
            diverges[lane] = lane_diverges(intersection, lane, j)
        s_path = s_m[a:b, lane]
        seen = (s_path >= 0) & (s_path <= length_m[lane])
        for g, s_div in sorted(diverges[lane].items(), key=lambda kv: kv[1]):
            dist = s_div - s_path
            sel = np.flatnonzero(seen & (dist > 0))
            if not len(sel):
                continue
            leave = g == int(goal_label[t])
            frame_pass.append(np.full(len(sel), len(passes)))
            frame_row.append(a + sel)
            frame_dist.append(dist[sel])
            frame_ok.append((goal_prob[a + sel, g] > LEAVE_PROB) == leave)
            passes.append(Pass(t, g, leave, s_div))
    cat = (lambda parts, dtype: np.concatenate(parts) if parts else np.zeros(0, dtype=dtype))
    return RoundaboutFrames(passes, cat(frame_pass, np.int64), cat(frame_row, np.int64), cat(frame_dist, float),
                            cat(frame_ok, bool),
                            goal_prob[rows, truth], reference[rows, truth])


def settled_m(rf: RoundaboutFrames) -> np.ndarray:
    """[passes] the distance before the diverge point from which every prediction is right (0: wrong at the
    last frame)."""
    out = np.zeros(len(rf.passes))
    for i in range(len(rf.passes)):
        sel = rf.frame_pass == i
        ok, dist = rf.frame_ok[sel], rf.frame_dist_m[sel]
        wrong = np.flatnonzero(~ok)
        first_right = wrong[-1] + 1 if len(wrong) else 0
        out[i] = dist[first_right] if first_right < len(ok) else 0.0
    return out


def summarize_roundabouts(per_junction: list[RoundaboutFrames], window: list[np.ndarray] | None = None) -> dict:
    """Leave and stay passes apart (accuracy by distance to the diverge point, median settled distance, share
    settled SETTLED_M or more before it) and the NLL of the true exit, model and position reference.

    `window`: per junction, [N] the frames the NLL counts (default: every frame)."""
    passes = [p for rf in per_junction for p in rf.passes]
    leave = np.array([p.leave for p in passes], dtype=bool)
    settled = np.concatenate([settled_m(rf) for rf in per_junction]) if per_junction else np.zeros(0)
    offset = np.cumsum([0] + [len(rf.passes) for rf in per_junction])
    frame_pass = np.concatenate([rf.frame_pass + o for rf, o in zip(per_junction, offset)]) if per_junction \
        else np.zeros(0, dtype=np.int64)
    dist = np.concatenate([rf.frame_dist_m for rf in per_junction]) if per_junction else np.zeros(0)
    ok = np.concatenate([rf.frame_ok for rf in per_junction]) if per_junction else np.zeros(0, dtype=bool)
    out = {}
    for name, kind in (("leave", True), ("stay", False)):
        sel = leave == kind
        frames = sel[frame_pass] if len(frame_pass) else np.zeros(0, dtype=bool)
        out[name] = {
            "passes": int(sel.sum()),
            "median_settled_m": float(np.median(settled[sel])) if sel.any() else None,
            f"share_settled_{SETTLED_M:g}m": float(np.mean(settled[sel] >= SETTLED_M)) if sel.any() else None,
            "share_never_right": float(np.mean(settled[sel] == 0)) if sel.any() else None,
            "by_dist_to_diverge_m": [
                {"from": float(lo), "to": None if np.isinf(hi) else float(hi),
                 "frames": int(np.sum(frames & (dist >= lo) & (dist < hi))),
                 "accuracy": float(np.mean(ok[frames & (dist >= lo) & (dist < hi)]))
                 if np.any(frames & (dist >= lo) & (dist < hi)) else None}
                for lo, hi in zip(DIVERGE_DIST_EDGES_M[:-1], DIVERGE_DIST_EDGES_M[1:])]}
    out["nll"] = nll_beside_reference(per_junction, window)
    out["intersections"] = len(per_junction)
    out["trajectories"] = len({(k, p.trajectory) for k, rf in enumerate(per_junction) for p in rf.passes})
    return out


def nll_beside_reference(per_junction: list[RoundaboutFrames], window: list[np.ndarray] | None = None) -> dict:
    """Mean NLL of the true exit over the `window` frames (per junction, [N] bool; default every frame), the
    model's and the position reference's, and the share of those frames where the reference gives the truth 0."""
    window = window or [np.ones(len(rf.p_model), dtype=bool) for rf in per_junction]
    p_model = np.concatenate([rf.p_model[w] for rf, w in zip(per_junction, window)]) if per_junction else np.zeros(0)
    p_ref = np.concatenate([rf.p_reference[w] for rf, w in zip(per_junction, window)]) if per_junction else np.zeros(0)
    return {"frames": int(len(p_model)), "model": _nll(p_model), "position_reference": _nll(p_ref),
            "reference_excludes_truth": float(np.mean(p_ref == 0)) if len(p_ref) else None}


def has_roundabout(data_dir: Path) -> bool:
    """Whether any intersection of a dataset is a roundabout (read from its maps, before an evaluation)."""
    from intent.metrics import layout_of
    from simgen.dataset import read_manifest, read_map

    return any(layout_of(read_map(data_dir, iid).meta) == "roundabout" for iid in read_manifest(data_dir).intersections)


def roundabout_result(data_dir: Path, preds, max_time_to_entry_s: float | None) -> dict | None:
    """summarize_roundabouts over the roundabouts among intent eval's predictions (None where there are none):
    the NLL over the eval's window (`nll`) and from the junction entry to the goal line (`nll_in_junction`)."""
    from intent.data import frame_columns
    from intent.metrics import layout_of
    from simgen.dataset import read_map

    per_junction, window, inside = [], [], []
    for p in preds:
        f = p.feats
        intersection = read_map(data_dir, f.intersection_id)
        if layout_of(intersection.meta) != "roundabout" or not f.n_trajectories:
            continue
        col = frame_columns(data_dir, f, ("x_m", "y_m"))
        xy = np.stack([col["x_m"], col["y_m"]], axis=1).astype(float)
        projected = None
        if f.lane_x.shape[1] == len(intersection.lanes):  # the features hold every frame's s and d on every lane
            exit_s_m = np.array([v.exit_s_m for v in intersection.lanes])
            projected = (f.lane_x[..., LANE_FEATURES.index("s_m")] + exit_s_m[None],
                         f.lane_x[..., LANE_FEATURES.index("d_m")])
        per_junction.append(roundabout_frames(intersection, xy, p.goal_prob, f.traj_start, f.goal_label, projected))
        window.append(np.ones(len(xy), dtype=bool) if max_time_to_entry_s is None
                      else f.time_to_entry_s <= max_time_to_entry_s)
        inside.append(f.dist_to_entry_m <= 0)
    if not per_junction:
        return None
    return {**summarize_roundabouts(per_junction, window),
            "nll_in_junction": nll_beside_reference(per_junction, inside),
            "nll_window": "intent eval's window" if max_time_to_entry_s is not None else "every stored frame"}


def _nll(p_true: np.ndarray) -> float | None:
    return float(np.mean(-np.log(np.clip(p_true, P_FLOOR, 1.0)))) if len(p_true) else None


def format_roundabout(r: dict) -> str:
    """Two or three lines for the eval printout."""
    lines = [f"roundabout exits ({r['intersections']} roundabouts, {r['trajectories']} trajectories):"]
    for name in ("leave", "stay"):
        x = r[name]
        if x["passes"]:
            lines.append(f"  {name:5s} passes {x['passes']:5d}  right from (median) {x['median_settled_m']:.1f} m "
                         f"before the diverge point, {x[f'share_settled_{SETTLED_M:g}m']:.3f} from {SETTLED_M:g} m "
                         f"or more")
    n = r["nll"]
    if n["frames"]:
        lines.append(f"  exit NLL over {n['frames']} frames: model {n['model']:.3f}, position reference "
                     f"{n['position_reference']:.3f} (it excludes the true exit on "
                     f"{n['reference_excludes_truth']:.3f} of them)")
    return "\n".join(lines)


def plot_roundabout(r: dict, path: Path, title: str = "") -> None:
    """Leave-or-stay accuracy against distance before the diverge point, leave and stay passes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from intent.evaluate import _save_figure

    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    for name, style in (("leave", "o-"), ("stay", "s--")):
        rows = r[name]["by_dist_to_diverge_m"]
        x = np.arange(len(rows))
        y = [np.nan if b["accuracy"] is None else b["accuracy"] for b in rows]
        share = r[name][f"share_settled_{SETTLED_M:g}m"]
        ax.plot(x, y, style, label=f"{name} ({r[name]['passes']} passes): right from a median "
                f"{r[name]['median_settled_m'] or 0:.1f} m on, {share or 0:.0%} from {SETTLED_M:g} m or more")
    labels = [f"{b['from']:g}-{b['to']:g}" if b["to"] is not None else f"{b['from']:g}+"
              for b in r["leave"]["by_dist_to_diverge_m"]]
    ax.set_xticks(np.arange(len(labels)), labels)
    ax.invert_xaxis()  # the vehicle drives toward the diverge point: left to right
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("distance before the exit's diverge point [m]")
    ax.set_ylabel("leave-or-stay accuracy (p > 0.5 = leave)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), fontsize=8)  # below: the lines cross everywhere
    ax.set_title(title or "roundabout exits: leave or stay", fontsize=9)
    fig.tight_layout()
    _save_figure(fig, path)
