"""The trajectory dataset layout shared by `simgen run`, the real-data importers and `intent`.

    DATA/manifest.json                    schema version, generator, config, seeds, splits, counts
    DATA/maps/<intersection_id>.json      the map model (netgen.Intersection JSON)
    DATA/frames/<intersection_id>.parquet one row per vehicle per frame (FRAME_SCHEMA)

Shards are written under a temporary name and renamed, so a reader never sees half a shard; the
manifest is rewritten (atomically) after every shard, so an interrupted run can be resumed.
See docs/dataset.md for the column reference.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from netgen.errors import InputError
from netgen.geometry import wrap_angle
from netgen.intersection import Intersection
from netgen.io import atomic_path, atomic_write_text
from netgen.safe_read import load_json

DATASET_SCHEMA_VERSION = 1
SPLITS = ("train", "val", "test")
# `intent eval --split` names: unseen = intersections never used in training.
SPLIT_ALIASES = {"unseen": ("test",), "seen": ("train",), "val": ("val",), "test": ("test",),
                 "train": ("train",), "all": ("train", "val", "test", "all")}
CURVED_THRESHOLD_DEG = 30.0  # a trajectory is "curved" when its two ends differ by more than this
CURVED_END_FRAMES = 5  # the heading at each end is the circular mean over this many frames

FRAME_SCHEMA = pa.schema([
    pa.field("intersection_id", pa.string(), nullable=False),
    pa.field("trajectory_id", pa.string(), nullable=False),   # unique in the dataset
    pa.field("frame", pa.int32(), nullable=False),            # 0.. within the trajectory
    pa.field("timestamp_s", pa.float64(), nullable=False),    # source clock (simulation time)
    pa.field("x_m", pa.float64(), nullable=False),            # vehicle centre, as recorded (noisy if enabled)
    pa.field("y_m", pa.float64(), nullable=False),
    pa.field("heading_rad", pa.float64(), nullable=False),    # ccw from +x
    pa.field("speed_mps", pa.float32(), nullable=False),
    pa.field("accel_mps2", pa.float32(), nullable=False),
    pa.field("x_true_m", pa.float64(), nullable=False),       # clean ground truth
    pa.field("y_true_m", pa.float64(), nullable=False),
    pa.field("heading_true_rad", pa.float64(), nullable=False),
    pa.field("source_lane_id", pa.string()),                  # SUMO lane / internal lane; null if unknown
    pa.field("dist_to_entry_m", pa.float32(), nullable=False),  # along the path; > 0 before the junction
    pa.field("time_to_entry_s", pa.float32(), nullable=False),  # > 0 before the junction
    pa.field("goal_id", pa.string(), nullable=False),         # label: the exit it took
    pa.field("lane_label_id", pa.string()),                   # label: the virtual lane; null if unknown
    pa.field("vehicle_class", pa.string(), nullable=False),
    pa.field("is_curved", pa.bool_(), nullable=False),
])

# No leading dot: hidden names in frames/ and maps/ are the temporaries of a write (netgen.io.atomic_path).
_SAFE_ID = re.compile(r"^[A-Za-z0-9_\-][A-Za-z0-9_.\-]*$")
SAFE_ID_RULE = "letters, digits, _ . - only, not starting with ."


@dataclass
class Manifest:
    """What a dataset is and how it was made; `intersections[id]` holds split and counts."""

    generator: str
    generator_version: str
    config: dict
    seed: int | None
    step_length_s: float
    sumo_version: str | None = None
    intersections: dict[str, dict] = field(default_factory=dict)
    dropped: dict[str, int] = field(default_factory=dict)
    curved_threshold_deg: float = CURVED_THRESHOLD_DEG
    schema_version: int = DATASET_SCHEMA_VERSION

    def ids_in(self, split: str) -> list[str]:
        """Intersection ids in a split (train/val/test, unseen/seen, or all), sorted."""
        if split not in SPLIT_ALIASES:
            raise InputError(f"unknown split {split!r}; choose from {', '.join(SPLIT_ALIASES)}")
        wanted = SPLIT_ALIASES[split]
        return sorted(i for i, info in self.intersections.items() if info["split"] in wanted)

    def to_json(self) -> str:
        return json.dumps(self.__dict__, indent=1, sort_keys=True)


def is_curved(heading_rad: np.ndarray, threshold_deg: float = CURVED_THRESHOLD_DEG) -> bool:
    """Curved (paper Sec. IV-A) when the headings at the trajectory's two ends differ by more than the threshold."""
    def end(part: np.ndarray) -> float:
        return float(np.arctan2(np.sin(part).mean(), np.cos(part).mean()))

    turn = end(heading_rad[-CURVED_END_FRAMES:]) - end(heading_rad[:CURVED_END_FRAMES])
    return bool(abs(wrap_angle(turn)) > np.radians(threshold_deg))


