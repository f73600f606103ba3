"""INTERACTION-format data -> dataset: `maps/<scenario>.osm` (Lanelet2) + `recorded_trackfiles/<scenario>/vehicle_tracks_NNN.csv`.

Track x/y are in the map's UTM-at-origin-(0, 0) frame; one scenario per map. Per-track problems (agent
types, out-of-order timestamps, NaN or empty values, tracks off the map, unmatched tracks) are counted
in the manifest; file-level ones (missing columns, a map without intersections, maps and tracks that do
not belong together) stop the import with one line.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
from tqdm import tqdm

from intent.importers.config import InteractionImportConfig
from netgen.lanelet2_map import read_lanelet2
from netgen.lanegraph import build_intersections
from intent.importers.matching import OUTSIDE_MAP, match_all
from intent.importers.tracks import TIMESTAMPS_OUT_OF_ORDER, Track, count, split_at_gaps, usable_states, vehicle_class_of
from intent.importers.writer import write_import
from netgen.errors import InputError
from simgen.dataset import run_bounds

TRACK_COLUMNS = ("track_id", "frame_id", "timestamp_ms", "agent_type", "x", "y", "vx", "vy", "psi_rad", "length", "width")
AGENT_TYPES: dict[str, str | None] = {"car": "car", "truck": "truck", "bus": "bus", "motorcycle": "motorcycle",
                                      "pedestrian/bicycle": None, "pedestrian": None, "bicycle": None}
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


def read_track_file(path: Path, scenario: str, dropped: dict[str, int]) -> list[Track]:
    """One vehicle_tracks CSV -> tracks sorted by frame; bad tracks are counted in `dropped`."""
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
        t_s = c["timestamp_ms"].astype(float) / 1000.0
        xy = np.stack([c["x"], c["y"]], axis=1).astype(float)
        psi = c["psi_rad"].astype(float)
        speed = np.hypot(c["vx"].astype(float), c["vy"].astype(float))
    except (ValueError, TypeError):
        raise InputError(f"{path}: non-numeric values in frame_id/timestamp_ms/x/y/vx/vy/psi_rad") from None
    ids = c["track_id"].astype(str)
    order = np.lexsort((frame, ids))
    ids, frame, frame_f, t_s, xy, psi, speed, kinds = (ids[order], frame[order], frame_f[order], t_s[order], xy[order],
                                                       psi[order], speed[order], c["agent_type"][order])
    starts, ends = run_bounds(ids)
    out = []
    for a, b in zip(starts, ends):
        kind = str(kinds[a])
        if vehicle_class_of(kind, AGENT_TYPES, dropped) is None:
            continue
        if not usable_states(t_s[a:b], (frame_f[a:b], xy[a:b], psi[a:b], speed[a:b]), dropped):
            continue
        if np.any(np.diff(frame[a:b]) <= 0):
            count(dropped, TIMESTAMPS_OUT_OF_ORDER)  # time must grow with frame_id
            continue
        track = Track(f"{scenario}/{path.stem}/{ids[a]}", kind, AGENT_TYPES[kind], t_s[a:b], xy[a:b], psi[a:b], speed[a:b])
        out.extend(split_at_gaps(track, NOMINAL_STEP_S))
    return out


def import_interaction(maps_dir: Path, tracks_dir: Path, out_dir: Path,
                       cfg: InteractionImportConfig = InteractionImportConfig(), overwrite: bool = False,
                       progress: bool = False):
    """Import every scenario (map + track folder) into one dataset; returns the manifest."""
    intersections, matches, dropped, sources = [], [], {}, {}
    for scenario, map_path, files in scenario_pairs(maps_dir, tracks_dir):
        m = read_lanelet2(map_path, cfg.projection)
        inters = build_intersections(m.graph, source=f"lanelet2:{map_path.name}", id_prefix=_safe(scenario), cfg=cfg.build)
        if not inters:
            raise InputError(f"{map_path}: no intersection found (no lanelets branch to two or more exit roads)")
        lo, hi = m.extent_xy_m[0] - MAP_MARGIN_M, m.extent_xy_m[1] + MAP_MARGIN_M
        for f in tqdm(files, desc=scenario, unit="file", file=sys.stderr, disable=None if progress else True):
            tracks = read_track_file(f, scenario, dropped)
            on_map = [t for t in tracks if np.any(np.all((t.xy_m >= lo) & (t.xy_m <= hi), axis=1))]
            if tracks and not on_map:
                raise InputError(f"{f}: none of its {len(tracks)} tracks lies on map {map_path.name} "
                                 f"(map x {lo[0]:.0f}..{hi[0]:.0f}, y {lo[1]:.0f}..{hi[1]:.0f}): map and tracks do not match")
            count(dropped, OUTSIDE_MAP, len(tracks) - len(on_map))
            ms, d = match_all(on_map, inters, cfg.match, m.graph)
            matches.extend(ms)
            for k, v in d.items():
                count(dropped, k, v)
        intersections.extend(inters)
        sources.update({i.intersection_id: str(map_path) for i in inters})
    dropped = {k: v for k, v in dropped.items() if v}
    return write_import(out_dir, generator="intent import interaction", config=cfg, step_length_s=NOMINAL_STEP_S,
                        sources=sources, intersections=intersections, matches=matches, dropped=dropped, overwrite=overwrite)


def _safe(name: str) -> str:
    return "".join(ch if ch.isalnum() or ch in "_.-" else "_" for ch in name)
