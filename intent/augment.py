"""Perception noise on training windows: a share of windows gets its features recomputed from noisy tracks.

Simulated tracks are exact; real ones come from a tracker. A window drawn for noise gets white
Gaussian noise on its positions and headings, with sigmas drawn per window between 0 and the
configured maxima (trackers differ, so one model should meet several noise levels), and its lane and
goal features are recomputed by intent.features from the noisy points. A step's change features
need the frame `rate_span_steps` model steps earlier, so a window of k steps is up to k + span noisy
points: the span frames before its first step (those the trajectory has) and its k steps, each
point with one noise draw.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import torch

from netgen.intersection import Intersection
from simgen.dataset import read_map
from intent.batch import Batch, SequenceRef
from intent.data import IntersectionFeatures, frame_columns
from intent.features import trajectory_features
from intent.perception_noise import add_noise


@dataclass(frozen=True, eq=False)
class Tracks:
    """The recorded state behind one IntersectionFeatures, frame for frame in its stacking order."""

    intersection: Intersection
    xy_m: np.ndarray  # [N, 2]
    heading_rad: np.ndarray  # [N]
    timestamp_s: np.ndarray  # [N]


def load_tracks(data_dir: Path, feats: list[IntersectionFeatures]) -> dict[str, Tracks]:
    """{intersection id: Tracks} for every intersection of `feats`, read from the dataset's shards."""
    out = {}
    for f in feats:
        col = frame_columns(data_dir, f, ("timestamp_s", "x_m", "y_m", "heading_rad"))
        out[f.intersection_id] = Tracks(read_map(data_dir, f.intersection_id),
                                        np.stack([col["x_m"], col["y_m"]], axis=1).astype(float),
                                        col["heading_rad"].astype(float), col["timestamp_s"].astype(float))
    return out


def noisy_features(tracks: Tracks, refs: list[SequenceRef], position_sigma_m: np.ndarray,
                   heading_sigma_rad: np.ndarray, rng: np.random.Generator) -> list[tuple[np.ndarray, np.ndarray]]:
    """(lane [k, L, F], goal [k, G, F]) of each window of one intersection, from noisy points.

    `refs` are windows (frames one model step apart) of one intersection; window r gets noise of
    sigmas position_sigma_m[r] and heading_sigma_rad[r]. Sigma 0 gives the recorded features back.
    """
    chains, n_prev = [], []
    span = refs[0].feats.rate_span_steps
    for r in refs:
        f = r.feats
        prev = r.frames[0] - f.lag * np.arange(span, 0, -1)
        prev = prev[prev >= f.traj_start[r.traj]]  # the trajectory's first frames have fewer before them
        n_prev.append(len(prev))
        chains.append(np.concatenate([prev, r.frames]))
    points = np.concatenate(chains)  # [P] frame indices
    start = np.concatenate([[0], np.cumsum([len(c) for c in chains])]).astype(np.int64)
    owner = np.repeat(np.arange(len(refs)), np.diff(start))  # [P] window of each point
    xy, heading = add_noise(tracks.xy_m[points], tracks.heading_rad[points], rng,
                            position_sigma_m=np.asarray(position_sigma_m)[owner, None],
                            heading_sigma_rad=np.asarray(heading_sigma_rad)[owner])
    ts = tracks.timestamp_s[points]
    # each chain is its own "trajectory", one point per model step, so the changes are taken at lag span
    lane, goal = trajectory_features(tracks.intersection, xy, heading, ts, span, start,
                                     entry_s=refs[0].feats.lane_entry_s, reachability=refs[0].feats.reachability)
    lane, goal = lane.astype(np.float32), goal.astype(np.float32)  # [P, L, F], [P, G, F]
    return [(lane[a + p:b], goal[a + p:b]) for a, b, p in zip(start[:-1], start[1:], n_prev)]


def add_perception_noise(batch: Batch, refs: list[SequenceRef], noisy: np.ndarray, tracks: dict[str, Tracks],
                         rng: np.random.Generator, *, max_position_sigma_m: float, max_heading_sigma_deg: float
                         ) -> Batch:
    """The batch with the features of each `noisy` item recomputed from noisy tracks (labels stay)."""
    items = np.flatnonzero(noisy)
    if len(items) == 0:
        return batch
    scale = rng.random(len(items))  # [n] per-window noise level in [0, 1) of the maxima
    lane_x, goal_x = batch.lane_x.clone(), batch.goal_x.clone()
    by_junction: dict[str, list[int]] = {}
    for n, i in enumerate(items):
        by_junction.setdefault(refs[i].feats.intersection_id, []).append(n)
    for iid, members in by_junction.items():
        sel = items[members]
        feats = noisy_features(tracks[iid], [refs[i] for i in sel], scale[members] * max_position_sigma_m,
                               scale[members] * np.radians(max_heading_sigma_deg), rng)
        for i, (lane, goal) in zip(sel, feats):
            lane_x[i, :len(lane), :lane.shape[1]] = torch.from_numpy(lane)
            goal_x[i, :len(goal), :goal.shape[1]] = torch.from_numpy(goal)
    return replace(batch, lane_x=lane_x, goal_x=goal_x)
