"""`simgen compare`: do simulated drivers approach a turn like real ones?

Over the last `WINDOW_S` seconds before the junction entry (0 < time_to_entry_s <= 5), per turn
class of the labelled virtual lane (left / straight / right / u-turn), five quantities from the
*recorded* state (what a perception system sees; real data has recorded == true):

- `speed_mps`;
- `decel_mps2`: minus the change of speed over `RATE_SPAN_S`, from the speed column on both sides
  (not `accel_mps2`: SUMO's is one 0.04 s step, the importers' a 10 Hz central difference, so the
  two would differ by their noise alone);
- `offset_m`: signed lateral offset from the labelled lane's centerline (left > 0);
- `heading_error_rad`: recorded heading minus the centerline's tangent, wrapped (left > 0);
- `lane_position`: the offset as a fraction of half the entrance's mean lane width, so that -1 / +1
  are the lane's right / left edges whatever the map's lane widths (US lanes are wider than the
  library's): whether drivers ride centred or lean to a side. |lane_position| > 1 is a vehicle
  still on a neighbour lane (a late lane change).

Each trajectory weighs the same, whatever its frame rate (25 Hz simulated, 10 Hz real) or how much
of the window it was recorded for. Distances are 1-D Wasserstein-1 between those weighted
distributions, in the quantity's unit. Dimensions: N frames, R trajectories, L virtual lanes,
C turn classes, B time bins.
"""

from __future__ import annotations

import argparse
import functools
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from netgen.errors import InputError
from netgen.geometry import arc_length_m, point_at_s, project_to_polyline, wrap_angle
from netgen.intersection import Intersection, VirtualLane
from netgen.io import (FIGURE, atomic_path, atomic_write_text, check_output_file, has_keys, is_within, json_result,
                       output_dir)
from simgen.dataset import (CURVED_THRESHOLD_DEG, SPLIT_ALIASES, read_frames, read_manifest, read_map,
                            sorted_columns)

GENERATOR = "simgen compare"
COMPARE_JSON = json_result(GENERATOR, has_keys("window_s", "datasets", "distances"))
WINDOW_S = 5.0
BIN_S = 0.5  # the figure's and the JSON's profiles: one median per half second of time to entry
RATE_SPAN_S = 0.5  # deceleration: speed change over this span, centred on the frame
TURN_CLASSES = ("left", "straight", "right", "u-turn")
# A lane turning by at most the curved threshold goes straight (the dataset's own straight / curved
# rule, applied to the lane); beyond UTURN_DEG (the map readers' u-turn rule, netgen.sumo_net and
# netgen.lanegraph) it turns round; in between the sign says left (ccw) or right.
STRAIGHT_MAX_DEG = CURVED_THRESHOLD_DEG
UTURN_DEG = 150.0
TANGENT_SPAN_M = 5.0  # the lane's heading at entry and exit: over this much centerline
NOISE_DRAWS = 30  # subsamples behind each sampling-noise distance (seeded: the same JSON every run)
STOPPED_MPS = 0.5  # simgen stats' threshold: below it a vehicle waits (a queue, a yield)
BRAKING_MPS2 = 1.0  # a frame slowing (or speeding up) harder than this counts as braking (accelerating)
QUANTITIES = {
    "speed_mps": "speed [m/s]",
    "decel_mps2": "deceleration [m/s²]",
    "offset_m": "lateral offset from the lane centre [m], left > 0",
    "heading_error_rad": "heading to the lane [rad], left > 0",
    "lane_position": "offset / half lane width (-1 right edge, +1 left edge)",
}
_COLUMNS = ["trajectory_id", "frame", "timestamp_s", "x_m", "y_m", "heading_rad", "speed_mps", "time_to_entry_s",
            "lane_label_id"]
_LEVELS = np.linspace(0.0, 1.0, 201)  # the CDF curves are drawn through these quantiles


def _bin_edges_s() -> np.ndarray:
    """[B+1] the profiles' time-to-entry bin edges, 0 to WINDOW_S."""
    return np.arange(0.0, WINDOW_S + BIN_S / 2, BIN_S)


