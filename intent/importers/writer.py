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
# 0.5: junctions joined by a lane under 20 m are one intersection (netgen.intersection.CLUSTER_JOIN_M)
IMPORTER_VERSION = "0.5.0"
# What --overwrite replaces in a dataset folder (the intent feature cache goes with the shards it was
# computed from); anything else there is carried over into the new dataset.
DATASET_ENTRIES = ("manifest.json", "maps", "frames", ".intent_cache")


def trajectory_columns(m: Match) -> dict[str, np.ndarray | list]:
    """FRAME_SCHEMA columns of one matched trajectory (real data: recorded = true state)."""
    t = m.track
    n = len(t.timestamp_s)
    accel = np.gradient(t.speed_mps, t.timestamp_s) if n > 1 else np.zeros(n)
    curved = is_curved(t.heading_rad)
    return {
        "intersection_id": [m.intersection_id] * n,
        "trajectory_id": [f"{m.intersection_id}/{t.track_id}"] * n,
        "frame": np.arange(n, dtype=np.int32),
        "timestamp_s": t.timestamp_s,
        "x_m": t.xy_m[:, 0], "y_m": t.xy_m[:, 1], "heading_rad": t.heading_rad,
        "speed_mps": t.speed_mps, "accel_mps2": accel,
        "x_true_m": t.xy_m[:, 0], "y_true_m": t.xy_m[:, 1], "heading_true_rad": t.heading_rad,
        "source_lane_id": m.source_lane_ids,
        "dist_to_entry_m": m.dist_to_entry_m, "time_to_entry_s": m.time_to_entry_s,
        "goal_id": [m.goal_id] * n, "lane_label_id": [m.lane_id] * n,
        "vehicle_class": [t.vehicle_class] * n, "is_curved": np.full(n, curved),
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
            cols = [trajectory_columns(m) for m in ms]
            table = frames_table({k: np.concatenate([np.asarray(c[k]) for c in cols]) for k in cols[0]})
            write_shard(stage, inter, table)
            manifest.intersections[inter.intersection_id] = {
                "split": "all", "source": sources.get(inter.intersection_id, inter.source),
                "trajectories": len(ms), "frames": int(table.num_rows),
                "curved": (curved := int(sum(bool(c["is_curved"][0]) for c in cols))), "straight": len(ms) - curved,
                "goals": len(inter.goals), "virtual_lanes": len(inter.lanes),
                "virtual_lanes_driven": len({m.lane_id for m in ms})}
        write_manifest(stage, manifest)
    return manifest
