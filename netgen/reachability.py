"""Which exits a vehicle can still reach, from its position, heading and the map model alone.

Never from a recorded lane id (a SUMO lane, a map matcher's lanelet): no user of the model has one.
The approach lane is a virtual lane's upstream part: virtual lanes with the same `from_lane_id` (the
SUMO incoming lane, the lane graph's entrance lanelet) share it, and it leads to their exits. Approach
lanes are lane-change neighbours where they stand next to each other in their entrance's `lane_ids`
(every reader lists them in order across the road: SUMO by lane index, lane graphs right to left).

The rule, per frame: the lanes that hold it are those whose centerline lies within HALF_LANE_M and
runs within 90 degrees of its heading (or the nearest such lane where none is that close; none at
all beyond SCOPE_M). Before the entry (the nearest holding lane's arc length short of its entry):
`on_lane` is the exits the holding approach lanes lead to, `by_lane_change` adds those of the
approach lanes one lane change away per LANE_CHANGE_M of distance left to the entry. Inside the
junction and beyond, both are the exits of the holding virtual lanes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from netgen.geometry import project_to_polyline, wrap_angle
from netgen.intersection import Intersection

# One lane change per 30 m left to the entry: lane changes last 4.6 s on average (Toledo & Zohar 2007,
# "Modeling duration of lane changes", TRR 1999), about 30 m at the 20-25 km/h of a vehicle slowing
# for a junction; nearer the entry a driver has no room for one more.
LANE_CHANGE_M = 30.0
HALF_LANE_M = 1.6  # half of SUMO's default 3.2 m lane: a vehicle this close to a centerline is on that lane
SCOPE_M = 5.0  # as the stream's scope: farther from every centerline, a frame is on no lane of the junction
_CHUNK_FRAMES = 4096  # frames projected at once: [chunk, segments, 2] arrays stay a few tens of MB


@dataclass(frozen=True, eq=False)
class ApproachLanes:
    """The approach lanes of an intersection: A of them, each the upstream part of its virtual lanes."""

    lane_ids: tuple[str, ...]  # (A,) from_lane_id of each
    of_virtual_lane: np.ndarray  # (L,) index into lane_ids of each virtual lane's approach lane
    exits: np.ndarray  # (A, G) bool: approach lane a leads to goal g
    changes: np.ndarray  # (A, A) int: lane changes from a to b (-1: not on the same entrance)


def approach_lanes(inter: Intersection) -> ApproachLanes:
    """The approach lanes of `inter`, their exits and the lane changes between them."""
    ids = tuple(dict.fromkeys(v.from_lane_id for v in inter.lanes))
    index = {lane_id: a for a, lane_id in enumerate(ids)}
    of_lane = np.array([index[v.from_lane_id] for v in inter.lanes], dtype=np.int64)
    exits = np.zeros((len(ids), len(inter.goals)), dtype=bool)
    exits[of_lane, inter.lane_goal_index] = True
    changes = np.full((len(ids), len(ids)), -1, dtype=np.int64)
    np.fill_diagonal(changes, 0)
    for entrance in inter.entrances:
        place = {lane_id: k for k, lane_id in enumerate(entrance.lane_ids)}
        members = [a for a, lane_id in enumerate(ids) if lane_id in place]
        for a in members:
            for b in members:
                changes[a, b] = abs(place[ids[a]] - place[ids[b]])
    return ApproachLanes(ids, of_lane, exits, changes)


def project_frames(inter: Intersection, xy_m: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frenet s_m, d_m and the tangent heading of (N, 2) points on every virtual lane: three (N, L)."""
    xy_m = np.asarray(xy_m, dtype=float).reshape(-1, 2)
    n, n_lanes = len(xy_m), len(inter.lanes)
    s, d, tangent = (np.zeros((n, n_lanes)) for _ in range(3))
    for lo in range(0, n, _CHUNK_FRAMES):
        part = xy_m[lo:lo + _CHUNK_FRAMES]
        for i, lane in enumerate(inter.lanes):
            s[lo:lo + len(part), i], d[lo:lo + len(part), i], tangent[lo:lo + len(part), i] = \
                project_to_polyline(part, lane.centerline_xy_m)
    return s, d, tangent


