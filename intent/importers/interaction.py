"""INTERACTION-format data -> dataset: `maps/<scenario>.osm` (Lanelet2) + `recorded_trackfiles/<scenario>/vehicle_tracks_NNN.csv`.

Track x/y are in the map's UTM-at-origin-(0, 0) frame (INTERACTION), or, where the track folder holds a
`meta_data.csv` naming each file's originLat/originLon (TAF-BW), in metres east/north of that origin by a
scaled spherical Mercator, and the map is projected the same way. Agent types are read case-insensitively
(`Car`, `car`). One scenario per map. Per-track problems (agent types, out-of-order timestamps, NaN or
empty values, tracks off the map, unmatched tracks) are counted in the manifest; file-level ones (missing
columns, a map without intersections, maps and tracks that do not belong together) stop the import with
one line.
"""

from __future__ import annotations

import sys
from datetime import datetime, timedelta
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
from tqdm import tqdm

from intent.importers.config import InteractionImportConfig
from netgen.lanelet2_map import read_lanelet2
from netgen.lanegraph import build_intersections
from intent.importers.matching import DUPLICATE_TRACK, OUTSIDE_MAP, drop_duplicates, match_all
from intent.importers.tracks import (Track, count, orient_by_motion, split_at_gaps, split_at_implausible_steps,
                                     usable_states, vehicle_class_of)
from intent.importers.writer import check_import_out, write_import
from netgen.errors import InputError
from netgen.projection import Projection, ScaledMercator, TransverseMercator
from simgen.dataset import run_bounds

TRACK_COLUMNS = ("track_id", "frame_id", "timestamp_ms", "agent_type", "x", "y", "vx", "vy", "psi_rad", "length", "width")
AGENT_TYPES: dict[str, str | None] = {"car": "car", "truck": "truck", "bus": "bus", "motorcycle": "motorcycle",
                                      "pedestrian/bicycle": None, "pedestrian": None, "bicycle": None,
                                      "bike": None}  # TAF-BW: 1.0 x 0.5 m, at most about 30 km/h: bicycles
META_FILE = "meta_data.csv"
# Projections about the origin that meta_data.csv names: the provider's (TAF-BW) and two for comparison.
ORIGIN_PROJECTIONS = {"mercator": ScaledMercator, "utm": TransverseMercator.utm_at, "tangent": TransverseMercator.local_at}
PROJECTIONS = ("auto", "utm0", "local", *ORIGIN_PROJECTIONS)
NOMINAL_STEP_S = 0.1
MAP_MARGIN_M = 20.0  # a track whose every point lies further than this outside the map's extent is off the map


def scenario_pairs(maps_dir: Path, tracks_dir: Path) -> list[tuple[str, Path, list[Path]]]:
    """(scenario, map file, track files) for every track folder; each needs maps/<scenario>.osm."""
    maps_dir, tracks_dir = Path(maps_dir), Path(tracks_dir)
    for d in (maps_dir, tracks_dir):
        if not d.is_dir():
            raise InputError(f"{d}: not a folder")
    folders = [tracks_dir] if any(tracks_dir.glob("vehicle_tracks_*.csv")) else sorted(p for p in tracks_dir.iterdir() if p.is_dir())
    maps = {p.stem: p for p in sorted(maps_dir.glob("*.osm"))}
    if not maps:
        raise InputError(f"{maps_dir}: no .osm maps")
    out = []
    for folder in folders:
        files = sorted(folder.glob("vehicle_tracks_*.csv"))
        if not files:
            continue
        if folder.name not in maps:
            raise InputError(f"{folder}: no map {maps_dir / (folder.name + '.osm')} for this track folder "
                             f"(maps: {', '.join(sorted(maps))}): map and track folders do not match")
        out.append((folder.name, maps[folder.name], files))
    if not out:
        raise InputError(f"{tracks_dir}: no vehicle_tracks_*.csv files (expected <scenario>/vehicle_tracks_NNN.csv)")
    return out


