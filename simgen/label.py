"""Labels from what each vehicle did: the virtual lane it drove, its exit, its recorded window.

Pure numpy over a `Recording` (no simulator): the lanes a vehicle was seen on are mapped back to
the map model's virtual lanes, its centre path is cut from `pre_entry_s` / `pre_entry_m` before the
junction to the step where it crosses its exit's goal line, and the per-frame columns of
`simgen.dataset.FRAME_SCHEMA` are filled.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from netgen.geometry import project_to_polyline, sumo_angle_to_heading_rad, wrap_angle
from netgen.intersection import ExitGoal, Intersection, VirtualLane
from simgen.dataset import is_curved, run_bounds
from simgen.demand import VehiclePlan, edge_of, inner_roads
from simgen.recording import Recording

# SUMO draws a vehicle as a rectangle behind its front bumper along its heading, so a long vehicle's
# centre cuts the corner of a tight turn and can pass just beside the goal line's ends.
GOAL_LINE_MARGIN_M = 3.0
# Plausible motion between two frames (also what `simgen validate` checks): a step no longer than
# (speed + JUMP_SLACK_MPS) * dt + JUMP_SLACK_M (sublane moves and the centre swinging on a turn),
# a heading change under MAX_HEADING_STEP_RAD. SUMO's sublane model now and then spins a vehicle
# on a tight internal lane; such a trajectory is dropped, not kept.
JUMP_SLACK_MPS = 3.0
JUMP_SLACK_M = 1.0
MAX_HEADING_STEP_RAD = np.pi / 2
# Two vehicles whose centres are this close at one instant overlap, whatever their size: a
# collision (SUMO does not flag every sublane or junction overlap), and both are dropped.
COLLISION_DISTANCE_M = 1.0
# A vehicle counts as standing below SUMO's own waiting-time threshold. SUMO can keep one standing
# inside a junction for minutes (a u-turn or left turn yielding to an endless stream, foes blocking
# each other) without teleporting it; no driver waits there that long, and at 25 Hz each such
# vehicle would weigh as much as a hundred normal passes in a per-frame metric. Longer stands than
# `max_junction_standing_s` inside the junction are dropped (`junction_stall`).
STANDING_SPEED_MPS = 0.1


@dataclass(frozen=True, eq=False)
class Labelled:
    """One labelled trajectory; arrays are (T,) or (T, 2) over its frames."""

    trajectory_id: str
    lane: VirtualLane
    time_s: np.ndarray
    centre_xy_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    accel_mps2: np.ndarray
    source_lane_ids: np.ndarray
    dist_to_entry_m: np.ndarray
    time_to_entry_s: np.ndarray
    vehicle_class: str
    is_curved: bool


def centre_from_front(front_xy_m: np.ndarray, heading_rad: np.ndarray, length_m: float) -> np.ndarray:
    """SUMO reports the middle of the front bumper; the centre is half a length behind it. (T, 2)"""
    return front_xy_m - 0.5 * length_m * np.stack([np.cos(heading_rad), np.sin(heading_rad)], axis=1)


def driven_lanes(lane_ids: np.ndarray) -> list[str]:
    """The lanes a vehicle was on, in order, each run of equal ids collapsed to one."""
    if len(lane_ids) == 0:
        return []
    change = np.concatenate([[True], lane_ids[1:] != lane_ids[:-1]])
    return [str(x) for x in lane_ids[change]]


def _is_subsequence(short: list[str], long: tuple[str, ...]) -> bool:
    it = iter(long)
    return all(any(x == y for y in it) for x in short)


def match_virtual_lane(driven: list[str], lanes: tuple[VirtualLane, ...]) -> VirtualLane | None:
    """The virtual lane whose connector the vehicle drove, or None if its path fits none.

    Each connection has internal lanes of its own, so one seen internal lane names it; the rest
    must agree: the internal lanes seen are that connector's, in its order, and the normal lanes
    seen just before and after it (where any was seen) are its from- and to-lane. A piece shorter
    than one step's travel may go unseen, a very short from- or to-lane too. A connection without
    internal lanes is matched by its from-lane followed directly by its to-lane.
    """
    owner = {via: vl for vl in lanes for via in vl.via_ids}
    seen = [(k, owner[x]) for k, x in enumerate(driven) if x in owner]
    if not seen:
        pairs = set(zip(driven[:-1], driven[1:]))
        direct = [vl for vl in lanes if not vl.via_ids and (vl.from_lane_id, vl.to_lane_id) in pairs]
        return direct[0] if len(direct) == 1 else None
    vl = seen[0][1]
    first, last = seen[0][0], seen[-1][0]
    if any(other is not vl for _, other in seen) or not _is_subsequence(driven[first:last + 1], vl.via_ids):
        return None
    normal = {v.from_lane_id for v in lanes} | {v.to_lane_id for v in lanes}
    before = driven[first - 1] if first > 0 else None
    after = driven[last + 1] if last + 1 < len(driven) else None
    if before in normal and before != vl.from_lane_id:
        return None
    if after in normal and after != vl.to_lane_id:
        return None
    return vl


@dataclass(frozen=True, eq=False)
class PathMatcher:
    """Which virtual lane a vehicle's driven lanes make, at one intersection (one node or a cluster)."""

    lanes: tuple[VirtualLane, ...]
    node_ids: tuple[str, ...] = ()
    inner_edges: frozenset[str] = frozenset()

    @classmethod
    def of(cls, intersection: Intersection) -> "PathMatcher":
        return cls(intersection.lanes, tuple(intersection.junction_ids),
                   frozenset(intersection.meta.get("inner_edges", ())))

    @property
    def is_cluster(self) -> bool:
        return len(self.node_ids) > 1

    def inside(self, lane_id: str) -> bool:
        """A lane between the entrance and exit lanes: a connector piece, or any lane of an inner road."""
        if not self.is_cluster:
            return lane_id in self._via
        if lane_id.startswith(":"):
            node = lane_id[1:].rsplit("_", 2)[0]
            return node in self._nodes
        return edge_of(lane_id) in self.inner_edges

    def match(self, driven: list[str]) -> VirtualLane | None:
        """The virtual lane driven (see `match_virtual_lane`); through a cluster, by `_match_through`."""
        return self._match_through(driven) if self.is_cluster else match_virtual_lane(driven, self.lanes)

    def _match_through(self, driven: list[str]) -> VirtualLane | None:
        """Through a cluster a vehicle may change lanes on inner roads, or circle a ring more than
        once: the lane before its first lane inside and the first lane after it name the virtual
        lane (it is labelled by where it leaves). Where inner roads give two ways between those
        lanes, the one whose inner roads end the vehicle's own is taken."""
        inside = [self.inside(x) for x in driven]
        if True not in inside:
            return None
        i = inside.index(True)
        j = next((k for k in range(i, len(driven)) if not inside[k]), None)
        if i == 0 or j is None:
            return None
        ways = [vl for vl in self.lanes if vl.from_lane_id == driven[i - 1] and vl.to_lane_id == driven[j]]
        if len(ways) <= 1:
            return ways[0] if ways else None
        roads = inner_roads(driven[i:j])
        own = {vl.lane_id: inner_roads(vl.via_ids) for vl in ways}
        exact = [vl for vl in ways if own[vl.lane_id] == roads]
        if exact:
            return exact[0]
        tails = [vl for vl in ways if own[vl.lane_id] and roads[-len(own[vl.lane_id]):] == own[vl.lane_id]]
        return max(tails, key=lambda vl: len(own[vl.lane_id])) if tails else None

    @cached_property
    def _via(self) -> frozenset[str]:
        return frozenset(v for vl in self.lanes for v in vl.via_ids)

    @cached_property
    def _nodes(self) -> frozenset[str]:
        return frozenset(self.node_ids)


