"""Real road networks into SUMO: `netgen import` (OSM, OpenDRIVE) and `netgen cut` (a junction-centred piece).

Both run the real netconvert with a fixed, vetted set of options and write `DIR/net.net.xml`
atomically: on any failure nothing is left behind (a folder we created is removed again).
Coordinates: `import` projects OSM to UTM and normalises the offset (netconvert's default);
`cut` keeps the source network's frame (`--offset.disable-normalization`), so a cut junction has
the same coordinates as in the city network it came from.
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from netgen.cli_util import DefaultsHelpFormatter
from netgen.options import add_options, read_options
from netgen.safe_read import refuse_entities
from netgen.config import config_field
from netgen.errors import InputError
from netgen.io import check_output_folder, output_dir, replaced_folder
from netgen.lanegraph_net import LANE_IDS_NAME, convert_commonroad, convert_lanelet2, is_lanelet2
from netgen.sumo_net import VEHICLE_CLASS
# run_netconvert and stable_header are also imported from here (netgen.lanegraph_net).
from netgen.sumo_cluster import is_cluster_spec
from netgen.sumo_tools import NET_NAME, SumoRejects, check_loads_in_sumo, run_netconvert, stable_header
from netgen.sumo_xml import check_sumo_net, iter_net_elements, root_element

BOUNDARY_VERTICES = 32  # the cut circle as a polygon; 32 sides lie within 0.5 % of the radius

OSM_SUFFIXES = (".osm", ".osm.xml", ".osm.gz", ".osm.xml.gz")
OPENDRIVE_SUFFIXES = (".xodr", ".xodr.gz")
COMMONROAD_SUFFIXES = (".xml", ".xml.xz")  # checked after the OSM ones (.osm.xml)


def junction_xy_m(net_path: Path, junction_id: str) -> np.ndarray:
    """(2,) position of one junction of a SUMO network, read straight from the XML."""
    check_sumo_net(net_path)
    for elem in iter_net_elements(net_path):
        if elem.tag == "junction" and elem.get("id") == junction_id:
            if elem.get("type") == "internal":
                raise InputError(f"{net_path}: {junction_id!r} is an internal junction, not an intersection")
            try:
                return np.array([float(elem.get("x")), float(elem.get("y"))])
            except (TypeError, ValueError):
                raise InputError(f"{net_path}: junction {junction_id!r} has no valid x/y") from None
    raise InputError(f"{net_path}: no junction {junction_id!r}")


def circle_polygon(center_xy_m: np.ndarray, radius_m: float, vertices: int = BOUNDARY_VERTICES) -> np.ndarray:
    """(vertices, 2) regular polygon circumscribing the circle, so every point within radius_m is inside."""
    angles = np.linspace(0.0, 2.0 * np.pi, vertices, endpoint=False)
    r = radius_m / np.cos(np.pi / vertices)
    return center_xy_m[None, :] + r * np.stack([np.cos(angles), np.sin(angles)], axis=1)


# --- running netconvert ----------------------------------------------------------------------------


def _netconvert_to(out_path: Path, args: list[str], subject: Path,
                   check: Callable[[Path], None] | None = None, header: dict[str, str] | None = None) -> Path:
    """netconvert into a private temporary folder beside out_path; `check(tmp)` may reject it before the rename."""
    # netconvert expands XML entities (a 1.7 KB "billion laughs" OSM runs for minutes) and reads .gz unbounded.
    refuse_entities(subject)
    # netconvert echoes its options into the header: running in the temporary folder with a relative
    # output name keeps the temporary name out of it (and keeps the real suffix, which picks gzip).
    work = Path(tempfile.mkdtemp(prefix=".netgen-", dir=out_path.parent))
    try:
        run_netconvert([*args, "--output-file", out_path.name], subject, cwd=work)
        produced = work / out_path.name
        if not produced.is_file():
            raise InputError(f"{subject}: netconvert wrote no network")
        if check is not None:
            check(produced)
        stable_header(produced, header)
        os.replace(produced, out_path)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return out_path


# --- netgen import -------------------------------------------------------------------------------


@dataclass(frozen=True)
class ImportConfig:
    """netconvert choices for real maps; the defaults are the vetted ones for junction-level intention."""

    # OSM maps a wide crossing as a cluster of nodes: make it one junction.
    join_junctions: bool = config_field(True, "join OSM node clusters into one junction")
    guess_roundabouts: bool = config_field(True, "detect roundabouts")
    guess_ramps: bool = config_field(True, "detect motorway on/off ramps")
    # OSM tags signals on the approach nodes, not on the junction.
    guess_signals: bool = config_field(True, "move OSM signals on approach nodes to the junction")
    # Footways, cycleways and rail hold no driver intentions.
    vehicles_only: bool = config_field(True, "keep only roads that admit passenger cars")
    # Real drivers rarely turn round at an intersection.
    uturns_at_dead_ends_only: bool = config_field(True, "build u-turns only at dead ends")
    corner_detail: int = config_field(5, "points per rounded junction corner (netconvert --junctions.corner-detail)")


def source_format(path: Path) -> str:
    name = Path(path).name.lower()
    if name.endswith(OSM_SUFFIXES):
        return "osm"
    if name.endswith(OPENDRIVE_SUFFIXES):
        return "opendrive"
    if name.endswith(COMMONROAD_SUFFIXES):
        return "commonroad"
    raise InputError(f"{path}: unknown map format (expected {', '.join(OSM_SUFFIXES + OPENDRIVE_SUFFIXES + COMMONROAD_SUFFIXES)})")


def import_args(source: Path, fmt: str, config: ImportConfig) -> list[str]:
    """The netconvert options for one real map."""
    args = ["--osm-files" if fmt == "osm" else "--opendrive-files", str(Path(source).resolve()),
            "--junctions.corner-detail", str(config.corner_detail),
            "--output.street-names", "true", "--output.original-names", "true",
            "--remove-edges.isolated", "true"]
    if config.vehicles_only:
        args += ["--keep-edges.by-vclass", VEHICLE_CLASS]
    if config.uturns_at_dead_ends_only:
        args += ["--no-turnarounds.except-deadend", "true"]
    if fmt == "osm":
        args += ["--geometry.remove", "true", "--junctions.join", str(config.join_junctions).lower(),
                 "--roundabouts.guess", str(config.guess_roundabouts).lower(),
                 "--ramps.guess", str(config.guess_ramps).lower(),
                 "--tls.guess-signals", str(config.guess_signals).lower(),
                 "--tls.discard-simple", "true", "--tls.join", "true"]
    else:
        # OpenDRIVE junctions are explicit: keep them as drawn, with their connector shapes.
        args += ["--opendrive.internal-shapes", "true"]
    return args


def _count_junctions(net_path: Path) -> int:
    return sum(1 for elem in iter_net_elements(net_path)
               if elem.tag == "junction" and elem.get("type") not in ("internal", "dead_end"))


# What an import writes; a rerun replaces all of them, so that no lane_ids.json of an earlier Lanelet2 map
# stays beside the network of another map.
LANE_GRAPH_PREFIXES = ("lanelet2", "commonroad")
IMPORT_FILES = (NET_NAME, LANE_IDS_NAME,
                *(f"{p}.{k}.xml" for p in LANE_GRAPH_PREFIXES for k in ("nod", "edg", "con")))
# Options every import's netconvert header holds: a road map's (OSM, OpenDRIVE), or a lane graph's plain XML.
IMPORT_MARKS = ("output.street-names", "output.original-names", "remove-edges.isolated")
LANE_GRAPH_MARKS = ("edge-files", "connection-files", "offset.disable-normalization", "no-turnarounds")


def is_import(folder: Path) -> bool:
    """Whether a folder holds an import of ours: netconvert's header of its net.net.xml holds our options."""
    try:
        with open(Path(folder) / NET_NAME, "rb") as f:
            head = f.read(16384)
    except OSError:
        return False
    if b"netconvert" not in head:
        return False

    def has(option: str) -> bool:
        return f"<{option} ".encode() in head

    road_map = (has("osm-files") or has("opendrive-files")) and all(map(has, IMPORT_MARKS))
    lane_graph = any(f'<node-files value="{p}.nod.xml"/>'.encode() in head for p in LANE_GRAPH_PREFIXES) \
        and all(map(has, LANE_GRAPH_MARKS))
    return road_map or lane_graph


