"""Per-frame predictions as one tidy Parquet table (`intent eval --predictions`).

One row per frame and candidate: every exit goal, every virtual lane and, for a model with one, the
unmapped lane slot. Within an intersection the rows come grouped by kind. The file's schema metadata
(`intent`) says which checkpoint, readout, dataset and split produced it.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from netgen.errors import InputError
from netgen.intersection import Intersection
from netgen.io import OutputKind, atomic_path, check_output_file
from simgen.dataset import read_map
from intent.data import frame_columns
from intent.evaluate import FramePredictions

PREDICTIONS_SCHEMA = pa.schema([
    ("intersection_id", pa.string()),
    ("trajectory_id", pa.string()),
    ("frame", pa.int32()),
    ("timestamp_s", pa.float64()),
    ("time_to_entry_s", pa.float32()),  # > 0 before the junction entry, as in the dataset
    ("dist_to_entry_m", pa.float32()),
    ("kind", pa.string()),  # goal | lane | unmapped_lane
    ("candidate_id", pa.string()),  # the goal or virtual lane id; null for the unmapped slot
    ("goal_id", pa.string()),  # the exit the candidate leads to; null for the unmapped slot
    ("prob", pa.float32()),
    ("is_label", pa.bool_()),  # the frame's true goal / lane; null where the frame has no such label
    ("on_lane", pa.bool_()),  # the frame's lane leads to the candidate's exit; null off every connector's lane
])
# What `intent predict` writes for unlabelled tracks: the columns only a labelled dataset fills are left out.
LABEL_COLUMNS = ("time_to_entry_s", "dist_to_entry_m", "is_label", "on_lane")
TRACK_PREDICTIONS_SCHEMA = pa.schema([f for f in PREDICTIONS_SCHEMA if f.name not in LABEL_COLUMNS])


def candidate_table(intersection: Intersection, frames: dict[str, np.ndarray], goal_prob: np.ndarray,
                    lane_prob: np.ndarray | None = None, unmapped_prob: np.ndarray | None = None, *,
                    goal_label: np.ndarray | None = None, lane_label: np.ndarray | None = None,
                    reach: np.ndarray | None = None) -> pa.Table:
    """The PREDICTIONS_SCHEMA rows of N frames at one intersection: goals, then lanes, then the unmapped slot.

    `frames`: the per-frame columns known ([N] arrays: trajectory_id, frame, timestamp_s, and for labelled
    data time_to_entry_s, dist_to_entry_m); the others are null. Probabilities are [N, G], [N, L], [N];
    labels [N] indices (-1: none), `reach` [N, G] (frame_lane_exits); None where unknown.
    """
    n = len(goal_prob)
    goal_ids = np.array([g.goal_id for g in intersection.goals], dtype=object)
    lane_goal = np.asarray(intersection.lane_goal_index)
    blocks = [("goal", goal_ids, goal_ids, goal_prob, goal_label, reach)]
    if lane_prob is not None:
        blocks.append(("lane", np.array([v.lane_id for v in intersection.lanes], dtype=object), goal_ids[lane_goal],
                       lane_prob, lane_label, None if reach is None else reach[:, lane_goal]))
    if unmapped_prob is not None:
        none = np.array([None], dtype=object)
        blocks.append(("unmapped_lane", none, none, unmapped_prob[:, None], None, None))
    columns: dict[str, list] = {name: [] for name in PREDICTIONS_SCHEMA.names}
    for kind, candidates, exits, prob, label, on_lane in blocks:
        k = len(candidates)
        per_row = {"intersection_id": np.full(n * k, intersection.intersection_id, dtype=object),
                   **{name: np.repeat(values, k) for name, values in frames.items()},
                   "kind": np.full(n * k, kind, dtype=object), "candidate_id": np.tile(candidates, n),
                   "goal_id": np.tile(exits, n), "prob": np.asarray(prob, dtype=np.float32).reshape(-1)}
        for name in PREDICTIONS_SCHEMA.names:
            kind_of = PREDICTIONS_SCHEMA.field(name).type
            if name in per_row:
                columns[name].append(pa.array(per_row[name], type=kind_of))
            elif name == "is_label" and label is not None:
                is_label = np.tile(np.arange(k), n) == np.repeat(label, k)
                columns[name].append(pa.array(is_label, mask=np.repeat(label < 0, k)))
            elif name == "on_lane" and on_lane is not None:
                columns[name].append(pa.array(on_lane.reshape(-1), mask=np.repeat(~reach.any(1), k)))
            else:
                columns[name].append(pa.nulls(n * k, kind_of))
    return pa.table({name: pa.concat_arrays(parts) for name, parts in columns.items()}, schema=PREDICTIONS_SCHEMA)


def predictions_table(pred: FramePredictions, intersection: Intersection, frame: np.ndarray,
                      timestamp_s: np.ndarray) -> pa.Table:
    """One intersection's predictions; `frame` and `timestamp_s` [N] are its frames in feature order."""
    f = pred.feats
    per_traj = np.diff(f.traj_start)
    frames = {"trajectory_id": np.repeat(f.trajectory_ids.astype(object), per_traj), "frame": frame,
              "timestamp_s": timestamp_s, "time_to_entry_s": f.time_to_entry_s, "dist_to_entry_m": f.dist_to_entry_m}
    return candidate_table(intersection, frames, pred.goal_prob, pred.lane_prob, pred.unmapped_prob,
                           goal_label=np.repeat(f.goal_label, per_traj), lane_label=f.lane_label, reach=pred.lane_exits)


def is_predictions(path: Path) -> bool:
    """Whether a file is a predictions Parquet of ours: the schema, with our provenance metadata."""
    try:
        schema = pq.read_schema(path)
    except Exception:  # pyarrow raises several types for what is not Parquet
        return False
    return b"intent" in (schema.metadata or {}) and schema.names in (PREDICTIONS_SCHEMA.names,
                                                                     TRACK_PREDICTIONS_SCHEMA.names)


PREDICTIONS = OutputKind("predictions file of intent eval or intent predict", is_predictions)


def check_predictions_path(path: Path, inputs=(), option: str = "--predictions") -> None:
    """InputError if path exists and is not a predictions file of ours: only such a file is replaced."""
    check_output_file(path, PREDICTIONS, inputs, option)


def write_predictions(path: Path, data_dir: Path, preds: list[FramePredictions], provenance: dict) -> int:
    """Write every intersection's predictions (a row group each) under a temporary name, then rename; returns rows.

    An existing file is replaced only if it is a predictions file (check_predictions_path).
    """
    def tables():
        for pred in preds:
            col = frame_columns(data_dir, pred.feats, ("frame", "timestamp_s"))
            yield predictions_table(pred, read_map(data_dir, pred.feats.intersection_id), col["frame"], col["timestamp_s"])

    return write_tables(path, tables(), provenance)


def write_tables(path: Path, tables, provenance: dict, schema: pa.Schema = PREDICTIONS_SCHEMA) -> int:
    """`schema` tables (a row group each) under a temporary name, then renamed, `provenance` in the
    schema metadata (`intent`); only a predictions file of ours is replaced. Returns the rows written."""
    check_predictions_path(path)
    schema = schema.with_metadata({"intent": json.dumps(provenance)})
    rows = 0
    with atomic_path(Path(path)) as tmp, pq.ParquetWriter(tmp, schema) as writer:
        for table in tables:
            writer.write_table(table.replace_schema_metadata(schema.metadata))
            rows += table.num_rows
    return rows
