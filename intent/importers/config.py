"""One config per import command: the map-model build and the map-matching thresholds, nested."""

from __future__ import annotations

from dataclasses import dataclass, field

from netgen.lanegraph import BuildConfig
from intent.importers.matching import MatchConfig


@dataclass(frozen=True)
class Av2ImportConfig:
    """`intent import av2`."""

    build: BuildConfig = field(default_factory=BuildConfig)
    match: MatchConfig = field(default_factory=MatchConfig)
    include_ego: bool = True  # the ego vehicle drives through the junction too (its pose track)


@dataclass(frozen=True)
class InteractionImportConfig:
    """`intent import interaction`."""

    build: BuildConfig = field(default_factory=BuildConfig)
    match: MatchConfig = field(default_factory=MatchConfig)
    projection: str = "auto"  # auto | utm0 (UTM at origin (0, 0), INTERACTION) | local (about the map centroid)
