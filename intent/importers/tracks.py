"""The importers' common track type: one agent's recorded states in the map frame, and its sanity checks."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from netgen.geometry import wrap_angle
from simgen.label import implausible_steps

# The vehicle classes of the dataset layout (docs/dataset.md), as `simgen run` writes them.
VEHICLE_CLASSES = ("car", "van", "truck", "bus", "motorcycle")
MAX_GAP_FACTOR = 1.5  # a step longer than this many nominal steps splits a track
# Drop reasons of a source's tracks before any map matching (intent.importers.matching adds the rest).
NOT_A_VEHICLE = "not_a_vehicle"
UNKNOWN_AGENT_TYPE = "unknown_agent_type"
TIMESTAMPS_OUT_OF_ORDER = "timestamps_out_of_order"
NON_FINITE_STATE = "non_finite_state"  # a NaN or inf time, position, heading or speed (a hole in the source)


@dataclass(frozen=True, eq=False)
class Track:
    """One agent's states; arrays (T,) or (T, 2), sorted by time. `vehicle_class` None: not a vehicle."""

    track_id: str
    agent_type: str
    vehicle_class: str | None
    timestamp_s: np.ndarray
    xy_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray


def speed_from_positions(timestamp_s: np.ndarray, xy_m: np.ndarray) -> np.ndarray:
    """Speed (T,) by central differences where the source gives no velocity."""
    if len(timestamp_s) < 2:
        return np.zeros(len(timestamp_s))
    v = np.gradient(xy_m, timestamp_s, axis=0)  # [T, 2]
    return np.linalg.norm(v, axis=1)


def split_at_gaps(track: Track, step_s: float) -> list[Track]:
    """Split a track where frames are missing (occlusions), so every piece is evenly sampled."""
    dt = np.diff(track.timestamp_s)
    cuts = np.flatnonzero(dt > MAX_GAP_FACTOR * step_s) + 1
    if len(cuts) == 0:
        return [track]
    bounds = np.concatenate([[0], cuts, [len(track.timestamp_s)]])
    out = []
    for k, (a, b) in enumerate(zip(bounds[:-1], bounds[1:])):
        out.append(Track(track_id=f"{track.track_id}#{k}", agent_type=track.agent_type, vehicle_class=track.vehicle_class,
                         timestamp_s=track.timestamp_s[a:b], xy_m=track.xy_m[a:b], heading_rad=track.heading_rad[a:b],
                         speed_mps=track.speed_mps[a:b]))
    return out


def split_at_implausible_steps(track: Track) -> list[Track]:
    """Split a track after every step no vehicle drives (simgen.label.implausible_steps, the rule simgen
    validate holds a dataset to): a tracker's jump or a heading turned more than 90 deg in a frame breaks
    the track as a gap does; each piece is matched on its own (TAF-BW: a tracker's first frames, a
    standing vehicle's heading thrown about)."""
    jump, flip = implausible_steps(track.timestamp_s, track.xy_m, track.heading_rad, track.speed_mps)
    cuts = np.flatnonzero(jump | flip) + 1
    if len(cuts) == 0:
        return [track]
    bounds = np.concatenate([[0], cuts, [len(track.timestamp_s)]])
    return [Track(track_id=f"{track.track_id}~{k}", agent_type=track.agent_type, vehicle_class=track.vehicle_class,
                  timestamp_s=track.timestamp_s[a:b], xy_m=track.xy_m[a:b], heading_rad=track.heading_rad[a:b],
                  speed_mps=track.speed_mps[a:b]) for k, (a, b) in enumerate(zip(bounds[:-1], bounds[1:]))]


def count(dropped: dict[str, int], reason: str, n: int = 1) -> None:
    """Add n tracks dropped for `reason` to a manifest's `dropped` counts."""
    dropped[reason] = dropped.get(reason, 0) + n


def vehicle_class_of(kind: str, type_map: dict[str, str | None], dropped: dict[str, int]) -> str | None:
    """Our vehicle class of a source's agent type; None, with the drop counted, for unknown types and non-vehicles."""
    if kind not in type_map:
        count(dropped, UNKNOWN_AGENT_TYPE)
        return None
    if type_map[kind] is None:
        count(dropped, NOT_A_VEHICLE)
    return type_map[kind]


def usable_states(timestamp_s: np.ndarray, arrays: tuple[np.ndarray, ...], dropped: dict[str, int]) -> bool:
    """Whether a track's time and state arrays are finite and its time increases; else the drop counted.

    NaN must be caught first: a comparison with it is False, so it slips through every later test."""
    if not (np.isfinite(timestamp_s).all() and all(np.isfinite(a).all() for a in arrays)):
        count(dropped, NON_FINITE_STATE)
        return False
    if np.any(np.diff(timestamp_s) <= 0):
        count(dropped, TIMESTAMPS_OUT_OF_ORDER)
        return False
    return True


def orient_by_motion(xy_m: np.ndarray, axis_rad: np.ndarray, window: int = 5, min_move_m: float = 1.0) -> np.ndarray:
    """Headings (T,) from an orientation known only modulo pi (a box axis): the axis made continuous
    (no step turns by pi/2 or more), then turned by pi as a whole where most of its moving frames point
    against the motion (the displacement over +-`window` frames, where that is at least `min_move_m`);
    with no moving frame, as given."""
    axis_rad = np.asarray(axis_rad, dtype=float)
    n = len(axis_rad)
    if n < 2:
        return axis_rad
    i = np.arange(n)
    step = xy_m[np.minimum(i + window, n - 1)] - xy_m[np.maximum(i - window, 0)]  # [T, 2]
    moving = np.flatnonzero(np.hypot(step[:, 0], step[:, 1]) >= min_move_m)
    if not len(moving):
        return axis_rad
    # A vehicle turns far less than pi/2 in one frame, so the axis's pi ambiguity is one for the whole
    # track: choosing it frame by frame from a noisy motion flips single frames (TAF-BW k733_2018).
    # A reversing vehicle keeps its heading so.
    axis = axis_rad[0] + np.concatenate([[0.0], np.cumsum(wrap_angle(2.0 * np.diff(axis_rad)) / 2.0)])
    motion = np.arctan2(step[moving, 1], step[moving, 0])
    against = np.count_nonzero(np.cos(axis[moving] - motion) < 0) > len(moving) / 2
    return wrap_angle(axis + (np.pi if against else 0.0))
