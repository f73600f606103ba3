"""Readers for files a user hands us: bounded in size (after decompression), in XML entity use and in nesting.

Every map, dataset manifest, catalogue and config file is read through here, so that a hostile or broken
file is one InputError naming the file and the bound, never a MemoryError, a RecursionError or a
netconvert run that expands entities for minutes. Each bound sits far above the largest real input we
hold: the 1,911-junction Berlin-Adlershof network in the eclipse-sumo wheel is 5.4 MB, the largest
CommonRoad NGSIM scenario 3.4 MB decompressed, the largest Argoverse 2 map 0.26 MB, the shipped
catalogue 0.06 MB; no map-model, manifest, catalogue or Argoverse 2 JSON we hold nests deeper than 5 levels.
"""

from __future__ import annotations

import gzip
import io
import json
import lzma
import zlib
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, BinaryIO

from netgen.errors import InputError

MiB = 2**20
MAP_LIMIT_BYTES = 256 * MiB    # ~50 times the 1,911-junction city network
JSON_LIMIT_BYTES = 64 * MiB    # ~250 times the largest Argoverse 2 map, ~1,000 times the shipped catalogue
TOML_LIMIT_BYTES = 1 * MiB     # a config file is a few hundred bytes
MAX_NESTING = 64               # JSON / TOML levels; real files use at most 5, Python's parsers fail near 1,000
_CHUNK = 1 * MiB
# Entities are declared only inside a DOCTYPE (internal subset or external DTD); none of our formats uses one.
# Matched after dropping NUL bytes and lower-casing, which also catches UTF-16 and UTF-32 files.
_REFUSED_MARKUP = (b"<!doctype", b"<!entity")
_EBCDIC_XML_DECL = b"\x4c\x6f\xa7\x94"  # "<?xm" in EBCDIC, which the byte scan above cannot read
_DECOMPRESS_ERRORS = (lzma.LZMAError, zlib.error, gzip.BadGzipFile, EOFError)


def _size_text(n_bytes: int) -> str:
    return f"{n_bytes / MiB:g} MiB" if n_bytes >= MiB else f"{n_bytes} bytes"


def _is_compressed(path: Path) -> bool:
    return path.name.lower().endswith((".gz", ".xz"))


def _too_large(path: Path, limit_bytes: int, what: str) -> InputError:
    verb = "expands past" if _is_compressed(path) else "is larger than"
    return InputError(f"{path}: {verb} {_size_text(limit_bytes)}, the limit for {what}")


class _BoundedReader(io.RawIOBase):
    """A binary stream over a (decompressed) file that raises InputError once it passes `limit_bytes`,
    and, for XML, before it hands out a DOCTYPE or ENTITY declaration."""

    def __init__(self, raw: BinaryIO, path: Path, limit_bytes: int, what: str, xml: bool):
        self._raw, self._path, self._limit, self._what, self._xml = raw, path, limit_bytes, what, xml
        self._seen = 0
        self._tail = b""

    def readable(self) -> bool:
        return True

    def readinto(self, buffer) -> int:
        data = self.read(len(buffer))
        buffer[:len(data)] = data
        return len(data)

    def read(self, size: int = -1) -> bytes:
        # One byte more than the limit may be read: that is how the excess is noticed without reading it all.
        want = self._limit + 1 - self._seen if size is None or size < 0 else min(size, self._limit + 1 - self._seen)
        try:
            data = self._raw.read(max(want, 1))
        except _DECOMPRESS_ERRORS as exc:
            kind = "xz" if self._path.name.lower().endswith(".xz") else "gzip"
            noun = self._what.split(" ", 1)[1] if self._what.startswith(("a ", "an ")) else self._what
            raise InputError(f"{self._path}: not a readable {noun} ({kind}: {exc})") from None
        if self._xml:
            self._scan(data)
        self._seen += len(data)
        if self._seen > self._limit:
            raise _too_large(self._path, self._limit, self._what)
        return data

    def _scan(self, data: bytes) -> None:
        if self._seen == 0 and data.startswith(_EBCDIC_XML_DECL):
            raise InputError(f"{self._path}: an EBCDIC-encoded XML file; {self._what} must be UTF-8 or UTF-16")
        window = (self._tail + data).replace(b"\x00", b"").lower()
        for marker in _REFUSED_MARKUP:
            if marker in window:
                tag = marker.decode().upper()
                raise InputError(f"{self._path}: holds a {tag} declaration (XML entities); {self._what} "
                                 "with one is refused")
        self._tail = (self._tail + data)[-64:]  # a marker split between two reads is found in the next window

    def close(self) -> None:
        self._raw.close()
        super().close()


