"""What every configuration dataclass of the project shares: fields whose --help text lives beside
their default, and the allowed ranges of numeric settings, checked with one message form
(`--batch-size must be an integer >= 1, got 0`) wherever a value comes from (a flag, a file, a checkpoint)."""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace

from netgen.errors import InputError


def config_field(default, help_text: str, *, experimental: bool = False):
    """A config dataclass field whose --help text lives beside its default. `experimental`: a research
    switch, off by default; it is accepted on the command line and in config files but not listed in
    the main --help (the studies that use it: configs/experiments/, docs/results.md)."""
    return dataclasses.field(default=default, metadata={"help": help_text, "experimental": experimental})


# --- allowed ranges of numeric settings (shared by every config of the project) ----------------


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else repr(x)


@dataclass(frozen=True)
class Range:
    """The values a numeric setting may take: finite, in [lo, hi] (open where said); `items`: a tuple of
    (min, max) such values."""

    lo: float | None = None
    hi: float | None = None
    integer: bool = False
    lo_open: bool = False
    hi_open: bool = False
    items: tuple[int, int] | None = None

    def __contains__(self, value) -> bool:
        if self.items is not None:
            return (isinstance(value, tuple) and self.items[0] <= len(value) <= self.items[1]
                    and all(v in replace(self, items=None) for v in value))
        if isinstance(value, bool) or not isinstance(value, numbers.Integral if self.integer else numbers.Real):
            return False
        if not isinstance(value, numbers.Integral) and not math.isfinite(value):
            return False
        if self.lo is not None and (value <= self.lo if self.lo_open else value < self.lo):
            return False
        return self.hi is None or (value < self.hi if self.hi_open else value <= self.hi)

    def __str__(self) -> str:
        if self.items is not None:
            return f"{self.items[0]} to {self.items[1]} values, each {replace(self, items=None)}"
        kind = "an integer " if self.integer else ""
        if self.lo is not None and self.hi is not None:
            return (f"{kind}in {'(' if self.lo_open else '['}{_num(self.lo)}, {_num(self.hi)}"
                    f"{')' if self.hi_open else ']'}")
        kind = kind or "a finite number "
        if self.lo is not None:
            return f"{kind}{'>' if self.lo_open else '>='} {_num(self.lo)}"
        if self.hi is not None:
            return f"{kind}{'<' if self.hi_open else '<='} {_num(self.hi)}"
        return kind.strip()


POSITIVE = Range(0.0, lo_open=True)
NON_NEGATIVE = Range(0.0)
SHARE = Range(0.0, 1.0)
COUNT = Range(0, integer=True)  # 0 is allowed (it means "none" or "all" where the field says so)
AT_LEAST_ONE = Range(1, integer=True)
SEED = Range(0, 2**32 - 1, integer=True)  # what numpy and torch both accept


class RangeError(InputError, ValueError):
    """A setting outside its Range; `name` is what the message calls it (a field, a flag or a file key).

    A ValueError too, so that config dataclasses raise it from __post_init__ as they raise other bad values."""

    def __init__(self, name: str, allowed: Range | str, value) -> None:
        self.name, self.allowed, self.value = name, allowed, value
        super().__init__(f"{name} must be {allowed}, got {value!r}")

    def named(self, name: str) -> "RangeError":
        return RangeError(name, self.allowed, self.value)


def check_range(name: str, value, allowed: Range):
    """`value` if it is in `allowed`, else RangeError naming it `name`."""
    if value not in allowed:
        raise RangeError(name, allowed, value)
    return value


def check_fields(obj, ranges: Mapping[str, Range], name: Callable[[str], str] = str) -> None:
    """Every field of `obj` named in `ranges` (dotted for nested configs) within its Range; `name(field)`
    is what a message calls it."""
    for key, allowed in ranges.items():
        check_range(name(key), get_dotted(obj, key), allowed)


def check_order(obj, pairs: tuple[tuple[str, str], ...], name: Callable[[str], str] = str) -> None:
    """Each (low, high) pair of fields with low <= high."""
    for lo_key, hi_key in pairs:
        lo, hi = (get_dotted(obj, k) for k in (lo_key, hi_key))
        if lo > hi:
            raise RangeError(name(lo_key), f"<= {name(hi_key)} ({hi!r})", lo)


def get_dotted(obj, dotted: str):
    """obj.a.b for "a.b"."""
    for part in dotted.split("."):
        obj = getattr(obj, part)
    return obj