def track_origin(folder: Path, files: list[Path]) -> tuple[float, float] | None:
    """(lat, lon) in degrees that the track files' x/y are measured from, per the folder's meta_data.csv
    (one row per file, `id` = the NNN of vehicle_tracks_NNN); None without that file."""
    path = Path(folder) / META_FILE
    if not path.is_file():
        return None
    try:
        table = pacsv.read_csv(path, convert_options=pacsv.ConvertOptions(column_types={"id": pa.string()}))
    except (pa.ArrowInvalid, OSError) as exc:
        raise InputError(f"{path}: unreadable CSV ({str(exc).splitlines()[0]})") from None
    missing = [c for c in ("id", "originLat", "originLon") if c not in table.column_names]
    if missing:
        raise InputError(f"{path}: missing columns {', '.join(missing)} (needs id, originLat, originLon)")
    rows = table.to_pydict()
    try:
        origin_of = {i: (float(la), float(lo)) for i, la, lo in zip(rows["id"], rows["originLat"], rows["originLon"])}
    except (TypeError, ValueError):
        raise InputError(f"{path}: originLat/originLon must be numbers") from None
    origins = set()
    for f in files:
        file_id = f.stem.removeprefix("vehicle_tracks_")
        if file_id not in origin_of:
            raise InputError(f"{path}: no row with id {file_id} for {f.name}")
        origins.add(origin_of[file_id])
    if len(origins) > 1:
        raise InputError(f"{path}: the track files name {len(origins)} different origins; one map frame needs one")
    (lat, lon), = origins
    if not (np.isfinite([lat, lon]).all() and abs(lat) <= 90.0 and abs(lon) <= 180.0):
        raise InputError(f"{path}: origin {lat}, {lon} is not a latitude/longitude")
    return lat, lon


def track_start_s(folder: Path, files: list[Path]) -> dict[Path, float]:
    """Each track file's start [s] after the folder's earliest, per meta_data.csv's date and startTime (TAF-BW
    cuts one recording into files, each timed from 0); 0 for every file without those columns."""
    path = Path(folder) / META_FILE
    if not path.is_file():
        return {f: 0.0 for f in files}
    try:
        table = pacsv.read_csv(path, convert_options=pacsv.ConvertOptions(
            column_types={c: pa.string() for c in ("id", "date", "startTime")}))
    except (pa.ArrowInvalid, OSError) as exc:
        raise InputError(f"{path}: unreadable CSV ({str(exc).splitlines()[0]})") from None
    if not {"id", "date", "startTime"} <= set(table.column_names):
        return {f: 0.0 for f in files}
    rows = table.to_pydict()
    try:  # H:M:S with fractional seconds, not always two digits each (TAF-BW k729: 11:30:1.698)
        start = {i: datetime.fromisoformat(d) + timedelta(hours=int(t.split(":")[0]), minutes=int(t.split(":")[1]),
                                                          seconds=float(t.split(":")[2]))
                 for i, d, t in zip(rows["id"], rows["date"], rows["startTime"])}
    except (TypeError, ValueError, IndexError, AttributeError):
        raise InputError(f"{path}: date/startTime must read as YYYY-MM-DD and H:M:S.sss") from None
    of_file = {f: start.get(f.stem.removeprefix("vehicle_tracks_")) for f in files}
    if None in of_file.values():  # track_origin names the file without a row
        return {f: 0.0 for f in files}
    first = min(of_file.values())
    return {f: (t - first).total_seconds() for f, t in of_file.items()}


def check_projection(projection: str) -> None:
    if projection not in PROJECTIONS:
        raise InputError(f"--projection: unknown {projection!r}; choose {', '.join(PROJECTIONS)}")


def map_projection(projection: str, origin: tuple[float, float] | None, where: Path) -> str | Projection:
    """What read_lanelet2 projects the map with: the provider's frame about `origin` where one is named
    ('auto' then means the scaled Mercator), else the map's own rule (utm0 for maps around (0, 0))."""
    check_projection(projection)
    if projection == "auto" and origin is not None:
        projection = "mercator"
    if projection in ORIGIN_PROJECTIONS:
        if origin is None:
            raise InputError(f"--projection {projection}: {where / META_FILE} names no origin (originLat, originLon)")
        return ORIGIN_PROJECTIONS[projection](*origin)
    return projection


