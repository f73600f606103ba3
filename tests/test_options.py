"""The one generator of command-line options from config dataclasses (netgen.options), on a tiny nested config."""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field

import pytest

from netgen.config import POSITIVE, RangeError, check_fields, config_field
from netgen.options import add_options, given_options, long_flag, read_options, type_metavar


@dataclass(frozen=True)
class Inner:
    speed_mps: float = config_field(2.5, "how fast")
    tags: tuple[str, ...] = config_field(("a", "b"), "labels")

    def __post_init__(self) -> None:
        check_fields(self, {"speed_mps": POSITIVE}, lambda name: long_flag("inner." + name))


@dataclass(frozen=True)
class Outer:
    count: int = config_field(3, "how many")
    loud: bool = config_field(True, "say it")
    secret: bool = config_field(False, "a research switch", experimental=True)
    inner: Inner = field(default_factory=Inner)


def _parser(**kwargs) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="t")
    add_options(parser, Outer(), **kwargs)
    return parser


def test_every_leaf_is_an_option_named_by_its_dotted_field_and_the_hidden_one_is_not_listed():
    text = _parser(metavar=type_metavar).format_help()
    for option in ("--count INT", "--loud, --no-loud", "--inner.speed-mps FLOAT", "--inner.tags A,B,..", "how fast"):
        assert option in text
    assert "secret" not in text and "research" not in text


def test_a_naming_function_and_a_section_rename_flags_and_dests():
    parser = argparse.ArgumentParser(prog="t")
    add_options(parser, Outer(), flag=lambda name: "--x-" + name.rpartition(".")[2].replace("_", "-"),
                overrides=True, section="s")
    args = parser.parse_args(["--x-speed-mps", "4", "--no-x-loud"])
    assert (args.cfg__s__inner__speed_mps, args.cfg__s__loud, args.cfg__s__count) == (4.0, False, None)
    assert given_options(args, Outer(), section="s") == {"inner.speed_mps": 4.0, "loud": False}


def test_the_parsed_options_round_trip_into_the_nested_dataclass():
    parser = _parser()
    assert read_options(parser.parse_args([]), Outer()) == Outer()
    args = parser.parse_args(["--count", "7", "--no-loud", "--secret", "--inner.tags", "x,y,z",
                              "--inner.speed-mps", "9"])
    assert read_options(args, Outer()) == Outer(7, False, True, Inner(9.0, ("x", "y", "z")))


def test_overrides_change_only_what_is_typed_on_a_base_config():
    base = Outer(count=5, inner=Inner(speed_mps=1.0))
    args = _parser(overrides=True).parse_args(["--inner.tags", "q"])
    assert read_options(args, base) == Outer(count=5, inner=Inner(1.0, ("q",)))


def test_a_value_out_of_range_is_refused_naming_its_flag():
    args = _parser().parse_args(["--inner.speed-mps", "-1"])
    with pytest.raises(RangeError, match=r"^--inner.speed-mps must be a finite number > 0, got -1.0$"):
        read_options(args, Outer())
