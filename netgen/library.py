"""The shipped intersection library: `netgen library` (rebuild it all) and `netgen stats` (what is in it).

    networks/catalogue.json   {"schema_version", "generator", "config", "intersections": [entry, ...]}
    networks/catalogue.csv    the same entries as a table
    networks/synth/<id>/      plain-XML sources, net.net.xml, junction.json (netgen synth)
    networks/real/<id>/       net.net.xml: a junction-centred cut of a real city network (netgen cut)

Real junctions come from the city networks shipped in the eclipse-sumo wheel, picked by a seeded
RNG among the ones that pass fixed filters; the train/val/test split is a seeded, stratified
assignment by intersection (source, exit count and control type are spread over all splits).
`netgen library --preset large` builds a larger library of its own instead (`netgen.library_large`); both
command lines are in `netgen.library_cli`.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import os
import re
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np

from netgen.config import config_field
from netgen.errors import InputError
from netgen.importer import CutConfig, cut_network
from netgen.intersection import Intersection
from netgen.io import holds_output, output_dir, replaced_folder, writer_lock
from netgen.safe_read import load_json
from netgen.sumo_xml import iter_net_elements

CATALOGUE_SCHEMA_VERSION = 1
CATALOGUE_JSON = "catalogue.json"
CATALOGUE_CSV = "catalogue.csv"
GENERATOR = "netgen library"
SPLITS = ("train", "val", "test")
ARM_GAP_DEG = 20.0  # exit/entrance directions closer than this belong to the same arm (road)


@dataclass(frozen=True)
class CitySource:
    """A real city network shipped in the eclipse-sumo wheel, relative to SUMO_HOME."""

    name: str
    path: str
    description: str


CITIES = (
    CitySource("berlin_adlershof", "tools/game/DRT/osm.net.xml", "Berlin-Adlershof (OSM)"),
    CitySource("koenigs_wusterhausen", "tools/game/A10KW/osm.net.xml", "Koenigs Wusterhausen, A10 (OSM)"),
    CitySource("braunschweig", "tools/game/bs3d/bs.net.xml", "Braunschweig centre"),
    CitySource("ingolstadt", "tools/game/fkk_in/ingolstadt.net.xml.gz", "Ingolstadt"),
    CitySource("braunschweig_fokr", "tools/game/fokr_bs_demo/fokr_bs.net.xml.gz", "Braunschweig research junction"),
)


@dataclass(frozen=True)
class LibraryConfig:
    """How the shipped library is made; the defaults give the paper's 145 = 77 + 34 + 34 split."""

    out: Path = config_field(Path("networks"), "library folder (catalogue.json, synth/, real/)")
    seed: int = config_field(0, "seed of the synthetic junctions, the real picks and the split")
    synthetic_count: int = config_field(95, "synthetic junctions (netgen synth)")
    real_count: int = config_field(50, "real junctions cut from the wheel's city networks")
    # 200 m gives >= 150 m approaches wherever the city has them.
    radius_m: float = config_field(200.0, "radius of each real cut in metres")
    train: int = config_field(77, "intersections in the training split")
    val: int = config_field(34, "intersections in the validation split")
    test: int = config_field(34, "intersections in the test (unseen) split")
    # Two-exit real junctions are mostly one side of a dual carriageway.
    min_real_exits: int = config_field(3, "real junctions need at least this many exits")
    # No tiny clusters of one wide crossing.
    min_spacing_m: float = config_field(30.0, "real junctions need this distance to the nearest other intersection")
    min_approach_m: float = config_field(40.0, "real junctions need this much road behind every entrance lane "
                                         "before the city network ends")
    cities: tuple[str, ...] = config_field(tuple(c.name for c in CITIES),
                                           "comma-separated city networks to cut real junctions from")
    # Junctions touching these OSM road types are driveways, car parks and farm tracks, not intersections.
    excluded_road_types: tuple[str, ...] = config_field(("highway.service", "highway.track"),
                                                        "comma-separated road types that disqualify a real junction")


@dataclass(frozen=True)
class CatalogueEntry:
    """One library intersection; `net` is relative to the catalogue's folder."""

    id: str
    source: str  # "synthetic" | "real"
    origin: str  # the city, or "netgen synth"
    net: str
    junction: str
    exits: int
    virtual_lanes: int
    entrances: int
    arms: int
    control: str
    split: str
    command: str  # the netgen command that rebuilds this entry alone


