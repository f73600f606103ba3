"""`netgen show`: a junction drawn as the paper's Figure 1 (exit goals, goal lines, virtual lanes).

`draw_intersection(ax, intersection, road_polygons)` draws onto any matplotlib Axes and is what
other commands reuse; matplotlib is imported lazily and pyplot never, so importing this module
changes no global state.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from netgen.cli_util import DefaultsHelpFormatter
from netgen.options import add_options, read_options
from netgen.config import config_field
from netgen.errors import InputError
from netgen.geometry import arc_length_m, offset_polyline, point_at_s
from netgen.intersection import Intersection
from netgen.io import FIGURE, atomic_path, check_output_file

ROAD_FACE = "#dcdcdc"
JUNCTION_FACE = "#c9c9c9"
BOUNDARY_COLOR = "black"  # goal line end on the road boundary (paper Fig. 1: black)
SEPARATOR_COLOR = "#1f4fd1"  # goal line end on the direction separator (paper Fig. 1: blue)
TITLE_ID_CHARS = 40
CONNECTOR_MARGIN_M = 12.0  # how much of the approach and exit to draw around each connector
CLUSTER_PATH_GAP_M = 0.7  # a cluster's paths to neighbouring exits are drawn this far apart


def goal_colors(count: int) -> list:
    """One distinct colour per exit goal (tab10, then tab20 for busier junctions)."""
    from matplotlib import colormaps

    cmap = colormaps["tab10" if count <= 10 else "tab20"]
    return [cmap(j % cmap.N) for j in range(count)]


def _slice_by_arc(xy_m: np.ndarray, s_from_m: float, s_to_m: float) -> np.ndarray:
    s = arc_length_m(xy_m)
    keep = (s >= s_from_m) & (s <= s_to_m)
    return xy_m[keep] if keep.sum() >= 2 else xy_m


def view_bounds(intersection: Intersection, margin_m: float = 20.0) -> tuple[float, float, float, float]:
    """(xmin, xmax, ymin, ymax) framing the connectors, goal lines and entrances."""
    pts = [intersection.outline_xy_m.reshape(-1, 2), intersection.center_xy_m.reshape(1, 2)]
    pts += [g.line_xy_m for g in intersection.goals] + [e.line_xy_m for e in intersection.entrances]
    for v in intersection.lanes:
        pts.append(_slice_by_arc(v.centerline_xy_m, v.entry_s_m - CONNECTOR_MARGIN_M, v.exit_s_m + CONNECTOR_MARGIN_M))
    xy = np.concatenate(pts, axis=0)
    lo, hi = xy.min(axis=0) - margin_m, xy.max(axis=0) + margin_m
    return float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1])


def draw_intersection(ax, intersection: Intersection, road_polygons: Sequence[np.ndarray] | None = None,
                      *, label_lanes: bool = True, title: bool = True) -> list:
    """Draw one junction on `ax` (paper Fig. 1 style); returns the goal colours, indexed like `goals`."""
    from matplotlib.patches import FancyArrow, Polygon

    colors = goal_colors(len(intersection.goals))
    for poly in road_polygons or ():
        ax.add_patch(Polygon(poly, closed=True, facecolor=ROAD_FACE, edgecolor="none", zorder=0))
    outline = intersection.outline_xy_m.reshape(-1, 2)
    cluster = "cluster" in intersection.meta
    if len(outline) >= 3:
        # A cluster's outline covers its ring and inner roads: under the roads, so that they show.
        ax.add_patch(Polygon(outline, closed=True, facecolor=JUNCTION_FACE, edgecolor="#555555",
                             linewidth=0.8, zorder=-1 if cluster else 1))

    goal_of = intersection.lane_goal_index
    n_goals = len(intersection.goals)
    for i, (v, j) in enumerate(zip(intersection.lanes, goal_of)):
        part = _slice_by_arc(v.centerline_xy_m, v.entry_s_m - CONNECTOR_MARGIN_M, v.exit_s_m + CONNECTOR_MARGIN_M)
        if cluster:  # paths to different exits share a ring or inner road: side by side, one offset per exit
            part = offset_polyline(part, CLUSTER_PATH_GAP_M * (j - (n_goals - 1) / 2))
        ax.plot(part[:, 0], part[:, 1], linestyle=(0, (1.5, 1.5)), color=colors[j], linewidth=1.4, zorder=3)
        if label_lanes:
            # Stagger labels along the connector so lanes sharing a path do not print on top of each other.
            frac = (0.5, 0.3, 0.7)[i % 3]
            p = point_at_s(v.centerline_xy_m, v.entry_s_m + frac * v.connector_m)[0]
            ax.text(p[0], p[1], str(i), fontsize=6, color=colors[j], ha="center", va="center", zorder=6,
                    bbox=dict(boxstyle="round,pad=0.12", facecolor="white", edgecolor="none", alpha=0.8))

    for j, (g, c) in enumerate(zip(intersection.goals, colors)):
        line = g.line_xy_m
        ax.plot(line[:, 0], line[:, 1], color=c, linewidth=3.0, solid_capstyle="butt", zorder=4)
        ax.plot(*line[0], marker="o", markersize=3, color=BOUNDARY_COLOR, zorder=5)
        ax.plot(*line[1], marker="o", markersize=3, color=SEPARATOR_COLOR, zorder=5)
        direction = np.array([np.cos(g.heading_rad), np.sin(g.heading_rad)])
        p = g.origin_xy_m + 7.0 * direction
        ax.text(p[0], p[1], g.goal_id, fontsize=9 if len(g.goal_id) <= 8 else 6, fontweight="bold", color="white", ha="center", va="center",
                zorder=7, bbox=dict(boxstyle="round,pad=0.25", facecolor=c, edgecolor="none"))

    for e in intersection.entrances:
        direction = np.array([np.cos(e.heading_rad), np.sin(e.heading_rad)])
        tip = e.line_xy_m.mean(axis=0) - 1.0 * direction
        tail = tip - 9.0 * direction
        ax.add_patch(FancyArrow(tail[0], tail[1], *(tip - tail), width=0.5, head_width=2.2, head_length=2.5,
                                length_includes_head=True, color="#333333", zorder=5))

    xmin, xmax, ymin, ymax = view_bounds(intersection)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if title:
        name = intersection.intersection_id
        name = name if len(name) <= TITLE_ID_CHARS else name[: TITLE_ID_CHARS - 3] + "..."  # SUMO cluster ids run long
        ax.set_title(f"{name}: {intersection.control.value}, "
                     f"{len(intersection.goals)} exits, {len(intersection.lanes)} virtual lanes", fontsize=10)
    return colors


@dataclass(frozen=True)
class ShowConfig:
    """How `netgen show` frames and renders the picture."""

    context_radius_m: float = config_field(150.0, "draw the road surface within this distance of the junction, "
                                                  "in metres")
    dpi: int = config_field(150, "resolution of a .png in dots per inch")
    width_in: float = config_field(7.0, "figure width in inches")


def render(net_path: Path, out_path: Path, junction_id: str | None = None, config: ShowConfig = ShowConfig()) -> Path:
    """Draw one junction of any map `load_intersection` reads into an image file (format from its suffix)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from netgen.load import lane_polygons, load_intersection

    out_path = Path(out_path)
    fmt = out_path.suffix.lstrip(".").lower() or "png"
    if fmt not in ("png", "pdf", "svg"):
        raise InputError(f"{out_path}: unsupported image format {fmt!r} (png, pdf or svg)")
    if out_path.is_dir():
        raise InputError(f"{out_path}: is a folder; give the image file, e.g. {out_path / 'junction.png'}")
    check_output_file(out_path, FIGURE, [net_path])  # never over the map, nor a file that is no image
    intersection = load_intersection(Path(net_path), junction_id)
    polys = lane_polygons(Path(net_path), intersection.center_xy_m, config.context_radius_m)

    fig = Figure(figsize=(config.width_in, config.width_in * 0.85))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    draw_intersection(ax, intersection, polys)
    fig.tight_layout()
    try:
        with atomic_path(out_path) as tmp:
            fig.savefig(tmp, format=fmt, dpi=config.dpi)
    except OSError as exc:
        raise InputError(f"{out_path}: cannot write the image ({exc.strerror})") from None
    return out_path


