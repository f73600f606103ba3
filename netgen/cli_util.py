"""What every command line of the project shares: one-line errors and exit code 2 for bad input."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence

from netgen.errors import InputError

EXIT_BAD_INPUT = 2


def run_cli(parser: argparse.ArgumentParser, argv: Sequence[str] | None) -> int:
    """Parse argv, call the chosen subcommand's `func(args) -> int | None`, map InputError to exit 2.

    Libraries raise; only here does an error become a message and an exit code.
    """
    args = parser.parse_args(argv)
    func: Callable | None = getattr(args, "func", None)
    if func is None:
        parser.print_help()
        return EXIT_BAD_INPUT
    try:
        return int(func(args) or 0)
    except InputError as exc:
        print(f"{parser.prog}: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print(f"{parser.prog}: interrupted; finished files are kept", file=sys.stderr)
        return 130