def sumo_home() -> Path:
    import sumo  # the eclipse-sumo wheel

    return Path(sumo.SUMO_HOME)


def count_arms(intersection: Intersection, gap_deg: float = ARM_GAP_DEG) -> int:
    """Roads meeting at the junction: outward directions of exits and (reversed) entrances, clustered by angle."""
    out = [g.heading_rad for g in intersection.goals] + [e.heading_rad + np.pi for e in intersection.entrances]
    if not out:
        return 0
    angles = np.sort(np.degrees(np.asarray(out)) % 360.0)
    gaps = np.diff(np.concatenate([angles, angles[:1] + 360.0]))
    return max(1, int(np.sum(gaps > gap_deg)))


def describe(intersection: Intersection) -> dict:
    """The catalogue's summary numbers of one intersection."""
    return {"exits": len(intersection.goals), "virtual_lanes": len(intersection.lanes),
            "entrances": len(intersection.entrances), "arms": count_arms(intersection),
            "control": intersection.control.value}


def real_entry_id(city: str, junction_id: str) -> str:
    """File-name-safe id; long SUMO cluster ids are shortened with a hash so they stay unique."""
    slug = re.sub(r"[^A-Za-z0-9_.-]", "-", junction_id)
    if len(slug) > 24:
        slug = f"{slug[:16]}-{hashlib.sha1(junction_id.encode()).hexdigest()[:6]}"
    return f"{city}_{slug}"


# --- picking real junctions ----------------------------------------------------------------------


def junction_road_types(net_path: Path) -> dict[str, set[str]]:
    """For each junction, the `type`s of the normal edges that start or end there (read from the XML)."""
    types: dict[str, set[str]] = {}
    for elem in iter_net_elements(net_path):
        if elem.tag == "edge" and elem.get("function") is None:
            for node in (elem.get("from"), elem.get("to")):
                types.setdefault(node, set()).add(elem.get("type", ""))
    return types


def real_candidates(net_path: Path, config: LibraryConfig) -> list[Intersection]:
    """The intersections of a city network that pass the library's filters, in id order."""
    from netgen.sumo_net import discover_intersections, read_intersection

    found = [read_intersection(net_path, j) for j in discover_intersections(net_path)]
    if not found:
        return []
    road_types = junction_road_types(net_path)
    centers = np.stack([i.center_xy_m for i in found])  # [N, 2]
    dist = np.linalg.norm(centers[:, None, :] - centers[None, :, :], axis=2)
    np.fill_diagonal(dist, np.inf)
    spacing = dist.min(axis=1)
    keep = []
    for inter, gap_m in zip(found, spacing):
        approach_m = min(v.entry_s_m for v in inter.lanes)
        minor = road_types.get(inter.junction_ids[0], set()) & set(config.excluded_road_types)
        if len(inter.goals) >= config.min_real_exits and gap_m >= config.min_spacing_m \
                and approach_m >= config.min_approach_m and not minor:
            keep.append(inter)
    return sorted(keep, key=lambda i: i.junction_ids[0])


def pick_order(candidates: dict[str, list[Intersection]], seed: int) -> list[tuple[str, Intersection]]:
    """All candidates in picking order: each city's in seeded random order, taken round-robin over the cities."""
    rng = np.random.default_rng([seed, 1])
    queues = {city: [c[k] for k in rng.permutation(len(c))] for city, c in sorted(candidates.items())}
    order: list[tuple[str, Intersection]] = []
    while any(queues.values()):
        for city in sorted(queues):
            if queues[city]:
                order.append((city, queues[city].pop(0)))
    return order


# --- the split -----------------------------------------------------------------------------------


def assign_splits(entries: list[dict], counts: dict[str, int], seed: int) -> list[str]:
    """Split labels for entries, exact counts per split, stratified by (source, exits, control).

    Entries are ordered by stratum (random order inside one), then each takes the split furthest
    behind its share so far; every stratum is thereby spread over the splits in proportion.
    """
    n = len(entries)
    if sum(counts.values()) != n:
        raise InputError(f"split sizes {counts} add up to {sum(counts.values())}, not the {n} intersections")
    rng = np.random.default_rng([seed, 2])
    tiebreak = rng.permutation(n)
    order = sorted(range(n), key=lambda k: (entries[k]["source"], min(entries[k]["exits"], 6),
                                            entries[k]["control"], tiebreak[k]))
    share = np.array([counts[s] / n for s in SPLITS])
    taken = np.zeros(len(SPLITS), dtype=int)
    limit = np.array([counts[s] for s in SPLITS])
    labels = [""] * n
    for step, k in enumerate(order, start=1):
        deficit = np.where(taken < limit, share * step - taken, -np.inf)
        s = int(np.argmax(deficit))
        taken[s] += 1
        labels[k] = SPLITS[s]
    return labels


