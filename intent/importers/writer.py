"""Matched tracks -> the shared dataset layout (simgen.dataset): one shard per intersection, split "all"."""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path

import numpy as np

from intent.importers.matching import Match
from netgen.errors import InputError
from netgen.intersection import Intersection
from netgen.io import holds_output, replaced_folder
from simgen.dataset import Manifest, holds_dataset, is_curved, frames_table, write_manifest, write_shard

# 0.2: frames carry source_lane_id; 0.3: AV2 lane links read from both ends; 0.4: tracks with NaN states are
# dropped (non_finite_state), the closest approach is measured to the lane lines (a drop reason can move);
# 0.5: junctions joined by a lane under 20 m are one intersection (netgen.intersection.CLUSTER_JOIN_M);
# 0.6: a track lost inside the junction on one exit's lanes is kept (simgen.label.ends_on_lanes), tracks are
# cut after a step no vehicle drives, the lane-graph outline is the connectors' area, TAF-BW's variant read;
# 0.7: in lane graphs a ring of lanes is one roundabout intersection whatever its lanes are called, with every
# junction within one queue of it (netgen.lanegraph.ring_lanes)
IMPORTER_VERSION = "0.7.0"
# What --overwrite replaces in a dataset folder (the intent feature cache goes with the shards it was
# computed from); anything else there is carried over into the new dataset.
DATASET_ENTRIES = ("manifest.json", "maps", "frames", ".intent_cache")


def trajectory_columns(m: Match) -> dict[str, np.ndarray | list]:
    """FRAME_SCHEMA columns of one matched trajectory (real data: recorded = true state)."""
    return shard_columns([m])


def shard_columns(ms: list[Match]) -> dict[str, np.ndarray]:
    """FRAME_SCHEMA columns of matched trajectories, one after the other (real data: recorded = true state)."""
    n = np.array([len(m.track.timestamp_s) for m in ms])
    starts = np.cumsum(n) - n

    def joined(arrays) -> np.ndarray:
        return np.concatenate(list(arrays)) if ms else np.zeros(0)

    def each(values) -> np.ndarray:  # one value per trajectory, repeated over its frames
        return np.repeat(np.array(list(values), dtype=object), n)

    xy = joined(m.track.xy_m for m in ms).reshape(-1, 2)
    heading = joined(m.track.heading_rad for m in ms)
    curved = [is_curved(m.track.heading_rad) for m in ms]
    return {
        "intersection_id": each(m.intersection_id for m in ms),
        "trajectory_id": each(f"{m.intersection_id}/{m.track.track_id}" for m in ms),
        "frame": (np.arange(int(n.sum())) - np.repeat(starts, n)).astype(np.int32),
        "timestamp_s": joined(m.track.timestamp_s for m in ms),
        "x_m": xy[:, 0], "y_m": xy[:, 1], "heading_rad": heading,
        "speed_mps": joined(m.track.speed_mps for m in ms),
        "accel_mps2": joined(np.gradient(m.track.speed_mps, m.track.timestamp_s) if len(m.track.timestamp_s) > 1
                             else np.zeros(len(m.track.timestamp_s)) for m in ms),
        "x_true_m": xy[:, 0], "y_true_m": xy[:, 1], "heading_true_rad": heading,
        "source_lane_id": joined(np.asarray(m.source_lane_ids, dtype=object) for m in ms),
        "dist_to_entry_m": joined(m.dist_to_entry_m for m in ms), "time_to_entry_s": joined(m.time_to_entry_s for m in ms),
        "goal_id": each(m.goal_id for m in ms), "lane_label_id": each(m.lane_id for m in ms),
        "vehicle_class": each(m.track.vehicle_class for m in ms), "is_curved": np.repeat(np.array(curved, dtype=bool), n),
    }


def check_import_out(out_dir: Path, overwrite: bool) -> None:
    """InputError unless out_dir is free, or holds a dataset and overwrite is set: never write into anything else."""
    if holds_output(out_dir, holds_dataset, "dataset (manifest.json)") and not overwrite:
        raise InputError(f"{out_dir}: already holds a dataset (pass --overwrite to replace it)")


def write_import(out_dir: Path, *, generator: str, config, step_length_s: float,
                 sources: dict[str, str], intersections: list[Intersection], matches: list[Match],
                 dropped: dict[str, int], overwrite: bool = False) -> Manifest:
    """Write maps, frames and manifest; every intersection gets split "all" and its counts.

    The dataset is built beside out_dir and swapped in at the end: a failed import leaves the old one as it was.
    """
    out_dir = Path(out_dir)
    check_import_out(out_dir, overwrite)
    if not matches:
        reasons = ", ".join(f"{k} {v}" for k, v in sorted(dropped.items())) or "no tracks"
        raise InputError(f"{out_dir}: no track could be matched to any intersection ({reasons}); nothing written")
    manifest = Manifest(generator=generator, generator_version=IMPORTER_VERSION, config=asdict(config), seed=None,
                        step_length_s=step_length_s, dropped=dict(sorted(dropped.items())))
    by_inter: dict[str, list[Match]] = {}
    for m in matches:
        by_inter.setdefault(m.intersection_id, []).append(m)
    # Intersections no track passed are listed, not written: a shard without trajectories evaluates nothing.
    manifest.config["intersections_without_tracks"] = sorted(i.intersection_id for i in intersections
                                                             if i.intersection_id not in by_inter)
    with replaced_folder(out_dir, DATASET_ENTRIES) as stage:
        for inter in intersections:
            ms = sorted(by_inter.get(inter.intersection_id, []), key=lambda m: m.track.track_id)
            if not ms:
                continue
            cols = shard_columns(ms)
            table = frames_table(cols)
            write_shard(stage, inter, table)
            manifest.intersections[inter.intersection_id] = {
                "split": "all", "source": sources.get(inter.intersection_id, inter.source),
                "trajectories": len(ms), "frames": int(table.num_rows),
                "curved": (curved := int(np.sum(cols["is_curved"][cols["frame"] == 0]))), "straight": len(ms) - curved,
                "goals": len(inter.goals), "virtual_lanes": len(inter.lanes),
                "virtual_lanes_driven": len({m.lane_id for m in ms})}
        write_manifest(stage, manifest)
    return manifest
