"""The typed batch the models eat, and the one collate that pads lanes, goals and time.

A batch item is one sequence of model steps: frames `frames` (indices into one intersection's
stacked frames, every `lag`-th frame of one trajectory) of trajectory `traj` of `feats`.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np
import torch

from intent.data import IntersectionFeatures, release_pages


@dataclass
class Batch:
    """Padded tensors; `*_valid` are True on real elements. Dimensions as in intent.model."""

    lane_x: torch.Tensor  # [B, T, L, F] float
    goal_x: torch.Tensor  # [B, T, G, F] float
    lane_valid: torch.Tensor  # [B, L] bool
    goal_valid: torch.Tensor  # [B, G] bool
    lane_goal_index: torch.Tensor  # [B, L] long: goal slot of each lane (0 on padding)
    time_valid: torch.Tensor  # [B, T] bool
    goal_label: torch.Tensor  # [B] long
    lane_label: torch.Tensor  # [B, T] long, -1 where unknown or padding
    lane_unmapped: torch.Tensor  # [B, T] bool: the driven lane is known but not in the map (drop_driven_lane)
    before_entry: torch.Tensor  # [B, T] bool: the frame is before the junction entry

    def to(self, device: torch.device | str) -> "Batch":
        return Batch(**{f.name: getattr(self, f.name).to(device) for f in fields(self)})

    @property
    def size(self) -> int:
        return self.lane_x.shape[0]


@dataclass(frozen=True, eq=False)
class SequenceRef:
    feats: IntersectionFeatures
    traj: int
    frames: np.ndarray  # [T] frame indices into feats' stacked arrays


def collate(items: list[SequenceRef], *, release: bool = False) -> Batch:
    """Pad a list of sequences (from any intersections) into one Batch. With `release`, the pages of an
    intersection's memory-mapped features are handed back as soon as its items are copied, so a batch
    keeps at most one intersection's touched pages resident (intent.data.release_pages)."""
    b = len(items)
    t = max(len(it.frames) for it in items)
    n_l = max(it.feats.lane_x.shape[1] for it in items)
    n_g = max(it.feats.goal_x.shape[1] for it in items)
    f_l = items[0].feats.lane_x.shape[2]
    f_g = items[0].feats.goal_x.shape[2]
    lane_x = np.zeros((b, t, n_l, f_l), dtype=np.float32)
    goal_x = np.zeros((b, t, n_g, f_g), dtype=np.float32)
    lane_valid = np.zeros((b, n_l), dtype=bool)
    goal_valid = np.zeros((b, n_g), dtype=bool)
    lane_goal_index = np.zeros((b, n_l), dtype=np.int64)
    time_valid = np.zeros((b, t), dtype=bool)
    goal_label = np.zeros(b, dtype=np.int64)
    lane_label = np.full((b, t), -1, dtype=np.int64)
    before_entry = np.zeros((b, t), dtype=bool)
    by_junction: dict[int, list[int]] = {}  # item indices per intersection; each row is filled on its own
    for i, it in enumerate(items):
        by_junction.setdefault(id(it.feats), []).append(i)
    for members in by_junction.values():
        for i in members:
            it = items[i]
            f = it.feats
            k, L, G = len(it.frames), f.lane_x.shape[1], f.goal_x.shape[1]
            lane_x[i, :k, :L] = f.lane_x[it.frames]
            goal_x[i, :k, :G] = f.goal_x[it.frames]
            lane_valid[i, :L] = True
            goal_valid[i, :G] = True
            lane_goal_index[i, :L] = f.lane_goal_index
            time_valid[i, :k] = True
            goal_label[i] = f.goal_label[it.traj]
            lane_label[i, :k] = f.lane_label[it.frames]
            before_entry[i, :k] = f.time_to_entry_s[it.frames] > 0
        if release:
            release_pages([items[members[0]].feats])
    lane_unmapped = np.zeros((b, t), dtype=bool)
    return Batch(*(torch.from_numpy(a) for a in (lane_x, goal_x, lane_valid, goal_valid, lane_goal_index,
                                                 time_valid, goal_label, lane_label, lane_unmapped,
                                                 before_entry)))


