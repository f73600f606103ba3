"""A dataset split as per-intersection feature arrays, computed once and cached beside the data.

Reads only through simgen.dataset. The cache lives in DATA/.intent_cache/<feature key>/<id>/, or
under $INTENT_CACHE_DIR/<dataset folder name>-<path hash>/ when that is set (for datasets that must
not be written to): one .npy file per array and stamp.json, keyed by the sha256 of the shard and of
the map, so a rewritten shard is recomputed whatever its size and modification time (hashing reads
each file once per load, a small part of reading the cache). The large per-frame arrays (lane_x, goal_x)
are read through read-only memory maps, so a split need not fit in memory (release_pages hands
touched pages back); where the cache cannot be written, features stay in memory.
"""

from __future__ import annotations

import errno
import hashlib
import json
import mmap
import os
import shutil
import sys
import tempfile
from collections.abc import Iterable
from contextlib import suppress
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from netgen.errors import InputError
from netgen.io import plain_permissions
from simgen.dataset import map_path, read_frames, read_manifest, read_map, shard_path, sorted_columns
from intent.features import FEATURE_SET_VERSION, FeatureConfig, model_lag, trajectory_features


@dataclass(frozen=True, eq=False)
class IntersectionFeatures:
    """All trajectories of one intersection; N frames stacked, n trajectories (offsets `traj_start`).

    lane_x and goal_x may be read-only memory maps of the feature cache: read them, never write."""

    intersection_id: str
    lane_x: np.ndarray  # [N, L, F] float32
    goal_x: np.ndarray  # [N, G, F] float32
    lane_goal_index: np.ndarray  # [L] goal slot of each lane
    traj_start: np.ndarray  # [n+1] frame offsets
    trajectory_ids: np.ndarray  # [n] str
    goal_label: np.ndarray  # [n] goal index
    lane_label: np.ndarray  # [N] lane index per frame, -1 where unknown
    is_curved: np.ndarray  # [n] bool
    dist_to_entry_m: np.ndarray  # [N]
    time_to_entry_s: np.ndarray  # [N]
    lag: int  # frames per model step
    rate_span_steps: int = 1  # model steps the change features are taken over (FeatureConfig)
    lane_entry_s: bool = False  # lane_x holds s_entry_m as an 8th feature (FeatureConfig)
    reachability: bool = False  # goal_x holds the two reachability features (FeatureConfig)

    @property
    def n_trajectories(self) -> int:
        return len(self.trajectory_ids)

    @property
    def n_lanes(self) -> int:
        return self.lane_x.shape[1]

    @property
    def has_lane_labels(self) -> bool:
        return bool(np.any(self.lane_label >= 0))


_ARRAYS = ("lane_x", "goal_x", "lane_goal_index", "traj_start", "trajectory_ids", "goal_label", "lane_label",
           "is_curved", "dist_to_entry_m", "time_to_entry_s")
_PER_FRAME = ("lane_x", "goal_x", "lane_label", "dist_to_entry_m", "time_to_entry_s")
# Read through memory maps: some 97 % of a split's bytes. Each map holds a file descriptor, so the
# small per-frame arrays stay in memory (a 1,000-junction split would need 5,000 descriptors otherwise).
_MAPPED = ("lane_x", "goal_x")
_PER_TRAJECTORY = ("trajectory_ids", "goal_label", "is_curved")
STAMP = "stamp.json"  # beside the .npy files of one intersection: what they were computed from


KEY_BASE = {"model_rate_hz": 5.0, "rate_span_steps": 1, "lane_entry_s": False, "reachability": False}


def feature_key(config: FeatureConfig) -> str:
    # a field added after the first caches enters the key only where it differs from what those caches
    # were computed with (KEY_BASE, not today's default), so they stay valid and are never read as another's
    items = {k: v for k, v in asdict(config).items() if k == "model_rate_hz" or v != KEY_BASE[k]}
    return f"v{FEATURE_SET_VERSION}-" + "-".join(f"{k}{v}" for k, v in sorted(items.items()))


def load_split(data_dir: Path, split: str, config: FeatureConfig, *, progress: bool = True, mapped: bool = True
               ) -> list[IntersectionFeatures]:
    """Features of every intersection in a split (train/val/test, unseen/seen, all).

    With `mapped` lane_x and goal_x are read-only memory maps of the cache; without, or where the
    cache cannot be written, they are in memory."""
    data_dir = Path(data_dir)
    manifest = read_manifest(data_dir)
    ids = manifest.ids_in(split)
    if not ids:
        raise InputError(f"{data_dir}: split {split!r} has no intersections")
    lag = model_lag(manifest.step_length_s, config)
    if mapped:
        _allow_open_files()
    from tqdm import tqdm

    out = []
    for iid in tqdm(ids, desc=f"features {split}", unit="junction", disable=not progress, file=sys.stderr):
        feats = _cached(data_dir, iid, config, lag, mapped)
        if feats.n_trajectories:
            out.append(feats)
    if not out:
        raise InputError(f"{data_dir}: split {split!r} has no trajectories")
    return out