def import_network(source: Path, out_dir: Path, config: ImportConfig = ImportConfig()) -> Path:
    """Convert an OSM, OpenDRIVE, Lanelet2 or CommonRoad file into `out_dir/net.net.xml`; returns its path.

    Only an absent or empty folder, or one of an earlier import, is written to (never the source's own);
    the new import is built beside it and swapped in, so a failure leaves the old one as it was.
    """
    source = Path(source)
    fmt = source_format(source)
    check_output_folder(out_dir, is_import, f"import ({NET_NAME} of netgen import)", [source])
    with replaced_folder(out_dir, IMPORT_FILES) as stage:
        _import_into(source, fmt, stage, config)
    return Path(out_dir) / NET_NAME


def _import_into(source: Path, fmt: str, out: Path, config: ImportConfig) -> Path:
    if fmt == "commonroad":  # a lanelet network, rebuilt as plain XML like Lanelet2 (netgen.lanegraph_net)
        return convert_commonroad(source, out)
    if fmt == "osm" and is_lanelet2(source):  # Lanelet2 maps share the .osm suffix but netconvert cannot read them
        return convert_lanelet2(source, out)
    tag, _ = root_element(source)
    expected = "osm" if fmt == "osm" else "OpenDRIVE"
    if tag != expected:
        raise InputError(f"{source}: not an {expected} file (root element <{tag}>)")

    def check(tmp_net: Path) -> None:
        if _count_junctions(tmp_net) == 0:
            raise InputError(f"{source}: no road junction for vehicles in the converted network")
        check_loads_in_sumo(tmp_net, source)

    return _netconvert_to(out / NET_NAME, import_args(source, fmt, config), source, check)