def register(subparsers) -> None:
    """Add `show` to the netgen command line."""
    p = subparsers.add_parser(
        "show", help="draw a junction: exit goals per colour, goal lines, virtual lanes (paper Fig. 1)",
        description="Draw one junction of a map (SUMO, Lanelet2, CommonRoad, Argoverse 2 or map-model JSON): "
        "goal lines in one colour per exit, labelled with the exit id the predictions use (black dot: road "
        "boundary, blue dot: direction separator), virtual lanes dotted in their goal's colour and labelled "
        "with their index, entrance arrows. Example: netgen show networks/synth/synth_0_000/net.net.xml -o j.png",
        formatter_class=DefaultsHelpFormatter)
    p.add_argument("net", type=Path, metavar="MAP", help="a map: SUMO .net.xml[.gz], Lanelet2 .osm, CommonRoad "
                   ".xml[.xz], Argoverse 2 log_map_archive_*.json or map-model .json")
    p.add_argument("--junction", metavar="ID", default=None,
                   help="SUMO junction id, or a cluster of nodes (A,B,C; roundabout:A; around:A:R:D), or the "
                   "intersection id the importer gives (default: the library catalogue's, else C, else the only "
                   "intersection)")
    p.add_argument("-o", "--out", type=Path, required=True, metavar="FIG", help="image file (.png, .pdf, .svg)")
    add_options(p, ShowConfig())
    p.set_defaults(func=_cmd_show)


def _cmd_show(args: argparse.Namespace) -> int:
    out = render(args.net, args.out, args.junction, read_options(args, ShowConfig()))
    print(f"wrote {out}")
    return 0