def run_bounds(keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(starts, ends) of the runs of equal consecutive keys in a sorted (N,) array; both (R,)."""
    if len(keys) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    starts = np.flatnonzero(np.concatenate([[True], keys[1:] != keys[:-1]]))
    return starts, np.append(starts[1:], len(keys))


def sorted_columns(table: pa.Table, names: tuple[str, ...] | None = None) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """A frames table's columns (`names`, default all) as numpy arrays sorted by trajectory and frame,
    and the trajectory offsets (R+1,): trajectory r is rows offsets[r]:offsets[r+1]."""
    table = table.sort_by([("trajectory_id", "ascending"), ("frame", "ascending")])
    cols = {n: table.column(n).to_numpy(zero_copy_only=False) for n in (names or table.column_names)}
    starts, _ = run_bounds(table.column("trajectory_id").to_numpy(zero_copy_only=False))
    return cols, np.append(starts, table.num_rows).astype(np.int64)


def trajectory_frames(traj_start: np.ndarray, keep: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The rows of trajectories `keep` (indices, in that order) and their new offsets."""
    traj_start = np.asarray(traj_start, dtype=np.int64)
    rows = [np.arange(traj_start[t], traj_start[t + 1]) for t in keep]
    frames = np.concatenate(rows) if rows else np.zeros(0, dtype=np.int64)
    return frames, np.concatenate([[0], np.cumsum(np.diff(traj_start)[keep])]).astype(np.int64)


def check_id(intersection_id: str) -> str:
    """The id itself if it can name a file in frames/ and maps/; InputError (it comes from some input) if not."""
    if not isinstance(intersection_id, str) or not _SAFE_ID.match(intersection_id):
        raise InputError(f"intersection id {intersection_id!r} is not file-name safe: {SAFE_ID_RULE}")
    return intersection_id


def shard_path(data_dir: Path, intersection_id: str) -> Path:
    return Path(data_dir) / "frames" / f"{check_id(intersection_id)}.parquet"


def map_path(data_dir: Path, intersection_id: str) -> Path:
    return Path(data_dir) / "maps" / f"{check_id(intersection_id)}.json"


def write_manifest(data_dir: Path, manifest: Manifest) -> None:
    atomic_write_text(Path(data_dir) / "manifest.json", manifest.to_json())


def read_manifest(data_dir: Path) -> Manifest:
    path = Path(data_dir) / "manifest.json"
    if not path.is_file():
        raise InputError(f"{path}: no manifest.json: not a dataset folder")
    data = load_json(path, what="a dataset manifest")  # bounded, UTF-8, nesting checked
    if not isinstance(data, dict):
        raise InputError(f"{path}: malformed manifest: a JSON {_json_type(data)}, expected an object")
    version = data.get("schema_version")
    if version != DATASET_SCHEMA_VERSION:
        raise InputError(f"{path}: dataset schema version {version!r}, this version reads {DATASET_SCHEMA_VERSION}")
    try:
        manifest = Manifest(**data)
    except TypeError as exc:
        raise InputError(f"{path}: malformed manifest ({exc})") from None
    problem = _shape_problem(manifest)
    if problem:
        raise InputError(f"{path}: {problem}")
    return manifest


def _json_type(value) -> str:
    return {type(None): "null", list: "array", dict: "object", str: "string", bool: "boolean"}.get(
        type(value), "number")


def _shape_problem(manifest: Manifest) -> str | None:
    """What makes a parsed manifest unusable (wrong JSON types, an unsafe id), or None."""
    for name in ("config", "intersections", "dropped"):
        value = getattr(manifest, name)
        if not isinstance(value, dict):
            return f"malformed manifest: {name!r} is {_json_type(value)}, expected an object"
    step = manifest.step_length_s
    if isinstance(step, bool) or not isinstance(step, (int, float)) or not 0 < step < float("inf"):
        return f"malformed manifest: step_length_s {step!r} is not a positive number"
    for iid, info in manifest.intersections.items():
        if not _SAFE_ID.match(iid):
            return f"intersection id {iid!r} is not file-name safe: {SAFE_ID_RULE}"
        if not isinstance(info, dict) or not isinstance(info.get("split"), str):
            return f"malformed manifest: intersection {iid} is not an object with a split"
    return None


def write_shard(data_dir: Path, intersection: Intersection, table: pa.Table, *, map_text: str | None = None
                ) -> None:
    """Write one intersection's map and frames; the frame shard appears atomically, last.

    `map_text`: the map's JSON when the caller already encoded it (encoding a big map is slow).
    """
    atomic_write_text(map_path(data_dir, intersection.intersection_id), map_text or intersection.to_json())
    table = table.select(FRAME_SCHEMA.names).cast(FRAME_SCHEMA)
    path = shard_path(data_dir, intersection.intersection_id)
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp, compression="zstd")


