"""A dataset split as per-intersection feature arrays, computed once and cached beside the data.

Reads only through simgen.dataset. The cache lives in DATA/.intent_cache/<feature key>/<id>.npz, or
under $INTENT_CACHE_DIR/<dataset folder name>-<path hash>/ when that is set (for datasets that must
not be written to), and is keyed by the shard's and map's size and modification time, so a
regenerated shard is recomputed; where the cache cannot be written, features stay in memory.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from netgen.errors import InputError
from netgen.io import atomic_path
from simgen.dataset import map_path, read_frames, read_manifest, read_map, shard_path, sorted_columns
from intent.features import FEATURE_SET_VERSION, FeatureConfig, goal_features, lane_features, model_lag


@dataclass(frozen=True, eq=False)
class IntersectionFeatures:
    """All trajectories of one intersection; N frames stacked, n trajectories (offsets `traj_start`)."""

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


def feature_key(config: FeatureConfig) -> str:
    # a field added after the first caches enters the key only when set, so those caches stay valid
    default = asdict(FeatureConfig())
    items = {k: v for k, v in asdict(config).items() if k == "model_rate_hz" or v != default[k]}
    return f"v{FEATURE_SET_VERSION}-" + "-".join(f"{k}{v}" for k, v in sorted(items.items()))


def load_split(data_dir: Path, split: str, config: FeatureConfig, *, progress: bool = True
               ) -> list[IntersectionFeatures]:
    """Features of every intersection in a split (train/val/test, unseen/seen, all)."""
    data_dir = Path(data_dir)
    manifest = read_manifest(data_dir)
    ids = manifest.ids_in(split)
    if not ids:
        raise InputError(f"{data_dir}: split {split!r} has no intersections")
    lag = model_lag(manifest.step_length_s, config)
    from tqdm import tqdm

    out = []
    for iid in tqdm(ids, desc=f"features {split}", unit="junction", disable=not progress, file=sys.stderr):
        feats = _cached(data_dir, iid, config, lag)
        if feats.n_trajectories:
            out.append(feats)
    if not out:
        raise InputError(f"{data_dir}: split {split!r} has no trajectories")
    return out


def cache_root(data_dir: Path) -> Path:
    env = os.environ.get("INTENT_CACHE_DIR")
    if not env:
        return Path(data_dir) / ".intent_cache"
    resolved = Path(data_dir).resolve()
    return Path(env) / f"{resolved.name}-{hashlib.sha1(str(resolved).encode()).hexdigest()[:8]}"


def _stamp(data_dir: Path, iid: str) -> dict:
    stamps = {}
    for name, path in (("shard", shard_path(data_dir, iid)), ("map", map_path(data_dir, iid))):
        if not path.is_file():
            raise InputError(f"{path}: {name} missing")
        st = path.stat()
        stamps[name] = [st.st_size, st.st_mtime_ns]
    return stamps


def _cached(data_dir: Path, iid: str, config: FeatureConfig, lag: int) -> IntersectionFeatures:
    stamp = _stamp(data_dir, iid)
    path = cache_root(data_dir) / feature_key(config) / f"{iid}.npz"
    if path.is_file():
        try:
            with np.load(path, allow_pickle=False) as z:
                if json.loads(str(z["stamp"])) == stamp and int(z["lag"]) == lag:
                    return IntersectionFeatures(intersection_id=iid, lag=lag, rate_span_steps=config.rate_span_steps,
                                                lane_entry_s=config.lane_entry_s, **{k: z[k] for k in _ARRAYS})
        except (OSError, ValueError, KeyError):
            pass  # a damaged cache file is recomputed
    feats = compute_intersection(data_dir, iid, lag, config.rate_span_steps, lane_entry_s=config.lane_entry_s)
    try:
        with atomic_path(path) as tmp:
            buf = io.BytesIO()
            np.savez(buf, stamp=json.dumps(stamp), lag=lag, **{k: getattr(feats, k) for k in _ARRAYS})
            tmp.write_bytes(buf.getvalue())
    except OSError:
        pass  # read-only dataset: keep the features in memory only
    return feats


def frame_columns(data_dir: Path, f: IntersectionFeatures, names: tuple[str, ...]) -> dict[str, np.ndarray]:
    """Columns of f's shard in the features' frame order (compute_intersection's sort), checked to still match."""
    col, _ = sorted_columns(read_frames(data_dir, f.intersection_id), names)
    if len(col[names[0]]) != len(f.lane_x):
        raise InputError(f"{data_dir}: shard of {f.intersection_id!r} changed since its features were computed")
    return col


def compute_intersection(data_dir: Path, iid: str, lag: int, rate_span_steps: int = 1, *,
                         lane_entry_s: bool = False) -> IntersectionFeatures:
    """Read one intersection's map and frames, check them, and compute its features."""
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
    return IntersectionFeatures(
        intersection_id=iid,
        lane_x=lane_features(intersection, xy, heading, ts, lag * rate_span_steps, traj_start,
                             entry_s=lane_entry_s).astype(np.float32),
        goal_x=goal_features(intersection, xy, heading, ts, lag * rate_span_steps, traj_start).astype(np.float32),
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
    )