def line_crossings(xy_m: np.ndarray, line_xy_m: np.ndarray, heading_rad: float,
                   margin_m: float = GOAL_LINE_MARGIN_M) -> tuple[np.ndarray, np.ndarray]:
    """Where a path crosses a line in the line's travel direction `heading_rad`.

    Returns (N-1,) bool, True where the step from frame k to k+1 crosses, and (N-1,) the fraction
    of that step at which it does. The line counts as prolonged by `margin_m` at both ends;
    crossing it the other way (a vehicle on the opposite lanes) does not count.
    """
    along = np.array([np.cos(heading_rad), np.sin(heading_rad)])
    across = line_xy_m[1] - line_xy_m[0]
    width = float(np.linalg.norm(across))
    across = across / max(width, 1e-9)
    rel = xy_m - line_xy_m.mean(axis=0)  # [N, 2]
    ahead = rel @ along
    lateral = rel @ across
    a, b = ahead[:-1], ahead[1:]
    frac = np.clip(-a / np.where(b - a != 0, b - a, 1.0), 0.0, 1.0)
    lat_at = lateral[:-1] + frac * (lateral[1:] - lateral[:-1])
    return (a < 0) & (b >= 0) & (np.abs(lat_at) <= 0.5 * width + margin_m), frac


def goal_crossings(xy_m: np.ndarray, goal: ExitGoal, margin_m: float = GOAL_LINE_MARGIN_M) -> np.ndarray:
    """(N-1,) bool: the step from frame k to k+1 crosses the goal line in the exit's direction."""
    return line_crossings(xy_m, goal.line_xy_m, goal.heading_rad, margin_m)[0]


