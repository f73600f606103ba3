"""`intent import interaction|av2|commonroad`: real-world data into the dataset layout (every intent command reads it)."""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path

from intent.importers.config import Av2ImportConfig, CommonRoadImportConfig, InteractionImportConfig, flag
from netgen.cli_util import run_cli
from netgen.options import add_options, read_options, type_metavar


def register(subparsers) -> None:
    """Add `import` with its `interaction`, `av2` and `commonroad` subcommands to an argparse subparsers object."""
    p = subparsers.add_parser("import", help="import real-world tracks and maps (INTERACTION/Lanelet2, Argoverse 2, "
                              "CommonRoad)",
                              description="Import real-world data into the dataset layout of `simgen run` "
                              "(map-model JSON, Parquet frames, manifest with split 'all').")
    sub = p.add_subparsers(title="sources", metavar="SOURCE")
    pi = sub.add_parser("interaction", help="Lanelet2 maps + INTERACTION-format track CSVs",
                        description="maps/<scenario>.osm (Lanelet2) + recorded_trackfiles/<scenario>/vehicle_tracks_NNN.csv.")
    pi.add_argument("--maps", type=Path, required=True, help="folder of <scenario>.osm Lanelet2 maps")
    pi.add_argument("--tracks", type=Path, required=True,
                    help="folder of <scenario>/ track folders (recorded_trackfiles), or one scenario's folder")
    _common(pi)
    _add_config_args(pi, InteractionImportConfig)
    pi.set_defaults(func=_run_interaction)
    pa = sub.add_parser("av2", help="Argoverse 2 sensor logs and motion-forecasting scenarios",
                        description="Every log folder (annotations*.feather, city_SE3_egovehicle.feather, "
                        "map/log_map_archive_*.json) and scenario (scenario_*.parquet + map JSON) under --logs.")
    pa.add_argument("--logs", type=Path, required=True, help="folder holding AV2 log and/or scenario folders")
    _common(pa)
    _add_config_args(pa, Av2ImportConfig)
    pa.set_defaults(func=_run_av2)
    pc = sub.add_parser("commonroad", help="CommonRoad scenarios (lanelet network, intersections, dynamic obstacles)",
                        description="Every *.xml or *.xml.xz CommonRoad scenario under --scenarios: each <intersection> "
                        "element becomes an intersection, each vehicle obstacle a track.")
    pc.add_argument("--scenarios", type=Path, required=True, help="folder of CommonRoad scenario files, or one file")
    _common(pc)
    _add_config_args(pc, CommonRoadImportConfig)
    pc.set_defaults(func=_run_commonroad)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", type=Path, required=True, help="dataset folder to write")
    p.add_argument("--overwrite", action=argparse.BooleanOptionalAction, default=False,
                   help="replace a dataset already in --out")
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=True, help="progress bars on stderr")


def _add_config_args(p: argparse.ArgumentParser, cls) -> None:
    group = p.add_argument_group("configuration (defaults shown; saved in the manifest)")
    add_options(group, cls(), flag=flag, metavar=type_metavar,
                help=lambda leaf: None if leaf.kind is bool else f"default {leaf.default}")


def _report(manifest, out: Path) -> None:
    n_traj = sum(v["trajectories"] for v in manifest.intersections.values())
    dropped = ", ".join(f"{k} {v}" for k, v in sorted(manifest.dropped.items())) or "none"
    print(f"{out}: {len(manifest.intersections)} intersections, {n_traj} trajectories; dropped: {dropped}")


def _run_interaction(args) -> int:
    from intent.importers.interaction import import_interaction

    cfg = read_options(args, InteractionImportConfig())
    _report(import_interaction(args.maps, args.tracks, args.out, cfg, overwrite=args.overwrite,
                                       progress=args.progress), args.out)
    return 0


def _run_av2(args) -> int:
    from intent.importers.av2 import import_av2

    cfg = read_options(args, Av2ImportConfig())
    _report(import_av2(args.logs, args.out, cfg, overwrite=args.overwrite, progress=args.progress), args.out)
    return 0


def _run_commonroad(args) -> int:
    from intent.importers.commonroad import import_commonroad

    cfg = read_options(args, CommonRoadImportConfig())
    _report(import_commonroad(args.scenarios, args.out, cfg, overwrite=args.overwrite, progress=args.progress), args.out)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="intent", description="intent import: real-world data importers")
    register(parser.add_subparsers(title="commands", metavar="COMMAND"))
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Standalone entry (`python -m intent.importers.cli import ...`); `intent` itself calls register()."""
    return run_cli(build_parser(), argv)


if __name__ == "__main__":
    raise SystemExit(main())
