"""One call from a map file to the map model: `load_intersection(path, junction_id=None)`.

The format comes from the file: a SUMO network (`.net.xml`, `.net.xml.gz`), a Lanelet2 map (`.osm`),
a CommonRoad scenario (`.xml`, `.xml.xz`) or a map-model JSON (`Intersection.to_json`, as datasets
keep them in `maps/`). A map holding several intersections needs `junction_id`: the SUMO node, or the
id the importer gives (listed in the error).
"""

from __future__ import annotations

from pathlib import Path

from netgen.errors import InputError
from netgen.intersection import Intersection
from netgen.safe_read import load_json


def load_intersection(path: str | Path, junction_id: str | None = None) -> Intersection:
    """The intersection of a map file (InputError naming the file when it has none, or several and no id)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such map file")
    name = path.name.lower()
    if name.endswith((".net.xml", ".net.xml.gz")):
        from netgen.show import catalogue_item, pick_junction
        from netgen.sumo_net import read_intersection

        junction = pick_junction(path, junction_id)
        item = catalogue_item(path) or {}
        listed = str(item["id"]) if "id" in item and str(item.get("junction")) == junction else None
        return read_intersection(path, junction, intersection_id=listed)
    if name.endswith(".json"):
        data = load_json(path, what="a map file")  # bounded, UTF-8, nesting checked
        if not isinstance(data, dict):
            raise InputError(f"{path}: not a map-model JSON (a JSON {type(data).__name__}, expected an object)")
        try:
            inter = Intersection.from_dict(data)
        except (ValueError, KeyError, TypeError, AttributeError) as exc:
            raise InputError(f"{path}: not a map-model JSON ({exc})") from None
        if junction_id is not None and junction_id != inter.intersection_id:
            raise InputError(f"{path}: holds intersection {inter.intersection_id!r}, not {junction_id!r}")
        return inter
    if name.endswith(".osm"):
        from netgen.lanelet2_map import lanelet2_intersections

        return _pick(path, lanelet2_intersections(path), junction_id)
    if name.endswith((".xml", ".xml.xz")):
        from netgen.commonroad_map import commonroad_intersections, read_commonroad_map

        return _pick(path, commonroad_intersections(read_commonroad_map(path)), junction_id)
    raise InputError(f"{path}: unknown map format (.net.xml[.gz], .osm, .xml[.xz] or a map-model .json)")


def _pick(path: Path, found: list[Intersection], junction_id: str | None) -> Intersection:
    ids = [i.intersection_id for i in found]
    if not found:
        raise InputError(f"{path}: no intersection where a vehicle has a choice of exits")
    if junction_id is None:
        if len(found) == 1:
            return found[0]
        raise InputError(f"{path}: {len(found)} intersections; name one ({', '.join(ids[:6])})")
    if junction_id not in ids:
        raise InputError(f"{path}: no intersection {junction_id!r} (it has {', '.join(ids[:6])})")
    return found[ids.index(junction_id)]
