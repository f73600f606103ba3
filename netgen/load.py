"""One call from a map file to the map model: `load_intersection(path, junction_id=None)`.

The format comes from the file: a SUMO network (`.net.xml`, `.net.xml.gz`), a Lanelet2 map (`.osm`),
a CommonRoad scenario (`.xml`, `.xml.xz`), an Argoverse 2 map archive (`log_map_archive_*.json`) or a
map-model JSON (`Intersection.to_json`, as datasets keep them in `maps/`). A map holding several
intersections needs `junction_id`: the SUMO node, or the id the importer gives (listed in the error).
`load_intersections` gives every intersection of a file, `lane_polygons` its lane surfaces (for pictures).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from netgen.errors import InputError
from netgen.intersection import Intersection
from netgen.safe_read import load_json

AV2_ARCHIVE_PREFIX = "log_map_archive_"


def catalogue_junction(net_path: Path) -> str | None:
    """The junction a library catalogue (catalogue.json up to three folders above the net) lists for this net."""
    item = catalogue_item(net_path)
    return None if item is None or item.get("junction") is None else str(item["junction"])


def catalogue_item(net_path: Path) -> dict | None:
    """The library catalogue's entry for this net, if a catalogue.json up to three folders above lists it."""
    target = Path(net_path).resolve()
    for folder in list(target.parents)[:3]:
        catalogue = folder / "catalogue.json"
        if not catalogue.is_file():
            continue
        try:
            data = load_json(catalogue, what="a catalogue")
        except (OSError, InputError):  # unreadable, too large, not UTF-8 or JSON: no catalogue to go by
            return None
        items = data.get("intersections", []) if isinstance(data, dict) else data
        for item in items if isinstance(items, list) else []:
            if isinstance(item, dict) and "net" in item and (folder / str(item["net"])).resolve() == target:
                return item
    return None


def pick_junction(net_path: Path, junction_id: str | None) -> str:
    """The junction to draw: the given one, else the library catalogue's, else the cluster a
    `netgen synth` junction.json names, else `C`, else the only intersection (a roundabout counts as one)."""
    from netgen.sumo_net import discover_intersections
    from netgen.synth_cluster import synth_cluster_junction

    if junction_id is not None:
        return junction_id
    listed = catalogue_junction(net_path)
    if listed is not None:
        return listed
    drawn = synth_cluster_junction(net_path)
    if drawn is not None:
        return drawn
    found = discover_intersections(net_path, clusters=True)
    if "C" in found:
        return "C"
    if len(found) == 1:
        return found[0]
    if not found:
        raise InputError(f"{net_path}: no junction where a vehicle has a choice")
    raise InputError(f"{net_path}: {len(found)} intersections; pick one with --junction "
                     f"(e.g. {', '.join(found[:5])})")


def load_intersection(path: str | Path, junction_id: str | None = None) -> Intersection:
    """The intersection of a map file (InputError naming the file when it has none, or several and no id)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such map file")
    name = path.name.lower()
    if name.endswith((".net.xml", ".net.xml.gz")):
        from netgen.sumo_net import read_intersection

        junction = pick_junction(path, junction_id)
        item = catalogue_item(path) or {}
        listed = str(item["id"]) if "id" in item and str(item.get("junction")) == junction else None
        return read_intersection(path, junction, intersection_id=listed)
    if name.endswith(".json") and _is_av2_archive(path):
        return _pick(path, _av2_intersections(path), junction_id)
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
    raise InputError(f"{path}: unknown map format (.net.xml[.gz], .osm, .xml[.xz], an Argoverse 2 "
                     "log_map_archive_*.json or a map-model .json)")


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


def _is_av2_archive(path: Path) -> bool:
    """An Argoverse 2 map archive by its name (log_map_archive_*.json), or by its lane segments."""
    if path.name.startswith(AV2_ARCHIVE_PREFIX):
        return True
    try:
        with path.open("rb") as f:
            head = f.read(4096)
    except OSError:
        return False
    return b'"lane_segments"' in head and b'"schema_version"' not in head


def av2_log_id(path: Path) -> str:
    """The log (or scenario) id an archive's name carries, as `intent import av2` names its intersections."""
    return Path(path).stem.removeprefix(AV2_ARCHIVE_PREFIX).split("____")[0]


def _av2_graph(path: Path):
    from netgen.av2_map import read_av2_map

    return read_av2_map(path)


def _av2_intersections(path: Path) -> list[Intersection]:
    from netgen.av2_map import av2_map_intersections, read_av2_map

    return av2_map_intersections(read_av2_map(path), av2_log_id(path))


def load_intersections(path: str | Path, junction_id: str | None = None) -> list[Intersection]:
    """Every intersection of a map file, or only `junction_id`; for a SUMO network the one its library
    catalogue or `netgen synth` names, else every junction where a vehicle has a choice."""
    path = Path(path)
    name = path.name.lower()
    if junction_id is not None or not name.endswith((".net.xml", ".net.xml.gz", ".osm", ".xml", ".xml.xz", ".json")):
        return [load_intersection(path, junction_id)]
    if not path.is_file():
        raise InputError(f"{path}: no such map file")
    if name.endswith((".net.xml", ".net.xml.gz")):
        from netgen.sumo_net import discover_intersections
        from netgen.synth_cluster import synth_cluster_junction

        if catalogue_junction(path) is not None or synth_cluster_junction(path) is not None:
            return [load_intersection(path)]
        return [load_intersection(path, j) for j in discover_intersections(path, clusters=True)]
    if name.endswith(".json") and _is_av2_archive(path):
        return _av2_intersections(path)
    if name.endswith(".osm"):
        from netgen.lanelet2_map import lanelet2_intersections

        return lanelet2_intersections(path)
    if name.endswith((".xml", ".xml.xz")):
        from netgen.commonroad_map import commonroad_intersections, read_commonroad_map

        return commonroad_intersections(read_commonroad_map(path))
    return [load_intersection(path)]


def lane_graph(path: str | Path):
    """The lane graph of a Lanelet2, CommonRoad or Argoverse 2 map (netgen.lanegraph.LaneGraph); None for
    a SUMO network or a map-model JSON."""
    path = Path(path)
    name = path.name.lower()
    if name.endswith((".net.xml", ".net.xml.gz")):
        return None
    if name.endswith(".json"):
        return _av2_graph(path) if _is_av2_archive(path) else None
    if name.endswith(".osm"):
        from netgen.lanelet2_map import read_lanelet2

        return read_lanelet2(path).graph
    if name.endswith((".xml", ".xml.xz")):
        from netgen.commonroad_map import read_commonroad_map

        return read_commonroad_map(path).graph
    return None


def lane_polygons(path: str | Path, center_xy_m: np.ndarray, radius_m: float) -> list[np.ndarray]:
    """(P, 2) outlines of the map's vehicle lanes within radius_m of a point, for pictures (none for a
    map-model JSON, which keeps no lane surfaces)."""
    path = Path(path)
    if path.name.lower().endswith((".net.xml", ".net.xml.gz")):
        from netgen.geometry import road_polygons
        from netgen.sumo_net import lane_shapes

        return road_polygons(lane_shapes(path, center_xy_m, radius_m))
    graph = lane_graph(path) if path.is_file() else None
    out = []
    for lane in graph.lanes.values() if graph is not None else ():
        ring = np.concatenate([lane.left_xy_m, lane.right_xy_m[::-1]])
        if np.min(np.linalg.norm(ring - np.asarray(center_xy_m, dtype=float), axis=1)) <= radius_m:
            out.append(ring)
    return out
