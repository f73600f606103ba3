"""Robustness of one checkpoint to the data it may meet: 10 Hz tracks, perception noise, a missing centerline.

Each variant of a split is written as a derived dataset in the simgen.dataset layout and scored
with intent.evaluate.evaluate_checkpoint:

- `clean`: the dataset as is (evaluated in place, like `intent eval`);
- `10hz`: every trajectory resampled at t0 + k * 0.1 s of its own clock (t0 = its first frame):
  positions and the other continuous columns linearly interpolated, headings on the circle,
  labels and names from the nearest frame; the manifest says 0.1 s, so the features pick their lag;
- `noise`: Gaussian noise on the recorded positions and headings and randomly dropped frames (never
  a trajectory's first or last, as simgen.noise does), from a seeded numpy Generator; labels stay;
- `missing-lane`: one derived intersection `<id>--nolane<k>` per (intersection, driven lane k): the
  map without that virtual lane, holding the trajectories that drove it (paper Fig. 5a). Their lane
  labels no longer name a lane of the map, so every frame is unlabelled and lane recall is null.

The transformations are pure functions over whole frame arrays; only `write_variant` and
`run_robustness` read and write files. Derived datasets live in a temporary folder (or --work, which
WORK_MARKER makes ours: only an absent or empty folder, or one of ours, is used), and
their feature cache is kept inside it (INTENT_CACHE_DIR), so nothing outlives the run.
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
import zlib
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np

from netgen.errors import InputError
from netgen.geometry import wrap_angle
from netgen.intersection import Intersection
from netgen.io import atomic_write_text, check_output_folder, json_written_by, output_dir
from netgen.config import NON_NEGATIVE, Range, check_fields
from intent.perception_noise import add_noise
from simgen.dataset import (SPLIT_ALIASES, Manifest, check_id, frames_table, read_frames, read_manifest, read_map,
                            sorted_columns, trajectory_frames, write_manifest, write_shard)

ROBUST_VERSION = "1"
GENERATOR = "intent-robust"
VARIANTS = ("clean", "10hz", "noise", "missing-lane")
RESAMPLE_STEP_S = 0.1
# Continuous columns follow the motion between two frames; time and distance to the entry are linear
# in time, so interpolating them keeps the --max-time-to-entry-s window and the distance bins exact.
LINEAR_COLUMNS = ("x_m", "y_m", "x_true_m", "y_true_m", "speed_mps", "accel_mps2", "dist_to_entry_m",
                  "time_to_entry_s")
ANGLE_COLUMNS = ("heading_rad", "heading_true_rad")
SUMMARY_KEYS = ("model", "goal_readout", "split", "goal_recall", "lane_recall", "goal_recall_straight",
                "goal_recall_curved", "lane_recall_straight", "lane_recall_curved", "goal_recall_before_entry",
                "lane_recall_before_entry", "goal_recall_in_junction", "lane_recall_in_junction", "frames",
                "frames_straight", "frames_curved", "frames_lane_labelled", "trajectories", "intersections",
                "frame_window", "max_time_to_entry_s", "by_time_to_entry_s", "goal_calibration", "lane_calibration",
                "goal_settled", "lane_settled")

Columns = dict[str, np.ndarray]


@dataclass(frozen=True)
class NoiseSpec:
    """Perception noise of the `noise` variant."""

    position_sigma_m: float = 0.3
    heading_sigma_deg: float = 2.0
    drop_prob: float = 0.05

    def check(self) -> "NoiseSpec":
        check_fields(self, NOISE_RANGES, lambda name: "--" + name.replace("_", "-"))
        return self


NOISE_RANGES: dict[str, Range] = {"position_sigma_m": NON_NEGATIVE, "heading_sigma_deg": NON_NEGATIVE,
                                  "drop_prob": Range(0.0, 1.0, hi_open=True)}  # 1 would drop every frame


# --- pure transformations ----------------------------------------------------------------------


def resample_index(timestamp_s: np.ndarray, traj_start: np.ndarray, step_s: float
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Samples at t0 + k*step_s within each trajectory (sorted frames, offsets `traj_start` (n+1,)).

    Returns (new timestamps (M,), new offsets (n+1,), left source frame (M,), weight (M,) in [0, 1]):
    a sample lies between source frames left and left+1 at fraction weight.
    """
    t = np.asarray(timestamp_s, dtype=float)
    traj_start = np.asarray(traj_start, dtype=np.int64)
    starts, ends = traj_start[:-1], traj_start[1:]
    if len(starts) == 0:
        empty = np.zeros(0)
        return empty, traj_start.copy(), empty.astype(np.int64), empty
    lengths = ends - starts
    t0 = t[starts]
    duration = t[ends - 1] - t0
    # the small slack keeps a last frame that lies on the grid up to float rounding
    n_new = np.floor(duration / step_s + 1e-6).astype(np.int64) + 1
    new_start = np.concatenate([[0], np.cumsum(n_new)]).astype(np.int64)
    traj = np.repeat(np.arange(len(starts)), n_new)
    rel_new = (np.arange(new_start[-1]) - new_start[traj]) * step_s
    rel = t - np.repeat(t0, lengths)
    # one sorted key over all trajectories (each in its own range) finds every left frame in one search
    span = float(duration.max()) + 2.0 * step_s + 1.0
    key = np.repeat(np.arange(len(starts)), lengths) * span + rel
    left = np.searchsorted(key, traj * span + rel_new, side="right") - 1
    first, last = starts[traj], ends[traj] - 1
    left = np.clip(left, first, np.maximum(last - 1, first))
    right = np.minimum(left + 1, last)
    dt = rel[right] - rel[left]
    weight = np.where(dt > 0, (rel_new - rel[left]) / np.where(dt > 0, dt, 1.0), 0.0)
    return t0[traj] + rel_new, new_start, left, np.clip(weight, 0.0, 1.0)