def split_items(batch: Batch, rows_per_part: int) -> list[Batch]:
    """The batch as consecutive slices of its items, each of at most rows_per_part lanes and goals
    (at least one item); a slice keeps the batch's padding."""
    per_item = int((batch.lane_valid.sum(1) + batch.goal_valid.sum(1)).max())
    n = max(1, rows_per_part // max(1, per_item))
    return [Batch(**{f.name: getattr(batch, f.name)[i:i + n] for f in fields(batch)}) for i in range(0, batch.size, n)]


def drop_driven_lane(batch: Batch, drop: np.ndarray) -> Batch:
    """The batch with each `drop`-ed item's driven virtual lane removed from its map, as if the map
    lacked that connector: the lane is no longer valid, and its labelled frames become `lane_unmapped`."""
    drop_t = torch.as_tensor(drop, dtype=torch.bool) & (batch.lane_label >= 0).any(1)  # [B]
    if not drop_t.any():
        return batch
    driven = batch.lane_label.max(1).values.clamp_min(0)  # [B]: one driven lane per trajectory
    lane_valid = batch.lane_valid.clone()
    lane_valid[drop_t.nonzero(as_tuple=True)[0], driven[drop_t]] = False
    lane_unmapped = batch.lane_unmapped | (drop_t[:, None] & (batch.lane_label >= 0))
    lane_label = torch.where(drop_t[:, None], -1, batch.lane_label)
    return replace(batch, lane_valid=lane_valid, lane_label=lane_label, lane_unmapped=lane_unmapped)


def training_windows(feats: list[IntersectionFeatures], window_steps: int, stride_steps: int
                     ) -> np.ndarray:
    """(W, 3) rows (junction index, trajectory index, first frame) of windows at phase 0.

    Windows of `window_steps` model steps every `stride_steps` steps; the last one ends at the
    trajectory's end, and a trajectory shorter than a window gives one shorter window.
    """
    rows = []
    for j, f in enumerate(feats):
        lengths = np.diff(f.traj_start)
        steps = (lengths + f.lag - 1) // f.lag  # model steps at phase 0
        for tr, (start, m) in enumerate(zip(f.traj_start[:-1], steps)):
            firsts = list(range(0, max(1, m - window_steps + 1), stride_steps))
            if m > window_steps and firsts[-1] != m - window_steps:
                firsts.append(m - window_steps)
            rows.extend((j, tr, start + s * f.lag) for s in firsts)
    return np.asarray(rows, dtype=np.int64).reshape(-1, 3)


def window_in_zone(feats: list[IntersectionFeatures], rows: np.ndarray, window_steps: int,
                   max_time_to_entry_s: float) -> np.ndarray:
    """[W] bool: the window's last frame is at most `max_time_to_entry_s` before the junction entry."""
    in_zone = np.zeros(len(rows), dtype=bool)
    for j, f in enumerate(feats):
        sel = np.flatnonzero(rows[:, 0] == j)
        last = np.minimum(rows[sel, 2] + (window_steps - 1) * f.lag, f.traj_start[rows[sel, 1] + 1] - 1)
        in_zone[sel] = f.time_to_entry_s[last] <= max_time_to_entry_s
    return in_zone


def window_ref(feats: list[IntersectionFeatures], row: np.ndarray, window_steps: int, phase: int) -> SequenceRef:
    """One training window, shifted by `phase` frames (0 <= phase < lag) where the trajectory allows."""
    f = feats[row[0]]
    end = f.traj_start[row[1] + 1]
    first = row[2] + phase if row[2] + phase < end else row[2]
    frames = np.arange(first, min(end, first + window_steps * f.lag), f.lag)
    return SequenceRef(f, int(row[1]), frames)


def history_refs(f: IntersectionFeatures, history_steps: int | None, overlap: bool = True
                 ) -> list[tuple[SequenceRef, int]]:
    """Chunks that predict every frame once, each from at most `history_steps` model steps of history.

    Returns (chunk, keep) pairs: the chunk's predictions count from its step `keep` on. A trajectory
    is run at every phase; each phase's chain is cut into chunks of `history_steps` steps overlapping
    by `history_steps - hop`, so a counted prediction has seen between `history_steps - hop + 1` and
    `history_steps` steps (fewer only near the trajectory's start), as the training windows did.
    `overlap=False` cuts the chains end to end (keep 0), for a model that scores each step alone.
    `None` runs each chain whole (one chunk per trajectory phase).
    """
    refs = []
    for tr in range(f.n_trajectories):
        a, b = f.traj_start[tr], f.traj_start[tr + 1]
        for p in range(min(f.lag, b - a)):
            chain = np.arange(a + p, b, f.lag)
            steps = len(chain) if history_steps is None else history_steps
            hop = max(1, steps // 2) if overlap else steps
            refs.append((SequenceRef(f, tr, chain[:steps]), 0))
            for start in range(hop, len(chain) - steps + hop, hop):
                refs.append((SequenceRef(f, tr, chain[start:start + steps]), steps - hop))
    return refs


def history_segments(f: IntersectionFeatures, history_steps: int, segment_steps: int
                     ) -> list[tuple[SequenceRef, int]]:
    """The chains of history_refs cut into segments for IntentModel.forward_history, which runs every
    live history chunk of a segment at once: (segment, keep) pairs predicting every frame once.

    A segment of `segment_steps` steps starts at a chunk start (a multiple of hop = history_steps // 2)
    and its predictions count from step `keep` on: 0 for a chain's first, history_steps - hop for the
    others, whose first steps only build the history their counted chunk needs. So segments overlap
    by history_steps - hop steps, and `segment_steps - history_steps` must be a multiple of hop.
    """
    hop = max(1, history_steps // 2)
    if segment_steps < history_steps or (segment_steps - history_steps) % hop:
        raise ValueError(f"segment_steps {segment_steps}: at least history_steps {history_steps}, "
                         f"and longer by a multiple of {hop}")
    warm = history_steps - hop  # steps a segment runs before its first counted step
    advance = segment_steps - warm
    refs = []
    for tr in range(f.n_trajectories):
        a, b = f.traj_start[tr], f.traj_start[tr + 1]
        for p in range(min(f.lag, b - a)):
            chain = np.arange(a + p, b, f.lag)
            refs.append((SequenceRef(f, tr, chain[:segment_steps]), 0))
            for start in range(advance, len(chain) - warm, advance):
                refs.append((SequenceRef(f, tr, chain[start:start + segment_steps]), warm))
    return refs