def release_pages(feats: Iterable[IntersectionFeatures]) -> None:
    """Drop the pages of feats' memory-mapped arrays from this process's resident memory.

    Touched pages of a map stay resident until it is unmapped; dropped ones are read again (from the
    page cache, same bytes) when next touched. A no-op for arrays in memory."""
    if not hasattr(mmap, "MADV_DONTNEED"):  # not on every platform; memory is then the kernel's business
        return
    for f in feats:
        for name in _MAPPED:
            m = _mapping(getattr(f, name))
            if m is not None:
                m.madvise(mmap.MADV_DONTNEED)


def _mapping(a: np.ndarray) -> mmap.mmap | None:
    """The memory map an array (or the array it is a view of) reads from; None for one in memory."""
    while isinstance(a, np.ndarray):
        a = a.base
    return a if isinstance(a, mmap.mmap) else None


def _allow_open_files() -> None:
    """Raise this process's soft limit on open files to its hard limit: every map holds a descriptor,
    two per intersection, and the usual soft limit of 1,024 is some 500 intersections."""
    try:
        import resource
    except ImportError:  # not on Windows
        return
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if hard != resource.RLIM_INFINITY and soft < hard:
        with suppress(ValueError, OSError):  # a sandbox may refuse: maps then fail with "Too many open files"
            resource.setrlimit(resource.RLIMIT_NOFILE, (hard, hard))


def cache_root(data_dir: Path) -> Path:
    env = os.environ.get("INTENT_CACHE_DIR")
    if not env:
        return Path(data_dir) / ".intent_cache"
    resolved = Path(data_dir).resolve()
    return Path(env) / f"{resolved.name}-{hashlib.sha1(str(resolved).encode()).hexdigest()[:8]}"


def _stamp(data_dir: Path, iid: str) -> dict:
    """What one intersection's features are computed from: the sha256 of its shard and of its map."""
    stamps = {}
    for name, path in (("shard", shard_path(data_dir, iid)), ("map", map_path(data_dir, iid))):
        if not path.is_file():
            raise InputError(f"{path}: {name} missing")
        stamps[f"{name}_sha256"] = _sha256(path)
    return stamps


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        while chunk := f.read(1 << 20):
            digest.update(chunk)
    return digest.hexdigest()


def _cached(data_dir: Path, iid: str, config: FeatureConfig, lag: int, mapped: bool) -> IntersectionFeatures:
    folder = cache_root(data_dir) / feature_key(config)
    meta = {"stamp": _stamp(data_dir, iid), "lag": lag}
    arrays = _read_cache(folder / iid, meta, mapped)
    if arrays is None:
        # caches of earlier formats (one .npz, or stamped by size and mtime) are recomputed: their stamp
        # cannot tell a rewritten file from the one they were computed from
        feats = compute_intersection(data_dir, iid, lag, config)
        arrays = {k: getattr(feats, k) for k in _ARRAYS}
        try:
            _write_cache(folder / iid, meta, arrays)
        except OSError:
            pass  # read-only dataset: keep the features in memory only
        else:  # read back: even the run that fills the cache holds no more of it in memory than later runs
            arrays = _read_cache(folder / iid, meta, mapped) or arrays
    return IntersectionFeatures(intersection_id=iid, lag=lag, rate_span_steps=config.rate_span_steps,
                                lane_entry_s=config.lane_entry_s, reachability=config.reachability, **arrays)


def _read_cache(path: Path, meta: dict, mapped: bool) -> dict[str, np.ndarray] | None:
    """One intersection's cached arrays (per-frame ones as read-only maps if `mapped`); None where the
    cache is missing, was computed from other files, or is damaged."""
    try:
        if json.loads((path / STAMP).read_text()) != meta:
            return None
        arrays = {k: np.load(path / f"{k}.npy", mmap_mode="r" if mapped and k in _MAPPED else None,
                             allow_pickle=False) for k in _ARRAYS}
    except OSError as exc:
        if exc.errno in (errno.EMFILE, errno.ENFILE):  # out of file descriptors: the cache is fine, the process not
            raise
        return None  # a missing or unreadable file
    except ValueError:  # a truncated or garbled file (json and numpy raise ValueError)
        return None
    return arrays if _consistent(arrays) else None


def _consistent(a: dict[str, np.ndarray]) -> bool:
    """Whether the arrays agree on the frame, trajectory and lane counts (a damaged cache may not)."""
    start = a["traj_start"]
    if start.ndim != 1 or len(start) == 0 or a["lane_x"].ndim != 3 or a["goal_x"].ndim != 3:
        return False
    return (all(len(a[k]) == start[-1] for k in _PER_FRAME)
            and all(len(a[k]) == len(start) - 1 for k in _PER_TRAJECTORY)
            and a["lane_x"].shape[1] == len(a["lane_goal_index"]))