@dataclass(frozen=True, eq=False)
class Samples:
    """Window frames of one dataset: [N] arrays, and per trajectory [R] its class (index into TURN_CLASSES)."""

    name: str
    split: str
    traj: np.ndarray  # [N] index of the frame's trajectory
    traj_class: np.ndarray  # [R]
    time_to_entry_s: np.ndarray  # [N]
    values: dict[str, np.ndarray]  # quantity -> [N], NaN where undefined
    skipped: dict[str, int]  # trajectories left out, by reason

    def in_class(self, c: int, quantity: str) -> np.ndarray:
        """[N] class c's frames where the quantity is defined."""
        return (self.traj_class[self.traj] == c) & np.isfinite(self.values[quantity])

    @functools.cache  # asked for the same class and quantity by the distances, the sides, the profiles, the figure
    def of_class(self, c: int, quantity: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(values, weights, time to entry) of class c's finite frames; weights sum to 1 per trajectory."""
        keep = self.in_class(c, quantity)
        return self.values[quantity][keep], trajectory_weights(self.traj[keep]), self.time_to_entry_s[keep]

    def trajectories_in(self, c: int) -> int:
        return int(np.unique(self.traj[self.traj_class[self.traj] == c]).size)


# --- pure parts ----------------------------------------------------------------------------------

def lane_turn_rad(lane: VirtualLane) -> float:
    """Signed heading change (left > 0) of a virtual lane from its entry to its goal line."""
    line = lane.centerline_xy_m
    length = arc_length_m(line)[-1]

    def tangent(s0: float, s1: float) -> float:
        lo = min(max(s0, 0.0), length - 1.0)  # at least 1 m of centerline, even where it is not extended
        hi = min(max(s1, lo + 1.0), length)
        a, b = point_at_s(line, np.array([lo, hi]))
        return math.atan2(b[1] - a[1], b[0] - a[0])

    return float(wrap_angle(tangent(lane.exit_s_m, lane.exit_s_m + TANGENT_SPAN_M)
                            - tangent(lane.entry_s_m - TANGENT_SPAN_M, lane.entry_s_m)))


def turn_classes(turn_rad: np.ndarray, is_uturn: np.ndarray) -> np.ndarray:
    """[L] index into TURN_CLASSES of lanes turning by turn_rad [L]; a map's u-turn flag [L] wins."""
    deg = np.degrees(np.asarray(turn_rad, dtype=float))
    return np.select([np.asarray(is_uturn, bool) | (np.abs(deg) > UTURN_DEG), deg > STRAIGHT_MAX_DEG,
                      deg >= -STRAIGHT_MAX_DEG], [3, 0, 1], default=2)


def half_lane_widths_m(intersection: Intersection) -> dict[str, float]:
    """Entrance id -> half its mean lane width (its entrance line spans its lanes)."""
    return {e.entrance_id: float(np.linalg.norm(e.line_xy_m[1] - e.line_xy_m[0])) / (2 * len(e.lane_ids))
            for e in intersection.entrances if e.lane_ids}


def approach_line(lane: VirtualLane) -> np.ndarray:
    """(P, 2) the centerline up to the entry: frames before the entry must not snap onto the connector
    or exit (a u-turn's exit runs beside its approach)."""
    line = lane.centerline_xy_m
    s = arc_length_m(line)
    inside = s < lane.entry_s_m
    return np.concatenate([line[inside], point_at_s(line, lane.entry_s_m)]) if inside.sum() >= 1 else line[:2]


def decel_mps2(t_s: np.ndarray, speed_mps: np.ndarray, offsets: np.ndarray, span_s: float = RATE_SPAN_S
               ) -> np.ndarray:
    """[N] minus the speed change over span_s centred on each frame (shorter at a trajectory's ends),
    for frames sorted by trajectory and time with offsets [R+1]; NaN for a one-frame trajectory."""
    n_per = np.diff(offsets)
    traj = np.repeat(np.arange(len(n_per)), n_per)  # [N]
    t_rel = t_s - t_s[offsets[:-1]][traj]  # source clocks can be 3e8 s: relative keeps the precision
    gap = (t_rel.max(initial=0.0) if len(t_rel) else 0.0) + 2 * span_s + 1.0
    key = traj * gap + t_rel  # sorted; no window reaches into the next trajectory
    lo = np.searchsorted(key, key - span_s / 2, side="left")
    hi = np.searchsorted(key, key + span_s / 2, side="right") - 1
    dt = t_s[hi] - t_s[lo]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(dt > 0, -(speed_mps[hi] - speed_mps[lo]) / np.where(dt > 0, dt, 1.0), np.nan)


def trajectory_weights(traj: np.ndarray) -> np.ndarray:
    """[N] 1 / (frames of the same trajectory): each trajectory weighs 1."""
    _, inverse, counts = np.unique(traj, return_inverse=True, return_counts=True)
    return 1.0 / counts[inverse]


def weighted_quantiles(x: np.ndarray, w: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Quantiles q [K] of a weighted sample (the inverse of its step CDF); NaN for an empty one."""
    q = np.asarray(q, dtype=float)
    if len(x) == 0:
        return np.full(q.shape, np.nan)
    order = np.argsort(x, kind="stable")
    cdf = np.cumsum(w[order]) / np.sum(w)  # [N]
    return x[order][np.minimum(np.searchsorted(cdf, q * (1 - 1e-12), side="left"), len(x) - 1)]


def wasserstein1(x: np.ndarray, y: np.ndarray, wx: np.ndarray | None = None, wy: np.ndarray | None = None) -> float:
    """Wasserstein-1 distance of two weighted 1-D samples: the integral of |F_x - F_y|, which is the
    integral over quantile levels of |F_x^-1 - F_y^-1|, exactly; NaN if either is empty."""
    if len(x) == 0 or len(y) == 0:
        return float("nan")
    wx = np.ones(len(x)) if wx is None else np.asarray(wx, dtype=float)
    wy = np.ones(len(y)) if wy is None else np.asarray(wy, dtype=float)
    ox, oy = np.argsort(x), np.argsort(y)
    xs, ys = x[ox], y[oy]
    cx, cy = np.cumsum(wx[ox]) / wx.sum(), np.cumsum(wy[oy]) / wy.sum()
    grid = np.union1d(xs, ys)  # [K] every step of either CDF
    fx = np.concatenate([[0.0], cx])[np.searchsorted(xs, grid, side="right")]
    fy = np.concatenate([[0.0], cy])[np.searchsorted(ys, grid, side="right")]
    return float(np.sum(np.abs(fx - fy)[:-1] * np.diff(grid)))


def sampling_noise(s: Samples, c: int, quantity: str, n_traj: int, rng: np.random.Generator,
                   draws: int = NOISE_DRAWS) -> float:
    """The 95th percentile of Wasserstein-1 between n_traj trajectories drawn from s and all of s: how
    far a real set that small lies from the simulation by chance alone; NaN if s has no more than n_traj."""
    keep = s.in_class(c, quantity)
    v, traj = s.values[quantity][keep], s.traj[keep]
    ids = np.unique(traj)
    if n_traj < 1 or len(ids) <= n_traj:
        return float("nan")
    w = trajectory_weights(traj)
    dist = []
    for _ in range(draws):
        sub = np.isin(traj, rng.choice(ids, n_traj, replace=False))
        dist.append(wasserstein1(v[sub], v, w[sub], w))
    return float(np.percentile(dist, 95))


def weighted_profile(v: np.ndarray, w: np.ndarray, t_s: np.ndarray, edges_s: np.ndarray) -> np.ndarray:
    """[B, 3] the 25th, 50th and 75th percentiles of v per time-to-entry bin (edges [B+1]); NaN where empty."""
    b = np.searchsorted(edges_s, t_s, side="left") - 1  # bins (lo, hi]: the window starts above 0
    out = np.full((len(edges_s) - 1, 3), np.nan)
    for k in range(len(edges_s) - 1):
        inside = b == k
        if inside.any():
            out[k] = weighted_quantiles(v[inside], w[inside], np.array([0.25, 0.5, 0.75]))
    return out


# --- from a dataset --------------------------------------------------------------------------------

def intersection_samples(data_dir: Path, intersection_id: str) -> tuple[dict[str, np.ndarray], dict[str, int]]:
    """One shard's window frames: [N] columns (trajectory_id, time_to_entry_s, class per frame, the
    quantities) and the trajectories left out by reason."""
    intersection = read_map(data_dir, intersection_id)
    table = read_frames(data_dir, intersection_id, _COLUMNS)
    cols, offsets = sorted_columns(table, tuple(_COLUMNS))
    speed = cols["speed_mps"].astype(float)
    decel = decel_mps2(cols["timestamp_s"].astype(float), speed, offsets)  # the whole trajectory: edges have neighbours
    tte = cols["time_to_entry_s"].astype(float)
    frames = np.flatnonzero((tte > 0) & (tte <= WINDOW_S))  # [N]
    label = cols["lane_label_id"][frames]
    lanes = {v.lane_id: v for v in intersection.lanes}
    half_width = half_lane_widths_m(intersection)
    n = len(frames)
    offset, heading_err, position = np.full(n, np.nan), np.full(n, np.nan), np.full(n, np.nan)
    cls = np.full(n, -1, dtype=np.int64)
    ids = cols["trajectory_id"][frames]  # [N]
    has_label = np.not_equal(label, None)  # [N] a null label reads back as None
    skipped = {"no_window_frames": int(len(offsets) - 1 - len(np.unique(ids))),  # offsets: [R+1], sorted ids
               "no_lane_label": int(len(np.unique(ids[~has_label]))), "label_not_in_map": 0}
    for lane_id in np.unique(label[has_label]):
        rows = np.flatnonzero(label == lane_id)
        lane = lanes.get(lane_id)
        if lane is None:
            skipped["label_not_in_map"] += int(len(np.unique(ids[rows])))
            continue
        xy = np.stack([cols["x_m"][frames[rows]], cols["y_m"][frames[rows]]], axis=1)  # [n, 2]
        _, d, tangent = project_to_polyline(xy, approach_line(lane))
        offset[rows] = d
        heading_err[rows] = wrap_angle(cols["heading_rad"][frames[rows]] - tangent)
        position[rows] = d / half_width.get(lane.entrance_id, np.nan)
        cls[rows] = turn_classes(np.array([lane_turn_rad(lane)]), np.array([lane.is_uturn]))[0]
    keep = cls >= 0
    return ({"trajectory_id": ids[keep], "time_to_entry_s": tte[frames][keep], "class": cls[keep],
             "speed_mps": speed[frames][keep], "decel_mps2": decel[frames][keep], "offset_m": offset[keep],
             "heading_error_rad": heading_err[keep], "lane_position": position[keep]}, skipped)


def dataset_samples(data_dir: Path, split: str, progress: bool = False) -> Samples:
    """The window frames of every intersection in a split ('all' for an imported dataset)."""
    from tqdm import tqdm

    data_dir = Path(data_dir)
    if not data_dir.is_dir():
        raise InputError(f"{data_dir}: no such dataset folder")
    manifest = read_manifest(data_dir)
    ids = manifest.ids_in(split)
    if not ids:
        splits = sorted({str(i["split"]) for i in manifest.intersections.values()})
        raise InputError(f"{data_dir / 'manifest.json'}: no intersection in split {split!r} "
                         f"(it has {', '.join(splits) or 'none'})")
    parts, skipped = [], {}
    for iid in tqdm(ids, desc=f"compare {data_dir.name}", unit="intersection", file=sys.stderr,
                    disable=None if progress else True):
        part, why = intersection_samples(data_dir, iid)
        parts.append(part)
        skipped = {k: skipped.get(k, 0) + v for k, v in why.items()}
    cat = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    tids, traj = np.unique(cat["trajectory_id"], return_inverse=True)  # [R], [N]
    traj_class = np.zeros(len(tids), dtype=np.int64)
    traj_class[traj] = cat["class"]
    return Samples(name=data_dir.name, split=split, traj=traj, traj_class=traj_class,
                   time_to_entry_s=cat["time_to_entry_s"], values={q: cat[q] for q in QUANTITIES}, skipped=skipped)


def _side(s: Samples, c: int, quantity: str) -> dict:
    v, w, _ = s.of_class(c, quantity)
    q25, median, q75 = weighted_quantiles(v, w, np.array([0.25, 0.5, 0.75]))
    out = {"trajectories": s.trajectories_in(c), "frames": int(len(v)), "median": _num(median),
           "q25": _num(q25), "q75": _num(q75)}
    share = (lambda m: _num(np.sum(w[m]) / np.sum(w)) if len(v) else None)
    if quantity == "speed_mps":
        out["stopped_share"] = share(v < STOPPED_MPS)
    if quantity == "decel_mps2":
        out["braking_share"], out["accelerating_share"] = share(v > BRAKING_MPS2), share(v < -BRAKING_MPS2)
    return out


def compare(sim: Samples, reals: list[Samples]) -> dict:
    """Per real dataset, turn class and quantity: Wasserstein-1 to the simulation, counts and medians;
    and per dataset the quartiles per time-to-entry bin."""
    edges = _bin_edges_s()
    names = _unique_names([sim, *reals])
    out = {"window_s": WINDOW_S, "bin_edges_s": edges.round(3).tolist(), "rate_span_s": RATE_SPAN_S,
           "turn_classes": {"straight_max_deg": STRAIGHT_MAX_DEG, "uturn_min_deg": UTURN_DEG},
           "quantities": QUANTITIES, "weighting": "each trajectory weighs 1", "stopped_mps": STOPPED_MPS,
           "braking_mps2": BRAKING_MPS2,
           "noise_95": f"95th percentile of the distance of {NOISE_DRAWS} random sets of as many simulated "
                       "trajectories as the real set has, to the whole simulation",
           "datasets": {n: {"split": s.split, "trajectories": int(len(s.traj_class)), "skipped": s.skipped,
                            "role": "sim" if s is sim else "real"} for n, s in zip(names, [sim, *reals])},
           "distances": {}, "profiles": {}}
    rng = np.random.default_rng(0)
    for name, real in zip(names[1:], reals):
        out["distances"][name] = {
            cls: {q: {"wasserstein": _num(_distance(sim, real, c, q)),
                      "noise_95": _num(sampling_noise(sim, c, q, real.trajectories_in(c), rng)),
                      "sim": _side(sim, c, q), "real": _side(real, c, q)} for q in QUANTITIES}
            for c, cls in enumerate(TURN_CLASSES)}
    for name, s in zip(names, [sim, *reals]):
        out["profiles"][name] = {cls: {q: _profile_json(s, c, q, edges) for q in QUANTITIES}
                                 for c, cls in enumerate(TURN_CLASSES)}
    return out


def _distance(a: Samples, b: Samples, c: int, q: str) -> float:
    (x, wx, _), (y, wy, _) = a.of_class(c, q), b.of_class(c, q)
    return wasserstein1(x, y, wx, wy)


def _num(x: float) -> float | None:
    return None if not np.isfinite(x) else round(float(x), 4)


def _profile_json(s: Samples, c: int, q: str, edges: np.ndarray) -> dict:
    p = weighted_profile(*s.of_class(c, q), edges)
    return {k: [_num(x) for x in p[:, j]] for j, k in enumerate(("q25", "median", "q75"))}


def _unique_names(samples: list[Samples]) -> list[str]:
    names = []
    for s in samples:
        name, k = s.name, 2
        while name in names:
            name, k = f"{s.name}#{k}", k + 1
        names.append(name)
    return names


# --- the figure ------------------------------------------------------------------------------------

_PROFILE_ROWS = ("speed_mps", "decel_mps2")
_SHORT = {"speed_mps": "speed [m/s]", "decel_mps2": "deceleration [m/s²]\n(> 0: slowing)",
          "offset_m": "lateral offset [m]\n(left > 0)", "heading_error_rad": "heading to the lane [rad]\n(left > 0)",
          "lane_position": "offset / half lane width\n(±1: the lane's edges)"}


def plot_comparison(sim: Samples, reals: list[Samples], path: Path) -> Path:
    """One PNG: a row of CDFs per quantity (with each real set's Wasserstein-1 to the simulation) and a
    row of median-per-bin curves for speed and deceleration, a column per turn class."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    names = _unique_names([sim, *reals])
    colours = ["black"] + [f"C{k}" for k in range(len(reals))]
    rows = [*QUANTITIES, *(f"{q}@tte" for q in _PROFILE_ROWS)]
    fig = Figure(figsize=(3.6 * len(TURN_CLASSES), 2.3 * len(rows)))
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(rows), len(TURN_CLASSES), squeeze=False)
    edges = _bin_edges_s()
    mids = 0.5 * (edges[1:] + edges[:-1])
    for c, cls in enumerate(TURN_CLASSES):
        for r, row in enumerate(rows):
            ax = axes[r, c]
            q = row.split("@")[0]
            profile = row.endswith("@tte")
            lo_hi = []
            for s, name, colour in zip([sim, *reals], names, colours):
                v, w, t = s.of_class(c, q)
                if len(v) == 0:
                    continue
                label = f"{name} (n={s.trajectories_in(c)})"
                if profile:
                    p = weighted_profile(v, w, t, edges)
                    ax.plot(mids, p[:, 1], color=colour, marker=".", label=label)
                    ax.fill_between(mids, p[:, 0], p[:, 2], color=colour, alpha=0.12, linewidth=0)
                else:
                    qs = weighted_quantiles(v, w, _LEVELS)
                    ax.plot(qs, _LEVELS, color=colour, drawstyle="steps-post", label=label)
                    lo_hi.append((qs[2], qs[-3]))
            if lo_hi:  # 1st to 99th percentile: a few off-lane frames would squash the rest
                lo, hi = min(a for a, _ in lo_hi), max(b for _, b in lo_hi)
                pad = 0.05 * (hi - lo) or 0.1
                ax.set_xlim(lo - pad, hi + pad)
                dist = [(name, _distance(sim, real, c, q)) for name, real in zip(names[1:], reals)]
                text = "\n".join(f"W1 {name}: {d:.3g}" for name, d in dist if np.isfinite(d))
                if text:
                    ax.text(0.98, 0.04, text, transform=ax.transAxes, ha="right", va="bottom", fontsize=7,
                            bbox={"facecolor": "white", "alpha": 0.8, "linewidth": 0})
            unit = _SHORT[q]
            if profile:
                ax.set_xlim(WINDOW_S, 0.0)  # time runs left to right, towards the entry
                if r == len(rows) - 1:
                    ax.set_xlabel("time to entry [s]", fontsize=8)
                if c == 0:
                    ax.set_ylabel(f"median {unit}, band: quartiles", fontsize=8)
            elif c == 0:
                ax.set_ylabel(f"CDF of {unit}", fontsize=8)
            if r == 0:
                ax.set_title(cls, fontsize=11)
                if ax.lines:  # once per class: the counts; a fixed corner, "best" costs seconds
                    ax.legend(fontsize=7, loc="upper left")
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
    fig.suptitle(f"Last {WINDOW_S:g} s before the junction entry, per turn class: simulated ({names[0]}, black) vs "
                 "real; CDF rows: x = the quantity; each trajectory weighs 1", fontsize=11)
    fig.subplots_adjust(left=0.07, right=0.99, bottom=0.03, top=0.95, wspace=0.2, hspace=0.3)  # tight_layout: seconds
    path = Path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=80)
    return path


