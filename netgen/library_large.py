"""`netgen library --preset large`: a library of its own of at least 1,000 junctions, synthetic and harvested.

    DIR/build.json              config, the excluded libraries' sha256, drops recorded so far; counts once complete
    DIR/catalogue.json          the shipped library's format plus each entry's `layout` and `signature`; written last
    DIR/catalogue.csv
    DIR/real/<city>/            a `netgen harvest` of that city network of the eclipse-sumo wheel
    DIR/synth/synth_<seed>_<i>/ a `netgen synth` junction

The shipped 145-junction library and its test split are the fixed unseen set and stay as they are;
no junction here has the layout signature of one of its test junctions (harvested ones are not those
junctions by place either: `netgen harvest` drops them). Harvested junctions are screened first (the
cities in `CITIES` order, each in id order), then synthetic ones are drawn by index until the library
holds `total`; an exact layout duplicate of a junction already kept is dropped. Every drop is counted
per reason. A killed build resumes: harvests resume, built synthetic junctions and recorded drops are
not redone, and the catalogue, written last, means the build is complete.
"""

from __future__ import annotations

import json
import os
import shutil
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

from netgen.config import AT_LEAST_ONE, COUNT, POSITIVE, SEED, SHARE, Range, check_fields, config_field
from netgen.errors import InputError
from netgen.harvest import HarvestConfig, catalogue_row, check_split_options, excluded_junctions, harvest, layout_of, \
    layout_signature, resume_refusal, split_counts
from netgen.io import atomic_write_text, holds_output, json_written_by, output_dir, writer_lock
from netgen.library import (CATALOGUE_CSV, CATALOGUE_JSON, CATALOGUE_SCHEMA_VERSION, CITIES, GENERATOR as SHIPPED,
                            SPLITS, CatalogueEntry, assign_splits, catalogue_csv, sumo_home)
from netgen.options import long_flag
from netgen.safe_read import load_json

GENERATOR = "netgen library --preset large"
BUILD_JSON = "build.json"
REASONS = ("duplicate_of_library_test", "duplicate", "netconvert_failure")
SHARED = ("out", "seed", "radius_m", "cities")  # flags `netgen library` already has
# The shipped library, wherever the command is run from: it is never written into.
SHIPPED_DIR = Path(__file__).resolve().parents[1] / "networks"


@dataclass(frozen=True)
class LargeLibraryConfig:
    """What `netgen library --preset large` builds; `out` is required and lies outside the shipped library."""

    out: Path
    seed: int = config_field(0, "seed of the synthetic junctions, the harvest order and the split")
    total: int = config_field(1000, "junctions in the library: every harvested one kept, synthetic ones up to this")
    # The shipped library holds junctions 0..94 of seed 0; these continue that stream, never repeat it.
    synthetic_first: int = config_field(95, "index of the first synthetic junction drawn (netgen synth --seed SEED)")
    cities: tuple[str, ...] = config_field(tuple(c.name for c in CITIES), "city networks to harvest")
    radius_m: float = config_field(200.0, "radius of each harvested cut in metres")
    min_exits: int = config_field(2, "a harvested junction needs at least this many exit roads (netgen harvest)")
    exclude_library: tuple[str, ...] = config_field(
        ("networks",), "comma-separated library folders whose --exclude-splits layouts no junction here may have")
    exclude_splits: tuple[str, ...] = config_field(("test",), "comma-separated splits of --exclude-library to exclude")
    val_share: float = config_field(0.15, "share of the junctions in the validation split")
    test_share: float = config_field(0.15, "share of the junctions in the test split")

    def __post_init__(self) -> None:
        check_fields(self, {"seed": SEED, "total": AT_LEAST_ONE, "synthetic_first": COUNT, "radius_m": POSITIVE,
                            "min_exits": Range(2, integer=True), "val_share": SHARE, "test_share": SHARE}, long_flag)
        check_split_options(self)
        unknown = sorted(set(self.cities) - {c.name for c in CITIES})
        if unknown:
            raise InputError(f"--cities: unknown {', '.join(unknown)} (known: {', '.join(c.name for c in CITIES)})")


@dataclass
class Screen:
    """Keeps a junction unless its layout is an excluded one or one already kept; counts each drop."""

    excluded: frozenset[str]
    taken: set[str] = field(default_factory=set)
    dropped: dict[str, int] = field(default_factory=lambda: dict.fromkeys(REASONS, 0))

    def reason(self, signature: str) -> str | None:
        """The drop reason of a junction of this signature (counted), or None: kept, and its layout taken."""
        why = ("duplicate_of_library_test" if signature in self.excluded
               else "duplicate" if signature in self.taken else None)
        if why is None:
            self.taken.add(signature)
        else:
            self.dropped[why] += 1
        return why


@dataclass(frozen=True)
class LargeReport:
    """The entries written and the counts per source and drop reason (as build.json keeps them)."""

    entries: list[CatalogueEntry]
    counts: dict


