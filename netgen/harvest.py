"""`netgen harvest`: every intersection of a city network cut into a single-junction network, near-duplicates removed.

    DIR/harvest.json        config, the source's sha256, the excluded libraries, cut failures, counts per drop reason
    DIR/catalogue.json      the library's catalogue format, one entry per kept junction; written last
    DIR/<id>/net.net.xml    a junction-centred cut (`netgen cut`), in the city's coordinate frame
    DIR/source/             the converted network, where the source is OSM, OpenDRIVE, Lanelet2 or CommonRoad

Every node a car road touches is found (dead ends too); with `clusters`, a roundabout or nodes joined
by car roads shorter than 20 m, with the nodes on a road that runs only between them, are one intersection
(`netgen.sumo_net.discover_intersections`). Each is kept or dropped for one reason, tested in this order:

- `too_small`: fewer than three roads meet there (a bend, a node along a road, a pedestrian crossing)
  or fewer than `min_exits` exit roads;
- `no_through_traffic`: no entrance leads through to two different exits (u-turns aside), so no
  driver has a choice there (where a two-way road splits into two one-way carriageways, say);
- `duplicate_of_library_test`: its layout signature is that of a junction in an excluded library
  split, or it is that junction (the same city network, a shared node or centres within
  `library_match_m`);
- `duplicate`: a junction met earlier in the seeded order, and kept, has the same layout signature;
- `netconvert_failure`: the cut failed (netconvert, the junction's choice lost in the cut, SUMO
  refusing the result); the message is kept in harvest.json.

Junctions are met in a seeded order; `max` stops after that many are kept (the rest: `not_drawn`).
A killed harvest resumes: a junction whose net.net.xml exists is not cut again, a recorded failure
is not retried; a rerun with another config, source or excluded library is refused. Near-duplicates
are told apart by `layout_signature`.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import re
import shutil
import tempfile
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np

from netgen.cli_util import DefaultsHelpFormatter
from netgen.config import COUNT, NON_NEGATIVE, POSITIVE, SEED, SHARE, Range, RangeError, check_fields, \
    config_field
from netgen.errors import InputError
from netgen.importer import CutConfig, cut_network, import_network
from netgen.intersection import Intersection
from netgen.io import atomic_write_text, holds_output, json_written_by, output_dir, writer_lock
from netgen.library import (ARM_GAP_DEG, CATALOGUE_JSON, CATALOGUE_SCHEMA_VERSION, SPLITS, CatalogueEntry,
                            assign_splits, describe, read_catalogue, real_entry_id, stats_table, sumo_home)
from netgen.options import add_options, long_flag, read_options
from netgen.sumo_net import VEHICLE_CLASS
from netgen.sumo_tools import NET_NAME
from netgen.sumo_xml import iter_net_elements, root_element

GENERATOR = "netgen harvest"
HARVEST_JSON = "harvest.json"
SOURCE_DIR = "source"
REASONS = ("too_small", "no_through_traffic", "duplicate_of_library_test", "duplicate", "netconvert_failure")
NOT_DRAWN = "not_drawn"


@dataclass(frozen=True)
class HarvestConfig:
    """What `netgen harvest` keeps of a city network; every field is a flag."""

    # A choice needs two exits; 3 leaves out forks and the sides of dual carriageways.
    min_exits: int = config_field(2, "an intersection needs at least this many exit roads")
    # 200 m gives >= 150 m approaches wherever the city has them (as in the shipped library).
    radius_m: float = config_field(200.0, "radius of each cut in metres (netgen cut --radius-m)")
    max: int = config_field(0, "stop once this many junctions are kept, met in the seeded order (0: all)")
    seed: int = config_field(0, "seed of the order junctions are met in (which of a set of duplicates is kept, "
                             "what --max draws) and of the split")
    clusters: bool = config_field(True, "a roundabout, and nodes joined by car roads shorter than 20 m, are one "
                                  "intersection (netgen.intersection.CLUSTER_JOIN_M)")
    # 15 degrees: a crossing at 84 degrees is one at 90; a skewed T at 60 degrees is not.
    angle_bin_deg: float = config_field(15.0, "layout signature: arm directions are rounded to this many degrees")
    exclude_library: tuple[str, ...] = config_field(
        ("networks",), "comma-separated library folders (with a catalogue.json; the default is the shipped library, "
        "run from the repository) whose --exclude-splits junctions are not harvested again ('' for none)")
    exclude_splits: tuple[str, ...] = config_field(("test",), "comma-separated splits of --exclude-library to exclude")
    # CLUSTER_JOIN_M: closer than this, two junctions would be one intersection.
    library_match_m: float = config_field(20.0, "a junction within this many metres of an excluded one of the same "
                                          "city network is that junction")
    val_share: float = config_field(0.15, "share of the kept junctions in the validation split")
    test_share: float = config_field(0.15, "share of the kept junctions in the test (unseen) split")
    name: str = config_field("", "id prefix of the harvested junctions (default: the source's file name up to its "
                             "first dot)")

    def __post_init__(self) -> None:
        check_fields(self, {"min_exits": Range(2, integer=True), "radius_m": POSITIVE, "max": COUNT, "seed": SEED,
                            "angle_bin_deg": Range(0.0, 180.0, lo_open=True), "library_match_m": NON_NEGATIVE,
                            "val_share": SHARE, "test_share": SHARE}, long_flag)
        check_split_options(self)
        if not re.fullmatch(r"[A-Za-z0-9_.-]*", self.name):
            raise InputError(f"--name {self.name!r}: only letters, digits, '_', '.' and '-' (it names folders)")


def check_split_options(config) -> None:
    """The checks of --val-share, --test-share and --exclude-splits shared with `netgen library --preset large`."""
    if config.val_share + config.test_share > 1.0:
        raise RangeError("--val-share + --test-share", "<= 1", config.val_share + config.test_share)
    unknown = sorted(set(config.exclude_splits) - set(SPLITS))
    if unknown:
        raise InputError(f"--exclude-splits: unknown split {unknown[0]!r} (known: {', '.join(SPLITS)})")


# --- the layout signature ------------------------------------------------------------------------


@dataclass(frozen=True)
class Arm:
    """One road meeting the junction: its outward direction and its car lanes."""

    heading_deg: float  # away from the junction, counter-clockwise from +x
    lanes_in: int
    lanes_out: int


@dataclass(frozen=True)
class Layout:
    """What a junction is, for telling near-duplicates apart; arms counter-clockwise."""

    control: str
    driving_side: str
    arms: tuple[Arm, ...]
    links: tuple[tuple[int, ...], ...]  # (A, A): virtual lanes from arm i's entrance lanes to arm j's exit lanes


def layout_of(intersection: Intersection, gap_deg: float = ARM_GAP_DEG) -> Layout:
    """The arms of an intersection: exits and (reversed) entrances whose directions lie within gap_deg are one road,
    the rule of `netgen.library.count_arms`."""
    items = [(float(np.degrees(g.heading_rad)) % 360.0, "goal", g.goal_id, g.lane_count) for g in intersection.goals]
    items += [(float(np.degrees(e.heading_rad + np.pi)) % 360.0, "entrance", e.entrance_id, len(e.lane_ids))
              for e in intersection.entrances]
    items.sort()
    angles = np.array([it[0] for it in items])
    gaps = np.diff(np.concatenate([angles, angles[:1] + 360.0]))  # gaps[k]: from item k to the next
    cuts = [k for k in range(len(items)) if gaps[k] > gap_deg]
    if not cuts:  # every direction within gap_deg of the next: one road
        groups = [items]
    else:
        start = (cuts[-1] + 1) % len(items)  # an arm starts after each wide gap
        rolled = items[start:] + items[:start]
        bounds = sorted((k - start) % len(items) + 1 for k in cuts)
        groups = [rolled[a:b] for a, b in zip([0, *bounds[:-1]], bounds)]
    arms, arm_of = [], {}
    for group in groups:
        rad = np.radians([it[0] for it in group])
        heading = float(np.degrees(np.arctan2(np.sin(rad).sum(), np.cos(rad).sum())) % 360.0)
        arms.append((heading, sum(it[3] for it in group if it[1] == "entrance"),
                     sum(it[3] for it in group if it[1] == "goal"), group))
    arms.sort(key=lambda a: a[0])
    for k, (_, _, _, group) in enumerate(arms):
        for it in group:
            arm_of[(it[1], it[2])] = k
    links = np.zeros((len(arms), len(arms)), dtype=int)
    for v in intersection.lanes:
        links[arm_of[("entrance", v.entrance_id)], arm_of[("goal", v.goal_id)]] += 1
    return Layout(control=intersection.control.value, driving_side=intersection.driving_side.value,
                  arms=tuple(Arm(h, i, o) for h, i, o, _ in arms),
                  links=tuple(tuple(int(c) for c in row) for row in links))


def layout_signature(layout: Layout, angle_bin_deg: float = 15.0) -> str:
    """A text equal for two layouts that differ only by a rotation and by small changes of arm direction.

    Why each part: the control type decides how drivers approach (stop, queue, yield); the driving side
    makes a left turn cross traffic or not; the arm directions give the turn geometry the model reads in
    each goal's frame; the lanes in and out per arm and the virtual lanes per arm pair say which movements
    exist and from which lanes (a banned left turn, a shared lane). The directions are snapped to a grid of
    angle_bin_deg, turned to fit them best, and written relative to one arm; the smallest text over every
    choice of that arm is taken, as a rotated copy has the same features. A mirror image is not a
    duplicate: it swaps left turns for right turns. Arm lengths, curvature and widths are left out:
    junctions that differ only in them are near-duplicates.
    """
    n = len(layout.arms)
    headings = [a.heading_deg for a in layout.arms]

    def misfit(turn_deg: float) -> float:
        return sum(abs((h - turn_deg + angle_bin_deg / 2) % angle_bin_deg - angle_bin_deg / 2) for h in headings)

    # The best grid offset puts some arm exactly on the grid (the misfit is piecewise linear in it).
    turn = min(sorted({h % angle_bin_deg for h in headings}), key=misfit) if n else 0.0
    snapped = [round((h - turn) / angle_bin_deg) * angle_bin_deg for h in headings]
    best = None
    for k in range(n):
        order = [(k + i) % n for i in range(n)]
        arms = tuple((float((snapped[i] - snapped[k]) % 360.0), layout.arms[i].lanes_in, layout.arms[i].lanes_out)
                     for i in order)
        links = tuple(tuple(layout.links[i][j] for j in order) for i in order)
        best = (arms, links) if best is None else min(best, (arms, links))
    arms, links = best if best is not None else ((), ())
    return (f"{layout.control} {layout.driving_side} | " + " ".join(f"{a:g}:{i}/{o}" for a, i, o in arms)
            + " | " + ";".join(",".join(map(str, row)) for row in links))


def signature_id(signature: str) -> str:
    """A short stable name of a layout signature (12 hex digits of its sha1)."""
    return hashlib.sha1(signature.encode()).hexdigest()[:12]


# --- selection and the split ---------------------------------------------------------------------


def harvest_order(specs: list[str], seed: int) -> list[str]:
    """The order junctions are met in: a seeded permutation of the sorted specs (stable for a seed)."""
    ordered = sorted(specs)
    return [ordered[k] for k in np.random.default_rng([seed, 3]).permutation(len(ordered))]


def split_counts(n: int, val_share: float, test_share: float) -> dict[str, int]:
    """Exact split sizes for n junctions; train takes what rounding leaves."""
    val, test = round(n * val_share), round(n * test_share)
    if val + test > n:
        val = n - test
    return {"train": n - val - test, "val": val, "test": test}


# --- reading the source --------------------------------------------------------------------------


@dataclass(frozen=True)
class Candidate:
    """One intersection of the source: its spec and, unless it is dropped before any cut, its layout signature."""

    spec: str
    reason: str | None  # a drop reason decided before cutting, else None
    signature: str | None = None


@dataclass(frozen=True)
class ExcludedJunction:
    """A junction of an excluded library split: its layout and, where its city network is found, where it lies."""

    signature: str
    source_sha256: str | None
    node_ids: tuple[str, ...]
    center_xy_m: tuple[float, float]


def _admits_cars(lane) -> bool:
    allow, disallow = lane.get("allow"), lane.get("disallow")
    if allow is not None:
        return bool({"all", VEHICLE_CLASS} & set(allow.split()))
    return disallow is None or not {"all", VEHICLE_CLASS} & set(disallow.split())


@dataclass(frozen=True)
class CarRoads:
    """The car roads of a network, read from the raw XML."""

    edges: dict[str, tuple[str, str, float]]  # edge id -> (from node, to node, length_m)
    nodes: dict[str, tuple[int, int]]  # node a car road touches -> (roads meeting, exits reached not turning round)


def car_roads(net_path: Path) -> CarRoads:
    """The normal edges with a lane that admits cars, and for each node they touch its roads and exits."""
    types: dict[str, str] = {}
    edges: dict[str, tuple[str, str, float]] = {}
    car_lanes: set[str] = set()
    links: list[tuple[str, str]] = []
    for elem in iter_net_elements(net_path):
        if elem.tag == "junction":
            types[elem.get("id")] = elem.get("type", "")
        elif elem.tag == "edge" and elem.get("function") is None:
            lanes = elem.findall("lane")
            cars = [lane.get("id") for lane in lanes if _admits_cars(lane)]
            if cars:
                edges[elem.get("id")] = (elem.get("from"), elem.get("to"), float(lanes[0].get("length", "inf")))
                car_lanes.update(cars)
        elif elem.tag == "connection" and elem.get("dir") != "t":
            a, b = elem.get("from"), elem.get("to")
            if f"{a}_{elem.get('fromLane')}" in car_lanes and f"{b}_{elem.get('toLane')}" in car_lanes:
                links.append((a, b))
    neighbours: dict[str, set[str]] = {}
    for frm, to, _ in edges.values():
        neighbours.setdefault(frm, set()).add(to)
        neighbours.setdefault(to, set()).add(frm)
    exits: dict[str, set[str]] = {}
    for a, b in links:
        if a in edges and b in edges and edges[a][1] == edges[b][0]:
            exits.setdefault(edges[a][1], set()).add(b)
    nodes = {node: (len(near - {node}), len(exits.get(node, ()))) for node, near in neighbours.items()
             if types.get(node) not in ("internal", None)}
    return CarRoads(edges, nodes)


def survey(net_path: Path, config: HarvestConfig, excluded: list[ExcludedJunction],
           net_sha256: str) -> list[Candidate]:
    """Every intersection of a SUMO network with the reason it is dropped before any cut (or None), in spec order."""
    from netgen.sumo_net import discover_intersections, read_intersection

    roads = car_roads(net_path)

    def by_roads(node: str) -> str:
        arms, exits = roads.nodes.get(node, (0, 0))
        return "too_small" if arms < 3 or exits < config.min_exits else "no_through_traffic"

    found, covered = [], set()
    for spec in discover_intersections(net_path, clusters=config.clusters):
        try:
            inter = read_intersection(net_path, spec)
        except InputError:  # a piece of a cluster without a choice of its own
            nodes = spec.split(",")
            covered.update(nodes)
            found.append(Candidate(spec, by_roads(spec) if len(nodes) == 1 else "no_through_traffic"))
            continue
        covered.update(inter.junction_ids)
        center = (float(inter.center_xy_m[0]), float(inter.center_xy_m[1]))
        if len(inter.goals) < config.min_exits:
            found.append(Candidate(spec, "too_small"))
            continue
        signature = layout_signature(layout_of(inter), config.angle_bin_deg)
        same = any(signature == x.signature or (x.source_sha256 == net_sha256 and (
            set(x.node_ids) & set(inter.junction_ids)
            or np.hypot(x.center_xy_m[0] - center[0], x.center_xy_m[1] - center[1]) <= config.library_match_m))
            for x in excluded)
        found.append(Candidate(spec, "duplicate_of_library_test" if same else None, signature))
    found += [Candidate(node, by_roads(node)) for node in roads.nodes if node not in covered]
    return sorted(found, key=lambda c: c.spec)


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _cut_source(command: str, library: Path) -> Path | None:
    """The network an entry's `netgen cut SRC ...` command cut, where it can be found."""
    match = re.match(r"netgen cut (\S+)", command)
    if not match:
        return None
    text = match.group(1)
    if text.startswith("$SUMO_HOME/"):
        try:
            text = str(sumo_home() / text[len("$SUMO_HOME/"):])
        except ImportError:
            return None
    path = Path(text) if Path(text).is_absolute() else library / text
    return path if path.is_file() else None


