"""Argoverse 2 -> dataset: sensor logs (ego-frame cuboid tracks + ego poses) and motion-forecasting scenarios.

Lane segments with `is_intersection` are the connectors; their non-intersection predecessors are the
entrance lanes and successors the exit lanes (lanegraph builds goals and virtual lanes from them).
Cuboids are composed with `city_SE3_egovehicle` at the same timestamp to get city-frame positions.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.feather as feather
import pyarrow.parquet as pq
from tqdm import tqdm

from intent.importers.config import Av2ImportConfig
from netgen.av2_map import av2_map_intersections, read_av2_map  # read_av2_map re-exported: the one map reader
from netgen.lanegraph import LaneGraph
from intent.importers.matching import match_all
from intent.importers.tracks import Track, count, speed_from_positions, split_at_gaps, usable_states, vehicle_class_of
from intent.importers.writer import check_import_out, write_import
from netgen.errors import InputError
from netgen.intersection import Intersection
from simgen.dataset import run_bounds

STEP_S = 0.1  # AV2 annotations and scenarios are at 10 Hz
# Sensor-log cuboid categories (AV2 taxonomy) -> our vehicle class; None: tracked but not a vehicle.
SENSOR_CATEGORIES: dict[str, str | None] = {
    "REGULAR_VEHICLE": "car", "EGO_VEHICLE": "car", "LARGE_VEHICLE": "truck", "TRUCK": "truck",
    "TRUCK_CAB": "truck", "BOX_TRUCK": "truck", "BUS": "bus", "SCHOOL_BUS": "bus", "ARTICULATED_BUS": "bus",
    "MOTORCYCLE": "motorcycle",
    **{c: None for c in ("PEDESTRIAN", "BICYCLE", "BICYCLIST", "MOTORCYCLIST", "WHEELED_DEVICE", "WHEELED_RIDER",
                         "STROLLER", "WHEELCHAIR", "DOG", "OFFICIAL_SIGNALER", "BOLLARD", "CONSTRUCTION_CONE",
                         "CONSTRUCTION_BARREL", "SIGN", "STOP_SIGN", "MOBILE_PEDESTRIAN_CROSSING_SIGN",
                         "MOBILE_PEDESTRIAN_SIGN", "MESSAGE_BOARD_TRAILER", "TRAFFIC_LIGHT_TRAILER",
                         "VEHICULAR_TRAILER", "RAILED_VEHICLE", "ANIMAL")},
}
# Forecasting `object_type` -> our vehicle class.
SCENARIO_TYPES: dict[str, str | None] = {
    "vehicle": "car", "bus": "bus", "motorcyclist": "motorcycle",
    **{c: None for c in ("pedestrian", "cyclist", "riderless_bicycle", "static", "background", "construction", "unknown")},
}
_ANNOTATION_COLUMNS = ("timestamp_ns", "track_uuid", "category", "qw", "qx", "qy", "qz", "tx_m", "ty_m")
_POSE_COLUMNS = ("timestamp_ns", "qw", "qx", "qy", "qz", "tx_m", "ty_m", "tz_m")
_SCENARIO_COLUMNS = ("track_id", "object_type", "timestep", "position_x", "position_y", "heading", "velocity_x", "velocity_y")


@dataclass(frozen=True)
class Av2Source:
    """One log or scenario found under --logs: its id, track file(s) and map."""

    log_id: str
    kind: str  # "sensor" | "scenario"
    tracks_path: Path
    map_path: Path
    poses_path: Path | None = None


def find_sources(logs_dir: Path) -> list[Av2Source]:
    """Every sensor log (annotations*.feather + city_SE3_egovehicle.feather + map/) and scenario under a folder."""
    logs_dir = Path(logs_dir)
    if not logs_dir.is_dir():
        raise InputError(f"{logs_dir}: not a folder")
    out = []
    for poses in sorted(logs_dir.rglob("city_SE3_egovehicle.feather")):
        log = poses.parent
        ann = sorted(log.glob("annotations*.feather"))
        maps = sorted((log / "map").glob("log_map_archive_*.json"))
        if not ann:
            raise InputError(f"{log}: has city_SE3_egovehicle.feather but no annotations*.feather")
        if not maps:
            raise InputError(f"{log}: no map/log_map_archive_*.json")
        out.append(Av2Source(log.name, "sensor", ann[0], maps[0], poses))
    for scen in sorted(logs_dir.rglob("scenario_*.parquet")):
        maps = sorted(scen.parent.glob("log_map_archive_*.json"))
        if not maps:
            raise InputError(f"{scen.parent}: scenario without log_map_archive_*.json beside it")
        out.append(Av2Source(scen.stem.removeprefix("scenario_"), "scenario", scen, maps[0]))
    if not out:
        raise InputError(f"{logs_dir}: no Argoverse 2 logs (city_SE3_egovehicle.feather) or scenarios (scenario_*.parquet)")
    return out


def av2_intersections(source: Av2Source, cfg: Av2ImportConfig, graph: LaneGraph | None = None) -> list[Intersection]:
    graph = read_av2_map(source.map_path) if graph is None else graph
    return av2_map_intersections(graph, source.log_id, cfg.build)


def _read_columns(path: Path, columns: tuple[str, ...], reader) -> dict[str, np.ndarray]:
    try:
        table = reader(path)
    except (OSError, pa.ArrowInvalid) as exc:
        raise InputError(f"{path}: unreadable ({exc})") from None
    missing = [c for c in columns if c not in table.column_names]
    if missing:
        raise InputError(f"{path}: missing columns {', '.join(missing)}")
    return {c: table.column(c).to_numpy(zero_copy_only=False) for c in columns}


def _quat_to_matrix(qw, qx, qy, qz) -> np.ndarray:
    """(N,) quaternions -> (N, 3, 3) rotation matrices."""
    return np.stack([
        np.stack([1 - 2 * (qy**2 + qz**2), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)], axis=-1),
        np.stack([2 * (qx * qy + qz * qw), 1 - 2 * (qx**2 + qz**2), 2 * (qy * qz - qx * qw)], axis=-1),
        np.stack([2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx**2 + qy**2)], axis=-1),
    ], axis=-2)


def _tracks_by_id(ids: np.ndarray, t_s: np.ndarray, xy_m: np.ndarray, heading: np.ndarray, speed: np.ndarray | None,
                  types: np.ndarray, type_map: dict[str, str | None], dropped: dict[str, int]) -> list[Track]:
    order = np.lexsort((t_s, ids))
    ids, t_s, xy_m, heading, types = ids[order], t_s[order], xy_m[order], heading[order], types[order]
    speed = None if speed is None else speed[order]
    starts, ends = run_bounds(ids)
    out = []
    for a, b in zip(starts, ends):
        kind = str(types[a])
        if vehicle_class_of(kind, type_map, dropped) is None:
            continue
        if not usable_states(t_s[a:b], (xy_m[a:b], heading[a:b]) + (() if speed is None else (speed[a:b],)), dropped):
            continue
        v = speed_from_positions(t_s[a:b], xy_m[a:b]) if speed is None else speed[a:b]
        track = Track(str(ids[a]), kind, type_map[kind], t_s[a:b], xy_m[a:b], heading[a:b], v)
        out.extend(split_at_gaps(track, STEP_S))
    return out


def read_sensor_tracks(source: Av2Source, include_ego: bool, dropped: dict[str, int]) -> list[Track]:
    """Cuboid tracks in the city frame (and the ego vehicle's own track where the log lacks it)."""
    ann = _read_columns(source.tracks_path, _ANNOTATION_COLUMNS, feather.read_table)
    pose = _read_columns(source.poses_path, _POSE_COLUMNS, feather.read_table)
    order = np.argsort(pose["timestamp_ns"])
    pose = {k: v[order] for k, v in pose.items()}
    k = np.searchsorted(pose["timestamp_ns"], ann["timestamp_ns"])
    k = np.clip(k, 0, len(order) - 1)
    if not np.all(pose["timestamp_ns"][k] == ann["timestamp_ns"]):
        raise InputError(f"{source.poses_path}: lacks ego poses at some annotation timestamps")
    r_ego = _quat_to_matrix(pose["qw"][k], pose["qx"][k], pose["qy"][k], pose["qz"][k])  # [N, 3, 3]
    t_ego = np.stack([pose["tx_m"][k], pose["ty_m"][k], pose["tz_m"][k]], axis=1)
    p_box = np.stack([ann["tx_m"], ann["ty_m"], np.zeros(len(k))], axis=1)
    xy = (np.einsum("nij,nj->ni", r_ego, p_box) + t_ego)[:, :2]
    r_city = r_ego @ _quat_to_matrix(ann["qw"], ann["qx"], ann["qy"], ann["qz"])
    heading = np.arctan2(r_city[:, 1, 0], r_city[:, 0, 0])
    ids, t_s, types = ann["track_uuid"].astype(str), ann["timestamp_ns"] * 1e-9, ann["category"].astype(str)
    if include_ego and "EGO_VEHICLE" not in set(types):
        ts = np.unique(ann["timestamp_ns"])
        j = np.searchsorted(pose["timestamp_ns"], ts)
        r = _quat_to_matrix(pose["qw"][j], pose["qx"][j], pose["qy"][j], pose["qz"][j])
        ids = np.concatenate([ids, np.full(len(ts), "ego")])
        t_s = np.concatenate([t_s, ts * 1e-9])
        xy = np.concatenate([xy, np.stack([pose["tx_m"][j], pose["ty_m"][j]], axis=1)])
        heading = np.concatenate([heading, np.arctan2(r[:, 1, 0], r[:, 0, 0])])
        types = np.concatenate([types, np.full(len(ts), "EGO_VEHICLE")])
    return _tracks_by_id(ids, t_s, xy, heading, None, types, SENSOR_CATEGORIES, dropped)


def read_scenario_tracks(source: Av2Source, dropped: dict[str, int]) -> list[Track]:
    """A motion-forecasting scenario's tracks (already in the city frame, with velocities)."""
    c = _read_columns(source.tracks_path, _SCENARIO_COLUMNS, pq.read_table)
    t_s = c["timestep"].astype(float) * STEP_S
    xy = np.stack([c["position_x"], c["position_y"]], axis=1).astype(float)
    speed = np.hypot(c["velocity_x"], c["velocity_y"]).astype(float)
    return _tracks_by_id(c["track_id"].astype(str), t_s, xy, c["heading"].astype(float), speed,
                         c["object_type"].astype(str), SCENARIO_TYPES, dropped)


def import_av2(logs_dir: Path, out_dir: Path, cfg: Av2ImportConfig = Av2ImportConfig(), overwrite: bool = False,
               progress: bool = False):
    """Import every log and scenario under logs_dir into one dataset; returns the manifest."""
    check_import_out(out_dir, overwrite)  # before reading anything: a folder that is not ours is never written
    intersections, matches, dropped, sources = [], [], {}, {}
    for src in tqdm(find_sources(logs_dir), desc="av2 logs", unit="log", file=sys.stderr, disable=None if progress else True):
        graph = read_av2_map(src.map_path)
        inters = av2_intersections(src, cfg, graph)
        tracks = read_sensor_tracks(src, cfg.include_ego, dropped) if src.kind == "sensor" else read_scenario_tracks(src, dropped)
        if not inters:
            # A log away from any junction: its vehicles are counted, the log is not an error.
            count(dropped, "no_intersection_in_map", len(tracks))
            continue
        ms, d = match_all(tracks, inters, cfg.match, graph)
        intersections.extend(inters)
        matches.extend(ms)
        for k, v in d.items():
            count(dropped, k, v)
        sources.update({i.intersection_id: str(src.tracks_path.parent) for i in inters})
    return write_import(out_dir, generator="intent import av2", config=cfg, step_length_s=STEP_S, sources=sources,
                        intersections=intersections, matches=matches, dropped=dropped, overwrite=overwrite)
