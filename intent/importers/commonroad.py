"""CommonRoad scenarios -> dataset: the lanelet network (netgen.commonroad_map) and the dynamic obstacles.

Every `*.xml` or `*.xml.xz` under --scenarios is one scenario: its `<intersection>` elements become
intersections (`cr_<benchmark>_<element id>`), its dynamic obstacles tracks at the file's
`timeStepSize`. Obstacles that are not vehicles, and states without an exact position, orientation or
time, are counted by reason in the manifest like the other importers' drops.
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from tqdm import tqdm

from intent.importers.config import CommonRoadImportConfig
from intent.importers.matching import DUPLICATE_TRACK, drop_duplicates, match_all
from intent.importers.tracks import Track, count, speed_from_positions, split_at_gaps, usable_states, vehicle_class_of
from intent.importers.writer import check_import_out, write_import
from netgen.commonroad_map import commonroad_intersections, parse_scenario, read_commonroad_map
from netgen.errors import InputError

# CommonRoad 2020a obstacle types -> our vehicle class; None: tracked but not a vehicle.
OBSTACLE_TYPES: dict[str, str | None] = {
    "car": "car", "taxi": "car", "priorityVehicle": "car", "truck": "truck", "bus": "bus", "motorcycle": "motorcycle",
    **{t: None for t in ("bicycle", "pedestrian", "train", "parkedVehicle", "constructionZone", "roadBoundary",
                         "building", "pillar", "median_strip", "unknown")},
}
INEXACT_STATE = "inexact_state"  # a state given as an interval, or without position, orientation or time


def find_scenarios(scenarios_dir: Path) -> list[Path]:
    """Every CommonRoad scenario file (`*.xml`, `*.xml.xz`) under a folder, sorted; or the one file given."""
    scenarios_dir = Path(scenarios_dir)
    if scenarios_dir.is_file():
        return [scenarios_dir]
    if not scenarios_dir.is_dir():
        raise InputError(f"{scenarios_dir}: no such folder")
    files = sorted([*scenarios_dir.rglob("*.xml"), *scenarios_dir.rglob("*.xml.xz")])
    if not files:
        raise InputError(f"{scenarios_dir}: no CommonRoad scenarios (*.xml, *.xml.xz)")
    return files


def _exact(state: ET.Element, tag: str) -> float | None:
    """A state's `<tag><exact>` value; None where it is missing or an interval."""
    try:
        return float(state.findtext(f"{tag}/exact"))
    except (TypeError, ValueError):
        return None


def _point(state: ET.Element) -> tuple[float, float] | None:
    try:
        return float(state.findtext("position/point/x")), float(state.findtext("position/point/y"))
    except (TypeError, ValueError):
        return None


def read_obstacle_tracks(root: ET.Element, scenario_id: str, step_s: float, dropped: dict[str, int]) -> list[Track]:
    """The dynamic obstacles of a parsed scenario as tracks (initial state, then the trajectory's states)."""
    out = []
    for ob in root.iter("dynamicObstacle"):
        kind = (ob.findtext("type") or "").strip()
        if vehicle_class_of(kind, OBSTACLE_TYPES, dropped) is None:
            continue
        states = [s for s in (ob.find("initialState"), *ob.findall("trajectory/state")) if s is not None]
        rows = [(_exact(s, "time"), _point(s), _exact(s, "orientation"), _exact(s, "velocity")) for s in states]
        if not rows or any(r[0] is None or r[1] is None or r[2] is None for r in rows):
            count(dropped, INEXACT_STATE)
            continue
        rows.sort(key=lambda r: r[0])
        t_s = np.array([r[0] for r in rows]) * step_s
        xy = np.array([r[1] for r in rows], dtype=float)
        heading = np.array([r[2] for r in rows])
        speed = np.array([np.nan if r[3] is None else r[3] for r in rows])
        if not usable_states(t_s, (xy, heading), dropped):
            continue
        if not np.isfinite(speed).all():  # velocity is optional in the format; recover it from the positions
            speed = speed_from_positions(t_s, xy)
        track = Track(f"{scenario_id}:{ob.get('id')}", kind, OBSTACLE_TYPES[kind], t_s, xy, heading, np.abs(speed))
        out.extend(split_at_gaps(track, step_s))
    return out


def import_commonroad(scenarios_dir: Path, out_dir: Path, cfg: CommonRoadImportConfig = CommonRoadImportConfig(),
                      overwrite: bool = False, progress: bool = False):
    """Import every scenario under scenarios_dir into one dataset; returns the manifest."""
    check_import_out(out_dir, overwrite)  # before reading anything: a folder that is not ours is never written
    intersections, matches, dropped, sources = [], [], {}, {}
    step_s = None
    for path in tqdm(find_scenarios(scenarios_dir), desc="commonroad scenarios", unit="scenario", file=sys.stderr,
                     disable=None if progress else True):
        root = parse_scenario(path)
        m = read_commonroad_map(path, root)
        if step_s is not None and abs(m.step_s - step_s) > 1e-9:
            raise InputError(f"{path}: timeStepSize {m.step_s} s, the scenarios before it have {step_s} s; "
                             "import scenarios of one rate together")
        step_s = m.step_s
        inters = commonroad_intersections(m, cfg.build)
        tracks = read_obstacle_tracks(root, m.benchmark_id, m.step_s, dropped)
        if not inters:
            count(dropped, "no_intersection_in_map", len(tracks))
            continue
        ms, d = match_all(tracks, inters, cfg.match, m.graph)
        ms, n_same = drop_duplicates(ms)
        if n_same:
            count(dropped, DUPLICATE_TRACK, n_same)
        intersections.extend(inters)
        matches.extend(ms)
        for k, v in d.items():
            count(dropped, k, v)
        sources.update({i.intersection_id: str(path) for i in inters})
    return write_import(out_dir, generator="intent import commonroad", config=cfg, step_length_s=step_s or 0.1,
                        sources=sources, intersections=intersections, matches=matches, dropped=dropped,
                        overwrite=overwrite)