def excluded_junctions(config: HarvestConfig) -> tuple[list[ExcludedJunction], list[dict]]:
    """The junctions of the excluded library splits, and each library catalogue's path and sha256 (for harvest.json)."""
    from netgen.sumo_net import read_intersection

    out, catalogues, shas = [], [], {}
    for folder in map(Path, config.exclude_library):
        catalogue = folder / CATALOGUE_JSON
        if not catalogue.is_file():
            raise InputError(f"--exclude-library {folder}: no {CATALOGUE_JSON} there (give a library folder, "
                             f"or --exclude-library '' to exclude none)")
        catalogues.append({"library": str(folder), "catalogue_sha256": _sha256(catalogue)})
        for entry in read_catalogue(catalogue):
            if entry.split not in config.exclude_splits:
                continue
            inter = read_intersection(folder / entry.net, entry.junction)
            src = _cut_source(entry.command, folder)
            if src is not None and src not in shas:
                shas[src] = _sha256(src)
            out.append(ExcludedJunction(layout_signature(layout_of(inter), config.angle_bin_deg),
                                        shas.get(src), inter.junction_ids,
                                        (float(inter.center_xy_m[0]), float(inter.center_xy_m[1]))))
    return out, catalogues


# --- the harvest ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class HarvestReport:
    """What a harvest found, kept and dropped (per reason), and the catalogue it wrote."""

    found: int
    kept: int
    dropped: dict[str, int]
    not_drawn: int
    catalogue: Path
    entries: list[CatalogueEntry]