# --- netgen cut ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class CutConfig:
    """How `netgen cut` keeps a junction's surroundings."""

    # 200 m gives >= 150 m approaches wherever the city has them.
    radius_m: float = config_field(200.0, "keep the edges that reach within this distance of the junction, in metres")
    vehicles_only: bool = config_field(True, "keep only roads that admit passenger cars")
    # Drops the fragments the circle separates from the junction.
    largest_component: bool = config_field(True, "keep only the largest connected piece")


CUT_MARKS = ("sumo-net-file", "keep-edges.in-boundary", "offset.disable-normalization")  # options every cut has


def cut_args(net_path: Path, center_xy_m: np.ndarray, config: CutConfig) -> list[str]:
    poly = circle_polygon(center_xy_m, config.radius_m)
    args = ["--sumo-net-file", str(Path(net_path).resolve()),
            # Edges that reach into the circle are kept whole, so approaches may extend beyond it.
            "--keep-edges.in-boundary", ",".join(f"{v:.2f}" for v in poly.ravel()),
            "--offset.disable-normalization", "true",
            "--no-internal-links", "false",
            "--remove-edges.isolated", "true"]
    if config.vehicles_only:
        args += ["--keep-edges.by-vclass", VEHICLE_CLASS]
    if config.largest_component:
        args += ["--keep-edges.components", "1"]
    return args


def _has_choice(net_path: Path, junction_id: str) -> bool:
    """Whether some incoming edge of the junction connects to >= 2 outgoing edges (u-turns aside), any vehicle class.

    A fast check on the raw XML before cutting; the cut itself is then checked with netgen.sumo_net.
    """
    edge_ends: dict[str, tuple[str, str]] = {}
    reach: dict[str, set[str]] = {}
    for elem in iter_net_elements(net_path):
        if elem.tag == "edge" and elem.get("function") is None:
            edge_ends[elem.get("id")] = (elem.get("from"), elem.get("to"))
        elif elem.tag == "connection" and elem.get("dir") != "t":
            a, b = elem.get("from"), elem.get("to")
            if a in edge_ends and b in edge_ends and edge_ends[a][1] == junction_id == edge_ends[b][0]:
                reach.setdefault(a, set()).add(b)
    return any(len(v) >= 2 for v in reach.values())


def is_cut(folder: Path) -> bool:
    """Whether a folder holds a cut of ours: netconvert's header of its net.net.xml holds the cut's options."""
    try:
        with open(Path(folder) / NET_NAME, "rb") as f:
            head = f.read(16384)
    except OSError:
        return False
    return b"netconvert" in head and all(f"<{o} ".encode() in head for o in CUT_MARKS)


def cut_network(net_path: Path, junction_id: str, out_dir: Path, config: CutConfig = CutConfig(),
                header: dict[str, str] | None = None) -> Path:
    """The part of a SUMO network within radius_m of one junction, as `out_dir/net.net.xml`.

    `header` rewrites strings in netconvert's header comment (the library hides its absolute SUMO_HOME).
    The result must load in SUMO. Dropping non-vehicle edges can leave a loaded traffic-light program
    with a link index it no longer has (netconvert 1.28, e.g. Ingolstadt's gneJ21); such a cut is
    made again with every edge kept (sidewalks and crossings stay, the signal program is intact).
    Only an absent or empty folder, or one of an earlier cut, is written to (never the source's own).
    """
    check_output_folder(out_dir, is_cut, f"cut network ({NET_NAME} of netgen cut)", [net_path])
    try:
        return _cut_once(net_path, junction_id, out_dir, config, header)
    except SumoRejects:
        if not config.vehicles_only:
            raise
        return _cut_once(net_path, junction_id, out_dir, replace(config, vehicles_only=False), header)