def is_large_library(folder: Path) -> bool:
    """Whether folder holds a build.json of this command (finished or not)."""
    return json_written_by(Path(folder) / BUILD_JSON, GENERATOR)


def _config_dict(config: LargeLibraryConfig) -> dict:
    return json.loads(json.dumps({k: v for k, v in asdict(config).items() if k != "out"}))


def _check_out(config: LargeLibraryConfig) -> Path:
    out = Path(config.out).resolve()
    for lib in {SHIPPED_DIR, *(Path(p).resolve() for p in config.exclude_library)}:
        if out == lib or out.is_relative_to(lib):
            raise InputError(f"--out {config.out}: --preset large needs a folder of its own, not inside the shipped "
                             f"library {lib}; nothing written")
    return Path(config.out)


def _check_synthetic_range(config: LargeLibraryConfig) -> None:
    """Refuse synthetic draws that repeat those of an excluded library built by `netgen library`."""
    for folder in map(Path, config.exclude_library):
        try:
            doc = load_json(folder / CATALOGUE_JSON, what="a catalogue")
        except (OSError, InputError):
            continue  # excluded_junctions says what is wrong with it
        shipped = doc.get("config") if isinstance(doc, dict) and doc.get("generator") == SHIPPED else None
        if isinstance(shipped, dict) and shipped.get("seed") == config.seed \
                and config.synthetic_first < int(shipped.get("synthetic_count", 0)):
            n = int(shipped["synthetic_count"])
            raise InputError(f"--synthetic-first {config.synthetic_first}: junctions 0..{n - 1} of seed {config.seed} "
                             f"are those of {folder}; start at {n}")


def _harvest_config(config: LargeLibraryConfig, city: str) -> HarvestConfig:
    return HarvestConfig(min_exits=config.min_exits, radius_m=config.radius_m, seed=config.seed,
                         exclude_library=config.exclude_library, exclude_splits=config.exclude_splits,
                         val_share=config.val_share, test_share=config.test_share, name=city)


def _signature(net: Path, junction: str, ident: str):
    from netgen.sumo_net import read_intersection

    inter = read_intersection(net, junction, intersection_id=ident)
    return inter, layout_signature(layout_of(inter))


def _harvested(out: Path, config: LargeLibraryConfig, screen: Screen, progress: bool) -> tuple[list[dict], dict]:
    """Harvest every city (resuming), then screen what each kept against the test layouts and each other."""
    home = sumo_home().resolve()
    by_name = {c.name: c for c in CITIES}
    raw, per_city = [], {}
    before = dict(screen.dropped)
    for city in [c.name for c in CITIES if c.name in config.cities]:
        src = home / by_name[city].path
        if not src.is_file():
            raise InputError(f"{src}: city network missing from the eclipse-sumo wheel")
        folder = out / "real" / city
        report = harvest(src, folder, _harvest_config(config, city), progress=progress)
        shown = f"$SUMO_HOME/{by_name[city].path}"
        kept = 0
        for e in report.entries:
            # The cut, not the city network, is what is simulated: its own layout is the one screened.
            inter, sig = _signature(folder / e.net, e.junction, e.id)
            if screen.reason(sig) is None:
                kept += 1
                net = (folder / e.net).relative_to(out).as_posix()
                command = (f"netgen cut {shown} --junction {e.junction} --radius-m {config.radius_m:g} "
                           f"--out real/{city}/{e.id}")
                raw.append(catalogue_row(e.id, "real", by_name[city].description, net, e.junction, inter, sig, command))
        per_city[city] = {"found": report.found, "harvested": report.kept, "kept": kept,
                          "harvest_dropped": report.dropped}
    dropped = {r: screen.dropped[r] - before[r] for r in REASONS}
    return raw, {"kept": len(raw), "dropped": dropped, "cities": per_city}