def is_harvest(folder: Path) -> bool:
    """Whether folder holds a harvest.json of `netgen harvest`."""
    return json_written_by(Path(folder) / HARVEST_JSON, GENERATOR)


def _config_dict(config: HarvestConfig) -> dict:
    return json.loads(json.dumps(asdict(config)))  # tuples as lists, as they read back


def resume_refusal(out: Path, old: dict, new: dict, what: str = "a harvest") -> str | None:
    """Why a folder holding `what` (state `old`) cannot be resumed with state `new` (None if it can); the source
    is compared only where `new` names one."""
    if "source" in new and old.get("source", {}).get("sha256") != new["source"]["sha256"]:
        return f"{out}: holds {what} of another source ({old.get('source', {}).get('name')})"
    if old.get("config") != new["config"]:
        differ = [long_flag(k) for k in new["config"] if (old.get("config") or {}).get(k) != new["config"][k]]
        return f"{out}: holds {what} with other settings ({', '.join(differ) or 'unknown ones'})"
    if old.get("excluded") != new["excluded"]:
        return f"{out}: holds {what} that excluded other library junctions (--exclude-library changed)"
    return None


def _shown_source(net: Path, out: Path) -> tuple[str, dict[str, str]]:
    """How the catalogue names the cut network, and the header rewrite that keeps machine paths out of the cuts."""
    net, out = net.resolve(), out.resolve()
    if net.is_relative_to(out):
        return net.relative_to(out).as_posix(), {str(out) + os.sep: ""}
    try:
        home = sumo_home().resolve()
    except ImportError:
        return str(net), {}
    if net.is_relative_to(home):
        return f"$SUMO_HOME/{net.relative_to(home).as_posix()}", {str(home): "$SUMO_HOME"}
    return str(net), {}


