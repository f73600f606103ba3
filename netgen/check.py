"""`netgen check`: the invariants of the map model, computed from an intersection's geometry alone.

Whatever built an `Intersection` (SUMO, Lanelet2, CommonRoad, Argoverse 2, a synthetic junction), its
outline, goal lines, entrances and virtual lanes must describe one junction the same way:

- `inside`: no goal line and no entrance line runs through the outline's interior;
- `leaves` / `enters`: every exit is a road that leaves the junction (its goal line touches the outline,
  the lanes ending there move out of it and do not come back within CLUSTER_JOIN_M), every entrance
  one that enters it;
- `nodes`: the outline and the exits describe the same set of nodes: every virtual lane's part
  between its entrance and its goal line lies inside the outline, and on a map no exit leads into
  another intersection within CLUSTER_JOIN_M, or one way round a ring (a roundabout read as several).

The checks use only the geometry (shapely), never the reader's own bookkeeping, so a reader cannot
pass them by construction. Whether the source map is at fault the map model cannot tell; for a lane
graph map `source_faults` looks at the source's lanes under each violation (a lane that ends without
a successor, or on top of a lane it is not linked to) and names them.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon

from netgen.cli_util import DefaultsHelpFormatter
from netgen.errors import InputError
from netgen.safe_read import load_json
from netgen.geometry import arc_length_m, point_at_s, project_to_polyline, wrap_angle
from netgen.intersection import CLUSTER_JOIN_M, DrivingSide, Intersection
from netgen.io import atomic_path, output_dir

TOL_M = 1.0         # how far off the outline an element may lie: bound rounding, hull corners, goal cut offsets
PROBE_M = 3.0       # how far along a lane to look on either side of a goal or entrance line
MIN_OUTSIDE_M = 2.0  # a virtual lane may leave the outline by at most this length (corner cutting)
INVARIANTS = ("inside", "leaves", "enters", "nodes")


@dataclass(frozen=True, eq=False)
class Violation:
    """One broken invariant: which intersection, which element, what is wrong, and where (for the picture)."""

    intersection_id: str
    invariant: str          # one of INVARIANTS
    element: str            # the goal, entrance or virtual lane id
    detail: str
    xy_m: np.ndarray        # (P, 2) the offending geometry, drawn highlighted
    source_fault: str = ""  # what the source map draws wrong there, where its lanes show it (source_faults)

    def line(self, map_name: str = "") -> str:
        where = f"{map_name}: " if map_name else ""
        fault = f" (source fault: {self.source_fault})" if self.source_fault else ""
        return f"{where}{self.intersection_id}: {self.invariant}: {self.element}: {self.detail}{fault}"


def _outline_polygon(inter: Intersection) -> Polygon | None:
    xy = np.asarray(inter.outline_xy_m, dtype=float).reshape(-1, 2)
    if len(xy) < 3:
        return None
    poly = shapely.make_valid(Polygon(xy))
    if poly.is_empty or poly.area <= 0:
        return None
    if poly.geom_type != "Polygon":  # a self-touching outline: its biggest piece is the junction
        poly = max(getattr(poly, "geoms", [poly]), key=lambda g: g.area)
        if poly.geom_type != "Polygon":
            return None
    return poly


def _signed_distance_m(poly: Polygon, xy_m: np.ndarray) -> float:
    """Distance to the outline's boundary, negative inside."""
    p = Point(xy_m)
    d = poly.exterior.distance(p)
    return -d if poly.contains(p) else d