def _cut_once(net_path: Path, junction_id: str, out_dir: Path, config: CutConfig,
              header: dict[str, str] | None) -> Path:
    net_path = Path(net_path)
    if not config.radius_m > 0:
        raise InputError(f"--radius-m {config.radius_m}: must be positive")
    if is_cluster_spec(junction_id):
        return _cut_cluster(net_path, junction_id, out_dir, config, header)
    center = junction_xy_m(net_path, junction_id)
    if not _has_choice(net_path, junction_id):
        raise InputError(f"{net_path}: junction {junction_id!r}: no entrance reaches two exits (no choice to predict)")

    def check(tmp_net: Path) -> None:
        try:
            junction_xy_m(tmp_net, junction_id)
        except InputError:
            raise InputError(f"{net_path}: junction {junction_id!r} did not survive the cut "
                             f"(radius {config.radius_m:g} m)") from None
        from netgen.sumo_net import discover_intersections  # the reader's own definition of a choice

        if junction_id not in discover_intersections(tmp_net):
            raise InputError(f"{net_path}: junction {junction_id!r} has no choice left after the cut "
                             f"(radius {config.radius_m:g} m)")
        check_loads_in_sumo(tmp_net, net_path)

    with output_dir(out_dir) as out:
        return _netconvert_to(out / NET_NAME, cut_args(net_path, center, config), net_path, check, header)


def _cut_cluster(net_path: Path, spec: str, out_dir: Path, config: CutConfig, header: dict[str, str] | None) -> Path:
    """A cut around a cluster of nodes (`netgen.sumo_cluster`): centred on the cluster, which must
    read as the same intersection with a choice afterwards."""
    from netgen.sumo_net import read_intersection

    center = read_intersection(net_path, spec).center_xy_m

    def check(tmp_net: Path) -> None:
        try:
            read_intersection(tmp_net, spec)
        except InputError as exc:
            raise InputError(f"{net_path}: cluster {spec!r} does not survive the cut (radius {config.radius_m:g} m): "
                             f"{str(exc).split(': ', 1)[-1]}") from None
        check_loads_in_sumo(tmp_net, net_path)

    with output_dir(out_dir) as out:
        return _netconvert_to(out / NET_NAME, cut_args(net_path, center, config), net_path, check, header)


# --- command line --------------------------------------------------------------------------------


def register(subparsers) -> None:
    """Add `import` and `cut` to the netgen command line."""
    imp = subparsers.add_parser(
        "import", help="convert an OSM (.osm, .osm.xml, .gz), Lanelet2 (.osm), OpenDRIVE (.xodr) or CommonRoad "
        "(.xml, .xml.xz) map into a SUMO network",
        description="Run netconvert with vetted options (junction joining, roundabout and ramp guessing, "
        "signals) and write DIR/net.net.xml. OSM is projected to UTM. A Lanelet2 map (.osm with lanelet relations) "
        "or a CommonRoad scenario's lanelet network is rebuilt as plain XML (one edge per road, one connection per "
        "connector lanelet, lane_ids.json naming each SUMO lane's lanelet) first. The result must load in SUMO; on any "
        "failure nothing is written. DIR must be absent, empty or an earlier import (whose files the new one "
        "replaces), never the map's own folder. Example: netgen import city.osm --out networks/city",
        formatter_class=DefaultsHelpFormatter)
    imp.add_argument("source", type=Path, metavar="FILE", help="the OSM, Lanelet2, OpenDRIVE or CommonRoad file")
    imp.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder (gets net.net.xml)")
    add_options(imp, ImportConfig())
    imp.set_defaults(func=_cmd_import)

    cut = subparsers.add_parser(
        "cut", help="cut a junction-centred sub-network out of a SUMO network",
        description="Keep every edge that reaches within --radius-m of the junction (whole, so approaches may "
        "run beyond the circle), in the source's coordinate frame, and write DIR/net.net.xml. The junction "
        "must give some entrance a choice of two exits, before and after the cut; the result must load in "
        "SUMO. Example: netgen cut city.net.xml --junction 1560223254 --out networks/real/j1",
        formatter_class=DefaultsHelpFormatter)
    cut.add_argument("net", type=Path, metavar="NET", help="a SUMO network (.net.xml or .net.xml.gz)")
    cut.add_argument("--junction", required=True, metavar="ID",
                     help="the SUMO junction at the centre: a node id, or a cluster of nodes (A,B,C; "
                     "roundabout:A for the <roundabout> holding A; around:A:R:D for A and the nodes within R m "
                     "joined by roads shorter than D m)")
    cut.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder (gets net.net.xml)")
    add_options(cut, CutConfig())
    cut.set_defaults(func=_cmd_cut)


def _cmd_import(args: argparse.Namespace) -> int:
    net = import_network(args.source, args.out, read_options(args, ImportConfig()))
    print(f"wrote {net} ({_count_junctions(net)} junctions)")
    return 0


def _cmd_cut(args: argparse.Namespace) -> int:
    net = cut_network(args.net, args.junction, args.out, read_options(args, CutConfig()))
    print(f"wrote {net} ({_count_junctions(net)} junctions around {args.junction})")
    return 0