# --- building ------------------------------------------------------------------------------------


def _entries_synth(stage: Path, config: LibraryConfig, progress: bool) -> list[dict]:
    from netgen.sumo_net import read_intersection
    from netgen.synth import CENTER_NODE_ID, build_synth_library

    dirs = build_synth_library(config.synthetic_count, config.seed, stage / "synth", progress=progress)
    out = []
    for d in dirs:
        net = d / "net.net.xml"
        inter = read_intersection(net, CENTER_NODE_ID, intersection_id=d.name)
        index = int(d.name.rsplit("_", 1)[-1])
        out.append({"id": d.name, "source": "synthetic", "origin": "netgen synth",
                    "net": net.relative_to(stage).as_posix(), "junction": CENTER_NODE_ID, **describe(inter),
                    "command": f"netgen synth --seed {config.seed} --count {index + 1} --out networks/synth"})
    return out


def _entries_real(stage: Path, config: LibraryConfig, progress: bool) -> list[dict]:
    from tqdm import tqdm

    from netgen.sumo_net import read_intersection

    if config.real_count <= 0:
        return []
    home = sumo_home().resolve()
    candidates = {}
    chosen = [c for c in CITIES if c.name in config.cities]
    for city in tqdm(chosen, desc="netgen library: scan cities", unit="city", disable=not progress):
        net = home / city.path
        if not net.is_file():
            raise InputError(f"{net}: city network missing from the eclipse-sumo wheel")
        candidates[city.name] = real_candidates(net, config)
    by_name = {c.name: c for c in CITIES}
    out = []
    bar = tqdm(total=config.real_count, desc="netgen library: cut real", unit="junction", disable=not progress)
    for city, inter in pick_order(candidates, config.seed):
        if len(out) == config.real_count:
            break
        junction = inter.junction_ids[0]
        ident = real_entry_id(city, junction)
        src = home / by_name[city].path
        try:
            net = cut_network(src, junction, stage / "real" / ident, CutConfig(radius_m=config.radius_m),
                              header={str(home): "$SUMO_HOME"})
        except InputError:
            continue  # e.g. the junction lies off the city's main connected network: take the next pick
        cut = read_intersection(net, junction, intersection_id=ident)
        out.append({"id": ident, "source": "real", "origin": by_name[city].description,
                    "net": net.relative_to(stage).as_posix(), "junction": junction, **describe(cut),
                    "command": f"netgen cut $SUMO_HOME/{by_name[city].path} --junction {junction} "
                               f"--radius-m {config.radius_m:g} --out networks/real/{ident}"})
        bar.update(1)
    bar.close()
    if len(out) < config.real_count:
        raise InputError(f"--real-count {config.real_count}: only {len(out)} real junctions pass the filters")
    return out


def catalogue_csv(entries: list[CatalogueEntry]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    names = [f.name for f in fields(CatalogueEntry)]
    writer.writerow(names)
    for e in entries:
        writer.writerow([getattr(e, n) for n in names])
    return buf.getvalue()


def _config_dict(config: LibraryConfig) -> dict:
    """The config as saved in the catalogue; `out` is left out so the bytes do not depend on where it was built."""
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(config).items() if k != "out"}