def _synthetic(out: Path, config: LargeLibraryConfig, screen: Screen, needed: int, state: dict,
               progress: bool) -> tuple[list[dict], dict]:
    """Draw synthetic junctions from config.synthetic_first on until `needed` are kept; built ones are reused."""
    from tqdm import tqdm

    from netgen.synth import CENTER_NODE_ID, SynthConfig, build_library_junction, junction_name

    folder = out / "synth"
    synth_config = SynthConfig(seed=config.seed, out=folder)
    recorded = state.setdefault("synthetic_dropped", {})
    raw, before, drawn = [], dict(screen.dropped), 0
    # A pipeline that drops more than it keeps has met a config it cannot fill; stop rather than spin.
    limit = config.synthetic_first + 2 * needed + 100
    with output_dir(folder):
        for stale in folder.glob(".synth_*"):
            shutil.rmtree(stale, ignore_errors=True)  # staging left by a killed build
    bar = tqdm(total=needed, desc="netgen library --preset large: synthetic", unit="junction", disable=not progress)
    index = config.synthetic_first
    while len(raw) < needed:
        if index >= limit:
            raise InputError(f"--total {config.total}: only {len(raw)} of {needed} synthetic junctions kept in "
                             f"{drawn} draws ({screen.dropped})")
        name = junction_name(config.seed, index)
        index += 1
        drawn += 1
        target = folder / name
        if name in recorded:
            screen.dropped[recorded[name]] += 1
            shutil.rmtree(target, ignore_errors=True)  # a build killed while removing it
            continue
        if not (target / "net.net.xml").is_file() or not (target / "junction.json").is_file():
            try:
                build_library_junction(index - 1, folder, synth_config)
            except InputError:
                _record_drop(out, state, name, "netconvert_failure")
                screen.dropped["netconvert_failure"] += 1
                continue
        inter, sig = _signature(target / "net.net.xml", CENTER_NODE_ID, name)
        why = screen.reason(sig)
        if why is not None:
            _record_drop(out, state, name, why)  # before the folder goes, so a resume never redraws it
            shutil.rmtree(target, ignore_errors=True)
            continue
        os.chmod(target, 0o755)  # mkdtemp made it private; the library is for everyone
        raw.append(catalogue_row(name, "synthetic", "netgen synth", f"synth/{name}/net.net.xml", CENTER_NODE_ID,
                                 inter, sig, f"netgen synth --seed {config.seed} --count {index} --out synth"))
        bar.update(1)
        bar.set_postfix(dropped=drawn - len(raw))
    bar.close()
    dropped = {r: screen.dropped[r] - before[r] for r in REASONS}
    return raw, {"drawn": drawn, "kept": len(raw), "dropped": dropped,
                 "indices": [config.synthetic_first, index - 1]}


def _record_drop(out: Path, state: dict, name: str, reason: str) -> None:
    state["synthetic_dropped"][name] = reason
    atomic_write_text(out / BUILD_JSON, json.dumps(state, indent=1) + "\n")


def build_large_library(config: LargeLibraryConfig, progress: bool = True) -> LargeReport:
    """Build (or resume) the large library under config.out and write its catalogue last (see module doc);
    InputError while another build writes there (a lock file beside it)."""
    _check_out(config)  # before the lock file: --out inside the shipped library is refused with nothing written
    beside = Path(config.out).resolve().parent
    with output_dir(beside), writer_lock(beside / f".{Path(config.out).resolve().name}.lock", GENERATOR,
                                         Path(config.out)):
        return _build_large_library(config, progress)


def _build_large_library(config: LargeLibraryConfig, progress: bool) -> LargeReport:
    out = _check_out(config)
    _check_synthetic_range(config)
    resumed = holds_output(out, is_large_library, f"large library ({BUILD_JSON} of {GENERATOR})")
    excluded, catalogues = excluded_junctions(HarvestConfig(exclude_library=config.exclude_library,
                                                            exclude_splits=config.exclude_splits))
    state = {"schema_version": CATALOGUE_SCHEMA_VERSION, "generator": GENERATOR, "config": _config_dict(config),
             "excluded": catalogues}
    old = json.loads((out / BUILD_JSON).read_text()) if resumed else {}
    if resumed and (why := resume_refusal(out, old, state, "a large library")):
        raise InputError(f"{why}; nothing written (choose another --out)")
    state.update(state="running", synthetic_dropped=dict(old.get("synthetic_dropped", {})))
    with output_dir(out):
        atomic_write_text(out / BUILD_JSON, json.dumps(state, indent=1) + "\n")
    screen = Screen(frozenset(x.signature for x in excluded))
    real, real_counts = _harvested(out, config, screen, progress)
    synth, synth_counts = _synthetic(out, config, screen, max(0, config.total - len(real)), state, progress)
    raw = sorted(real + synth, key=lambda r: r["id"])
    labels = assign_splits(raw, split_counts(len(raw), config.val_share, config.test_share), config.seed)
    names = [f.name for f in fields(CatalogueEntry) if f.name != "split"]
    entries = [CatalogueEntry(split=s, **{k: r[k] for k in names}) for r, s in zip(raw, labels)]
    docs = [{**asdict(e), "layout": r["layout"], "signature": r["signature"]} for e, r in zip(entries, raw)]
    counts = {"total": len(docs), "splits": {s: labels.count(s) for s in SPLITS}, "real": real_counts,
              "synthetic": synth_counts, "dropped": dict(screen.dropped)}
    state.update(state="complete", counts=counts)
    atomic_write_text(out / BUILD_JSON, json.dumps(state, indent=1) + "\n")
    atomic_write_text(out / CATALOGUE_CSV, catalogue_csv(entries))
    doc = {"schema_version": CATALOGUE_SCHEMA_VERSION, "generator": GENERATOR, "config": state["config"],
           "intersections": docs}
    atomic_write_text(out / CATALOGUE_JSON, json.dumps(doc, indent=1) + "\n")  # last: its presence means complete
    return LargeReport(entries=entries, counts=counts)
