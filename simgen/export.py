"""A simgen dataset's trajectories written as a real source writes them: INTERACTION CSV or CommonRoad XML.

This closes a round trip through the real-data importers (intent.studies.roundtrip): a real map is
converted to SUMO (`netgen import`), driven by `simgen run`, and its recorded traffic written back
beside the original map, in that map's own format, for `intent import interaction|commonroad`.
The recorded columns are written (x_m, y_m, heading_rad, speed_mps: what a sensor saw), one track per
trajectory; `track_ids.json` beside them names the simgen trajectory of every track.
"""

from __future__ import annotations

import argparse
import json
import shutil
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv

from netgen.errors import InputError
from netgen.io import OutputKind, atomic_path, atomic_write_text, check_output_file, check_output_folder
from simgen.dataset import Manifest, Trajectory, read_frames, read_manifest, trajectories

TRACK_IDS_NAME = "track_ids.json"
# Our vehicle classes in the sources' vocabularies (neither has a van); box sizes are nominal, the
# importers do not read them.
# Both sources name their types alike.
SOURCE_TYPES = {"car": "car", "van": "car", "truck": "truck", "bus": "bus", "motorcycle": "motorcycle"}
BOX_M = {"car": (4.5, 1.8), "van": (5.2, 2.0), "truck": (8.0, 2.5), "bus": (12.0, 2.5), "motorcycle": (2.2, 0.8)}


@dataclass(frozen=True)
class Exported:
    """What an export wrote: the map and track paths to hand to the importer, and the track names."""

    maps_dir: Path        # INTERACTION: the maps/ folder; CommonRoad: the folder of the scenario file
    tracks_dir: Path      # INTERACTION: recorded_trackfiles/; CommonRoad: same as maps_dir
    track_ids: dict[str, str]  # the source's track id -> simgen trajectory id


def track_format(map_path: Path) -> str:
    """The track format that goes with a map: "interaction" for Lanelet2, "commonroad" for CommonRoad."""
    from netgen.importer import source_format
    from netgen.lanegraph_net import is_lanelet2

    fmt = source_format(map_path)
    if fmt == "commonroad":
        return "commonroad"
    if fmt == "osm" and is_lanelet2(map_path):
        return "interaction"
    raise InputError(f"{map_path}: tracks go beside a Lanelet2 (.osm) or CommonRoad (.xml, .xml.xz) map only")


def is_export(folder: Path) -> bool:
    """Whether a folder holds an export of ours: the track_ids.json beside its tracks."""
    folder = Path(folder)
    return (folder / TRACK_IDS_NAME).is_file() or any(folder.glob(f"recorded_trackfiles/*/{TRACK_IDS_NAME}"))


def _written_here(path: Path) -> bool:
    """Whether a track or map file is one an export wrote: its folder's track_ids.json (INTERACTION: the
    scenario's tracks folder, whose maps/ file sits two levels up) says so."""
    path = Path(path)
    if path.parent.name == "maps":
        return (path.parent.parent / "recorded_trackfiles" / path.stem / TRACK_IDS_NAME).is_file()
    return (path.parent / TRACK_IDS_NAME).is_file()


EXPORTED_FILE = OutputKind("file of simgen export (track_ids.json beside it)", _written_here)


def check_export_out(data_dir: Path, map_path: Path, out_dir: Path, outputs: list[Path]) -> None:
    """InputError unless out_dir is absent, empty or an export of ours, overlaps neither input, and each
    of `outputs` may be written there: none the map itself, none a file the export did not write."""
    check_output_folder(out_dir, is_export, f"export ({TRACK_IDS_NAME} of simgen export)", [data_dir, map_path])
    for path in outputs:
        check_output_file(path, EXPORTED_FILE, [map_path, data_dir])


def dataset_trajectories(data_dir: Path, split: str = "all", manifest: Manifest | None = None) -> list[Trajectory]:
    """Every trajectory of a dataset's split ("all": every split), sorted by trajectory id;
    `manifest`: the dataset's, when the caller has read it already."""
    manifest = manifest or read_manifest(data_dir)
    ids = sorted(i for i, v in manifest.intersections.items() if split == "all" or v.get("split") == split)
    if not ids:
        raise InputError(f"{data_dir}: no intersection in split {split!r}")
    out = [t for iid in ids for t in trajectories(read_frames(data_dir, iid))]
    return sorted(out, key=lambda t: t.trajectory_id)