def format_table(result: dict) -> str:
    """The distances as text: one line per real dataset and class, one column per quantity."""
    head = f"{'real':14s} {'class':9s} {'n sim':>6s} {'n real':>6s} " + " ".join(f"{q:>17s}" for q in QUANTITIES)
    lines = [f"Wasserstein-1 distance, simulation vs real, last {result['window_s']:g} s before the entry "
             "(in brackets: what as few simulated trajectories give by chance, 95th percentile)", head]
    for name, per_class in result["distances"].items():
        for cls, per_q in per_class.items():
            first = per_q["speed_mps"]
            cells = [f"{_cell(per_q[q]):>17s}" for q in QUANTITIES]
            lines.append(f"{name:14s} {cls:9s} {first['sim']['trajectories']:6d} {first['real']['trajectories']:6d} "
                         + " ".join(cells))
    return "\n".join(lines)


def _cell(entry: dict) -> str:
    if entry["wasserstein"] is None:
        return "-"
    noise = "" if entry["noise_95"] is None else f" ({entry['noise_95']:.3f})"
    return f"{entry['wasserstein']:.3f}{noise}"


# --- command line ----------------------------------------------------------------------------------

def register(subparsers) -> None:
    """Add `compare` to the simgen command line."""
    p = subparsers.add_parser(
        "compare", help="simulated vs real drivers before a turn: distributions, distances, one figure",
        description=f"Over the last {WINDOW_S:g} s before the junction entry, per turn class of the driven "
        "virtual lane (left / straight / right / u-turn): speed, deceleration, lateral offset, heading to the "
        "lane and position in the lane of a simulated dataset against each real one. Writes compare.json "
        "(Wasserstein-1 distances, counts, medians, profiles) and compare.png to OUT.")
    p.add_argument("--sim", type=Path, required=True, metavar="DATA", help="simulated dataset folder")
    p.add_argument("--real", type=Path, required=True, action="append", metavar="DATA",
                   help="real dataset folder (intent import), all of its splits; repeat for several")
    p.add_argument("--split", default="test", choices=tuple(SPLIT_ALIASES),
                   help="split of the simulated dataset (default: test = unseen)")
    p.add_argument("--out", type=Path, required=True, metavar="DIR", help="folder for compare.json and compare.png")
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=True, help="progress bars")
    p.set_defaults(func=_cmd)