ENDS_ON_LANE_M = 2.5  # how far off its lane a track cut off inside the junction may end (intent import's max_lateral_m)
ENDS_ON_LANE_HEADING_RAD = np.radians(45.0)  # its mean heading error there (intent import's max_heading_err_deg)
ENDS_ON_LANE_FRAMES = 5  # the last frames that must lie on the lane


def ends_on_lanes(xy_m: np.ndarray, heading_rad: np.ndarray, lanes: list[VirtualLane],
                  max_lateral_m: float = ENDS_ON_LANE_M, max_heading_err_rad: float = ENDS_ON_LANE_HEADING_RAD,
                  n_frames: int = ENDS_ON_LANE_FRAMES) -> np.ndarray:
    """(L,) bool: whether a track (T, 2) ends inside the junction on each lane: its last n_frames points
    each between the lane's entry and its goal line, their mean |d| and mean heading error within the bounds.

    The one rule for a recorded track cut off before any goal line: intent import keeps it, labelled by
    the goal these lanes share, and simgen validate accepts it on its labelled lane."""
    xy_m = np.asarray(xy_m, dtype=float).reshape(-1, 2)
    if len(xy_m) < n_frames or not lanes:
        return np.zeros(len(lanes), dtype=bool)
    xy, heading = xy_m[-n_frames:], np.asarray(heading_rad, dtype=float)[-n_frames:]
    out = np.zeros(len(lanes), dtype=bool)
    for k, lane in enumerate(lanes):
        s_m, d_m, tangent_rad = project_to_polyline(xy, lane.centerline_xy_m)
        out[k] = bool(np.all((s_m >= lane.entry_s_m) & (s_m <= lane.exit_s_m))
                      and np.mean(np.abs(d_m)) <= max_lateral_m
                      and np.mean(np.abs(wrap_angle(heading - tangent_rad))) <= max_heading_err_rad)
    return out


def ends_on_lane(xy_m: np.ndarray, heading_rad: np.ndarray, lane: VirtualLane | None, **bounds) -> bool:
    """ends_on_lanes for one lane; False for None."""
    return lane is not None and bool(ends_on_lanes(xy_m, heading_rad, [lane], **bounds)[0])


def implausible_steps(time_s: np.ndarray, xy_m: np.ndarray, heading_rad: np.ndarray, speed_mps: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray]:
    """(T-1,) bool each: the step to the next frame jumps further than the speed allows / the
    heading flips."""
    dt = np.diff(time_s)
    step = np.linalg.norm(np.diff(xy_m, axis=0), axis=1)
    vmax = np.maximum(speed_mps[:-1], speed_mps[1:])
    jump = step > (vmax + JUMP_SLACK_MPS) * np.maximum(dt, 0.0) + JUMP_SLACK_M
    flip = np.abs(wrap_angle(np.diff(heading_rad))) > MAX_HEADING_STEP_RAD
    return jump, flip


