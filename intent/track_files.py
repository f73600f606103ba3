"""`intent predict`: a file of tracks (CSV or Parquet) through the streaming predictor into predictions Parquet.

Tracks: one row per vehicle and timestamp, columns `vehicle_id, timestamp_s, x_m, y_m` and optionally
`heading_rad` (where absent, the stream takes it from the motion); or a real recording, its vehicles read
by the importer's own reader: a CommonRoad scenario (`intent import commonroad`), an INTERACTION-layout
`vehicle_tracks_NNN.csv` (`intent import interaction`; TAF-BW's too, whose map `load_junction` projects
about the folder's meta_data.csv origin), an Argoverse 2 sensor log (its folder or annotations feather,
poses composed) or forecasting scenario (`scenario_*.parquet`) (`intent import av2`). Any rate works (10 Hz, 25 Hz):
the frames are fed in time order, every vehicle of one timestamp in one update, exactly as a vehicle
would see them. Two tables come out: the long one, the predictions schema of `intent eval
--predictions` (docs/dataset.md) less the columns only a labelled dataset fills (a row per frame and
candidate), and beside it (wide_path) the wide one, a row per frame (WIDE_SCHEMA).
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pacsv
import pyarrow.parquet as pq

from netgen.errors import InputError
from netgen.intersection import Intersection
from netgen.io import OutputKind, atomic_path
from intent.predictor import Predictor

TRACK_COLUMNS = ("vehicle_id", "timestamp_s", "x_m", "y_m")
OPTIONAL_COLUMNS = ("heading_rad",)
COMMONROAD_SUFFIXES = (".xml", ".xml.xz")  # a CommonRoad scenario: its dynamic obstacles that are vehicles
# The columns that make a CSV an INTERACTION track file and a Parquet file an Argoverse 2 scenario (the importers')
INTERACTION_COLUMNS = ("track_id", "frame_id", "timestamp_ms", "agent_type", "x", "y", "psi_rad")
AV2_SCENARIO_COLUMNS = ("track_id", "object_type", "timestep", "position_x", "position_y", "heading")
# A row per frame with a prediction, for a person to read: the vehicle's state and the top exit and lane.
WIDE_SCHEMA = pa.schema([
    ("vehicle_id", pa.string()),
    ("frame", pa.int32()),  # counts the vehicle's rows in the track file from 0
    ("timestamp_s", pa.float64()),
    ("state", pa.string()),  # approaching | inside | exited (intent.predictor.VehicleState)
    ("exit_goal_id", pa.string()),  # the goal line crossed, on the vehicle's "exited" row; null before
    ("top_goal_id", pa.string()),  # the exit of highest probability
    ("top_goal_prob", pa.float32()),
    ("top_lane_id", pa.string()),  # the virtual lane of highest probability; null for a model without lanes
    ("top_lane_prob", pa.float32()),
])


def track_source(path: Path) -> str:
    """What a --tracks path holds: "commonroad", "interaction", "av2_log", "av2_scenario" or "table" (our columns)."""
    path = Path(path)
    if path.is_dir() or path.suffix.lower() == ".feather":
        return "av2_log"
    name = path.name.lower()
    if name.endswith(COMMONROAD_SUFFIXES):
        return "commonroad"
    if name.endswith(".csv") and path.is_file():
        with path.open("rb") as f:
            header = f.readline(4096).decode("utf-8", "replace").strip().split(",")
        if set(INTERACTION_COLUMNS) <= {c.strip().strip('"') for c in header}:
            return "interaction"
    if name.endswith(".parquet") and path.is_file():
        try:
            names = pq.read_schema(path).names
        except Exception:  # not Parquet: _table_columns says so in one line
            return "table"
        if set(AV2_SCENARIO_COLUMNS) <= set(names):
            return "av2_scenario"
    return "table"


def read_tracks(path: Path, dropped: dict[str, int] | None = None) -> dict[str, np.ndarray]:
    """The track columns of a CSV or Parquet file, or the vehicles of a real recording (track_source), as
    arrays sorted by time, then vehicle; heading NaN where absent. `dropped` counts a recording's tracks
    (CommonRoad: obstacles) not read, by reason."""
    path = Path(path)
    kind = track_source(path)
    if not path.is_file() and not (kind == "av2_log" and path.is_dir()):
        raise InputError(f"{path}: no such track file")
    dropped = {} if dropped is None else dropped
    if kind == "commonroad":
        cols = _commonroad_columns(path, dropped)
    elif kind == "table":
        cols = _table_columns(path)
    else:
        cols = _importer_columns(path, kind, dropped)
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


def _table_columns(path: Path) -> dict[str, np.ndarray]:
    """The track columns of a CSV or Parquet file, unsorted."""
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
    if table.num_rows == 0:
        raise InputError(f"{path}: no track rows (only a header); nothing to predict")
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
    return cols


def _commonroad_columns(path: Path, dropped: dict[str, int]) -> dict[str, np.ndarray]:
    """The track columns of a CommonRoad scenario's vehicles, as `intent import commonroad` reads them: a
    vehicle a piece of an obstacle's track between missing states, `<benchmark>:<obstacle id>[#piece]`."""
    from intent.importers.commonroad import read_obstacle_tracks
    from netgen.commonroad_map import parse_scenario, read_commonroad_map

    root = parse_scenario(path)
    scenario = read_commonroad_map(path, root)
    tracks = read_obstacle_tracks(root, scenario.benchmark_id, scenario.step_s, dropped)
    if not tracks:
        reasons = ", ".join(f"{k} {v}" for k, v in sorted(dropped.items())) or "none in the file"
        raise InputError(f"{path}: no vehicle tracks among the dynamic obstacles (not read: {reasons})")
    return _columns_of(tracks)


