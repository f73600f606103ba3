"""`netgen strata`: the library of the junction classes the real junctions lose most on (issue 38 §5).

    networks/strata/catalogue.json   the main library's schema, plus each entry's `measure` of its class
    networks/strata/catalogue.csv
    networks/strata/<id>/            plain XML, net.net.xml, junction.json (netgen.synth_strata)

A library of its own, beside the 145-junction one and the multi-node one, which stay byte-identical
so that every earlier figure stays comparable. The split is by intersection, stratified by layout
(long_dual_crossing, large_signalised, close_exits), exit count and control type.
"""

from __future__ import annotations

import argparse
import json
import os
import re
from dataclasses import asdict, dataclass
from pathlib import Path

from tqdm import tqdm

from netgen.cli_util import DefaultsHelpFormatter
from netgen.config import SEED, Range, check_fields, config_field
from netgen.errors import InputError
from netgen.io import holds_output, output_dir, replaced_folder, writer_lock
from netgen.library import (CATALOGUE_CSV, CATALOGUE_JSON, CATALOGUE_SCHEMA_VERSION, CatalogueEntry, assign_splits,
                            catalogue_csv, describe, is_library, stats_table)
from netgen.options import add_options, long_flag, read_options

GENERATOR = "netgen strata"
_JUNCTION_DIR = re.compile(r"(dualx|signal|slip)_\d+_\d{3}")
_COUNT = Range(0, 10_000, integer=True)  # each junction is a netconvert run or more


@dataclass(frozen=True)
class StrataLibraryConfig:
    """How the strata library is made: junctions per class and the split."""

    out: Path = config_field(Path("networks/strata"), "library folder (catalogue.json and one folder per junction)")
    seed: int = config_field(0, "seed of the drawn junctions and of the split")
    long_dual_crossings: int = config_field(16, "divided-road crossings whose inner roads are 20 to 60 m long")
    large_signalised: int = config_field(16, "traffic-light junctions, straight and left connectors 60 to 90 m long")
    close_exits: int = config_field(16, "junctions with two exits a few metres apart (a slip road, or a fork)")
    train: int = config_field(24, "intersections in the training split")
    val: int = config_field(12, "intersections in the validation split")
    test: int = config_field(12, "intersections in the test (unseen) split")

    def __post_init__(self) -> None:
        counts = ("long_dual_crossings", "large_signalised", "close_exits", "train", "val", "test")
        check_fields(self, {"seed": SEED, **dict.fromkeys(counts, _COUNT)}, long_flag)
        total = self.long_dual_crossings + self.large_signalised + self.close_exits
        if total == 0:
            raise InputError("--long-dual-crossings, --large-signalised and --close-exits are all 0: no junction "
                             "to build")
        if self.train + self.val + self.test != total:
            raise InputError(f"--train + --val + --test must be the {total} junctions built, got "
                             f"{self.train}+{self.val}+{self.test}")

    def jobs(self) -> list[tuple[str, int]]:
        """(layout, index) of every junction, in build order."""
        return [("long_dual_crossing", i) for i in range(self.long_dual_crossings)] + \
               [("large_signalised", i) for i in range(self.large_signalised)] + \
               [("close_exits", i) for i in range(self.close_exits)]


def is_strata_library(folder: Path) -> bool:
    return is_library(folder, GENERATOR)


def class_measure(net_path: Path, spec: dict, inter) -> dict:
    """The numbers that put a junction in its class (rounded to 0.1 m), for the catalogue."""
    from netgen.synth_strata import closest_exits_m, inner_road_lengths_m, turn_deg

    if spec["layout"] == "long_dual_crossing":
        lengths = inner_road_lengths_m(net_path, spec["cluster_nodes"]).values()
        return {"inner_road_m": [round(min(lengths), 1), round(max(lengths), 1)]}
    if spec["layout"] == "large_signalised":
        long = [v.connector_m for v in inter.lanes if turn_deg(v) > -45.0]
        return {"straight_left_connector_m": [round(min(long), 1), round(max(long), 1)]}
    return {"variant": spec["params"]["variant"], "closest_exits_m": round(closest_exits_m(inter), 1)}