def read_track_file(path: Path, scenario: str, dropped: dict[str, int], start_s: float = 0.0) -> list[Track]:
    """One vehicle_tracks CSV -> tracks sorted by frame, timed from `start_s`; bad tracks are counted in `dropped`."""
    try:
        table = pacsv.read_csv(path, convert_options=pacsv.ConvertOptions(
            column_types={"agent_type": pa.string(), "track_id": pa.string()}))
    except (pa.ArrowInvalid, OSError) as exc:
        raise InputError(f"{path}: unreadable CSV ({str(exc).splitlines()[0]})") from None
    missing = [c for c in TRACK_COLUMNS if c not in table.column_names]
    if missing:
        raise InputError(f"{path}: missing columns {', '.join(missing)} (INTERACTION format: {','.join(TRACK_COLUMNS)})")
    try:
        c = {k: table.column(k).to_numpy(zero_copy_only=False) for k in TRACK_COLUMNS}
        frame_f = c["frame_id"].astype(float)  # an empty cell reads as NaN, which int64 cannot hold
        frame = np.where(np.isfinite(frame_f), frame_f, 0).astype(np.int64)
        t_s = start_s + c["timestamp_ms"].astype(float) / 1000.0
        xy = np.stack([c["x"], c["y"]], axis=1).astype(float)
        psi = c["psi_rad"].astype(float)
        speed = np.hypot(c["vx"].astype(float), c["vy"].astype(float))
    except (ValueError, TypeError):
        raise InputError(f"{path}: non-numeric values in frame_id/timestamp_ms/x/y/vx/vy/psi_rad") from None
    ids = c["track_id"].astype(str)
    # Frame, then time: a provider's frame counter may stall for a few frames while the time runs on (TAF-BW).
    order = np.lexsort((t_s, frame, ids))
    ids, frame, frame_f, t_s, xy, psi, speed, kinds = (ids[order], frame[order], frame_f[order], t_s[order], xy[order],
                                                       psi[order], speed[order], c["agent_type"][order])
    starts, ends = run_bounds(ids)
    # A file whose every psi lies in [-pi/2, pi/2] gives box axes, not headings (TAF-BW k733_2018): the
    # way each vehicle faces is the way it moves.
    axes_only = bool(np.all(np.abs(psi[np.isfinite(psi)]) <= np.pi / 2 + 1e-6))
    out = []
    for a, b in zip(starts, ends):
        kind = str(kinds[a])
        vehicle_class = vehicle_class_of(kind.lower(), AGENT_TYPES, dropped)
        if vehicle_class is None:
            continue
        # In frame order, time must grow (two rows of one time: two objects under one id, or a duplicate).
        if not usable_states(t_s[a:b], (frame_f[a:b], xy[a:b], psi[a:b], speed[a:b]), dropped):
            continue
        heading = orient_by_motion(xy[a:b], psi[a:b]) if axes_only else psi[a:b]
        track = Track(f"{scenario}/{path.stem}/{ids[a]}", kind, vehicle_class, t_s[a:b], xy[a:b], heading, speed[a:b])
        out.extend(split_at_gaps(track, NOMINAL_STEP_S))
    return out


def import_interaction(maps_dir: Path, tracks_dir: Path, out_dir: Path,
                       cfg: InteractionImportConfig = InteractionImportConfig(), overwrite: bool = False,
                       progress: bool = False):
    """Import every scenario (map + track folder) into one dataset; returns the manifest."""
    intersections, matches, dropped, sources = [], [], {}, {}
    check_projection(cfg.projection)  # before any file is read
    check_import_out(out_dir, overwrite)  # so is a folder that is not ours: never written, refused at once
    for scenario, map_path, files in scenario_pairs(maps_dir, tracks_dir):
        folder = files[0].parent
        m = read_lanelet2(map_path, map_projection(cfg.projection, track_origin(folder, files), folder))
        inters = build_intersections(m.graph, source=f"lanelet2:{map_path.name}", id_prefix=_safe(scenario), cfg=cfg.build)
        if not inters:
            raise InputError(f"{map_path}: no intersection found (no lanelets branch to two or more exit roads)")
        lo, hi = m.extent_xy_m[0] - MAP_MARGIN_M, m.extent_xy_m[1] + MAP_MARGIN_M
        found = []
        # On one clock, the files of a recording never put two vehicles of different files at one instant.
        start_s = track_start_s(folder, files)
        for f in tqdm(files, desc=scenario, unit="file", file=sys.stderr, disable=None if progress else True):
            # What no vehicle drives breaks a track as a gap does (simgen validate holds the dataset to it).
            tracks = [p for t in read_track_file(f, scenario, dropped, start_s[f]) for p in split_at_implausible_steps(t)]
            on_map = [t for t in tracks if np.any(np.all((t.xy_m >= lo) & (t.xy_m <= hi), axis=1))]
            if tracks and not on_map:
                raise InputError(f"{f}: none of its {len(tracks)} tracks lies on map {map_path.name} "
                                 f"(map x {lo[0]:.0f}..{hi[0]:.0f}, y {lo[1]:.0f}..{hi[1]:.0f}): map and tracks do not match")
            count(dropped, OUTSIDE_MAP, len(tracks) - len(on_map))
            ms, d = match_all(on_map, inters, cfg.match, m.graph)
            found.extend(ms)
            for k, v in d.items():
                count(dropped, k, v)
        # A scenario's files may overlap in time and place (TAF-BW k729): one vehicle under two ids.
        found, n_same = drop_duplicates(found)
        matches.extend(found)
        count(dropped, DUPLICATE_TRACK, n_same)
        intersections.extend(inters)
        sources.update({i.intersection_id: str(map_path) for i in inters})
    dropped = {k: v for k, v in dropped.items() if v}
    return write_import(out_dir, generator="intent import interaction", config=cfg, step_length_s=NOMINAL_STEP_S,
                        sources=sources, intersections=intersections, matches=matches, dropped=dropped, overwrite=overwrite)


def _safe(name: str) -> str:
    return "".join(ch if ch.isalnum() or ch in "_.-" else "_" for ch in name)