def interpolate_linear(values: np.ndarray, left: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """values[left] + weight * (values[left+1] - values[left]) (weight 0 never reads left+1)."""
    v = np.asarray(values, dtype=float)
    right = np.minimum(left + 1, len(v) - 1)
    return v[left] + weight * (v[right] - v[left])


def interpolate_angle(angle_rad: np.ndarray, left: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """Angles interpolated along the shorter arc (across +-pi), wrapped into [-pi, pi)."""
    a = np.asarray(angle_rad, dtype=float)
    right = np.minimum(left + 1, len(a) - 1)
    return wrap_angle(a[left] + weight * wrap_angle(a[right] - a[left]))


def nearest(values: np.ndarray, left: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """The value of the nearer source frame (the left one on a tie)."""
    # 25 Hz -> 10 Hz puts every other sample exactly halfway; the slack makes those ties go left despite rounding
    return np.asarray(values)[left + (weight > 0.5 + 1e-6)]


def resample_frames(cols: Columns, traj_start: np.ndarray, step_s: float = RESAMPLE_STEP_S
                    ) -> tuple[Columns, np.ndarray]:
    """Frame columns (FRAME_SCHEMA names, sorted by trajectory and frame) resampled every step_s seconds."""
    ts, new_start, left, weight = resample_index(cols["timestamp_s"], traj_start, step_s)
    out: Columns = {}
    for name, values in cols.items():
        if name in LINEAR_COLUMNS:
            out[name] = interpolate_linear(values, left, weight)
        elif name in ANGLE_COLUMNS:
            out[name] = interpolate_angle(values, left, weight)
        else:
            out[name] = nearest(values, left, weight)
    out["timestamp_s"] = ts
    # a new sensor clock: frames count the 10 Hz samples
    out["frame"] = (np.arange(len(ts)) - np.repeat(new_start[:-1], np.diff(new_start))).astype(np.int32)
    return out, new_start


def drop_frames(traj_start: np.ndarray, drop_prob: float, rng: np.random.Generator) -> np.ndarray:
    """(N,) mask of the frames kept: each goes with probability drop_prob, except a trajectory's first and last."""
    traj_start = np.asarray(traj_start, dtype=np.int64)
    n = int(traj_start[-1])
    keep = rng.random(n) >= drop_prob
    # the ends stay so that the trajectory keeps its extent (as simgen.noise keeps them)
    keep[traj_start[:-1]] = True
    keep[traj_start[1:] - 1] = True
    return keep


def perturb_frames(cols: Columns, traj_start: np.ndarray, rng: np.random.Generator, noise: NoiseSpec
                   ) -> tuple[Columns, np.ndarray]:
    """Noisy recorded state (x_m, y_m, heading_rad) and dropped rows; truth columns and labels stay."""
    xy, heading = add_noise(np.stack([cols["x_m"], cols["y_m"]], axis=1), cols["heading_rad"], rng,
                            position_sigma_m=noise.position_sigma_m,
                            heading_sigma_rad=float(np.radians(noise.heading_sigma_deg)))
    keep = drop_frames(traj_start, noise.drop_prob, rng)
    out = {**cols, "x_m": xy[:, 0], "y_m": xy[:, 1], "heading_rad": heading}
    out = {k: np.asarray(v)[keep] for k, v in out.items()}  # `frame` keeps counting: the gap stays visible
    kept_per_traj = np.add.reduceat(keep.astype(np.int64), traj_start[:-1]) if len(keep) else np.zeros(0, np.int64)
    return out, np.concatenate([[0], np.cumsum(kept_per_traj)]).astype(np.int64)


def missing_lane_id(intersection_id: str, lane_index: int) -> str:
    """The derived intersection id of (intersection, dropped lane); lane ids are not file-name safe, indices are."""
    return check_id(f"{intersection_id}--nolane{lane_index:03d}")


def missing_lane_groups(intersection: Intersection, lane_of_trajectory: np.ndarray
                        ) -> tuple[list[tuple[str, Intersection, np.ndarray]], dict[str, int]]:
    """Per driven lane: (derived id, the map without that lane, indices of its trajectories); and the skipped counts.

    `lane_of_trajectory` (n,) holds each trajectory's lane label (None if unknown). Trajectories without a
    label, or whose label is not a lane of the map, have no centerline to remove and are skipped; so are
    those of a junction with a single lane (a map without lanes cannot be scored).
    """
    order = {v.lane_id: k for k, v in enumerate(intersection.lanes)}
    skipped = {"no_lane_label": 0, "lane_not_in_map": 0, "only_lane": 0}
    groups: dict[int, list[int]] = {}
    for i, lane in enumerate(lane_of_trajectory):
        if lane is None:
            skipped["no_lane_label"] += 1
        elif lane not in order:
            skipped["lane_not_in_map"] += 1
        elif len(order) == 1:
            skipped["only_lane"] += 1
        else:
            groups.setdefault(order[lane], []).append(i)
    out = []
    for k in sorted(groups):
        lane = intersection.lanes[k]
        derived = replace(intersection.without_lane(lane.lane_id),
                          intersection_id=missing_lane_id(intersection.intersection_id, k),
                          meta={**intersection.meta, "derived_from": intersection.intersection_id,
                                "dropped_lane_id": lane.lane_id})
        out.append((derived.intersection_id, derived, np.array(groups[k], dtype=np.int64)))
    return out, {k: v for k, v in skipped.items() if v}


def select_trajectories(cols: Columns, traj_start: np.ndarray, keep: np.ndarray) -> tuple[Columns, np.ndarray]:
    """The frames of trajectories `keep` (indices, in that order) and their new offsets."""
    frames, new_start = trajectory_frames(traj_start, keep)
    return {k: np.asarray(v)[frames] for k, v in cols.items()}, new_start


# --- derived datasets (I/O) --------------------------------------------------------------------

# A transform gets (intersection, columns, offsets) and returns the shards to write: (map, columns, offsets, info).
Transform = Callable[[Intersection, Columns, np.ndarray], tuple[list[tuple[Intersection, Columns, np.ndarray, dict]],
                                                                 dict[str, int]]]


def _resample_transform(inter: Intersection, cols: Columns, start: np.ndarray):
    new_cols, new_start = resample_frames(cols, start, RESAMPLE_STEP_S)
    return [(inter, new_cols, new_start, {})], {}


def _noise_transform(seed: int, noise: NoiseSpec) -> Transform:
    def transform(inter: Intersection, cols: Columns, start: np.ndarray):
        # one stream per intersection: its noise does not depend on which other intersections are in the split
        rng = np.random.default_rng([seed, zlib.crc32(inter.intersection_id.encode())])
        new_cols, new_start = perturb_frames(cols, start, rng, noise)
        return [(inter, new_cols, new_start, {})], {}
    return transform


def _missing_lane_transform(inter: Intersection, cols: Columns, start: np.ndarray):
    labels = np.asarray(cols["lane_label_id"], dtype=object)[start[:-1]]
    groups, skipped = missing_lane_groups(inter, labels)
    shards = []
    for derived_id, derived, keep in groups:
        sub, sub_start = select_trajectories(cols, start, keep)
        sub["intersection_id"] = np.full(len(sub["intersection_id"]), derived_id, dtype=object)
        shards.append((derived, sub, sub_start, {"derived_from": inter.intersection_id,
                                                 "dropped_lane_id": derived.meta["dropped_lane_id"]}))
    return shards, skipped


# A --work folder is ours once it holds this marker; only then are its variant datasets and cache replaced.
WORK_MARKER = "robust_work.json"
# What a run writes there: the derived datasets and their features.
WORK_SUBS = (*(v for v in VARIANTS if v != "clean"), "cache")


def _is_variant_dir(path: Path) -> bool:
    try:
        return (path / "manifest.json").is_file() and read_manifest(path).generator == GENERATOR
    except InputError:  # a manifest.json that is not one
        return False


def _check_variant_dir(path: Path) -> None:
    """InputError unless `path` is absent, an empty folder or a derived dataset of ours."""
    if path.exists() and (not path.is_dir() or any(path.iterdir()) and not _is_variant_dir(path)):
        raise InputError(f"{path}: exists and is not a derived dataset of `intent robust`; choose another --work")


def is_work_folder(folder: Path) -> bool:
    """Whether a folder is a --work folder of ours: its WORK_MARKER, or (from before the marker) nothing but
    derived datasets of ours and their feature cache."""
    folder = Path(folder)
    if json_written_by(folder / WORK_MARKER, GENERATOR):
        return True
    entries = list(folder.iterdir())
    variants = [e for e in entries if e.name in WORK_SUBS and e.name != "cache"]
    return bool(variants) and all(e.name in WORK_SUBS for e in entries) and all(map(_is_variant_dir, variants))


def check_work_folder(work_dir: Path, inputs: list[Path | None]) -> None:
    """InputError unless work_dir is absent, empty or a work folder of ours whose variant folders are ours,
    and is none of `inputs`, inside one or holding one."""
    work_dir = Path(work_dir)
    check_output_folder(work_dir, is_work_folder, f"work folder ({WORK_MARKER} of intent robust)", inputs,
                        option="--work")
    for sub in WORK_SUBS:
        if sub != "cache":
            _check_variant_dir(work_dir / sub)


def _prepare_variant_dir(path: Path) -> None:
    """An empty folder for a derived dataset; a previous one of ours is replaced, anything else refused."""
    _check_variant_dir(path)
    if path.exists():
        shutil.rmtree(path)
    path.mkdir(parents=True)


def write_variant(data_dir: Path, out_dir: Path, variant: str, ids: list[str], transform: Transform, *,
                  step_length_s: float, params: dict, progress: bool = False) -> Manifest:
    """Write the derived dataset of one variant over the intersections `ids`; splits are kept."""
    from tqdm import tqdm

    data_dir, out_dir = Path(data_dir), Path(out_dir)
    source = read_manifest(data_dir)
    _prepare_variant_dir(out_dir)
    manifest = Manifest(generator=GENERATOR, generator_version=ROBUST_VERSION,
                        config={"variant": variant, "params": params, "source": str(data_dir.resolve()),
                                "source_generator": source.generator, "source_step_length_s": source.step_length_s},
                        seed=params.get("seed"), step_length_s=step_length_s, sumo_version=source.sumo_version,
                        curved_threshold_deg=source.curved_threshold_deg)
    dropped: dict[str, int] = {}
    for iid in tqdm(ids, desc=f"write {variant}", unit="junction", disable=not progress, file=sys.stderr):
        inter = read_map(data_dir, iid)
        cols, start = sorted_columns(read_frames(data_dir, iid))
        if len(start) < 2:
            continue  # an empty shard has nothing to derive
        shards, skipped = transform(inter, cols, start)
        for k, v in skipped.items():
            dropped[k] = dropped.get(k, 0) + v
        for derived, dcols, dstart, info in shards:
            write_shard(out_dir, derived, frames_table(dcols))
            curved = int(np.asarray(dcols["is_curved"])[dstart[:-1]].sum())
            manifest.intersections[derived.intersection_id] = {
                "split": source.intersections[iid]["split"], "trajectories": len(dstart) - 1,
                "frames": int(dstart[-1]), "curved": curved, "straight": len(dstart) - 1 - curved, **info}
    manifest.dropped = dict(sorted(dropped.items()))
    write_manifest(out_dir, manifest)  # once, last: a temporary dataset is never resumed
    return manifest


@contextmanager
def cache_in(path: Path) -> Iterator[None]:
    """Point intent.data's feature cache (INTENT_CACHE_DIR) at `path` for the block, then restore it."""
    old = os.environ.get("INTENT_CACHE_DIR")
    os.environ["INTENT_CACHE_DIR"] = str(path)
    try:
        yield
    finally:
        if old is None:
            os.environ.pop("INTENT_CACHE_DIR", None)
        else:
            os.environ["INTENT_CACHE_DIR"] = old


def summary(result: dict, *, variant: str, params: dict, manifest: Manifest | None = None) -> dict:
    """The per-variant part of the robust JSON: headline recalls, counts and what the variant changed."""
    out = {k: result[k] for k in SUMMARY_KEYS if k in result}
    out["variant"] = variant
    out["params"] = params
    out["lane_recall_counts"] = "frames whose lane label is a lane of the (derived) map"
    if manifest is not None:
        out["dropped_trajectories"] = dict(manifest.dropped)
    if variant == "missing-lane":
        out["lane_recall_note"] = ("null: each trajectory's own lane was removed from its map, so no frame "
                                   "has a lane label left; only goal recall is meaningful")
    return out


def run_robustness(data_dir: Path, split: str, checkpoint: Path, *, work_dir: Path | None = None, seed: int = 0,
                   max_time_to_entry_s: float | None = None, every_frame: bool = False,
                   variants: tuple[str, ...] = VARIANTS, noise: NoiseSpec = NoiseSpec(), progress: bool = True,
                   threads: int | None = None, goal_readout: str | None = None) -> dict[str, dict]:
    """Evaluate one checkpoint on every variant of a split; {variant: summary}.

    The frame window is evaluate_checkpoint's default unless `max_time_to_entry_s` or `every_frame` sets it;
    `threads` (torch) and `goal_readout` default to the run's own.
    """
    from intent.checkpoint import read_checkpoint
    from intent.evaluate import evaluate_checkpoint

    unknown = [v for v in variants if v not in VARIANTS]
    if unknown or not variants:
        raise InputError(f"unknown variant {unknown[0] if unknown else ''!r}; choose from {', '.join(VARIANTS)}")
    if split not in SPLIT_ALIASES:
        raise InputError(f"unknown split {split!r}; choose from {', '.join(SPLIT_ALIASES)}")
    noise.check()
    data_dir = Path(data_dir)
    if work_dir is not None:  # before anything is read: a folder that is not ours is never written into
        check_work_folder(work_dir, [data_dir, Path(checkpoint)])
    ids = read_manifest(data_dir).ids_in(split)
    if not ids:
        raise InputError(f"{data_dir}: split {split!r} has no intersections")
    read_checkpoint(checkpoint)  # a bad checkpoint fails now, not after the datasets are written

    # Left unset, the window is whatever `intent eval` uses by default, so the clean row matches its headline.
    window = {"max_time_to_entry_s": None} if every_frame else \
        {} if max_time_to_entry_s is None else {"max_time_to_entry_s": max_time_to_entry_s}

    def evaluate(path: Path) -> dict:
        result, _ = evaluate_checkpoint(path, split, checkpoint, progress=progress, threads=threads,
                                        goal_readout=goal_readout, **window)
        return result

    params = {"clean": {}, "10hz": {"step_s": RESAMPLE_STEP_S},
              "noise": {**asdict(noise), "seed": seed}, "missing-lane": {}}
    transforms: dict[str, tuple[Transform, float | None]] = {
        "10hz": (_resample_transform, RESAMPLE_STEP_S), "noise": (_noise_transform(seed, noise), None),
        "missing-lane": (_missing_lane_transform, None)}
    results: dict[str, dict] = {}
    with _work(work_dir) as work:
        for variant in variants:
            if variant == "clean":
                results[variant] = summary(evaluate(data_dir), variant=variant, params=params[variant])
                continue
            transform, step = transforms[variant]
            manifest = write_variant(data_dir, work / variant, variant, ids, transform,
                                     step_length_s=step or read_manifest(data_dir).step_length_s,
                                     params=params[variant], progress=progress)
            if not manifest.intersections:
                results[variant] = {"variant": variant, "params": params[variant], "frames": 0, "trajectories": 0,
                                    "goal_recall": None, "lane_recall": None, "goal_recall_curved": None,
                                    "dropped_trajectories": dict(manifest.dropped),
                                    "note": "no trajectory to evaluate in this variant"}
                continue
            with cache_in(work / "cache"):  # the derived datasets' features go with them
                results[variant] = summary(evaluate(work / variant), variant=variant, params=params[variant],
                                           manifest=manifest)
    return results


@contextmanager
def _work(work_dir: Path | None) -> Iterator[Path]:
    if work_dir is None:
        with tempfile.TemporaryDirectory(prefix="intent-robust-") as tmp:
            yield Path(tmp)
    else:
        with output_dir(Path(work_dir)) as out:
            atomic_write_text(out / WORK_MARKER, json.dumps({"generator": GENERATOR}) + "\n")
            yield out


def _fmt(v) -> str:
    return "-" if v is None else f"{v:.4f}"


def format_robustness(results: dict[str, dict]) -> str:
    """A plain-text table: one row per variant, goal recall also as the change from clean."""
    first = next(iter(results.values()), {})
    lines = [f"model {first.get('model', '?')}  split {first.get('split', '?')}  "
             f"frame window: {first.get('frame_window', '?')}",
             f"{'variant':14s} {'frames':>9s} {'trajectories':>12s} {'goal':>7s} {'lane':>7s} "
             f"{'goal curved':>11s} {'goal - clean':>12s}"]
    clean = results.get("clean", {}).get("goal_recall")
    for name, r in results.items():
        g = r.get("goal_recall")
        delta = "-" if g is None or clean is None else f"{g - clean:+.4f}"
        lines.append(f"{name:14s} {r.get('frames', 0):>9d} {r.get('trajectories', 0):>12d} {_fmt(g):>7s} "
                     f"{_fmt(r.get('lane_recall')):>7s} {_fmt(r.get('goal_recall_curved')):>11s} {delta:>12s}")
    if "missing-lane" in results:
        lines.append("missing-lane: each trajectory's own lane is removed from its map, so lane recall is null")
    return "\n".join(lines)
