"""What every command line of the project shares: one-line errors and exit code 2 for bad input."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence

from netgen.errors import InputError

EXIT_BAD_INPUT = 2
EXIT_FAILURE = 1


class DefaultsHelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """--help shows each option's default (a tuple as it is typed: a,b), except where it has none."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        if action.default is None or action.required:
            return action.help
        if isinstance(action.default, tuple):
            return f"{action.help} (default: {','.join(map(str, action.default))})"
        return super()._get_help_string(action)


def run_cli(parser: argparse.ArgumentParser, argv: Sequence[str] | None) -> int:
    """Parse argv, call the chosen subcommand's `func(args) -> int | None`, map InputError to exit 2 and a
    failing disk (OSError) to exit 1, each as one line.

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
    except OSError as exc:  # disk full, permissions: the machine's fault, not the input's; nothing half-written stays
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"{parser.prog}: error: {where}{exc.strerror or exc}; finished files are kept", file=sys.stderr)
        return EXIT_FAILURE