def check_compare_out(out: Path, inputs: list[Path]) -> None:
    """InputError unless compare.json and compare.png may be written in out: where nothing is, or over
    those of an earlier compare; never inside an input dataset."""
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: exists and is not a folder")
    for data in inputs:
        if is_within(out, data):
            raise InputError(f"--out {out}: lies inside the input dataset {data}; nothing written")
    check_output_file(out / "compare.json", COMPARE_JSON, inputs)
    check_output_file(out / "compare.png", FIGURE, inputs)


def result_json(result: dict) -> str:
    """compare.json: the result, marked as ours."""
    return json.dumps({"generator": GENERATOR, **result}, indent=1, allow_nan=False)


def _cmd(args: argparse.Namespace) -> int:
    for data in (args.sim, *args.real):  # every input before the first long read
        if not Path(data).is_dir():
            raise InputError(f"{data}: no such dataset folder")
        read_manifest(data)
    check_compare_out(args.out, [args.sim, *args.real])
    sim = dataset_samples(args.sim, args.split, progress=args.progress)
    reals = [dataset_samples(r, "all", progress=args.progress) for r in args.real]
    result = compare(sim, reals)
    result["datasets"] = {k: {**v, "data": str(p)} for (k, v), p in zip(result["datasets"].items(),
                                                                         [args.sim, *args.real])}
    with output_dir(args.out) as out:
        atomic_write_text(out / "compare.json", result_json(result))
        plot_comparison(sim, reals, out / "compare.png")
    print(format_table(result))
    print(f"simgen compare: wrote {args.out / 'compare.json'} and {args.out / 'compare.png'}")
    return 0