def _prefix(source: Path, config: HarvestConfig) -> str:
    return config.name or re.sub(r"[^A-Za-z0-9_.-]", "-", source.name.split(".", 1)[0]) or "junction"


def _is_sumo_net(path: Path) -> bool:
    name = path.name.lower()
    if name.endswith((".net.xml", ".net.xml.gz")):
        return True
    return not name.endswith(".xz") and root_element(path)[0] == "net"  # .xz (CommonRoad): root_element cannot open it


def _write_state(out: Path, state: dict) -> None:
    atomic_write_text(out / HARVEST_JSON, json.dumps(state, indent=1) + "\n")


def harvest(source: Path, out_dir: Path, config: HarvestConfig = HarvestConfig(),
            progress: bool = False) -> HarvestReport:
    """Cut every kept intersection of `source` into out_dir/<id>/net.net.xml and write the catalogue (see module doc).

    InputError, with nothing written, where no intersection is left after the filters, or while another
    harvest writes into out_dir (a lock file beside it).
    """
    beside = Path(out_dir).resolve().parent
    with output_dir(beside), writer_lock(beside / f".{Path(out_dir).resolve().name}.lock", GENERATOR, Path(out_dir)):
        return _harvest(source, out_dir, config, progress)


def _harvest(source: Path, out_dir: Path, config: HarvestConfig, progress: bool) -> HarvestReport:
    source, out = Path(source), Path(out_dir)
    if not source.is_file():
        raise InputError(f"{source}: no such file")
    resumed = holds_output(out, is_harvest, f"harvest ({HARVEST_JSON} of {GENERATOR})")
    excluded, catalogues = excluded_junctions(config)
    state = {"schema_version": CATALOGUE_SCHEMA_VERSION, "generator": GENERATOR, "config": _config_dict(config),
             "source": {"name": source.name, "sha256": _sha256(source)}, "excluded": catalogues}
    old = json.loads((out / HARVEST_JSON).read_text()) if resumed else {}
    if resumed and (why := resume_refusal(out, old, state)):
        raise InputError(f"{why}; nothing written (choose another --out)")
    staged = None
    try:
        if _is_sumo_net(source):
            net = source
        elif (out / SOURCE_DIR / NET_NAME).is_file():
            net = out / SOURCE_DIR / NET_NAME  # converted by the run this one resumes
        else:  # converted outside DIR, so that a source with nothing to harvest leaves nothing behind
            staged = Path(tempfile.mkdtemp(prefix="netgen-harvest-"))
            net = import_network(source, staged / SOURCE_DIR)
        net_sha256 = state["source"]["sha256"] if net == source else _sha256(net)
        candidates = survey(net, config, excluded, net_sha256)
        counts = {r: sum(c.reason == r for c in candidates) for r in REASONS}
        pending = {c.spec: c for c in candidates if c.reason is None}
        if not pending:
            summary = ", ".join(f"{counts[r]} {r}" for r in REASONS if counts[r])
            raise InputError(f"{source}: no intersection left after filtering ({len(candidates)} found"
                             + (f": {summary})" if summary else ")"))
        prefix = _prefix(source, config)
        ids = {spec: real_entry_id(prefix, spec) for spec in pending}
        if len(set(ids.values())) < len(ids):
            raise InputError(f"{source}: two junction specs give the same folder name under --name {prefix!r}")
        with output_dir(out):
            if staged is not None:
                shutil.copytree(staged / SOURCE_DIR, out / SOURCE_DIR, dirs_exist_ok=True)
                net = out / SOURCE_DIR / NET_NAME
        state.update(failed=dict(old.get("failed", {})), state="running")
        _write_state(out, state)
    finally:
        if staged is not None:
            shutil.rmtree(staged, ignore_errors=True)

    shown, header = _shown_source(net, out)
    kept, not_drawn = _cut_in_order(net, out, pending, ids, state, counts, config, header, progress)
    if not kept:
        # Nothing of value is left: drop our own files, so that no half harvest stays behind.
        shutil.rmtree(out / SOURCE_DIR, ignore_errors=True)
        (out / HARVEST_JSON).unlink(missing_ok=True)
        if not any(out.iterdir()):
            out.rmdir()
        first = next(iter(state["failed"].values()), "")
        raise InputError(f"{source}: no intersection left: all {counts['netconvert_failure']} cuts failed ({first})")
    entries = _catalogue_entries(kept, ids, out, shown, config)
    state.update(state="complete", counts={"found": len(candidates), "kept": len(kept), "dropped": counts,
                                           NOT_DRAWN: not_drawn})
    _write_state(out, state)
    doc = {"schema_version": CATALOGUE_SCHEMA_VERSION, "generator": GENERATOR, "config": state["config"],
           "source": state["source"], "intersections": entries}
    atomic_write_text(out / CATALOGUE_JSON, json.dumps(doc, indent=1) + "\n")  # last: its presence means complete
    names = {f.name for f in fields(CatalogueEntry)}
    return HarvestReport(found=len(candidates), kept=len(kept), dropped=counts, not_drawn=not_drawn,
                         catalogue=out / CATALOGUE_JSON,
                         entries=[CatalogueEntry(**{k: e[k] for k in names}) for e in entries])