def build_library(config: LibraryConfig, progress: bool = True) -> list[CatalogueEntry]:
    """Rebuild the whole library under config.out; it is swapped in only once everything is built."""
    out = Path(config.out)
    total = config.synthetic_count + config.real_count
    counts = {"train": config.train, "val": config.val, "test": config.test}
    if sum(counts.values()) != total:
        raise InputError(f"--train/--val/--test {config.train}+{config.val}+{config.test} != "
                         f"{config.synthetic_count} synthetic + {config.real_count} real")
    unknown = sorted(set(config.cities) - {c.name for c in CITIES})
    if unknown:
        raise InputError(f"--cities: unknown {', '.join(unknown)} (known: {', '.join(c.name for c in CITIES)})")
    holds_output(out, is_library, f"network library ({CATALOGUE_JSON} of {GENERATOR})")
    # Staged beside (not inside) the library, so a reader scanning it never sees a half-built one;
    # what else the folder holds (its README) is carried over.
    # The lock beside it too: two builds at once would swap in each other's junctions.
    beside = out.resolve().parent
    with output_dir(beside), writer_lock(beside / f".{out.resolve().name}.lock", GENERATOR, out), \
            replaced_folder(out, ("synth", "real", CATALOGUE_JSON, CATALOGUE_CSV)) as stage:
        raw = _entries_synth(stage, config, progress) + _entries_real(stage, config, progress)
        labels = assign_splits(raw, counts, config.seed)
        entries = sorted((CatalogueEntry(split=s, **r) for r, s in zip(raw, labels)), key=lambda e: e.id)
        doc = {"schema_version": CATALOGUE_SCHEMA_VERSION, "generator": GENERATOR,
               "config": _config_dict(config), "intersections": [asdict(e) for e in entries]}
        (stage / CATALOGUE_JSON).write_text(json.dumps(doc, indent=1) + "\n")
        (stage / CATALOGUE_CSV).write_text(catalogue_csv(entries))
        for d in (stage / "synth", stage / "real"):  # mkdtemp folders are private; the library is for everyone
            for sub in [d, *d.iterdir()] if d.is_dir() else []:
                os.chmod(sub, 0o755)
    return entries


def is_library(folder: Path, generator: str = GENERATOR) -> bool:
    """Whether folder holds a catalogue written by `generator` (a hand-made catalogue is not replaced)."""
    try:
        data = load_json(Path(folder) / CATALOGUE_JSON, what="a catalogue")
    except (OSError, InputError):
        return False
    return isinstance(data, dict) and data.get("generator") == generator


# --- reading and stats ---------------------------------------------------------------------------


def read_catalogue(path: Path) -> list[CatalogueEntry]:
    """The entries of a catalogue.json (or of the catalogue.json inside a folder)."""
    path = Path(path)
    if path.is_dir():
        path = path / CATALOGUE_JSON
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    data = load_json(path, what="a catalogue")  # bounded, UTF-8, nesting checked
    items = data.get("intersections") if isinstance(data, dict) else data
    if not isinstance(items, list):
        raise InputError(f"{path}: expected a list of intersections (or {{\"intersections\": [...]}})")
    names = {f.name for f in fields(CatalogueEntry)}
    entries = []
    for k, item in enumerate(items):
        if not isinstance(item, dict):
            raise InputError(f"{path}: entry {k} is not an object")
        missing = sorted(names - set(item))
        if missing:
            raise InputError(f"{path}: entry {k} ({item.get('id', '?')}) lacks {', '.join(missing)}")
        entries.append(CatalogueEntry(**{n: item[n] for n in names}))
    return entries


def stats_table(entries: list[CatalogueEntry]) -> str:
    """Junction counts by exits, control type and source, per split (plain text)."""
    cols = [*SPLITS, "all"]

    def counts(keep) -> str:
        return "".join(f"{sum(1 for e in entries if keep(e) and c in ('all', e.split)):>7}" for c in cols)

    lines = [f"{'':<24}" + "".join(f"{c:>7}" for c in cols)]
    groups = [("exits", lambda e: e.exits), ("control", lambda e: e.control), ("source", lambda e: e.source)]
    if all(e.source == "synthetic" and e.origin != "netgen synth" for e in entries):
        groups.append(("layout", lambda e: e.origin))  # a multi-node library: roundabouts, split junctions
    for title, key in groups:
        lines.append(title)
        for value in sorted({key(e) for e in entries}):
            lines.append(f"  {value!s:<22}" + counts(lambda e, k=key, v=value: k(e) == v))
    lines.append(f"{'total':<24}" + counts(lambda e: True))
    vl = {c: [e.virtual_lanes for e in entries if c in ("all", e.split)] for c in cols}
    lines.append(f"{'virtual lanes (mean)':<24}" + "".join(f"{(np.mean(v) if v else 0):>7.1f}" for v in vl.values()))
    return "\n".join(lines)
