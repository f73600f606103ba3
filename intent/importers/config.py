"""One config per import command: the map-model build and the map-matching thresholds, nested."""

from __future__ import annotations

from dataclasses import dataclass, field

from netgen.lanegraph import BuildConfig
from netgen.config import AT_LEAST_ONE, COUNT, NON_NEGATIVE, POSITIVE, Range, check_fields
from netgen.options import long_flag
from intent.importers.matching import MatchConfig

_ANGLE_DEG = Range(0.0, 180.0)
# Every numeric field of the nested build and match configs; the importers' flags are their bare names.
IMPORT_RANGES: dict[str, Range] = {
    "build.extend_m": POSITIVE,
    "build.step_m": Range(0.01, 10.0),  # finer would resample every lane into millions of points
    "build.same_road_heading_deg": _ANGLE_DEG,
    "build.same_road_gap_m": NON_NEGATIVE,
    "build.min_goals_per_entrance": AT_LEAST_ONE,
    "build.uturn_heading_deg": _ANGLE_DEG,
    "build.fill_gaps_m": NON_NEGATIVE,
    "match.near_m": POSITIVE,
    "match.max_lateral_m": POSITIVE,
    "match.max_heading_err_deg": Range(0.0, 180.0, lo_open=True),
    "match.goal_line_margin_m": NON_NEGATIVE,
    "match.max_upstream_m": POSITIVE,
    "match.min_frames_before_entry": COUNT,
    "match.min_frames": AT_LEAST_ONE,
}


def flag(name: str) -> str:
    """The import option of a (dotted) field: its bare name, `--near-m` for `match.near_m`."""
    return long_flag(name.rpartition(".")[2])


def _check(cfg) -> None:
    """Before any file is read: RangeError (an InputError) naming the flag, e.g. `--near-m`."""
    check_fields(cfg, IMPORT_RANGES, flag)


@dataclass(frozen=True)
class Av2ImportConfig:
    """`intent import av2`."""

    build: BuildConfig = field(default_factory=BuildConfig)
    match: MatchConfig = field(default_factory=MatchConfig)
    include_ego: bool = True  # the ego vehicle drives through the junction too (its pose track)

    def __post_init__(self) -> None:
        _check(self)


@dataclass(frozen=True)
class InteractionImportConfig:
    """`intent import interaction`."""

    build: BuildConfig = field(default_factory=BuildConfig)
    match: MatchConfig = field(default_factory=MatchConfig)
    # auto | utm0 (UTM at origin (0, 0), INTERACTION) | local (about the map centroid) | mercator, utm, tangent:
    # about the origin of the tracks' meta_data.csv (auto takes mercator there: TAF-BW's scaled spherical Mercator)
    projection: str = "auto"

    def __post_init__(self) -> None:
        _check(self)


@dataclass(frozen=True)
class CommonRoadImportConfig:
    """`intent import commonroad`."""

    build: BuildConfig = field(default_factory=BuildConfig)
    # NGSIM windows are 1 to 13 s long: most vehicles are seen only for part of their pass.
    match: MatchConfig = field(default_factory=lambda: MatchConfig(keep_started_inside=True))

    def __post_init__(self) -> None:
        _check(self)