def check_intersection(inter: Intersection, tol_m: float = TOL_M) -> list[Violation]:
    """Every violation of the map model's invariants in one intersection (empty when it is sound)."""
    iid = inter.intersection_id
    poly = _outline_polygon(inter)
    if poly is None:
        return [Violation(iid, "nodes", "outline", "the outline is not an area (fewer than 3 distinct corners)",
                          np.asarray(inter.outline_xy_m, dtype=float).reshape(-1, 2))]
    core = poly.buffer(-tol_m)
    reach = poly.buffer(tol_m)
    out: list[Violation] = []

    def inside(kind: str, element: str, line_xy: np.ndarray) -> None:
        piece = LineString(line_xy).intersection(core)
        if piece.length > 0:
            out.append(Violation(iid, "inside", element, f"{kind} line runs {piece.length:.1f} m through the "
                                 f"intersection's outline", np.asarray(line_xy)))

    for g in inter.goals:
        inside("goal", g.goal_id, g.line_xy_m)
    for e in inter.entrances:
        inside("entrance", e.entrance_id, e.line_xy_m)

    lanes_of_entrance: dict[str, list] = {}
    for v in inter.lanes:
        lanes_of_entrance.setdefault(v.entrance_id, []).append(v)
    for g in inter.goals:
        off = LineString(g.line_xy_m).distance(poly.exterior)
        if off > tol_m:
            out.append(Violation(iid, "leaves", g.goal_id, f"goal line lies {off:.1f} m from the outline",
                                 g.line_xy_m))
            continue
        for v in inter.lanes_of(g.goal_id):
            before = _signed_distance_m(poly, point_at_s(v.centerline_xy_m, v.exit_s_m - PROBE_M)[0])
            after = _signed_distance_m(poly, point_at_s(v.centerline_xy_m, v.exit_s_m + PROBE_M)[0])
            if after < -tol_m or after <= before:
                out.append(Violation(iid, "leaves", g.goal_id, f"virtual lane {v.lane_id} does not move out of "
                                     f"the outline across the goal line ({before:+.1f} m -> {after:+.1f} m from "
                                     "its edge, negative inside)",
                                     _slice(v, v.exit_s_m - PROBE_M, v.exit_s_m + PROBE_M)))
                break
            back = _part(v, v.exit_s_m + PROBE_M, v.exit_s_m + CLUSTER_JOIN_M).intersection(core)
            if back.length > 0:
                out.append(Violation(iid, "leaves", g.goal_id, f"virtual lane {v.lane_id} comes back into the "
                                     f"outline within {CLUSTER_JOIN_M:.0f} m of the goal line: the road leads "
                                     "into this junction again", _part_xy(v, v.exit_s_m, v.exit_s_m + CLUSTER_JOIN_M)))
                break
    for e in inter.entrances:
        off = LineString(e.line_xy_m).distance(poly.exterior)
        if off > tol_m:
            out.append(Violation(iid, "enters", e.entrance_id, f"entrance line lies {off:.1f} m from the outline",
                                 e.line_xy_m))
            continue
        for v in lanes_of_entrance.get(e.entrance_id, ()):
            before = _signed_distance_m(poly, point_at_s(v.centerline_xy_m, v.entry_s_m - PROBE_M)[0])
            after = _signed_distance_m(poly, point_at_s(v.centerline_xy_m, v.entry_s_m + PROBE_M)[0])
            if before < -tol_m or after >= before:
                out.append(Violation(iid, "enters", e.entrance_id, f"virtual lane {v.lane_id} does not move "
                                     f"into the outline across the entrance line ({before:+.1f} m -> {after:+.1f} "
                                     "m from its edge, negative inside)",
                                     _slice(v, v.entry_s_m - PROBE_M, v.entry_s_m + PROBE_M)))
                break
            back = _part(v, v.entry_s_m - CLUSTER_JOIN_M, v.entry_s_m - PROBE_M).intersection(core)
            if back.length > 0:
                out.append(Violation(iid, "enters", e.entrance_id, f"virtual lane {v.lane_id} comes from inside "
                                     f"the outline within {CLUSTER_JOIN_M:.0f} m of the entrance: the road comes "
                                     "from this junction already", _part_xy(v, v.entry_s_m - CLUSTER_JOIN_M, v.entry_s_m)))
                break

    for v in inter.lanes:
        part = _part_xy(v, v.entry_s_m, v.exit_s_m)
        if len(part) < 2:
            continue
        outside = LineString(part).difference(reach)
        if outside.length > MIN_OUTSIDE_M:
            out.append(Violation(iid, "nodes", v.lane_id, f"virtual lane runs {outside.length:.1f} m of its "
                                 f"junction part outside the outline", part))
    return out


