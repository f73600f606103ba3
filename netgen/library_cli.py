"""`netgen library` and `netgen stats`: the command lines of the shipped library (netgen.library) and of
the large one (netgen.library_large, which builds on netgen.library and netgen.harvest)."""

from __future__ import annotations

import argparse
from dataclasses import fields
from pathlib import Path

from netgen.cli_util import DefaultsHelpFormatter
from netgen.errors import InputError
from netgen.library import CATALOGUE_JSON, LibraryConfig, build_library, read_catalogue, stats_table
from netgen.library_large import SHARED, LargeLibraryConfig, build_large_library
from netgen.options import add_options, field_help, given_options, long_flag, read_options


def _names(text: str) -> tuple[str, ...]:
    return tuple(n.strip() for n in text.split(",") if n.strip())


def register(subparsers) -> None:
    """Add `library` and `stats` to the netgen command line."""
    p = subparsers.add_parser(
        "library", help="rebuild the whole shipped library (synthetic + real junctions, catalogue, split)",
        description="Build the synthetic junctions, cut real junctions out of the city networks shipped with "
        "eclipse-sumo, assign the train/val/test split by intersection and write catalogue.json and "
        "catalogue.csv. The new library replaces the old one only once all of it is built.",
        formatter_class=DefaultsHelpFormatter)
    add_options(p, LibraryConfig(), parsers={"cities": _names, "excluded_road_types": _names})
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=True, help="progress bars")
    _register_large(p)
    p.set_defaults(func=_cmd_library)

    s = subparsers.add_parser("stats", help="table of the library: junctions by exits and control type per split",
                              description="Print junction counts by number of exits, control type and source, "
                              "per split (train, val, test = unseen, all), and the mean number of virtual lanes, "
                              "from a library catalogue.", formatter_class=DefaultsHelpFormatter)
    s.add_argument("catalogue", type=Path, nargs="?", default=Path("networks") / CATALOGUE_JSON,
                   metavar="CATALOGUE", help="catalogue.json or its folder")
    s.set_defaults(func=_cmd_stats)


def _register_large(p) -> None:
    p.add_argument("--preset", choices=("large",), default=None,
                   help="large: a library of its own (>= 1,000 synthetic and harvested junctions, none with the layout "
                   "of a shipped test junction) in --out DIR, which must lie outside networks/; resumable")
    group = p.add_argument_group("--preset large", "Options of the large library only (netgen.library_large); "
                                 "--out, --seed, --radius-m and --cities apply to it too.")
    defaults = LargeLibraryConfig(out=Path("."))
    add_options(group, defaults, section="large", skip=SHARED, overrides=True,
                help=lambda leaf: f"{field_help(leaf)} (default: {_shown(leaf.default)})")


def _shown(value) -> str:
    return ",".join(map(str, value)) if isinstance(value, tuple) else str(value)


def _cmd_library(args: argparse.Namespace) -> int:
    large = given_options(args, LargeLibraryConfig(out=Path(".")), section="large", skip=SHARED)
    if args.preset == "large":
        return _cmd_library_large(args)
    if large:
        raise InputError(f"{long_flag(next(iter(large)))}: an option of --preset large only")
    config = read_options(args, LibraryConfig())
    entries = build_library(config, progress=args.progress)
    print(f"wrote {len(entries)} intersections to {config.out / CATALOGUE_JSON}")
    print(stats_table(entries))
    return 0


def _cmd_stats(args: argparse.Namespace) -> int:
    print(stats_table(read_catalogue(args.catalogue)))
    return 0


def _cmd_library_large(args: argparse.Namespace) -> int:
    given = read_options(args, LibraryConfig())
    ignored = [f.name for f in fields(LibraryConfig)
               if f.name not in SHARED and getattr(given, f.name) != getattr(LibraryConfig(), f.name)]
    if ignored:
        raise InputError(f"{long_flag(ignored[0])}: not an option of --preset large (see netgen library --help)")
    if given.out == LibraryConfig().out:  # also where --out was not typed: the default is the shipped library
        raise InputError("--preset large needs --out DIR, a folder of its own outside networks/; nothing written")
    base = LargeLibraryConfig(out=given.out, seed=given.seed, radius_m=given.radius_m, cities=given.cities)
    config = read_options(args, base, section="large", skip=SHARED)
    report = build_large_library(config, progress=args.progress)
    print(f"wrote {len(report.entries)} intersections to {Path(config.out) / CATALOGUE_JSON}")
    real, synth = report.counts["real"], report.counts["synthetic"]
    dropped = ", ".join(f"{n} {r}" for r, n in report.counts["dropped"].items() if n) or "none"
    print(f"{real['kept']} harvested + {synth['kept']} synthetic (of {synth['drawn']} drawn); dropped: {dropped}")
    print(stats_table(report.entries))
    return 0
