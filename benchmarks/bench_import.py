"""Speed of the real-data importers: tracks read per second, end to end (parse, map model, matching, writing).

    python benchmarks/bench_import.py [--realdata ../shared/realdata] [--repeats 1]

Imports the CommonRoad NGSIM scenarios and the Argoverse 2 logs of `--realdata` into temporary
datasets and prints, per source, the wall time, the tracks read (every vehicle track the source
holds, kept or dropped) and the tracks per second. The target for a user's import is 100 tracks/s.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from intent.importers.av2 import import_av2
from intent.importers.commonroad import import_commonroad

ROOT = Path(__file__).resolve().parents[1]


def tracks_read(manifest) -> int:
    return sum(v["trajectories"] for v in manifest.intersections.values()) + sum(manifest.dropped.values())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--realdata", type=Path, default=ROOT.parent / "shared" / "realdata")
    ap.add_argument("--repeats", type=int, default=1, help="runs per source; the best is printed")
    args = ap.parse_args()
    sources = {"commonroad": (import_commonroad, args.realdata / "commonroad-ngsim"),
               "av2": (import_av2, args.realdata / "av2")}
    for name, (run, folder) in sources.items():
        if not folder.is_dir():
            print(f"{name}: {folder} missing, skipped")
            continue
        best = None
        for _ in range(args.repeats):
            with tempfile.TemporaryDirectory() as tmp:
                t0 = time.perf_counter()
                manifest = run(folder, Path(tmp) / "data")
                wall = time.perf_counter() - t0
            best = wall if best is None else min(best, wall)
        n = tracks_read(manifest)
        kept = sum(v["trajectories"] for v in manifest.intersections.values())
        print(f"{name}: {n} tracks read ({kept} kept) in {best:.1f} s: {n / best:.0f} tracks/s")


if __name__ == "__main__":
    main()
