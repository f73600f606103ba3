"""`intent predict`: a file of tracks (CSV or Parquet) through the streaming predictor into predictions Parquet.

Tracks: one row per vehicle and timestamp, columns `vehicle_id, timestamp_s, x_m, y_m` and optionally
`heading_rad` (where absent, the stream takes it from the motion). Any rate works (10 Hz, 25 Hz):
the frames are fed in time order, every vehicle of one timestamp in one update, exactly as a vehicle
would see them. The output has the predictions schema of `intent eval --predictions`
(docs/dataset.md); columns only a labelled dataset has (time to the entry, labels) are null.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pacsv
import pyarrow.parquet as pq

from netgen.errors import InputError
from netgen.intersection import Intersection
from intent.predictor import Predictor

TRACK_COLUMNS = ("vehicle_id", "timestamp_s", "x_m", "y_m")
OPTIONAL_COLUMNS = ("heading_rad",)


def read_tracks(path: Path) -> dict[str, np.ndarray]:
    """The track columns of a CSV or Parquet file as arrays sorted by time, then vehicle; heading NaN where absent."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such track file")
    try:
        if path.suffix.lower() == ".parquet":
            table = pq.read_table(path)
        else:
            table = pacsv.read_csv(path, convert_options=pacsv.ConvertOptions(
                column_types={"vehicle_id": pa.string()}))
    except (pa.ArrowInvalid, OSError) as exc:
        raise InputError(f"{path}: not a readable {'Parquet' if path.suffix.lower() == '.parquet' else 'CSV'} "
                         f"track file ({str(exc).splitlines()[0]})") from None
    missing = [c for c in TRACK_COLUMNS if c not in table.column_names]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)} (needs {', '.join(TRACK_COLUMNS)}"
                         f", optional {', '.join(OPTIONAL_COLUMNS)})")
    try:
        cols = {"vehicle_id": table.column("vehicle_id").cast(pa.string()).to_numpy(zero_copy_only=False)}
        for name in ("timestamp_s", "x_m", "y_m", *OPTIONAL_COLUMNS):
            if name in table.column_names:
                cols[name] = pc.cast(table.column(name), pa.float64()).to_numpy(zero_copy_only=False)
    except (pa.ArrowInvalid, pa.ArrowNotImplementedError) as exc:
        raise InputError(f"{path}: a track column is not numeric ({str(exc).splitlines()[0]})") from None
    if "heading_rad" not in cols:
        cols["heading_rad"] = np.full(len(cols["x_m"]), np.nan)
    if pc.any(pc.is_null(table.column("vehicle_id"))).as_py():
        raise InputError(f"{path}: vehicle_id has empty values")
    if not np.all(np.isfinite(cols["timestamp_s"])):
        raise InputError(f"{path}: timestamp_s has empty, NaN or infinite values")
    order = np.lexsort((cols["vehicle_id"], cols["timestamp_s"]))
    cols = {k: v[order] for k, v in cols.items()}
    by_vehicle = np.lexsort((cols["timestamp_s"], cols["vehicle_id"]))
    vid, ts = cols["vehicle_id"][by_vehicle], cols["timestamp_s"][by_vehicle]
    repeated = (vid[1:] == vid[:-1]) & (ts[1:] == ts[:-1])
    if repeated.any():
        k = int(np.flatnonzero(repeated)[0])
        raise InputError(f"{path}: vehicle {vid[k]!r} has two rows at timestamp_s {ts[k]:g}")
    return cols


def predict_file(predictor: Predictor, junction: Intersection, tracks: dict[str, np.ndarray], *,
                 progress: bool = True) -> tuple[pa.Table, dict[str, int]]:
    """Stream the tracks frame by frame; (predictions table, skipped frames by reason).

    A vehicle's bad rows (NaN positions, far outside the junction) are skipped and counted, never fatal.
    """
    from tqdm import tqdm

    stream = predictor.stream(junction)
    t = tracks["timestamp_s"]
    bounds = np.flatnonzero(np.r_[True, t[1:] != t[:-1], True])
    frame_no: dict[str, int] = {}
    rows: list[tuple[str, int, float, object]] = []
    for a, b in tqdm(list(zip(bounds[:-1], bounds[1:])), desc="predict", unit="frame", file=sys.stderr,
                     disable=None if progress else True):
        states = {}
        for k in range(a, b):
            h = tracks["heading_rad"][k]
            states[tracks["vehicle_id"][k]] = (tracks["x_m"][k], tracks["y_m"][k], None if np.isnan(h) else h)
        out = stream.update(float(t[a]), states)
        for vid in states:
            n = frame_no.get(vid, 0)
            frame_no[vid] = n + 1
            if vid in out:
                rows.append((vid, n, float(t[a]), out[vid]))
    return _table(junction, rows), dict(sorted(stream.skipped.items()))


def _table(junction: Intersection, rows: list) -> pa.Table:
    """The predictions schema from (vehicle, frame, time, Prediction) rows."""
    from intent.export import candidate_table

    n = len(rows)
    first = rows[0][3] if rows else None
    frames = {"trajectory_id": np.array([r[0] for r in rows], dtype=object),
              "frame": np.array([r[1] for r in rows], dtype=np.int32), "timestamp_s": np.array([r[2] for r in rows])}
    goal = np.array([list(r[3].goals.values()) for r in rows]).reshape(n, len(junction.goals))
    lane = np.array([list(r[3].lanes.values()) for r in rows]) if first is not None and first.lanes else None
    slot = np.array([r[3].unmapped for r in rows]) if first is not None and first.unmapped is not None else None
    return candidate_table(junction, frames, goal, lane, slot)