def _cut_in_order(net: Path, out: Path, pending: dict[str, Candidate], ids: dict[str, str], state: dict,
                  counts: dict[str, int], config: HarvestConfig, header: dict[str, str],
                  progress: bool) -> tuple[list[Candidate], int]:
    """Meet the candidates in the seeded order, cutting each whose layout is new; (kept, how many were not drawn).

    Counts duplicates and failures into `counts`; each new failure is recorded in harvest.json at once.
    """
    from tqdm import tqdm

    cut_config = CutConfig(radius_m=config.radius_m)
    kept: list[Candidate] = []
    taken: set[str] = set()
    not_drawn = 0
    bar = tqdm(harvest_order(list(pending), config.seed), desc="netgen harvest", unit="junction",
               disable=not progress)
    for spec in bar:
        cand, folder = pending[spec], out / ids[spec]
        if config.max and len(kept) == config.max:
            not_drawn += 1
            continue
        if cand.signature in taken:
            counts["duplicate"] += 1
            continue
        if not (folder / NET_NAME).is_file():
            if ids[spec] in state["failed"]:
                counts["netconvert_failure"] += 1
                continue
            for stale in folder.glob(".netgen-*") if folder.is_dir() else ():
                shutil.rmtree(stale, ignore_errors=True)  # left by a cut that was killed
            try:
                cut_network(net, spec, folder, cut_config, header=header)
            except InputError as exc:
                counts["netconvert_failure"] += 1
                state["failed"][ids[spec]] = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
                _write_state(out, state)
                if folder.is_dir() and not any(folder.iterdir()):
                    folder.rmdir()
                continue
        kept.append(cand)
        taken.add(cand.signature)
        bar.set_postfix(kept=len(kept))
    bar.close()
    return kept, not_drawn


