"""`netgen synth`: the command that draws junctions, single-node (`netgen.synth`) or of several nodes
(`netgen.synth_cluster`)."""

from __future__ import annotations

import argparse

from tqdm import tqdm

from netgen.cli_util import DefaultsHelpFormatter
from netgen.options import add_options, read_options
from netgen.io import holds_output
from netgen.synth import SynthConfig, build_synth_library, is_synth_output
from netgen.synth_cluster import CLUSTER_KINDS, build_cluster_junction


def register(subparsers) -> None:
    """Add `synth` to the netgen command line; every SynthConfig field is an option."""
    p = subparsers.add_parser(
        "synth", help="build N diverse single-junction SUMO networks from a seed",
        description="Draw N single-junction networks (2..6 roads, irregular angles, 1..4 lanes per direction, "
        "one-way arms, medians, curved and staggered approaches, dedicated/shared turn lanes, four control types) "
        "and build each with netconvert into OUT/synth_<seed>_<index>/ (plain XML, net.net.xml, junction.json). "
        "Deterministic: the same seed and options give the same bytes, and junction i does not depend on --count. "
        "--kind roundabout or split draws intersections of several nodes instead (OUT/<kind>_<seed>_<index>/): "
        "roundabouts of 3 to 6 skewed arms, 1 or 2 ring lanes, radius 12 to 40 m, with and without bypass lanes; "
        "staggered node pairs and crossings of divided roads (their arm options are fixed, not the ones below). "
        "OUT must be absent, empty or hold only junctions of netgen synth (a rerun replaces those it draws).",
        formatter_class=DefaultsHelpFormatter)
    p.add_argument("--kind", choices=("single", *CLUSTER_KINDS), default="single",
                   help="single-node junctions, roundabouts, or split junctions")
    add_options(p, SynthConfig())
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    config = read_options(args, SynthConfig())
    # A rerun replaces the junction folders it draws: only a folder of netgen synth junctions is written into.
    holds_output(config.out, is_synth_output, "junctions of netgen synth")
    if args.kind == "single":
        paths = build_synth_library(config.count, config.seed, config.out, config)
    else:
        paths = [build_cluster_junction(args.kind, i, config.out, config)
                 for i in tqdm(range(config.count), desc=f"netgen synth {args.kind}", unit="junction")]
    print(f"wrote {len(paths)} junction{'s' if len(paths) != 1 else ''} to {config.out}")
    return 0