def standing_runs(time_s: np.ndarray, speed_mps: np.ndarray, inside: np.ndarray,
                  new_track: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(first frame, span [s]) of each stretch of consecutive frames with `inside` set in which the
    vehicle stood; `new_track` (True at a trajectory's first frame) keeps stretches apart."""
    stood = (np.asarray(speed_mps) < STANDING_SPEED_MPS) & np.asarray(inside, dtype=bool)
    brk = np.zeros(len(stood) + 1, dtype=bool)
    if new_track is not None:
        brk[:-1] = new_track
    before = np.r_[False, stood[:-1]] & ~brk[:-1]
    after = np.r_[stood[1:], False] & ~brk[1:]
    first, last = np.flatnonzero(stood & ~before), np.flatnonzero(stood & ~after)
    return first, np.asarray(time_s, dtype=float)[last] - np.asarray(time_s, dtype=float)[first]


def longest_standing_s(time_s: np.ndarray, speed_mps: np.ndarray, inside: np.ndarray) -> float:
    """Longest span [s] of consecutive frames with `inside` set in which the vehicle stood."""
    _, span = standing_runs(time_s, speed_mps, inside)
    return float(span.max()) if len(span) else 0.0


def close_pairs(time_s: np.ndarray, x_m: np.ndarray, y_m: np.ndarray, owner: np.ndarray,
                distance_m: float = COLLISION_DISTANCE_M) -> np.ndarray:
    """(K, 2) row pairs of different owners (trajectories) closer than `distance_m` at one instant."""
    t = np.round(np.asarray(time_s, dtype=float), 4)
    order = np.argsort(t, kind="stable")
    t, x, y, who = t[order], x_m[order], y_m[order], owner[order]
    if len(t) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    _, sizes = np.unique(t, return_counts=True)
    hits = []
    for k in range(1, int(sizes.max())):  # each row against the k-th next row of the same instant
        near = (t[k:] == t[:-k]) & (np.hypot(x[k:] - x[:-k], y[k:] - y[:-k]) < distance_m) & (who[k:] != who[:-k])
        i = np.flatnonzero(near)
        hits.append(np.stack([order[i], order[i + k]], axis=1))
    return np.concatenate(hits) if hits else np.zeros((0, 2), dtype=np.int64)


def _window(time_s: np.ndarray, dist_m: np.ndarray, t_entry: float, pre_entry_s: float, pre_entry_m: float,
            max_pre_entry_s: float) -> int:
    """First frame kept: early enough for both pre_entry_s and pre_entry_m (where the road allows),
    but not more than max_pre_entry_s before entry (which still leaves >= pre_entry_s)."""
    by_time = np.flatnonzero(t_entry - time_s >= pre_entry_s)
    by_dist = np.flatnonzero(dist_m >= pre_entry_m)
    start_t = int(by_time[-1]) if len(by_time) else 0
    start_d = int(by_dist[-1]) if len(by_dist) else 0
    not_before = int(np.searchsorted(time_s, t_entry - max(max_pre_entry_s, pre_entry_s)))
    return max(min(start_t, start_d), not_before)


def label_vehicle(trajectory_id: str, plan: VehiclePlan, time_s: np.ndarray, front_xy_m: np.ndarray,
                  angle_deg: np.ndarray, speed_mps: np.ndarray, lane_ids: np.ndarray,
                  intersection: Intersection, step_length_s: float, pre_entry_s: float,
                  pre_entry_m: float, max_pre_entry_s: float = 20.0,
                  max_junction_standing_s: float = 60.0,
                  matcher: PathMatcher | None = None) -> tuple[Labelled | None, str | None]:
    """One vehicle's labelled trajectory, or None and the reason it was dropped (`matcher`: the
    intersection's, built once per recording)."""
    # A road that leaves the recording circle and comes back leaves a gap: keep the last stretch.
    gaps = np.flatnonzero(np.diff(time_s) > 1.5 * step_length_s)
    if len(gaps):
        k = int(gaps[-1]) + 1
        time_s, front_xy_m, angle_deg, speed_mps, lane_ids = (
            time_s[k:], front_xy_m[k:], angle_deg[k:], speed_mps[k:], lane_ids[k:])
    lane = (matcher or PathMatcher.of(intersection)).match(driven_lanes(lane_ids))
    if lane is None:
        return None, "no_virtual_lane"
    heading = sumo_angle_to_heading_rad(angle_deg)
    centre = centre_from_front(front_xy_m, heading, plan.length_m)
    goal = intersection.goals[intersection.goal_index(lane.goal_id)]
    crossed = np.flatnonzero(goal_crossings(centre, goal))
    if len(crossed) == 0:
        return None, "no_goal_crossing"
    end = int(crossed[0]) + 2  # through the first frame past the goal line
    # Entry: the centre crosses the entrance line (the end of the approach lanes). Distances run
    # along the vehicle's own path, so they need no projection onto a lane.
    entrance = next(e for e in intersection.entrances if e.entrance_id == lane.entrance_id)
    hit, frac = line_crossings(centre[:end], entrance.line_xy_m, entrance.heading_rad)
    hit = np.flatnonzero(hit)
    if len(hit) == 0:
        return None, "no_approach"
    i = int(hit[0])
    path_m = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(centre[:end], axis=0), axis=1))])
    s_entry = path_m[i] + frac[i] * (path_m[i + 1] - path_m[i])
    t_entry = float(time_s[i] + frac[i] * (time_s[i + 1] - time_s[i]))
    dist_m = s_entry - path_m
    start = _window(time_s[:end], dist_m, t_entry, pre_entry_s, pre_entry_m, max_pre_entry_s)
    sl = slice(start, end)
    speed = speed_mps.astype(float)
    # SUMO's acceleration is the speed change of the last step: the same, from the recorded speeds.
    accel = np.empty_like(speed)
    accel[1:] = np.diff(speed) / np.maximum(np.diff(time_s), 1e-9)
    accel[0] = accel[1] if len(accel) > 1 else 0.0
    jump, flip = implausible_steps(time_s[sl], centre[sl], heading[sl], speed[sl])
    if jump.any() or flip.any():
        return None, "implausible_motion"
    if longest_standing_s(time_s[sl], speed[sl], dist_m[sl] <= 0) > max_junction_standing_s:
        return None, "junction_stall"
    return Labelled(
        trajectory_id=trajectory_id,
        lane=lane,
        time_s=time_s[sl],
        centre_xy_m=centre[sl],
        heading_rad=heading[sl],
        speed_mps=speed[sl],
        accel_mps2=accel[sl],
        source_lane_ids=lane_ids[sl],
        dist_to_entry_m=dist_m[sl],
        time_to_entry_s=t_entry - time_s[sl],
        vehicle_class=plan.vehicle_class,
        is_curved=is_curved(heading[sl]),
    ), None