def _slice(lane, s_from_m: float, s_to_m: float) -> np.ndarray:
    return point_at_s(lane.centerline_xy_m, np.linspace(s_from_m, s_to_m, 7))


def _part_xy(lane, s_from_m: float, s_to_m: float) -> np.ndarray:
    """(P, 2) the centreline between two arc lengths (clamped to its ends), every vertex kept."""
    s = arc_length_m(lane.centerline_xy_m)
    lo, hi = max(s_from_m, 0.0), min(s_to_m, s[-1])
    inner = lane.centerline_xy_m[(s > lo) & (s < hi)]
    return np.concatenate([point_at_s(lane.centerline_xy_m, lo), inner, point_at_s(lane.centerline_xy_m, hi)])


def _part(lane, s_from_m: float, s_to_m: float) -> LineString:
    return LineString(_part_xy(lane, s_from_m, s_to_m))


def check_map(intersections: Sequence[Intersection], tol_m: float = TOL_M) -> list[Violation]:
    """The violations of every intersection of one map, and of the map as a whole (one junction read as
    several): an exit that leads into another intersection's outline within CLUSTER_JOIN_M, or one that
    leads round a ring into another with no road back (a roundabout's nodes are one intersection)."""
    out = [v for inter in intersections for v in check_intersection(inter, tol_m)]
    cores = [p.buffer(-tol_m) if (p := _outline_polygon(i)) is not None else None for i in intersections]
    hops: dict[tuple[int, int], list[tuple[str, np.ndarray]]] = {}  # (a, b): a's goal and the way into b
    for a, inter in enumerate(intersections):
        for v in inter.lanes:
            ahead_xy = _part_xy(v, v.exit_s_m, np.inf)
            ahead = LineString(ahead_xy)
            for b, core in enumerate(cores):
                if b != a and core is not None and not core.is_empty and ahead.intersects(core):
                    s_in = float(np.min(project_to_polyline(shapely.get_coordinates(ahead.intersection(core)),
                                                            v.centerline_xy_m)[0]))
                    hops.setdefault((a, b), []).append((v.goal_id, _part_xy(v, v.exit_s_m, s_in)))
    ring_sign = -1.0 if intersections and intersections[0].driving_side == DrivingSide.LEFT else 1.0  # rings turn left
    for (a, b), ways in sorted(hops.items()):
        name_a, name_b = intersections[a].intersection_id, intersections[b].intersection_id
        near = [(g, xy) for g, xy in ways if arc_length_m(xy)[-1] <= CLUSTER_JOIN_M]
        turns = [(g, xy, _turn_deg(xy)) for g, xy in ways]
        ring = [(g, xy, t) for g, xy, t in turns if ring_sign * t >= RING_TURN_DEG] if (b, a) not in hops else []
        if near:
            g, xy = near[0]
            out.append(Violation(name_a, "nodes", g, f"exit leads into intersection {name_b} within "
                                 f"{CLUSTER_JOIN_M:.0f} m: one junction read as two", xy))
        elif ring:
            g, xy, t = ring[0]
            out.append(Violation(name_a, "nodes", g, f"exit leads round a ring ({abs(t):.0f} deg in "
                                 f"{arc_length_m(xy)[-1]:.0f} m, one way) into intersection {name_b}: one "
                                 "roundabout read as several", xy))
    return out


RING_TURN_DEG = 45.0  # a one-way road bending this much (to the left, right-hand traffic) between two junctions


def _turn_deg(xy_m: np.ndarray) -> float:
    """How far a polyline turns, end to end (positive: counter-clockwise)."""
    heading = np.arctan2(np.diff(xy_m[:, 1]), np.diff(xy_m[:, 0]))
    return float(np.degrees(np.sum(wrap_angle(np.diff(heading)))))


