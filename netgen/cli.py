"""`netgen`: make, import, cut, harvest, inspect and catalogue SUMO intersection networks."""

from __future__ import annotations

import argparse
from collections.abc import Sequence

from netgen import check, harvest, importer, library_cli, multinode_library, show, strata_library, synth_cli
from netgen.cli_util import run_cli


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="netgen",
        description="SUMO intersection networks for open-set intention prediction: synthetic junctions by "
        "seed, real networks through netconvert, and the shipped library with its train/val/test split.",
    )
    sub = parser.add_subparsers(title="commands", metavar="COMMAND")
    # Each module owns its subcommands: register(sub) adds them with func=... defaults.
    for module in (synth_cli, importer, harvest, show, check, library_cli, multinode_library, strata_library):
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    return run_cli(build_parser(), argv)


if __name__ == "__main__":
    raise SystemExit(main())
