"""Command-line options from a (possibly nested) frozen config dataclass, and the parsed options back
into it: the one generator every command of the project uses. Torch-free, so `--help` stays fast.

A field `a.b` (field `b` of the nested config in field `a`) is the option `flag("a.b")`, stored in
`args.cfg__a__b` (`cfg__<section>__a__b` under a section); bool fields get --x/--no-x. Fields made with
`config_field(..., experimental=True)` are accepted but left out of --help. Range checks stay with the
dataclasses: reading the options back builds them, so their __post_init__ checks run.
"""

from __future__ import annotations

import argparse
import dataclasses
import typing
from collections.abc import Callable, Collection, Iterator, Mapping
from typing import NamedTuple


class Leaf(NamedTuple):
    """One option's field: its dotted name, the dataclass field, its annotation and its default value."""

    name: str
    field: dataclasses.Field
    kind: type
    default: object


def long_flag(name: str) -> str:
    """`--traffic.sigma-max` for the field `traffic.sigma_max`."""
    return "--" + name.replace("_", "-")


def field_help(leaf: Leaf) -> str | None:
    """The help text given to `config_field`."""
    return leaf.field.metadata.get("help")


def name_metavar(leaf: Leaf) -> str:
    """SEED for the field `seed`: what argparse itself shows for an option named --seed."""
    return leaf.name.rpartition(".")[2].upper()


def type_metavar(leaf: Leaf) -> str:
    """INT, FLOAT, STR; A,B,.. for a tuple."""
    return "A,B,.." if typing.get_origin(leaf.kind) is tuple else leaf.kind.__name__.upper()


def leaves(defaults, skip: Collection[str] = frozenset(), prefix: str = "") -> Iterator[Leaf]:
    """Every non-dataclass field of the config `defaults`, nested configs flattened, but those in `skip`."""
    hints = typing.get_type_hints(type(defaults))
    for f in dataclasses.fields(defaults):
        name, value = prefix + f.name, getattr(defaults, f.name)
        if dataclasses.is_dataclass(hints[f.name]):
            yield from leaves(value, skip, name + ".")
        elif name not in skip:
            yield Leaf(name, f, hints[f.name], value)


def _dest(section: str, name: str) -> str:
    return "__".join(["cfg", *filter(None, [section]), *name.split(".")])


def _comma_list(inner: type) -> Callable[[str], tuple]:
    return lambda text: tuple(inner(x) for x in text.split(",") if x)


def add_options(parser, defaults, *, flag: Callable[[str], str] = long_flag,
                help: Callable[[Leaf], str | None] = field_help, metavar: Callable[[Leaf], str] = name_metavar,
                overrides: bool = False, parsers: Mapping[str, Callable[[str], object]] | None = None,
                section: str = "", skip: Collection[str] = frozenset()) -> None:
    """One option per field of the config instance `defaults` on `parser` (or an argument group).

    `flag` names a (dotted) field's option, `help` and `metavar` show it; `parsers` parse the fields
    (by dotted name) whose annotation cannot parse a string (tuples default to comma-separated lists).
    `overrides`: every option defaults to None, so that only what is typed replaces a preset's or a
    file's value (`help` then says what the default is). `section` keeps the dests of several configs
    on one parser apart.
    """
    for leaf in leaves(defaults, skip):
        shown = argparse.SUPPRESS if leaf.field.metadata.get("experimental") else help(leaf)
        common = dict(dest=_dest(section, leaf.name), default=None if overrides else leaf.default, help=shown)
        if leaf.kind is bool:
            parser.add_argument(flag(leaf.name), action=argparse.BooleanOptionalAction, **common)
        else:
            kind = (parsers or {}).get(leaf.name) or (
                _comma_list(typing.get_args(leaf.kind)[0]) if typing.get_origin(leaf.kind) is tuple else leaf.kind)
            parser.add_argument(flag(leaf.name), type=kind, metavar=metavar(leaf), **common)


def given_options(args: argparse.Namespace, defaults, *, section: str = "",
                  skip: Collection[str] = frozenset()) -> dict[str, object]:
    """{dotted field name: value} of the options `add_options` added that hold a value (not None)."""
    values = {leaf.name: getattr(args, _dest(section, leaf.name), None) for leaf in leaves(defaults, skip)}
    return {name: value for name, value in values.items() if value is not None}


def read_options(args: argparse.Namespace, base, *, section: str = "",
                 skip: Collection[str] = frozenset()):
    """The config `base` with every option that holds a value applied; nested configs are rebuilt (and so
    checked) before the config that holds them."""
    return _replaced(base, given_options(args, base, section=section, skip=skip))


def _replaced(config, values: Mapping[str, object]):
    own = {name: value for name, value in values.items() if "." not in name}
    for part in dict.fromkeys(name.split(".", 1)[0] for name in values if "." in name):  # in field order
        inner = {name.split(".", 1)[1]: value for name, value in values.items() if name.startswith(part + ".")}
        own[part] = _replaced(getattr(config, part), inner)
    return dataclasses.replace(config, **own)
