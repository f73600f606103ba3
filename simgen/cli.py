"""`simgen`: labelled trajectory datasets from randomized libsumo traffic (run, validate, stats)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from netgen.cli_util import run_cli
from simgen.config import PRESETS, add_config_arguments, config_from_args


def _cmd_run(args: argparse.Namespace) -> int:
    from netgen.config import POSITIVE, check_range
    from netgen.errors import InputError
    from simgen.ray_backend import CONNECT_TIMEOUT_S, RayOptions
    from simgen.run import run

    cfg = config_from_args(args)
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers must be >= 1, got {args.workers}")
    if args.ray_timeout_s is not None:
        check_range("--ray-timeout-s", args.ray_timeout_s, POSITIVE)
    for flag, value in (("--ray-address", args.ray_address), ("--ray-timeout-s", args.ray_timeout_s)):
        if value is not None and args.backend != "ray":
            raise InputError(f"{flag} needs --backend ray")
    ray = RayOptions(args.ray_address, args.ray_timeout_s or CONNECT_TIMEOUT_S) if args.backend == "ray" else None
    summary = run(args.networks, args.out, cfg, workers=args.workers, ray=ray)
    print(f"simgen run: {summary.done} intersections written ({summary.resumed} already there), "
          f"{len(summary.failed)} failed; {summary.trajectories} trajectories, {summary.frames} frames; "
          f"{summary.wall_s:.1f} s -> {args.out}")
    for iid, error in sorted(summary.failed.items()):
        print(f"simgen run: FAILED {iid}: {error}", file=sys.stderr)
    return 0 if summary.ok else 1


def _cmd_validate(args: argparse.Namespace) -> int:
    from simgen.validate import validate

    report = validate(args.data)
    for split, c in sorted(report.counts.items()):
        print(f"{split}: {c['intersections']} intersections, {c['trajectories']} trajectories, {c['frames']} frames")
    for problem in report.problems:
        print(f"simgen validate: FAIL {problem}", file=sys.stderr)
    print(f"simgen validate: {'OK' if report.ok else f'{len(report.problems)} problem(s)'}: {args.data}")
    return 0 if report.ok else 1


def _cmd_stats(args: argparse.Namespace) -> int:
    from netgen.config import POSITIVE, check_range
    from simgen.stats import choice_stats, dataset_stats, format_choices, format_table

    for flag in ("seq_len_s", "seq_stride_s", "choice_window_s"):
        check_range("--" + flag.replace("_", "-"), getattr(args, flag), POSITIVE)

    rows = dataset_stats(args.data, args.seq_len_s, args.seq_stride_s)
    print(format_table(rows, args.seq_len_s, args.seq_stride_s))
    print()
    print(format_choices(choice_stats(args.data, args.choice_window_s)))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="simgen",
        description="Randomized libsumo traffic over intersection networks, recorded at 25 Hz and written "
        "as a labelled trajectory dataset (Parquet shards, map JSON, manifest; see docs/dataset.md).")
    sub = parser.add_subparsers(title="commands", metavar="COMMAND")

    p = sub.add_parser("run", help="simulate every intersection of a network library into a dataset",
                       description="Simulate every intersection of NETWORKS (its catalogue.json, or every "
                       "*.net.xml below it) and write the dataset to OUT. Re-running finishes what is missing.")
    p.add_argument("--networks", type=Path, required=True, help="network library folder")
    p.add_argument("--out", type=Path, required=True, help="dataset folder (created; resumed if it exists)")
    p.add_argument("--preset", default="paper",
                   help=f"one of {', '.join(PRESETS)}: paper = the paper's Table I (default), small = a few junctions "
                   "for a quick look, calibrated = paper with drivers moved toward real tracks, multinode = the "
                   "multi-node dataset (networks/multinode) with drivers riding outward before a ring's exit")
    p.add_argument("--workers", type=int,
                   help="simulations at once (the output does not depend on it): local worker processes "
                   "(default 1), or Ray tasks (default: the cluster's CPUs)")
    p.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="where the simulations run: local worker processes (default), or Ray tasks on a cluster "
                   "(the [ray] extra); both write the same files")
    p.add_argument("--ray-address", metavar="HOST:PORT",
                   help="the head of a running Ray cluster, as `ray start --head` prints it (auto: Ray's own "
                   "discovery); default: start a local Ray cluster of --workers CPUs")
    p.add_argument("--ray-timeout-s", type=float,
                   help="seconds to wait for the Ray head at --ray-address to answer (default 10)")
    add_config_arguments(p)
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("validate", help="check a dataset: schema, labels against the map, physics, counts")
    p.add_argument("data", type=Path, help="dataset folder")
    p.set_defaults(func=_cmd_validate)

    p = sub.add_parser("stats", help="a table like the paper's Table I")
    p.add_argument("data", type=Path, help="dataset folder")
    p.add_argument("--seq-len-s", type=float, default=2.0, help="length of one sequence (sample) in seconds")
    p.add_argument("--seq-stride-s", type=float, default=1.0, help="time between sequence starts in seconds")
    p.add_argument("--choice-window-s", type=float, default=3.0,
                   help="approach window of the second table: exits still open from the vehicle's lane")
    p.set_defaults(func=_cmd_stats)

    from simgen.compare import register as register_compare  # local: keeps `simgen --help` light
    from simgen.export import register as register_export
    register_compare(sub)
    register_export(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    return run_cli(build_parser(), argv)


if __name__ == "__main__":
    raise SystemExit(main())