def interaction_table(trajs: list[Trajectory], step_s: float) -> tuple[pa.Table, dict[str, str]]:
    """The INTERACTION vehicle_tracks columns of trajectories (track ids 1..N) and the track names."""
    names = {str(k + 1): t.trajectory_id for k, t in enumerate(trajs)}
    n = [len(t.timestamp_s) for t in trajs]
    t_s = np.concatenate([t.timestamp_s for t in trajs])  # [F]
    xy = np.concatenate([t.xy_m for t in trajs])  # [F, 2]
    psi = np.concatenate([t.heading_rad for t in trajs])
    speed = np.concatenate([t.speed_mps for t in trajs])
    kinds = [t.vehicle_class for t in trajs]
    box = np.repeat(np.array([BOX_M[k] for k in kinds]), n, axis=0)  # [F, 2]
    table = pa.table({
        "track_id": np.repeat(np.arange(1, len(trajs) + 1), n),
        "frame_id": np.rint(t_s / step_s).astype(np.int64) + 1,
        "timestamp_ms": np.rint(t_s * 1000.0).astype(np.int64),
        "agent_type": np.repeat(np.array([SOURCE_TYPES[k] for k in kinds], dtype=object), n),
        "x": np.round(xy[:, 0], 3), "y": np.round(xy[:, 1], 3),
        "vx": np.round(speed * np.cos(psi), 3), "vy": np.round(speed * np.sin(psi), 3),
        "psi_rad": np.round(psi, 4), "length": box[:, 0], "width": box[:, 1],
    })
    return table, names


def write_interaction(data_dir: Path, map_path: Path, out_dir: Path, split: str = "all") -> Exported:
    """out_dir/maps/<scenario>.osm (a copy of the map) and out_dir/recorded_trackfiles/<scenario>/
    vehicle_tracks_000.csv, the scenario named after the map file."""
    map_path, out_dir = Path(map_path), Path(out_dir)
    if not map_path.is_file():
        raise InputError(f"{map_path}: no such map file")
    scenario = map_path.name.split(".")[0]
    tracks = out_dir / "recorded_trackfiles" / scenario
    check_export_out(data_dir, map_path, out_dir,
                     [out_dir / "maps" / f"{scenario}.osm", tracks / "vehicle_tracks_000.csv", tracks / TRACK_IDS_NAME])
    manifest = read_manifest(data_dir)
    table, names = interaction_table(dataset_trajectories(data_dir, split, manifest), manifest.step_length_s)
    with atomic_path(out_dir / "maps" / f"{scenario}.osm") as tmp:
        shutil.copyfile(map_path, tmp)
    with atomic_path(tracks / "vehicle_tracks_000.csv") as tmp:
        pacsv.write_csv(table, tmp)
    atomic_write_text(tracks / TRACK_IDS_NAME, json.dumps(names, indent=1) + "\n")
    return Exported(out_dir / "maps", out_dir / "recorded_trackfiles", names)


def write_commonroad(data_dir: Path, scenario_path: Path, out_dir: Path, split: str = "all") -> Exported:
    """out_dir/<benchmark>.xml: the scenario's map with its dynamic obstacles replaced by the trajectories."""
    from netgen.commonroad_map import parse_scenario

    scenario_path, out_dir = Path(scenario_path), Path(out_dir)
    name = scenario_path.name.split(".")[0]
    check_export_out(data_dir, scenario_path, out_dir, [out_dir / f"{name}.xml", out_dir / TRACK_IDS_NAME])
    root = parse_scenario(scenario_path)
    manifest = read_manifest(data_dir)
    step_s = manifest.step_length_s
    for ob in root.findall("dynamicObstacle"):
        root.remove(ob)
    root.set("timeStepSize", f"{step_s:g}")
    used = [int(e.get("id")) for e in root.iter() if (e.get("id") or "").lstrip("-").isdigit()]
    first = max(used, default=0) + 1  # CommonRoad ids are unique over the whole scenario
    names = {}
    for k, t in enumerate(dataset_trajectories(data_dir, split, manifest)):
        oid = str(first + k)
        names[oid] = t.trajectory_id
        root.append(_obstacle(oid, t, step_s))
    ET.indent(root)
    with atomic_path(out_dir / f"{name}.xml") as tmp:
        ET.ElementTree(root).write(tmp, encoding="utf-8", xml_declaration=True)
    atomic_write_text(out_dir / TRACK_IDS_NAME, json.dumps(names, indent=1) + "\n")
    return Exported(out_dir, out_dir, names)