def build_strata_library(config: StrataLibraryConfig, progress: bool = True) -> list[CatalogueEntry]:
    """Build every junction, split them, write the catalogue; swapped in only once all is built."""
    from netgen.sumo_net import read_intersection
    from netgen.synth_strata import build_strata_junction

    counts = {"train": config.train, "val": config.val, "test": config.test}
    out = Path(config.out).resolve()  # a link is followed, as replaced_folder follows it
    with output_dir(out.parent), writer_lock(out.parent / f".{out.name}.lock", GENERATOR, out):
        holds_output(out, is_strata_library, f"strata library ({CATALOGUE_JSON} of {GENERATOR})")
        old = [p.name for p in out.iterdir() if _JUNCTION_DIR.fullmatch(p.name)] if out.is_dir() else []
        with replaced_folder(out, [*old, CATALOGUE_JSON, CATALOGUE_CSV]) as stage:
            raw, measures = [], {}
            for layout, i in tqdm(config.jobs(), desc=GENERATOR, unit="junction", disable=not progress):
                folder = build_strata_junction(layout, i, stage, config.seed)
                meta = json.loads((folder / "junction.json").read_text())
                inter = read_intersection(folder / "net.net.xml", meta["junction"], intersection_id=folder.name)
                measures[folder.name] = class_measure(folder / "net.net.xml", meta, inter)
                raw.append({"id": folder.name, "source": "synthetic", "origin": layout,
                            "net": f"{folder.name}/net.net.xml", "junction": meta["junction"], **describe(inter),
                            "command": f"netgen strata --seed {config.seed} --out DIR"})
                os.chmod(folder, 0o755)
            # Stratified by layout, not by source (all are synthetic).
            labels = assign_splits([{**r, "source": r["origin"]} for r in raw], counts, config.seed)
            entries = sorted((CatalogueEntry(split=s, **r) for r, s in zip(raw, labels)), key=lambda e: e.id)
            doc = {"schema_version": CATALOGUE_SCHEMA_VERSION, "generator": GENERATOR,
                   "config": {k: v for k, v in asdict(config).items() if k != "out"},
                   "intersections": [{**asdict(e), "measure": measures[e.id]} for e in entries]}
            (stage / CATALOGUE_JSON).write_text(json.dumps(doc, indent=1) + "\n")
            (stage / CATALOGUE_CSV).write_text(catalogue_csv(entries))
    return entries


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "strata", help="build the library of long divided-road crossings, large signalised junctions and close exits",
        description="Draw, by seed, the junction classes the real junctions lose most on: divided-road crossings "
        "whose inner roads are 20 to 60 m long (two or four nodes), traffic-light junctions with wide arms and "
        "stop lines set back so that every straight and left connector is 60 to 90 m, and junctions with two "
        "exits a few metres apart (a right-turn slip road that leaves the approach before the junction, or an "
        "exit road that forks just after it). Each is built with netconvert and redrawn until it has its "
        "class's property; they are split train/val/test by intersection (stratified by layout) and written "
        "with catalogue.json and catalogue.csv, each entry's junction the cluster of its nodes and its measure "
        "the class's numbers. The new library replaces the old one only once all of it is built. The same seed "
        "gives the same bytes.", formatter_class=DefaultsHelpFormatter)
    add_options(p, StrataLibraryConfig())
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=True, help="progress bars")
    p.set_defaults(func=_cmd_strata)


def _cmd_strata(args: argparse.Namespace) -> int:
    config = read_options(args, StrataLibraryConfig())
    entries = build_strata_library(config, progress=args.progress)
    print(f"wrote {len(entries)} intersections to {Path(config.out) / CATALOGUE_JSON}")
    print(stats_table(entries))
    return 0