def source_faults(graph, violations: Sequence[Violation], near_m: float = 3.0) -> list[Violation]:
    """The violations, each with `source_fault` naming the source lanes drawn wrong within near_m of it: a
    lane with no successor (no predecessor) whose end (start) lies there, on a lane it is not linked to or
    on none (the lane after it is missing). `graph` is the map's netgen.lanegraph.LaneGraph."""
    from dataclasses import replace

    lanes = graph.lanes
    ids = list(lanes)
    tree = shapely.STRtree([lanes[i].polygon for i in ids])
    out = []
    for v in violations:
        xy = np.asarray(v.xy_m, dtype=float).reshape(-1, 2)
        shape = LineString(xy) if len(xy) > 1 else Point(xy[0])
        where = shape.buffer(near_m)
        faults = []
        for k in sorted(tree.query(where, predicate="intersects")):
            lane = lanes[ids[k]]
            for missing, at, what in ((not lane.successors, lane.centerline_xy_m[-1], "successor"),
                                      (not lane.predecessors, lane.centerline_xy_m[0], "predecessor")):
                if not missing or ids[k].endswith(("^", "$")) or shape.distance(Point(at)) > near_m:
                    continue
                under = [ids[j] for j in tree.query(Point(at).buffer(0.2), predicate="within")] + \
                    [ids[j] for j in tree.query(Point(at), predicate="intersects")
                     if lanes[ids[j]].polygon.buffer(-0.2).contains(Point(at))]
                under = sorted({u for u in under if u != ids[k]})
                side = "ends" if what == "successor" else "starts"
                faults.append(f"lane {ids[k]} has no {what} and {side} on lane {', '.join(under[:3])}" if under
                              else f"lane {ids[k]} has no {what} (the lane {'after' if side == 'ends' else 'before'} "
                              "it is missing or cropped off)")
        out.append(replace(v, source_fault="; ".join(faults)) if faults else v)
    return out


HIGHLIGHT_COLOR = "#e8000b"
PLOT_RADIUS_M = 120.0


