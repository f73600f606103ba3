"""Speed of the real-data importers: tracks read per second, end to end (parse, map model, matching, writing).

    python benchmarks/bench_import.py [--realdata ../shared/realdata] [--repeats 1] [--interaction-tracks 1000]
                                      [--interaction EXPORT] [--sources commonroad,av2,interaction]

Imports the CommonRoad NGSIM scenarios and the Argoverse 2 logs of `--realdata` into temporary
datasets and prints, per source, the wall time, the tracks read (every vehicle track the source
holds, kept or dropped) and the tracks per second. The target for a user's import is 100 tracks/s.
No INTERACTION-format recording of an intersection is at hand, so that source is made: simgen traffic
on the Karlsruhe Lanelet2 map (7 intersections), written as INTERACTION CSV (intent.studies.roundtrip);
its simulation is not timed. `--interaction` times an export already made (its maps/ and
recorded_trackfiles/) instead. The CPU seconds are printed too: on a loaded machine they move less
than the wall time.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from intent.importers.av2 import import_av2
from intent.importers.commonroad import import_commonroad
from intent.importers.interaction import import_interaction
from intent.studies.roundtrip import RoundTripConfig, drive_map

ROOT = Path(__file__).resolve().parents[1]


def tracks_read(manifest) -> int:
    return sum(v["trajectories"] for v in manifest.intersections.values()) + sum(manifest.dropped.values())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--realdata", type=Path, default=ROOT.parent / "shared" / "realdata")
    ap.add_argument("--repeats", type=int, default=1, help="runs per source; the best is printed")
    ap.add_argument("--interaction-tracks", type=int, default=1000, help="simulated tracks of the INTERACTION source")
    ap.add_argument("--interaction", type=Path, help="an INTERACTION export (maps/, recorded_trackfiles/) to time "
                    "instead of simulating one")
    ap.add_argument("--sources", default="commonroad,av2,interaction", help="comma-separated sources to time")
    args = ap.parse_args()
    wanted = set(args.sources.split(","))
    sources = {"commonroad": (import_commonroad, args.realdata / "commonroad-ngsim"),
               "av2": (import_av2, args.realdata / "av2")}
    sources = {k: v for k, v in sources.items() if k in wanted}
    with tempfile.TemporaryDirectory() as work:
        lanelet2_map = args.realdata / "lanelet2" / "karlsruhe_mapping_example.osm"
        if "interaction" in wanted and args.interaction is not None:
            maps_dir = args.interaction / "maps"
            sources["interaction"] = (lambda tracks, out: import_interaction(maps_dir, tracks, out),
                                      args.interaction / "recorded_trackfiles")
        elif "interaction" in wanted and lanelet2_map.is_file():
            _, _, exported = drive_map(lanelet2_map, Path(work), RoundTripConfig(trajectories=args.interaction_tracks))
            sources["interaction"] = (lambda tracks, out: import_interaction(exported.maps_dir, tracks, out),
                                      exported.tracks_dir)
        measure(sources, args.repeats)


def measure(sources: dict, repeats: int) -> None:
    for name, (run, folder) in sources.items():
        if not folder.is_dir():
            print(f"{name}: {folder} missing, skipped")
            continue
        best = cpu = None
        for _ in range(repeats):
            with tempfile.TemporaryDirectory() as tmp:
                t0, c0 = time.perf_counter(), time.process_time()
                manifest = run(folder, Path(tmp) / "data")
                wall, used = time.perf_counter() - t0, time.process_time() - c0
            best, cpu = (wall, used) if best is None or wall < best else (best, cpu)
        n = tracks_read(manifest)
        kept = sum(v["trajectories"] for v in manifest.intersections.values())
        print(f"{name}: {n} tracks read ({kept} kept) in {best:.1f} s ({cpu:.1f} s CPU): {n / best:.0f} tracks/s")


if __name__ == "__main__":
    main()