def catalogue_row(ident: str, source: str, origin: str, net: str, junction: str, inter: Intersection,
                  signature: str, command: str) -> dict:
    """A catalogue entry before its split, with its layout signature (also `netgen library --preset large`'s)."""
    return {"id": ident, "source": source, "origin": origin, "net": net, "junction": junction, **describe(inter),
            "command": command, "layout": signature, "signature": signature_id(signature)}


def _catalogue_entries(kept: list[Candidate], ids: dict[str, str], out: Path, shown: str,
                       config: HarvestConfig) -> list[dict]:
    """Catalogue rows of the kept junctions, read back from their cuts, split by intersection, in id order."""
    from netgen.sumo_net import read_intersection

    raw = []
    for cand in kept:
        ident = ids[cand.spec]
        inter = read_intersection(out / ident / NET_NAME, cand.spec, intersection_id=ident)
        raw.append(catalogue_row(ident, "real", shown, f"{ident}/{NET_NAME}", cand.spec, inter, cand.signature,
                                 f"netgen cut {shown} --junction {cand.spec} --radius-m {config.radius_m:g} "
                                 f"--out {ident}"))
    raw.sort(key=lambda r: r["id"])
    labels = assign_splits(raw, split_counts(len(raw), config.val_share, config.test_share), config.seed)
    names = [f.name for f in fields(CatalogueEntry)]
    return [{**{k: r[k] for k in names if k != "split"}, "split": s, "layout": r["layout"], "signature": r["signature"]}
            for r, s in zip(raw, labels)]


