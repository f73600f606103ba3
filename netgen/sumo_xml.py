"""SUMO files read as plain XML, without sumolib: `.xml` or `.xml.gz`, the root element, a streaming walk."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

import netgen.safe_read as safe_read
from netgen.errors import InputError


def open_xml(path: Path):
    """A SUMO file for xml.etree, `.gz` decompressed: bounded in size, DOCTYPE and ENTITY refused (netgen.safe_read)."""
    return safe_read.open_xml(path)


def root_element(path: Path) -> tuple[str, dict[str, str]]:
    """The root element's tag and attributes; InputError if the file is missing, unreadable or empty."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    try:
        with open_xml(path) as fh:
            for _event, elem in ET.iterparse(fh, events=("start",)):
                return elem.tag, dict(elem.attrib)
    except (ET.ParseError, OSError, EOFError) as exc:
        raise InputError(f"{path}: not a readable XML file ({exc})") from None
    raise InputError(f"{path}: empty XML file")


def check_sumo_net(path: Path) -> dict[str, str]:
    """The `<net>` root attributes of a SUMO network; InputError if the file is something else."""
    tag, attrs = root_element(path)
    if tag != "net":
        raise InputError(f"{path}: not a SUMO network (root element <{tag}>, expected <net>)")
    return attrs


def iter_net_elements(path: Path) -> Iterator[ET.Element]:
    """A SUMO network's `<edge>`, `<junction>` and `<connection>` elements in file order; InputError if malformed.

    Each element is freed once the caller moves on, so memory stays flat on city-sized networks.
    """
    try:
        with open_xml(path) as fh:
            for _event, elem in ET.iterparse(fh, events=("end",)):
                if elem.tag in ("edge", "junction", "connection"):
                    yield elem
                    elem.clear()
    except (ET.ParseError, OSError, EOFError) as exc:
        raise InputError(f"{path}: malformed SUMO network ({exc})") from None