def _importer_columns(path: Path, kind: str, dropped: dict[str, int]) -> dict[str, np.ndarray]:
    """The track columns of an INTERACTION track file or an Argoverse 2 log or scenario, read by the importer's
    reader (its vehicles only, split where frames are missing: `<id>#<piece>`)."""
    if kind == "interaction":
        from intent.importers.interaction import read_track_file

        tracks = read_track_file(path, path.parent.name, dropped)
    elif kind == "av2_scenario":
        from intent.importers.av2 import Av2Source, read_scenario_tracks

        tracks = read_scenario_tracks(Av2Source(path.stem.removeprefix("scenario_"), "scenario", path, path), dropped)
    else:
        from intent.importers.av2 import find_sources, read_sensor_tracks

        log = path if path.is_dir() else path.parent
        sources = [src for src in find_sources(log) if src.kind == "sensor"
                   and (path.is_dir() or src.tracks_path.resolve() == path.resolve())]
        if len(sources) != 1:
            raise InputError(f"{path}: {len(sources)} Argoverse 2 sensor logs here; give one log folder "
                             "(city_SE3_egovehicle.feather, annotations*.feather, map/)")
        tracks = read_sensor_tracks(sources[0], True, dropped)
    if not tracks:
        reasons = ", ".join(f"{k} {v}" for k, v in sorted(dropped.items())) or "none in the file"
        raise InputError(f"{path}: no vehicle tracks (not read: {reasons})")
    return _columns_of(tracks)


def _columns_of(tracks) -> dict[str, np.ndarray]:
    """The track columns of importer Tracks (intent.importers.tracks.Track)."""
    return {"vehicle_id": np.concatenate([np.full(len(tr.timestamp_s), tr.track_id, dtype=object) for tr in tracks]),
            "timestamp_s": np.concatenate([tr.timestamp_s for tr in tracks]),
            "x_m": np.concatenate([tr.xy_m[:, 0] for tr in tracks]),
            "y_m": np.concatenate([tr.xy_m[:, 1] for tr in tracks]),
            "heading_rad": np.concatenate([tr.heading_rad for tr in tracks])}


def load_junction(map_path: Path, tracks_path: Path, junction_id: str | None = None) -> Intersection:
    """The junction of `map_path` in the frame of the tracks: a Lanelet2 map beside INTERACTION-layout tracks
    projected as `intent import interaction` projects it (TAF-BW: about meta_data.csv's origin); else
    netgen.load.load_intersection."""
    from netgen.load import load_intersection

    map_path, tracks_path = Path(map_path), Path(tracks_path)
    lanelet2 = map_path.name.lower().endswith(".osm") and map_path.is_file()
    if not (lanelet2 and track_source(tracks_path) == "interaction"):
        return load_intersection(map_path, junction_id)
    from intent.importers.interaction import map_projection, track_origin
    from netgen.lanelet2_map import lanelet2_intersections
    from netgen.load import _pick  # the one rule for naming one of a map's intersections

    folder = tracks_path.parent
    projection = map_projection("auto", track_origin(folder, [tracks_path]), folder)
    return _pick(map_path, lanelet2_intersections(map_path, projection=projection), junction_id)