def frames_table(columns: dict[str, np.ndarray | list]) -> pa.Table:
    """Build a FRAME_SCHEMA table from column arrays (missing nullable columns become null)."""
    n = len(next(iter(columns.values())))
    arrays = []
    for f in FRAME_SCHEMA:
        if f.name in columns:
            arrays.append(pa.array(columns[f.name], type=f.type))
        elif f.nullable:
            arrays.append(pa.nulls(n, type=f.type))
        else:
            raise ValueError(f"frames table lacks required column {f.name!r}")
    return pa.Table.from_arrays(arrays, schema=FRAME_SCHEMA)


def read_frames(data_dir: Path, intersection_id: str, columns: list[str] | None = None) -> pa.Table:
    """One shard's frames, `columns` (default: all of FRAME_SCHEMA) in that order; InputError if unreadable."""
    path = shard_path(data_dir, intersection_id)
    names = list(columns or FRAME_SCHEMA.names)
    if not path.is_file():
        raise InputError(f"{path}: shard missing")
    try:
        shard = pq.ParquetFile(path)
        found = set(shard.schema_arrow.names)
        table = shard.read(columns=[n for n in names if n in found])
    except Exception as exc:  # pyarrow raises several types for corrupt files
        raise InputError(f"{path}: unreadable Parquet shard ({exc})") from None
    missing = set(names) - found
    if missing:
        raise InputError(f"{path}: missing columns {sorted(missing)}")
    return table.select(names)


def read_map(data_dir: Path, intersection_id: str) -> Intersection:
    path = map_path(data_dir, intersection_id)
    if not path.is_file():
        raise InputError(f"{path}: map missing")
    data = load_json(path, what="a map file")
    try:
        return Intersection.from_dict(data)
    except (ValueError, KeyError, TypeError, AttributeError) as exc:  # AttributeError: not a JSON object
        raise InputError(f"{path}: malformed map ({exc})") from None


@dataclass(frozen=True, eq=False)
class Trajectory:
    """One vehicle's pass through one intersection; arrays are (T,) or (T, 2) over frames."""

    trajectory_id: str
    intersection_id: str
    timestamp_s: np.ndarray
    xy_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    dist_to_entry_m: np.ndarray
    time_to_entry_s: np.ndarray
    goal_id: str
    lane_label_id: str | None
    vehicle_class: str
    is_curved: bool


def trajectories(table: pa.Table) -> list[Trajectory]:
    """Split a frames table into trajectories, ordered by trajectory id and frame."""
    cols, offsets = sorted_columns(table)
    ids = cols["trajectory_id"]
    out = []
    for a, b in zip(offsets[:-1], offsets[1:]):
        out.append(Trajectory(
            trajectory_id=str(ids[a]),
            intersection_id=str(cols["intersection_id"][a]),
            timestamp_s=cols["timestamp_s"][a:b].astype(float),
            xy_m=np.stack([cols["x_m"][a:b], cols["y_m"][a:b]], axis=1).astype(float),
            heading_rad=cols["heading_rad"][a:b].astype(float),
            speed_mps=cols["speed_mps"][a:b].astype(float),
            dist_to_entry_m=cols["dist_to_entry_m"][a:b].astype(float),
            time_to_entry_s=cols["time_to_entry_s"][a:b].astype(float),
            goal_id=str(cols["goal_id"][a]),
            lane_label_id=None if cols["lane_label_id"][a] is None else str(cols["lane_label_id"][a]),
            vehicle_class=str(cols["vehicle_class"][a]),
            is_curved=bool(cols["is_curved"][a]),
        ))
    return out


def holds_dataset(data_dir: Path) -> bool:
    """Whether data_dir holds a manifest.json of this layout (a dataset of ours, finished or not)."""
    try:
        data = load_json(Path(data_dir) / "manifest.json", what="a dataset manifest")
    except (OSError, InputError):  # missing, unreadable, too large, not UTF-8, not JSON
        return False
    return isinstance(data, dict) and {"schema_version", "generator", "intersections"} <= set(data)