def _obstacle(oid: str, t: Trajectory, step_s: float) -> ET.Element:
    ob = ET.Element("dynamicObstacle", id=oid)
    ET.SubElement(ob, "type").text = SOURCE_TYPES[t.vehicle_class]
    shape = ET.SubElement(ET.SubElement(ob, "shape"), "rectangle")
    length, width = BOX_M[t.vehicle_class]
    ET.SubElement(shape, "length").text = f"{length:g}"
    ET.SubElement(shape, "width").text = f"{width:g}"
    steps = np.rint(t.timestamp_s / step_s).astype(int)
    ob.append(_state("initialState", steps[0], t.xy_m[0], t.heading_rad[0], t.speed_mps[0]))
    traj = ET.SubElement(ob, "trajectory")
    for k in range(1, len(steps)):
        traj.append(_state("state", steps[k], t.xy_m[k], t.heading_rad[k], t.speed_mps[k]))
    return ob


def _state(tag: str, step: int, xy: np.ndarray, heading: float, speed: float) -> ET.Element:
    s = ET.Element(tag)
    pos = ET.SubElement(ET.SubElement(s, "position"), "point")
    ET.SubElement(pos, "x").text = f"{xy[0]:.3f}"
    ET.SubElement(pos, "y").text = f"{xy[1]:.3f}"
    for name, value in (("orientation", f"{heading:.4f}"), ("time", str(int(step))), ("velocity", f"{speed:.3f}")):
        ET.SubElement(ET.SubElement(s, name), "exact").text = value
    return s


def read_track_ids(folder: Path) -> dict[str, str]:
    """The track names an export wrote into `folder`."""
    path = Path(folder) / TRACK_IDS_NAME
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise InputError(f"{path}: unreadable track names ({exc})") from None


def register(subparsers) -> None:
    """Add `export` to the simgen command line."""
    p = subparsers.add_parser(
        "export", help="write a dataset's trajectories as INTERACTION CSV or CommonRoad XML beside a map",
        description="Write every trajectory of --data (recorded positions, headings and speeds, one track each) in "
        "a real source's format: with a Lanelet2 .osm --map, OUT/maps/<map>.osm and OUT/recorded_trackfiles/<map>/"
        "vehicle_tracks_000.csv (INTERACTION); with a CommonRoad .xml/.xml.xz --map, OUT/<map>.xml, that scenario "
        "with its dynamic obstacles replaced. track_ids.json names the trajectory of every track. The map must be "
        "the one the dataset was simulated on (netgen import of it): coordinates are written as they are.")
    p.add_argument("--data", type=Path, required=True, help="dataset folder")
    p.add_argument("--map", type=Path, required=True, help="the Lanelet2 (.osm) or CommonRoad map file")
    p.add_argument("--out", type=Path, required=True,
                   help="output folder: absent, empty or an earlier export (track_ids.json); never the map's own")
    p.add_argument("--split", default="all", help="train, val, test or all (default)")
    p.set_defaults(func=_cmd_export)


def _cmd_export(args: argparse.Namespace) -> int:
    kind = track_format(args.map)
    write = write_interaction if kind == "interaction" else write_commonroad
    done = write(args.data, args.map, args.out, args.split)
    print(f"wrote {len(done.track_ids)} tracks ({kind}) to {done.tracks_dir}")
    return 0