def draw_violations(ax, inter: Intersection, violations: Sequence[Violation],
                    road_polygons: Sequence[np.ndarray] | None = None) -> None:
    """The junction as `netgen show` draws it, each offending element over it in thick red, named."""
    from netgen.show import draw_intersection

    draw_intersection(ax, inter, road_polygons, label_lanes=False)
    for k, v in enumerate(violations):
        xy = np.asarray(v.xy_m, dtype=float).reshape(-1, 2)
        ax.plot(xy[:, 0], xy[:, 1], color=HIGHLIGHT_COLOR, linewidth=4.5, alpha=0.75, solid_capstyle="round", zorder=8)
        ax.text(*xy[len(xy) // 2], f"{k + 1}", fontsize=8, fontweight="bold", color="white", ha="center",
                va="center", zorder=9, bbox=dict(boxstyle="circle,pad=0.2", facecolor=HIGHLIGHT_COLOR, edgecolor="none"))
    # Frame the highlights too: an exit that leads into a neighbour reaches beyond the junction's own view.
    pts = np.concatenate([np.asarray(v.xy_m, dtype=float).reshape(-1, 2) for v in violations]) if violations else None
    if pts is not None:
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        ax.set_xlim(min(x0, pts[:, 0].min() - 10), max(x1, pts[:, 0].max() + 10))
        ax.set_ylim(min(y0, pts[:, 1].min() - 10), max(y1, pts[:, 1].max() + 10))
    lines = [f"{k + 1}: {v.invariant} {v.element}" + (" (source fault)" if v.source_fault else "")
             for k, v in enumerate(violations[:8])]
    if len(violations) > 8:
        lines.append(f"... {len(violations) - 8} more")
    ax.text(0.01, 0.01, "\n".join(lines), transform=ax.transAxes, fontsize=6, va="bottom", ha="left", zorder=10,
            bbox=dict(boxstyle="round,pad=0.3", facecolor="white", edgecolor=HIGHLIGHT_COLOR, alpha=0.9))


def write_violation_figure(out_path: Path, inter: Intersection, violations: Sequence[Violation],
                           road_polygons: Sequence[np.ndarray] | None = None, dpi: int = 130) -> Path:
    """One PNG of an intersection with its violations highlighted."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(7.0, 6.0))
    FigureCanvasAgg(fig)
    draw_violations(fig.add_subplot(1, 1, 1), inter, violations, road_polygons)
    fig.tight_layout()
    with atomic_path(Path(out_path)) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi)
    return Path(out_path)


def figure_name(intersection_id: str) -> str:
    return "".join(c if c.isalnum() or c in "_.-" else "_" for c in intersection_id) + ".png"


def catalogue_nets(path: Path) -> list[tuple[Path, str]] | None:
    """(net, junction) of every entry of a library catalogue.json; None when the file is not one."""
    try:
        data = load_json(Path(path), what="a catalogue")  # bounded, UTF-8, nesting checked
    except InputError:
        return None
    items = data.get("intersections") if isinstance(data, dict) else None
    if not isinstance(items, list) or not all(isinstance(i, dict) and "net" in i and "junction" in i for i in items):
        return None
    return [(Path(path).parent / str(i["net"]), str(i["junction"])) for i in items]


def register(subparsers) -> None:
    """Add `check` to the netgen command line."""
    p = subparsers.add_parser(
        "check", help="check a map's intersections against the map model's invariants",
        description="Read every intersection of a map (SUMO, Lanelet2, CommonRoad, Argoverse 2, map-model JSON, or "
        "a library catalogue.json: each junction it lists) and check the invariants of the map model: no goal "
        "line or entrance inside the outline (inside), every exit leaves and every entrance enters the "
        "junction (leaves, enters), the outline and the exits describe the same nodes (nodes). Prints one line "
        "per violation; exit code 1 when there is any. Example: netgen check map.osm --plot-dir check_figs",
        formatter_class=DefaultsHelpFormatter)
    p.add_argument("map", type=Path, metavar="MAP", help="a map file, or a library catalogue.json")
    p.add_argument("--junction", metavar="ID", default=None, help="check only this intersection (as `netgen show` "
                   "names it)")
    p.add_argument("--plot-dir", type=Path, metavar="DIR", default=None,
                   help="write one PNG per violating intersection into DIR, the offending elements in red")
    p.set_defaults(func=_cmd_check)


def _cmd_check(args: argparse.Namespace) -> int:
    from netgen.load import lane_graph, lane_polygons, load_intersections

    listed = catalogue_nets(args.map) if args.map.name == "catalogue.json" else None
    if listed is not None and args.junction is not None:
        raise InputError(f"{args.map}: --junction names one junction of one map, not of a catalogue")
    if args.plot_dir is not None and args.plot_dir.exists() and not args.plot_dir.is_dir():
        raise InputError(f"--plot-dir {args.plot_dir}: exists and is not a folder")
    maps = [(net, [junction]) for net, junction in listed] if listed is not None else [(args.map, [args.junction])]
    checked = bad = 0
    for path, junctions in maps:
        inters = [i for j in junctions for i in load_intersections(path, j)]
        violations = check_map(inters)
        graph = lane_graph(path) if violations else None
        violations = source_faults(graph, violations) if graph is not None else violations
        checked += len(inters)
        for v in violations:
            print(v.line(str(path)))
        by_id: dict[str, list[Violation]] = {}
        for v in violations:
            by_id.setdefault(v.intersection_id, []).append(v)
        bad += len(by_id)
        if args.plot_dir is not None and by_id:
            with output_dir(args.plot_dir) as folder:
                for inter in inters:
                    if inter.intersection_id in by_id:
                        polys = lane_polygons(path, inter.center_xy_m, PLOT_RADIUS_M)
                        out = write_violation_figure(folder / figure_name(inter.intersection_id), inter,
                                                     by_id[inter.intersection_id], polys)
                        print(f"wrote {out}")
    print(f"netgen check: {checked} intersection(s), {bad} with violations")
    return 1 if bad else 0
