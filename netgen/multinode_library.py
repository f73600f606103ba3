"""`netgen multinode`: the library of intersections of several nodes (roundabouts, split junctions).

    networks/multinode/catalogue.json   the same schema as the main library's; `junction` is a cluster spec
    networks/multinode/catalogue.csv
    networks/multinode/<id>/            plain XML, net.net.xml, junction.json (netgen synth --kind ...)

A library of its own, beside the 145-junction one rather than inside it: that library and its
test split are the fixed set every earlier figure was measured on, and stay byte-identical. Train
on both with `intent train --data A --data B`; score either split on its own. The split is by
intersection and stratified by layout (roundabout, staggered, dual crossing) and exit count.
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
from netgen.options import add_options, long_flag, read_options
from netgen.config import SEED, Range, check_fields, config_field
from netgen.errors import InputError
from netgen.io import holds_output, output_dir, replaced_folder, writer_lock
from netgen.library import (CATALOGUE_CSV, CATALOGUE_JSON, CATALOGUE_SCHEMA_VERSION, CatalogueEntry, assign_splits,
                            catalogue_csv, describe, is_library, stats_table)
from netgen.synth import SynthConfig

GENERATOR = "netgen multinode"
_JUNCTION_DIR = re.compile(r"(roundabout|split)_\d+_\d{3}")


@dataclass(frozen=True)
class MultinodeLibraryConfig:
    """How the multi-node library is made: counts per kind and the split."""

    out: Path = config_field(Path("networks/multinode"), "library folder (catalogue.json and one folder per junction)")
    seed: int = config_field(0, "seed of the drawn junctions and of the split")
    roundabouts: int = config_field(24, "roundabouts (3 to 6 arms, 1 or 2 ring lanes, some with bypasses)")
    splits: int = config_field(24, "split junctions (staggered pairs of nodes, crossings of divided roads)")
    train: int = config_field(24, "intersections in the training split")
    val: int = config_field(12, "intersections in the validation split")
    test: int = config_field(12, "intersections in the test (unseen) split")

    def __post_init__(self) -> None:
        check_fields(self, {"seed": SEED, **dict.fromkeys(("roundabouts", "splits", "train", "val", "test"), _COUNT)},
                     long_flag)
        total = self.roundabouts + self.splits
        if total == 0:
            raise InputError("--roundabouts and --splits are both 0: no junction to build")
        if self.train + self.val + self.test != total:
            raise InputError(f"--train + --val + --test must be the {total} junctions built (--roundabouts "
                             f"{self.roundabouts} + --splits {self.splits}), got {self.train}+{self.val}+{self.test}")


_COUNT = Range(0, 10_000, integer=True)  # each junction is a netconvert run: 10,000 take hours


def is_multinode_library(folder: Path) -> bool:
    return is_library(folder, GENERATOR)


def build_multinode_library(config: MultinodeLibraryConfig, progress: bool = True) -> list[CatalogueEntry]:
    """Build every junction, split them, write the catalogue; swapped in only once all is built."""
    from netgen.sumo_net import read_intersection
    from netgen.synth_cluster import build_cluster_junction

    counts = {"train": config.train, "val": config.val, "test": config.test}
    out = Path(config.out).resolve()  # a link is followed, as replaced_folder follows it
    # Beside the library, as its staging folder is: two builds at once would swap in each other's junctions.
    with output_dir(out.parent), writer_lock(out.parent / f".{out.name}.lock", GENERATOR, out):
        holds_output(out, is_multinode_library, f"multi-node library ({CATALOGUE_JSON} of {GENERATOR})")
        jobs = [("roundabout", i) for i in range(config.roundabouts)] + [("split", i) for i in range(config.splits)]
        synth_config = SynthConfig(seed=config.seed)
        # Every junction folder of the old library is replaced, not only those of the new counts.
        old = [p.name for p in out.iterdir() if _JUNCTION_DIR.fullmatch(p.name)] if out.is_dir() else []
        with replaced_folder(out, [*old, CATALOGUE_JSON, CATALOGUE_CSV]) as stage:
            raw = []
            for kind, i in tqdm(jobs, desc="netgen multinode", unit="junction", disable=not progress):
                folder = build_cluster_junction(kind, i, stage, synth_config)
                meta = json.loads((folder / "junction.json").read_text())
                inter = read_intersection(folder / "net.net.xml", meta["junction"], intersection_id=folder.name)
                raw.append({"id": folder.name, "source": "synthetic", "origin": meta["layout"],
                            "net": f"{folder.name}/net.net.xml", "junction": meta["junction"], **describe(inter),
                            "command": f"netgen synth --kind {kind} --seed {config.seed} --count {i + 1} --out DIR"})
                os.chmod(folder, 0o755)
            # Stratified by layout, not by source (all are synthetic).
            labels = assign_splits([{**r, "source": r["origin"]} for r in raw], counts, config.seed)
            entries = sorted((CatalogueEntry(split=s, **r) for r, s in zip(raw, labels)), key=lambda e: e.id)
            doc = {"schema_version": CATALOGUE_SCHEMA_VERSION, "generator": GENERATOR,
                   "config": {k: v for k, v in asdict(config).items() if k != "out"},
                   "intersections": [asdict(e) for e in entries]}
            (stage / CATALOGUE_JSON).write_text(json.dumps(doc, indent=1) + "\n")
            (stage / CATALOGUE_CSV).write_text(catalogue_csv(entries))
    return entries


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "multinode", help="build the library of roundabouts and split junctions (several SUMO nodes each)",
        description="Draw roundabouts and split junctions (staggered node pairs, crossings of divided roads) by "
        "seed, build each with netconvert, split them train/val/test by intersection (stratified by layout) and "
        "write catalogue.json and catalogue.csv. Each entry's junction is the cluster of its nodes. The new "
        "library replaces the old one only once all of it is built.", formatter_class=DefaultsHelpFormatter)
    add_options(p, MultinodeLibraryConfig())
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=True, help="progress bars")
    p.set_defaults(func=_cmd_multinode)


def _cmd_multinode(args: argparse.Namespace) -> int:
    config = read_options(args, MultinodeLibraryConfig())
    entries = build_multinode_library(config, progress=args.progress)
    print(f"wrote {len(entries)} intersections to {Path(config.out) / CATALOGUE_JSON}")
    print(stats_table(entries))
    return 0