# --- command line --------------------------------------------------------------------------------


def register(subparsers) -> None:
    """Add `harvest` to the netgen command line."""
    p = subparsers.add_parser(
        "harvest", help="cut every intersection of a city network into single-junction networks (duplicates removed)",
        description="Find every intersection of a city network (SUMO, or OSM, OpenDRIVE, Lanelet2 or CommonRoad "
        "through netgen import), drop those too small, without a choice, of a layout already kept or in an excluded "
        "library's test split, cut each kept one with netgen cut into DIR/<id>/net.net.xml and write "
        "DIR/catalogue.json (split by intersection) and DIR/harvest.json (config, source sha256, counts per drop "
        "reason). A killed harvest resumes where it stopped. Example: netgen harvest city.net.xml --out harvested",
        formatter_class=DefaultsHelpFormatter)
    p.add_argument("net", type=Path, metavar="NET", help="the city network (.net.xml[.gz], .osm, .xodr, .xml[.xz])")
    p.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder (a harvest of the same "
                   "network and settings there is resumed)")
    add_options(p, HarvestConfig())
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=True, help="progress bar")
    p.set_defaults(func=_cmd_harvest)


def _cmd_harvest(args: argparse.Namespace) -> int:
    report = harvest(args.net, args.out, read_options(args, HarvestConfig()), progress=args.progress)
    dropped = ", ".join(f"{n} {r}" for r, n in report.dropped.items() if n)
    print(f"wrote {report.kept} junctions to {report.catalogue} (found {report.found}; dropped: {dropped or 'none'}"
          + (f"; not drawn: {report.not_drawn}" if report.not_drawn else "") + ")")
    print(stats_table(report.entries))
    return 0
