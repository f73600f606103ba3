"""Real road networks into SUMO: `netgen import` (OSM, OpenDRIVE) and `netgen cut` (a junction-centred piece).

Both run the real netconvert with a fixed, vetted set of options and write `DIR/net.net.xml`
atomically: on any failure nothing is left behind (a folder we created is removed again).
Coordinates: `import` projects OSM to UTM and normalises the offset (netconvert's default);
`cut` keeps the source network's frame (`--offset.disable-normalization`), so a cut junction has
the same coordinates as in the city network it came from.
"""

from __future__ import annotations

import argparse
import gzip
import os
import re
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np

from netgen.errors import InputError

NET_NAME = "net.net.xml"
VEHICLE_CLASS = "passenger"
BOUNDARY_VERTICES = 32  # the cut circle as a polygon; 32 sides lie within 0.5 % of the radius
NETCONVERT_TIMEOUT_S = 600

OSM_SUFFIXES = (".osm", ".osm.xml", ".osm.gz", ".osm.xml.gz")
OPENDRIVE_SUFFIXES = (".xodr", ".xodr.gz")


def sumo_tool(name: str) -> str:
    """A binary of the installed eclipse-sumo wheel (`netconvert`, `sumo`), or the one on PATH."""
    found = shutil.which(name)
    if found:
        return found
    import sumo  # the eclipse-sumo wheel; imported lazily so that importing netgen stays cheap

    binary = Path(sumo.SUMO_HOME) / "bin" / name
    if not binary.is_file():
        raise InputError(f"{binary}: {name} not found (install eclipse-sumo)")
    return str(binary)


def netconvert_binary() -> str:
    return sumo_tool("netconvert")


class SumoRejects(InputError):
    """netconvert wrote a network that SUMO itself refuses to load."""


def check_loads_in_sumo(net_path: Path, subject: Path) -> None:
    """Load a network in the real SUMO (no simulation steps); SumoRejects with SUMO's first error if it fails."""
    cmd = [sumo_tool("sumo"), "--net-file", str(net_path), "--end", "0", "--no-step-log", "true",
           "--no-warnings", "true", "--duration-log.disable", "true"]
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=NETCONVERT_TIMEOUT_S)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise SumoRejects(f"{subject}: cannot load the result in SUMO ({exc})") from None
    if done.returncode != 0:
        raise SumoRejects(f"{subject}: the result does not load in SUMO: {_first_error(done.stderr + done.stdout)}")


# --- small XML helpers (no sumolib: that is netgen.sumo_net's job) ---------------------------------


def _open_xml(path: Path):
    return gzip.open(path, "rb") if path.name.endswith(".gz") else open(path, "rb")


def xml_root_tag(path: Path) -> str:
    """The root element's tag of an XML file (`.gz` allowed); InputError if missing or unreadable."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    try:
        with _open_xml(path) as fh:
            for _event, elem in ET.iterparse(fh, events=("start",)):
                return elem.tag
    except (ET.ParseError, OSError, EOFError) as exc:
        raise InputError(f"{path}: not a readable XML file ({exc})") from None
    raise InputError(f"{path}: empty XML file")


def check_sumo_net(path: Path) -> None:
    tag = xml_root_tag(path)
    if tag != "net":
        raise InputError(f"{path}: not a SUMO network (root element <{tag}>, expected <net>)")


def junction_xy_m(net_path: Path, junction_id: str) -> np.ndarray:
    """(2,) position of one junction of a SUMO network, read straight from the XML."""
    check_sumo_net(net_path)
    try:
        with _open_xml(net_path) as fh:
            for _event, elem in ET.iterparse(fh, events=("end",)):
                if elem.tag == "junction" and elem.get("id") == junction_id:
                    if elem.get("type") == "internal":
                        raise InputError(f"{net_path}: {junction_id!r} is an internal junction, not an intersection")
                    return np.array([float(elem.get("x")), float(elem.get("y"))])
                if elem.tag in ("edge", "junction", "connection"):
                    elem.clear()  # keep memory flat on city-sized networks
    except (ET.ParseError, OSError, EOFError) as exc:
        raise InputError(f"{net_path}: malformed SUMO network ({exc})") from None
    except (TypeError, ValueError):
        raise InputError(f"{net_path}: junction {junction_id!r} has no valid x/y") from None
    raise InputError(f"{net_path}: no junction {junction_id!r}")


def circle_polygon(center_xy_m: np.ndarray, radius_m: float, vertices: int = BOUNDARY_VERTICES) -> np.ndarray:
    """(vertices, 2) regular polygon circumscribing the circle, so every point within radius_m is inside."""
    angles = np.linspace(0.0, 2.0 * np.pi, vertices, endpoint=False)
    r = radius_m / np.cos(np.pi / vertices)
    return center_xy_m[None, :] + r * np.stack([np.cos(angles), np.sin(angles)], axis=1)


# --- running netconvert ----------------------------------------------------------------------------


def _first_error(text: str) -> str:
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    errors = [ln for ln in lines if ln.startswith("Error")]
    line = errors[0] if errors else (lines[-1] if lines else "no message")
    return line.removeprefix("Error:").strip()


def run_netconvert(args: list[str], subject: Path, cwd: Path | None = None) -> str:
    """Run netconvert with `args`; InputError naming `subject` and netconvert's first error on failure."""
    cmd = [netconvert_binary(), *args]
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=NETCONVERT_TIMEOUT_S, cwd=cwd)
    except subprocess.TimeoutExpired:
        raise InputError(f"{subject}: netconvert ran longer than {NETCONVERT_TIMEOUT_S} s") from None
    except OSError as exc:
        raise InputError(f"{subject}: cannot run netconvert ({exc})") from None
    if done.returncode != 0:
        raise InputError(f"{subject}: netconvert failed: {_first_error(done.stderr + done.stdout)}")
    return done.stderr


