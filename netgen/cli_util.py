"""What every command line of the project shares: one-line errors and exit code 2 for bad input."""

from __future__ import annotations

import argparse
import dataclasses
import sys
import typing
from collections.abc import Callable, Mapping, Sequence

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


def add_config_options(parser: argparse.ArgumentParser, config_cls: type,
                       parsers: Mapping[str, Callable[[str], object]] | None = None) -> None:
    """One --option per field of a config dataclass (help from `config_field`); bool fields get --x/--no-x.

    `parsers` names the type of the fields whose annotation cannot parse a string (e.g. tuples).
    """
    hints = typing.get_type_hints(config_cls)
    for f in dataclasses.fields(config_cls):
        flag, help_text = f"--{f.name.replace('_', '-')}", f.metadata.get("help")
        if hints[f.name] is bool:
            parser.add_argument(flag, dest=f.name, default=f.default, action=argparse.BooleanOptionalAction,
                                help=help_text)
        else:
            kind = (parsers or {}).get(f.name, hints[f.name])
            parser.add_argument(flag, dest=f.name, type=kind, default=f.default, help=help_text)


def config_from_args(args: argparse.Namespace, config_cls: type):
    """The config dataclass filled from the options `add_config_options` added."""
    return config_cls(**{f.name: getattr(args, f.name) for f in dataclasses.fields(config_cls)})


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