@dataclass(frozen=True, eq=False)
class ReachabilityMap:
    """What the rule reads of an intersection, computed once (a stream calls the rule every update)."""

    entry_s_m: np.ndarray  # (L,) arc length of each virtual lane's entry line
    n_goals: int
    approach: ApproachLanes
    lane_goal: np.ndarray  # (L, G) 1.0 where virtual lane l leads to goal g
    lane_approach: np.ndarray  # (L, A) 1.0 where virtual lane l is the downstream part of approach lane a
    approach_exits: np.ndarray  # (A, G) ApproachLanes.exits as 1.0 / 0.0
    within: tuple[np.ndarray, ...]  # (A, A) for k = 0, 1, ...: 1.0 where b is at most k lane changes from a

    @classmethod
    def of(cls, inter: Intersection) -> "ReachabilityMap":
        ap = approach_lanes(inter)
        n_lanes, n_goals = len(inter.lanes), len(inter.goals)
        lane_goal = np.zeros((n_lanes, n_goals))
        lane_goal[np.arange(n_lanes), np.asarray(inter.lane_goal_index, dtype=np.int64).reshape(-1)] = 1.0
        lane_approach = np.zeros((n_lanes, len(ap.lane_ids)))
        lane_approach[np.arange(n_lanes), ap.of_virtual_lane] = 1.0
        most = int(ap.changes.max()) if ap.changes.size else 0
        within = tuple(((ap.changes >= 0) & (ap.changes <= k)).astype(float) for k in range(most + 1))
        return cls(np.array([v.entry_s_m for v in inter.lanes], dtype=float).reshape(-1), n_goals, ap,
                   lane_goal, lane_approach, ap.exits.astype(float), within)


def reachable_exits(inter: Intersection, xy_m: np.ndarray, heading_rad: np.ndarray | None = None,
                    *, lane_change_m: float = LANE_CHANGE_M) -> tuple[np.ndarray, np.ndarray]:
    """(on_lane, by_lane_change), both (N, G) bool, for (N, 2) positions and (N,) headings (NaN or None:
    any direction): the exits the lane each frame is on leads to, and those it can reach after the
    lane changes the distance left allows (module docstring). A row with no exit: no lane within SCOPE_M."""
    xy_m = np.asarray(xy_m, dtype=float).reshape(-1, 2)
    n = len(xy_m)
    heading = np.full(n, np.nan) if heading_rad is None else np.asarray(heading_rad, dtype=float).reshape(n)
    if n == 0 or not inter.lanes:
        empty = np.zeros((n, len(inter.goals)), dtype=bool)
        return empty, empty.copy()
    return reachable_from_projection(ReachabilityMap.of(inter), *project_frames(inter, xy_m), heading,
                                     lane_change_m=lane_change_m)


def reachable_from_projection(rm: ReachabilityMap, s_m: np.ndarray, d_m: np.ndarray, tangent_rad: np.ndarray,
                              heading_rad: np.ndarray, *, lane_change_m: float = LANE_CHANGE_M
                              ) -> tuple[np.ndarray, np.ndarray]:
    """reachable_exits from the frames' Frenet projection on every virtual lane (s_m from each lane's
    start, d_m, tangent heading: three (N, L)), for callers that have it already (the features, the stream)."""
    s, d, tangent = s_m, d_m, tangent_rad
    n, n_lanes = s.shape
    heading = np.asarray(heading_rad, dtype=float).reshape(n)
    if n == 0 or n_lanes == 0:
        empty = np.zeros((n, rm.n_goals), dtype=bool)
        return empty, empty.copy()
    along = ~(np.abs(wrap_angle(tangent - heading[:, None])) > np.pi / 2)  # NaN heading: every lane
    dist = np.where(along & np.isfinite(d), np.abs(d), np.inf)  # [N, L]
    nearest = dist.argmin(axis=1)  # [N]
    rows = np.arange(n)
    in_scope = dist[rows, nearest] <= SCOPE_M
    holds = dist <= HALF_LANE_M  # [N, L]
    holds[rows, nearest] = True
    holds &= in_scope[:, None]
    entry_s = rm.entry_s_m  # [L]
    left_m = entry_s[nearest] - s[rows, nearest]  # [N] distance left to the entry on the nearest lane
    approaching = in_scope & (left_m > 0)

    on_vlane = holds @ rm.lane_goal > 0  # [N, G] (bool @ float: a count)
    held_ap = (holds & (s < entry_s[None])) @ rm.lane_approach > 0  # [N, A] approach lanes holding it
    # lane changes left; more than the widest entrance has are as many as it has
    allowed = np.minimum(np.floor(np.maximum(left_m, 0.0) / lane_change_m), len(rm.within) - 1).astype(np.int64)
    if n == 1:  # a stream's one vehicle: no grouping
        reach_ap = held_ap @ rm.within[allowed[0]] > 0
    else:
        reach_ap = np.zeros_like(held_ap)  # [N, A]
        for k in np.unique(allowed):  # a few values (0, 1, 2 at 60 m): one [A, A] step per value, not per frame
            sel = allowed == k
            reach_ap[sel] = held_ap[sel] @ rm.within[k] > 0
    on_ap = held_ap @ rm.approach_exits > 0  # [N, G]
    by_ap = reach_ap @ rm.approach_exits > 0

    on_lane = np.where(approaching[:, None], on_ap, on_vlane)
    by_change = np.where(approaching[:, None], by_ap, on_vlane)
    return on_lane, by_change