@contextmanager
def output_dir(out_dir: Path) -> Iterator[Path]:
    """Yield out_dir, created if needed; folders created here are removed again if the block fails."""
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise InputError(f"{out_dir}: exists and is not a folder")
    created = [d for d in [out_dir, *out_dir.parents] if not d.exists()]  # deepest first
    out_dir.mkdir(parents=True, exist_ok=True)
    try:
        yield out_dir
    except BaseException:
        for d in created:
            if d.is_dir() and not any(d.iterdir()):
                d.rmdir()
        raise


_GENERATED_ON = re.compile(r"<!-- generated on [^\n]*? by ")


def stable_header(net_path: Path, replacements: dict[str, str] | None = None) -> None:
    """Drop the build time from netconvert's header comment (and rewrite paths in it), so builds are byte-stable."""
    if net_path.name.endswith(".gz"):
        return
    text = net_path.read_text()
    cut = text.find("<net ")
    head, body = (text[:cut], text[cut:]) if cut >= 0 else ("", text)
    head = _GENERATED_ON.sub("<!-- generated by ", head, count=1)
    for old, new in (replacements or {}).items():
        head = head.replace(old, new)
    net_path.write_text(head + body)


def _netconvert_to(out_path: Path, args: list[str], subject: Path,
                   check: Callable[[Path], None] | None = None, header: dict[str, str] | None = None) -> Path:
    """netconvert into a private temporary folder beside out_path; `check(tmp)` may reject it before the rename."""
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

    join_junctions: bool = True  # OSM maps a wide crossing as a cluster of nodes: make it one junction
    guess_roundabouts: bool = True
    guess_ramps: bool = True
    guess_signals: bool = True  # OSM tags signals on the approach nodes, not on the junction
    vehicles_only: bool = True  # drop footways, cycleways and rail: they hold no driver intentions
    uturns_at_dead_ends_only: bool = True  # real drivers rarely turn round at an intersection
    corner_detail: int = 5


def source_format(path: Path) -> str:
    name = Path(path).name.lower()
    if name.endswith(OSM_SUFFIXES):
        return "osm"
    if name.endswith(OPENDRIVE_SUFFIXES):
        return "opendrive"
    raise InputError(f"{path}: unknown map format (expected {', '.join(OSM_SUFFIXES + OPENDRIVE_SUFFIXES)})")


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
    with _open_xml(net_path) as fh:
        count = 0
        for _event, elem in ET.iterparse(fh, events=("end",)):
            if elem.tag == "junction" and elem.get("type") not in ("internal", "dead_end"):
                count += 1
            if elem.tag in ("edge", "junction", "connection"):
                elem.clear()
    return count


def import_network(source: Path, out_dir: Path, config: ImportConfig = ImportConfig()) -> Path:
    """Convert an OSM or OpenDRIVE file into `out_dir/net.net.xml`; returns its path."""
    source = Path(source)
    fmt = source_format(source)
    tag = xml_root_tag(source)
    expected = "osm" if fmt == "osm" else "OpenDRIVE"
    if tag != expected:
        raise InputError(f"{source}: not an {expected} file (root element <{tag}>)")

    def check(tmp_net: Path) -> None:
        if _count_junctions(tmp_net) == 0:
            raise InputError(f"{source}: no road junction for vehicles in the converted network")
        check_loads_in_sumo(tmp_net, source)

    with output_dir(out_dir) as out:
        return _netconvert_to(out / NET_NAME, import_args(source, fmt, config), source, check)