def label_recording(rec: Recording, plans: dict[str, VehiclePlan], intersection: Intersection, target: int,
                    step_length_s: float, pre_entry_s: float, pre_entry_m: float,
                    max_pre_entry_s: float = 20.0, max_junction_standing_s: float = 60.0
                    ) -> tuple[list[Labelled], Counter]:
    """Label the cleanly finished vehicles and keep, in arrival order, the first of every virtual
    lane and then the earliest others up to `target`; count the dropped ones."""
    dropped: Counter = Counter()
    dropped["collision"] = len(rec.collided)
    dropped["teleport"] = len(rec.teleported - rec.collided)
    starts, ends = run_bounds(rec.vehicle_ids)
    bounds = dict(zip(rec.vehicle_ids[starts], zip(starts, ends)))
    out = []
    matcher = PathMatcher.of(intersection)
    for vid in rec.finished:
        if vid not in bounds:
            dropped["never_recorded"] += 1
            continue
        a, b = bounds[vid]
        labelled, why = label_vehicle(
            f"{intersection.intersection_id}:{vid}", plans[vid], rec.time_s[a:b], rec.front_xy_m[a:b],
            rec.angle_deg[a:b], rec.speed_mps[a:b], rec.lane_ids[a:b], intersection, step_length_s,
            pre_entry_s, pre_entry_m, max_pre_entry_s, max_junction_standing_s, matcher)
        if labelled is None:
            dropped[why] += 1
        else:
            out.append(labelled)
    out = _without_close_encounters(out, dropped)
    keep = _cover_then_fill(out, target)
    dropped["surplus"] = len(out) - len(keep)
    return sorted(keep, key=lambda t: t.trajectory_id), +dropped


def _without_close_encounters(trajectories: list[Labelled], dropped: Counter) -> list[Labelled]:
    if len(trajectories) < 2:
        return trajectories
    owner = np.repeat(np.arange(len(trajectories)), [len(t.time_s) for t in trajectories])
    xy = np.concatenate([t.centre_xy_m for t in trajectories])
    pairs = close_pairs(np.concatenate([t.time_s for t in trajectories]), xy[:, 0], xy[:, 1], owner)
    bad = set(owner[pairs.ravel()].tolist())
    dropped["too_close"] += len(bad)
    return [t for k, t in enumerate(trajectories) if k not in bad]


def _cover_then_fill(in_arrival_order: list[Labelled], target: int) -> list[Labelled]:
    seen: set[str] = set()
    first = []
    for t in in_arrival_order:
        if t.lane.lane_id not in seen:
            seen.add(t.lane.lane_id)
            first.append(t.trajectory_id)
    chosen = set(first)
    for t in in_arrival_order:
        if len(chosen) >= target:
            break
        chosen.add(t.trajectory_id)
    return [t for t in in_arrival_order if t.trajectory_id in chosen]
