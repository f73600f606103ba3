"""Which intersections a run covers: the network library's catalogue, or every net below a folder.

`networks/catalogue.json` is a JSON list (or `{"intersections": [...]}`) of entries
`{"id": ..., "net": <path relative to the catalogue's folder>, "junction": <SUMO junction id>,
"split": "train" | "val" | "test", ...}`; extra keys are ignored. A folder without a catalogue
contributes every junction that `netgen.sumo_net.discover_intersections` finds in each
`*.net.xml(.gz)` below it (a `<roundabout>` as one), or the cluster a multi-node `netgen synth`
junction.json names, all in split "train". "junction" may be a cluster spec (`netgen.sumo_cluster`).
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass
from pathlib import Path

from netgen.errors import InputError
from netgen.safe_read import load_json
from simgen.dataset import SPLITS

CATALOGUE_NAME = "catalogue.json"
_UNSAFE = re.compile(r"[^A-Za-z0-9_.\-]")


@dataclass(frozen=True)
class IntersectionJob:
    """One intersection to simulate: where its network is, which junction, which split."""

    intersection_id: str
    net_path: Path
    junction_id: str
    split: str


def safe_id(text: str) -> str:
    """A file-name safe id: unsafe characters become '_' (SUMO ids may hold '#', ':' or spaces)."""
    return _UNSAFE.sub("_", text)


def stable_seed(run_seed: int, intersection_id: str) -> int:
    """A per-intersection seed from the run seed and the id (not Python's salted hash)."""
    digest = hashlib.sha256(f"{run_seed}:{intersection_id}".encode()).digest()
    return int.from_bytes(digest[:4], "little") & 0x7FFFFFFF


def read_library(networks_dir: Path) -> list[IntersectionJob]:
    """The intersections of a network library folder, sorted by id; raises InputError on bad input."""
    root = Path(networks_dir)
    if not root.is_dir():
        raise InputError(f"{root}: no such network folder")
    catalogue = root / CATALOGUE_NAME
    jobs = _from_catalogue(catalogue) if catalogue.is_file() else _discover(root)
    if not jobs:
        raise InputError(f"{root}: no intersection found (no catalogue entries, no junction with a choice of exits)")
    ids = [j.intersection_id for j in jobs]
    dupes = sorted({i for i in ids if ids.count(i) > 1})
    if dupes:
        raise InputError(f"{catalogue if catalogue.is_file() else root}: duplicate intersection ids {dupes[:5]}")
    return sorted(jobs, key=lambda j: j.intersection_id)


def _from_catalogue(path: Path) -> list[IntersectionJob]:
    data = load_json(path, what="a catalogue")  # bounded, UTF-8, nesting checked
    entries = data.get("intersections") if isinstance(data, dict) else data
    if not isinstance(entries, list):
        raise InputError(f"{path}: expected a list of intersections (or {{\"intersections\": [...]}})")
    jobs = []
    for k, entry in enumerate(entries):
        if not isinstance(entry, dict):
            raise InputError(f"{path}: entry {k} is not an object")
        missing = [key for key in ("id", "net", "junction", "split") if key not in entry]
        if missing:
            raise InputError(f"{path}: entry {k} ({entry.get('id', '?')}) lacks {', '.join(missing)}")
        split = str(entry["split"])
        if split not in SPLITS:
            raise InputError(f"{path}: entry {entry['id']!r}: split {split!r} is not one of {', '.join(SPLITS)}")
        ident = str(entry["id"])
        if safe_id(ident) != ident:
            raise InputError(f"{path}: entry id {ident!r} is not file-name safe (letters, digits, _ . - only)")
        jobs.append(IntersectionJob(ident, (path.parent / entry["net"]), str(entry["junction"]), split))
    return jobs


def _discover(root: Path) -> list[IntersectionJob]:
    from netgen.synth_cluster import synth_cluster_junction
    from netgen.sumo_net import discover_intersections

    nets = sorted(p for p in root.rglob("*") if p.name.endswith((".net.xml", ".net.xml.gz")))
    if not nets:
        raise InputError(f"{root}: no {CATALOGUE_NAME} and no *.net.xml below it")
    jobs = []
    for net in nets:
        stem = net.name.split(".net.xml")[0]
        drawn = synth_cluster_junction(net)  # a multi-node `netgen synth` junction names its cluster
        if drawn:
            jobs.append(IntersectionJob(safe_id(net.parent.name), net, drawn, "train"))
            continue
        for junction in discover_intersections(net, clusters=True):
            jobs.append(IntersectionJob(safe_id(f"{stem}__{junction}"), net, junction, "train"))
    return jobs


def select(jobs: list[IntersectionJob], max_intersections: int) -> list[IntersectionJob]:
    """The first `max_intersections` (0 = all): one of each split first, then in id order."""
    if max_intersections <= 0 or max_intersections >= len(jobs):
        return jobs
    chosen: list[IntersectionJob] = []
    for split in SPLITS:
        first = next((j for j in jobs if j.split == split), None)
        if first is not None and len(chosen) < max_intersections:
            chosen.append(first)
    for j in jobs:
        if len(chosen) >= max_intersections:
            break
        if j not in chosen:
            chosen.append(j)
    return sorted(chosen, key=lambda j: j.intersection_id)