@contextmanager
def open_bounded(path: Path, limit_bytes: int, what: str, xml: bool = False) -> Iterator[BinaryIO]:
    """`path` opened for binary reading, `.gz` and `.xz` decompressed on the fly; reads raise InputError past
    `limit_bytes` (decompressed) and, with `xml`, at a DOCTYPE or ENTITY declaration. `what` names the
    kind of file in messages ("a map file")."""
    path = Path(path)
    name = path.name.lower()
    if not _is_compressed(path) and path.is_file() and path.stat().st_size > limit_bytes:
        raise _too_large(path, limit_bytes, what)
    opener = gzip.open if name.endswith(".gz") else lzma.open if name.endswith(".xz") else open
    try:
        raw = opener(path, "rb")
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise InputError(f"{path}: is a folder, not a file") from None
    reader = _BoundedReader(raw, path, limit_bytes, what, xml)
    try:
        yield io.BufferedReader(reader, buffer_size=_CHUNK) if not xml else reader
    finally:
        reader.close()


def read_bytes_bounded(path: Path, limit_bytes: int, what: str = "this file", xml: bool = False) -> bytes:
    """The whole (decompressed) content of `path`; InputError past `limit_bytes` (see open_bounded)."""
    with open_bounded(path, limit_bytes, what, xml) as fh:
        parts = []
        while chunk := fh.read(_CHUNK):
            parts.append(chunk)
    return b"".join(parts)


def refuse_entities(path: Path, limit_bytes: int | None = None, what: str = "a map file") -> None:
    """Read `path` through once (decompressed) and raise InputError at a DOCTYPE or ENTITY declaration or past
    `limit_bytes` (MAP_LIMIT_BYTES by default): the check before a tool that expands entities (netconvert)."""
    with open_bounded(path, MAP_LIMIT_BYTES if limit_bytes is None else limit_bytes, what, xml=True) as fh:
        while fh.read(_CHUNK):
            pass


@contextmanager
def open_xml(path: Path, limit_bytes: int | None = None, what: str = "a map file") -> Iterator[BinaryIO]:
    """An XML file for xml.etree (parse, iterparse): decompressed, bounded, DOCTYPE and ENTITY refused."""
    path = Path(path)
    limit_bytes = MAP_LIMIT_BYTES if limit_bytes is None else limit_bytes
    if _is_compressed(path):
        # Decompressed once without parsing: a bomb is refused in a second or two, before a parser builds
        # a tree of the limit's size (a 170 KB .xz of 1 GiB: 3 GB and a minute in xml.etree).
        refuse_entities(path, limit_bytes, what)
    with open_bounded(path, limit_bytes, what, xml=True) as fh:
        yield fh


def nesting_depth(value: Any) -> int:
    """How many levels of lists and dicts `value` holds (a scalar: 0), without recursion."""
    depth, todo = 0, [(value, 1)]
    while todo:
        item, level = todo.pop()
        children = item.values() if isinstance(item, dict) else item if isinstance(item, list) else None
        if children is None:
            continue
        depth = max(depth, level)
        todo.extend((c, level + 1) for c in children if isinstance(c, (dict, list)))
    return depth


def _text(path: Path, limit_bytes: int, what: str) -> str:
    try:
        return read_bytes_bounded(path, limit_bytes, what).decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(f"{path}: not UTF-8 text (byte {exc.start}: {exc.reason})") from None


def _check_nesting(path: Path, value: Any, max_depth: int) -> Any:
    if nesting_depth(value) > max_depth:
        raise InputError(f"{path}: nested deeper than {max_depth} levels, the limit for a data file")
    return value


def _load(path: Path, parse, errors: tuple, kind: str, limit_bytes: int, what: str, max_depth: int | None) -> Any:
    """`parse` of a bounded UTF-8 file, its `errors` and a RecursionError each one InputError naming the file."""
    path = Path(path)
    max_depth = MAX_NESTING if max_depth is None else max_depth
    text = _text(path, limit_bytes, what)
    try:
        value = parse(text)
    except errors as exc:
        detail = f"{exc.msg}, line {exc.lineno}" if isinstance(exc, json.JSONDecodeError) else str(exc)
        raise InputError(f"{path}: not valid {kind} ({detail})") from None
    except RecursionError:
        raise InputError(f"{path}: nested deeper than {max_depth} levels, the limit for a data file") from None
    return _check_nesting(path, value, max_depth)


def load_json(path: Path, limit_bytes: int | None = None, what: str = "a JSON file",
              max_depth: int | None = None) -> Any:
    """A UTF-8 JSON file parsed; InputError if it is missing, too large, not UTF-8, not JSON or nested too deep."""
    return _load(path, json.loads, (json.JSONDecodeError,), "JSON",
                 JSON_LIMIT_BYTES if limit_bytes is None else limit_bytes, what, max_depth)


def load_toml(path: Path, limit_bytes: int | None = None, what: str = "a config file",
              max_depth: int | None = None) -> dict:
    """A UTF-8 TOML file parsed; InputError if it is missing, too large, not UTF-8, not TOML or nested too deep."""
    try:  # only the config readers need it
        import tomllib
    except ImportError:  # Python 3.10: the same parser under its first name
        import tomli as tomllib

    return _load(path, tomllib.loads, (tomllib.TOMLDecodeError,), "TOML",
                 TOML_LIMIT_BYTES if limit_bytes is None else limit_bytes, what, max_depth)