# --- netgen cut ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class CutConfig:
    radius_m: float = 200.0  # enough for >= 150 m approaches wherever the city has them
    vehicles_only: bool = True
    largest_component: bool = True  # drop fragments the circle separates from the junction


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
    with _open_xml(net_path) as fh:
        for _event, elem in ET.iterparse(fh, events=("end",)):
            if elem.tag == "edge" and elem.get("function") is None:
                edge_ends[elem.get("id")] = (elem.get("from"), elem.get("to"))
            elif elem.tag == "connection":
                a, b = elem.get("from"), elem.get("to")
                if a in edge_ends and b in edge_ends and edge_ends[a][1] == junction_id == edge_ends[b][0]:
                    if elem.get("dir") != "t":
                        reach.setdefault(a, set()).add(b)
            if elem.tag in ("edge", "junction", "connection"):
                elem.clear()
    return any(len(v) >= 2 for v in reach.values())


def cut_network(net_path: Path, junction_id: str, out_dir: Path, config: CutConfig = CutConfig(),
                header: dict[str, str] | None = None) -> Path:
    """The part of a SUMO network within radius_m of one junction, as `out_dir/net.net.xml`.

    `header` rewrites strings in netconvert's header comment (the library hides its absolute SUMO_HOME).
    The result must load in SUMO. Dropping non-vehicle edges can leave a loaded traffic-light program
    with a link index it no longer has (netconvert 1.28, e.g. Ingolstadt's gneJ21); such a cut is
    made again with every edge kept (sidewalks and crossings stay, the signal program is intact).
    """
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


# --- command line --------------------------------------------------------------------------------


def _add_bool(parser: argparse.ArgumentParser, name: str, default: bool, help_text: str) -> None:
    parser.add_argument(f"--{name.replace('_', '-')}", dest=name, default=default,
                        action=argparse.BooleanOptionalAction, help=help_text)


def register(subparsers) -> None:
    imp = subparsers.add_parser(
        "import", help="convert an OSM (.osm, .osm.xml, .gz) or OpenDRIVE (.xodr) map into a SUMO network",
        description="Run netconvert with vetted options (junction joining, roundabout and ramp guessing, "
        "signals) and write DIR/net.net.xml.")
    imp.add_argument("source", type=Path, metavar="FILE", help="the OSM or OpenDRIVE file")
    imp.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder (gets net.net.xml)")
    d = ImportConfig()
    _add_bool(imp, "join_junctions", d.join_junctions, "join OSM node clusters into one junction")
    _add_bool(imp, "guess_roundabouts", d.guess_roundabouts, "detect roundabouts")
    _add_bool(imp, "guess_ramps", d.guess_ramps, "detect motorway on/off ramps")
    _add_bool(imp, "guess_signals", d.guess_signals, "move OSM signals on approach nodes to the junction")
    _add_bool(imp, "vehicles_only", d.vehicles_only, "keep only roads that admit passenger cars")
    _add_bool(imp, "uturns_at_dead_ends_only", d.uturns_at_dead_ends_only, "build u-turns only at dead ends")
    imp.add_argument("--corner-detail", type=int, default=d.corner_detail, help="points per junction corner")
    imp.set_defaults(func=_cmd_import)

    cut = subparsers.add_parser(
        "cut", help="cut a junction-centred sub-network out of a SUMO network",
        description="Keep the edges reaching within --radius-m of the junction (whole), in the source's "
        "coordinate frame, and write DIR/net.net.xml.")
    cut.add_argument("net", type=Path, metavar="NET", help="a SUMO network (.net.xml or .net.xml.gz)")
    cut.add_argument("--junction", required=True, metavar="ID", help="the SUMO junction id at the centre")
    c = CutConfig()
    cut.add_argument("--radius-m", type=float, default=c.radius_m, help="keep edges within this distance")
    cut.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder (gets net.net.xml)")
    _add_bool(cut, "vehicles_only", c.vehicles_only, "keep only roads that admit passenger cars")
    _add_bool(cut, "largest_component", c.largest_component, "keep only the largest connected piece")
    cut.set_defaults(func=_cmd_cut)


def _config_from(args: argparse.Namespace, cls):
    return cls(**{k: getattr(args, k) for k in asdict(cls()) if hasattr(args, k)})


def _cmd_import(args: argparse.Namespace) -> int:
    net = import_network(args.source, args.out, _config_from(args, ImportConfig))
    print(f"wrote {net} ({_count_junctions(net)} junctions)")
    return 0


def _cmd_cut(args: argparse.Namespace) -> int:
    net = cut_network(args.net, args.junction, args.out, _config_from(args, CutConfig))
    print(f"wrote {net} ({_count_junctions(net)} junctions around {args.junction})")
    return 0