def _write_cache(path: Path, meta: dict, arrays: dict[str, np.ndarray]) -> None:
    """Write one intersection's arrays as path/<name>.npy plus its stamp, all or nothing: into a
    temporary folder beside `path`, renamed to it at the end (a stale `path` is moved away first)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent))
    try:
        for k in _ARRAYS:
            np.save(tmp / f"{k}.npy", arrays[k], allow_pickle=False)
        (tmp / STAMP).write_text(json.dumps(meta))
        plain_permissions(tmp, 0o777)  # mkdtemp folders are private; the cache is not
        if path.exists():  # a folder is not renamed over a non-empty one: the stale one goes aside first
            os.replace(path, tmp.with_suffix(".old"))
        os.replace(tmp, path)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
        shutil.rmtree(tmp.with_suffix(".old"), ignore_errors=True)


def frame_columns(data_dir: Path, f: IntersectionFeatures, names: tuple[str, ...]) -> dict[str, np.ndarray]:
    """Columns of f's shard in the features' frame order (compute_intersection's sort), checked to still match."""
    col, _ = sorted_columns(read_frames(data_dir, f.intersection_id), names)
    if len(col[names[0]]) != len(f.lane_x):
        raise InputError(f"{data_dir}: shard of {f.intersection_id!r} changed since its features were computed")
    return col


def compute_intersection(data_dir: Path, iid: str, lag: int, config: FeatureConfig = FeatureConfig()
                         ) -> IntersectionFeatures:
    """Read one intersection's map and frames, check them, and compute the features `config` names."""
    rate_span_steps, lane_entry_s, reachability = config.rate_span_steps, config.lane_entry_s, config.reachability
    intersection = read_map(data_dir, iid)
    table = read_frames(data_dir, iid)
    shard = shard_path(data_dir, iid)
    if not intersection.lanes or not intersection.goals:
        raise InputError(f"{map_path(data_dir, iid)}: intersection has no virtual lanes or no goals")
    col, traj_start = sorted_columns(table, ("trajectory_id", "timestamp_s", "x_m", "y_m", "heading_rad", "goal_id",
                                             "lane_label_id", "is_curved", "dist_to_entry_m", "time_to_entry_s"))
    ids = col["trajectory_id"]
    starts = traj_start[:-1]
    xy = np.stack([col["x_m"], col["y_m"]], axis=1).astype(float)
    heading = col["heading_rad"].astype(float)
    ts = col["timestamp_s"].astype(float)
    finite = np.isfinite(xy).all(axis=1) & np.isfinite(heading) & np.isfinite(ts)
    if not finite.all():
        bad = ids[np.flatnonzero(~finite)[0]]
        raise InputError(f"{shard}: trajectory {bad!r} has NaN or infinite positions, headings or timestamps")
    same = ids[1:] == ids[:-1]
    if np.any(same & (np.diff(ts) <= 0)):
        bad = ids[1:][same & (np.diff(ts) <= 0)][0]
        raise InputError(f"{shard}: trajectory {bad!r} has timestamps that do not increase")
    goal_order = {g.goal_id: j for j, g in enumerate(intersection.goals)}
    lane_order = {v.lane_id: i for i, v in enumerate(intersection.lanes)}
    goal_ids = col["goal_id"][starts]
    unknown = [g for g in goal_ids if g not in goal_order]
    if unknown:
        raise InputError(f"{shard}: goal id {unknown[0]!r} is not an exit of map {iid!r}")
    # lanes missing from the map (e.g. a deleted centerline) count as unlabelled frames
    lane_label = np.array([lane_order.get(v, -1) if v is not None else -1 for v in col["lane_label_id"]],
                          dtype=np.int64)
    lane_x, goal_x = trajectory_features(intersection, xy, heading, ts, lag * rate_span_steps, traj_start,
                                         entry_s=lane_entry_s, reachability=reachability)
    return IntersectionFeatures(
        intersection_id=iid,
        lane_x=lane_x.astype(np.float32),
        goal_x=goal_x.astype(np.float32),
        lane_goal_index=intersection.lane_goal_index,
        traj_start=traj_start,
        trajectory_ids=ids[starts].astype(str),
        goal_label=np.array([goal_order[g] for g in goal_ids], dtype=np.int64),
        lane_label=lane_label,
        is_curved=col["is_curved"][starts].astype(bool),
        dist_to_entry_m=col["dist_to_entry_m"].astype(np.float32),
        time_to_entry_s=col["time_to_entry_s"].astype(np.float32),
        lag=lag,
        rate_span_steps=rate_span_steps,
        lane_entry_s=lane_entry_s,
        reachability=reachability,
    )