@dataclass(frozen=True)
class TrackPredictions:
    """What `intent predict` writes and reports: the long and the wide table, the frames without a prediction
    by reason and the vehicles restarted by reason (Stream.skipped, Stream.resets)."""

    long: pa.Table  # TRACK_PREDICTIONS_SCHEMA: a row per frame and candidate
    wide: pa.Table  # WIDE_SCHEMA: a row per frame
    skipped: dict[str, int]
    resets: dict[str, int]


def predict_file(predictor: Predictor, junction: Intersection, tracks: dict[str, np.ndarray], *,
                 progress: bool = True) -> TrackPredictions:
    """Stream the tracks frame by frame into the long and the wide predictions table.

    A vehicle's bad rows (NaN positions, far outside the junction, after its exit) are skipped and
    counted, never fatal.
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
    return TrackPredictions(_long_table(junction, rows), _wide_table(rows), dict(sorted(stream.skipped.items())),
                            dict(sorted(stream.resets.items())))


def _long_table(junction: Intersection, rows: list) -> pa.Table:
    """TRACK_PREDICTIONS_SCHEMA from (vehicle, frame, time, Prediction) rows."""
    from intent.export import TRACK_PREDICTIONS_SCHEMA, candidate_table

    n = len(rows)
    first = rows[0][3] if rows else None
    frames = {"trajectory_id": np.array([r[0] for r in rows], dtype=object),
              "frame": np.array([r[1] for r in rows], dtype=np.int32), "timestamp_s": np.array([r[2] for r in rows])}
    goal = np.array([list(r[3].goals.values()) for r in rows]).reshape(n, len(junction.goals))
    lane = np.array([list(r[3].lanes.values()) for r in rows]) if first is not None and first.lanes else None
    slot = np.array([r[3].unmapped for r in rows]) if first is not None and first.unmapped is not None else None
    return candidate_table(junction, frames, goal, lane, slot).select(TRACK_PREDICTIONS_SCHEMA.names)


def _top(probs: dict[str, float]) -> tuple[str | None, float | None]:
    """The candidate of highest probability and that probability; (None, None) where there are none."""
    if not probs:
        return None, None
    best = max(probs, key=probs.get)
    return best, probs[best]


def _wide_table(rows: list) -> pa.Table:
    """WIDE_SCHEMA from (vehicle, frame, time, Prediction) rows."""
    tops = [(_top(r[3].goals), _top(r[3].lanes)) for r in rows]
    return pa.table({"vehicle_id": [r[0] for r in rows], "frame": [r[1] for r in rows],
                     "timestamp_s": [r[2] for r in rows], "state": [r[3].state.value for r in rows],
                     "exit_goal_id": [r[3].exit_goal_id for r in rows],
                     "top_goal_id": [g[0] for g, _ in tops], "top_goal_prob": [g[1] for g, _ in tops],
                     "top_lane_id": [v[0] for _, v in tops], "top_lane_prob": [v[1] for _, v in tops]},
                    schema=WIDE_SCHEMA)


def wide_path(out: Path) -> Path:
    """Where the wide table goes beside the long one: OUT's name less a .parquet suffix, plus .wide.parquet."""
    out = Path(out)
    stem = out.name[:-len(".parquet")] if out.name.lower().endswith(".parquet") else out.name
    return out.with_name(stem + ".wide.parquet")


def is_wide(path: Path) -> bool:
    """Whether a file is a wide predictions table of ours: the schema, with our provenance metadata."""
    try:
        schema = pq.read_schema(path)
    except Exception:  # pyarrow raises several types for what is not Parquet
        return False
    return b"intent" in (schema.metadata or {}) and schema.names == WIDE_SCHEMA.names


WIDE = OutputKind("wide predictions file of intent predict", is_wide)


def write_wide(path: Path, table: pa.Table, provenance: dict) -> None:
    """The wide table under a temporary name, then renamed, `provenance` in the schema metadata (`intent`)."""
    with atomic_path(Path(path)) as tmp:
        pq.write_table(table.replace_schema_metadata({"intent": json.dumps(provenance)}), tmp)
