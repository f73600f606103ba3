"""Run a model over trajectories and score every frame.

The GRU runs at the model rate: with `lag` frames per model step a trajectory is run `lag` times
(phases 0..lag-1), so every recorded frame gets a prediction made from its own causal history.
That history is bounded by the training window (`history_steps`, see intent.batch.history_refs):
the GRU never runs longer than it was trained to, and a prediction does not depend on how long
ago the track began, as on a real vehicle whose tracks start anywhere.

A model with a GRU runs those chunks through IntentModel.forward_history, a chain segment at a
time (intent.batch.history_segments): every frame's embeddings and attentions once, the recurrence
once per live chunk, as the stream shares them. The probabilities are those of each chunk through
the model's forward on its own (tests/test_eval_fast.py holds them to 1e-6).
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pyarrow as pa
import torch

from netgen.errors import InputError
from intent.batch import Batch, collate, history_refs, history_segments
from intent.data import IntersectionFeatures, frame_columns, load_split, release_pages
from intent.metrics import HEADLINE_MAX_TIME_TO_ENTRY_S, layout_of, summarize
from intent.model import IntentModel, Output, goal_log_probs
from intent.threads import use_threads
from intent.reachability_metrics import unreachable_exit
from netgen.config import NON_NEGATIVE, check_range
from simgen.dataset import read_map, trajectory_frames
from simgen.stats import lane_exits

# Lanes and goals of a batch's items at one model step: the tensors of a step then stay in a core's
# cache. Far more (the 1,024 chunks of 41 lanes of the earlier per-chunk batches) spill to memory: a
# GRU step took twice as long a row at 16k rows as at 1k; far fewer pay the overhead of each operation.
EVAL_ROWS_PER_STEP = 2048
EVAL_SEGMENT_STEPS = 64  # model steps per segment of a chain (at least): each repeats history_steps / 2 of the last
NON_TEMPORAL_CHUNK_STEPS = 32  # model steps per chunk of a model without a GRU


@dataclass(frozen=True, eq=False)
class FramePredictions:
    feats: IntersectionFeatures
    goal_prob: np.ndarray  # [N, G]
    lane_prob: np.ndarray | None  # [N, L]; with an unmapped slot a row sums to 1 minus its mass
    unmapped_prob: np.ndarray | None = None  # [N] the unmapped slot's mass; None without a slot
    lane_exits: np.ndarray | None = None  # [N, G] True where the frame's lane leads to goal g (frame_lane_exits)


@torch.no_grad()
def predict(model: torch.nn.Module, feats: list[IntersectionFeatures], *, history_steps: int,
            progress: bool = True, goal_readout: str | None = None) -> list[FramePredictions]:
    """Per-frame goal and lane probabilities; exits read out as `goal_readout` (default: the model's own)."""
    from tqdm import tqdm

    readout = goal_readout or model.config.goal_readout
    model.eval()
    out = []
    for f in tqdm(feats, desc="predict", unit="junction", disable=not progress, file=sys.stderr):
        goal_prob = np.zeros(f.goal_x.shape[:2], dtype=np.float32)
        lane_prob = np.zeros(f.lane_x.shape[:2], dtype=np.float32)
        unmapped_prob = np.zeros(len(f.lane_x), dtype=np.float32)
        has_lane = has_slot = True
        for batch, frames, counted in _batches(model, f, history_steps):
            result = _scores(model, batch, history_steps)
            g = goal_log_probs(result, batch, readout).exp().numpy()  # [B, T, G]
            lp = None if result.lane_logp is None else result.lane_logp.exp().numpy()  # [B, T, L]
            um = None if result.unmapped_logp is None else result.unmapped_logp.exp().numpy()  # [B, T]
            has_lane, has_slot = lp is not None, um is not None
            goal_prob[frames[counted]] = g[counted]
            if lp is not None:
                lane_prob[frames[counted]] = lp[counted]
            if um is not None:
                unmapped_prob[frames[counted]] = um[counted]
        release_pages([f])  # a split read through maps holds one intersection's pages at a time
        pred = FramePredictions(f, goal_prob, lane_prob if has_lane else None, unmapped_prob if has_slot else None)
        check_finite(pred)
        out.append(pred)
    return out


def _batches(model: torch.nn.Module, f: IntersectionFeatures, history_steps: int
             ) -> Iterator[tuple[Batch, np.ndarray, np.ndarray]]:
    """(batch, frames [B, T], counted [B, T]) covering every frame of f once: the frame index of
    each item's step, and whether its prediction counts there. A batch holds about
    EVAL_ROWS_PER_STEP lanes and goals a step, so its memory does not grow with f's frames."""
    if _steps_history(model):
        hop = max(1, history_steps // 2)
        segment = max(history_steps, history_steps + hop * -(-(EVAL_SEGMENT_STEPS - history_steps) // hop))
        refs = history_segments(f, history_steps, segment)
    else:
        # A model without a GRU (knn, mlp) scores each step alone: chains cut end to end give the same
        # predictions as one-step chunks, from far fewer Python objects.
        refs = history_refs(f, NON_TEMPORAL_CHUNK_STEPS, overlap=False)
    refs = sorted(refs, key=lambda rk: -len(rk[0].frames))  # longest first (forward_history), little padding
    per_batch = max(1, EVAL_ROWS_PER_STEP // (f.lane_x.shape[1] + f.goal_x.shape[1]))
    for i in range(0, len(refs), per_batch):
        chunk = refs[i:i + per_batch]
        t = len(chunk[0][0].frames)
        frames = np.zeros((len(chunk), t), dtype=np.int64)
        counted = np.zeros((len(chunk), t), dtype=bool)
        for b, (r, keep) in enumerate(chunk):
            frames[b, :len(r.frames)] = r.frames
            counted[b, keep:len(r.frames)] = True
        # each batch hands the pages of f's maps back: resident memory stays one batch's, not f's
        yield collate([r for r, _ in chunk], release=True), frames, counted


def _steps_history(model: torch.nn.Module) -> bool:
    """Whether the model runs a GRU through IntentModel.forward_history (not knn, not mlp)."""
    return isinstance(model, IntentModel) and bool(model.config.temporal)


def _scores(model: torch.nn.Module, batch: Batch, history_steps: int) -> Output:
    return model.forward_history(batch, history_steps) if _steps_history(model) else model(batch)


def check_finite(pred: FramePredictions) -> None:
    """InputError where a probability is NaN or inf: a recall counted from them would mean nothing."""
    for name in ("goal_prob", "lane_prob", "unmapped_prob"):
        values = getattr(pred, name)
        if values is not None and not np.isfinite(values).all():
            raise InputError(f"intersection {pred.feats.intersection_id}: the model gives non-finite "
                             f"{name.split('_')[0]} probabilities (NaN or inf weights or features)")


def subset(feats: list[IntersectionFeatures], max_trajectories: int, seed: int) -> list[IntersectionFeatures]:
    """A fixed random subset of at most max_trajectories trajectories (for quick validation)."""
    total = sum(f.n_trajectories for f in feats)
    if max_trajectories <= 0 or total <= max_trajectories:
        return feats
    rng = np.random.default_rng(seed)
    chosen = np.zeros(total, dtype=bool)
    chosen[rng.choice(total, max_trajectories, replace=False)] = True
    out, k = [], 0
    for f in feats:
        keep = np.flatnonzero(chosen[k:k + f.n_trajectories])
        k += f.n_trajectories
        if len(keep):
            out.append(select_trajectories(f, keep))
    return out


def select_trajectories(f: IntersectionFeatures, keep: np.ndarray) -> IntersectionFeatures:
    frames, new_start = trajectory_frames(f.traj_start, keep)
    return replace(f, lane_x=f.lane_x[frames], goal_x=f.goal_x[frames], traj_start=new_start,
                   trajectory_ids=f.trajectory_ids[keep], goal_label=f.goal_label[keep],
                   lane_label=f.lane_label[frames], is_curved=f.is_curved[keep],
                   dist_to_entry_m=f.dist_to_entry_m[frames], time_to_entry_s=f.time_to_entry_s[frames])


def frame_lane_exits(data_dir: Path, f: IntersectionFeatures) -> np.ndarray:
    """[N, G] simgen.stats.lane_exits of each of f's frames (no exit where the dataset records no lane)."""
    col = frame_columns(data_dir, f, ("source_lane_id",))
    return lane_exits(pa.array(col["source_lane_id"], type=pa.string()), read_map(data_dir, f.intersection_id))


def evaluate_checkpoint(data_dir: Path, split: str, checkpoint: Path, *, progress: bool = True,
                        max_time_to_entry_s: float | None = HEADLINE_MAX_TIME_TO_ENTRY_S,
                        threads: int | None = None, goal_readout: str | None = None
                        ) -> tuple[dict, list[FramePredictions]]:
    """Load a checkpoint, predict a split and summarize it; `threads` and `goal_readout` default to the run's own."""
    from intent.checkpoint import load_model
    from intent.config import TRAIN_RANGES

    if max_time_to_entry_s is not None:
        check_range("max_time_to_entry_s", max_time_to_entry_s, NON_NEGATIVE)
    if threads is not None:
        check_range("threads", threads, TRAIN_RANGES["threads"])
    model, config, _ = load_model(checkpoint)
    readout = goal_readout or config.model.goal_readout
    try:
        replace(config.model, goal_readout=readout)  # ModelConfig's own check: a readout the model can give
    except ValueError as exc:
        raise InputError(f"{checkpoint}: {exc}") from None
    use_threads(threads or config.train.threads)
    feats = load_split(data_dir, split, config.features, progress=progress)
    try:
        preds = predict(model, feats, history_steps=config.train.window_steps, progress=progress, goal_readout=readout)
    except InputError as exc:
        raise InputError(f"{checkpoint}: {exc}") from None
    preds = [replace(p, lane_exits=frame_lane_exits(data_dir, p.feats)) for p in preds]
    layouts = {p.feats.intersection_id: layout_of(read_map(data_dir, p.feats.intersection_id).meta) for p in preds}
    result = summarize(preds, split=split, model=config.model.name, max_time_to_entry_s=max_time_to_entry_s,
                       layouts=layouts)
    result["unreachable_exit"] = unreachable_exit(data_dir, preds, max_time_to_entry_s=max_time_to_entry_s)
    return {**result, "goal_readout": readout}, preds


def plot_recall_vs_entry(result: dict, path: Path) -> None:
    """Goal and lane recall against distance and time to the junction entry (two panels)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for ax, key, unit in ((axes[0], "by_dist_to_entry_m", "distance to junction entry [m]"),
                          (axes[1], "by_time_to_entry_s", "time to junction entry [s]")):
        rows = [r for r in result[key] if r["frames"]]
        labels = [f"{'<' if r['from'] is None else ''}{r['to'] if r['from'] is None else r['from']:g}"
                  + ("+" if r["to"] is None else "") for r in rows]
        x = np.arange(len(rows))
        for name, style in (("goal_recall", "o-"), ("lane_recall", "s--")):
            y = [np.nan if r[name] is None else r[name] for r in rows]
            ax.plot(x, y, style, label=name.replace("_", " "))
        ax.set_xticks(x, labels)
        ax.set_xlabel(unit + " (bin start; > 0 before entry)")
        ax.set_ylabel("top-1 recall")
        ax.grid(alpha=0.3)
        ax.invert_xaxis()  # time runs left to right: far before the junction on the left
        ax.legend(loc="lower right")
    fig.suptitle(f"{result['model']} on {result['split']}: per-frame recall vs. approach")
    fig.tight_layout()
    _save_figure(fig, path)


def plot_calibration(result: dict, path: Path) -> None:
    """Reliability diagram: accuracy against top-1 probability, goal and lane, with each bin's frame share."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.2, 4.6))
    ax.plot([0, 1], [0, 1], color="0.6", lw=1, label="calibrated")
    for name, style, color, side in (("goal", "o-", "C0", -1), ("lane", "s--", "C1", 1)):
        c = result.get(f"{name}_calibration")
        if c is None:
            continue
        rows = [b for b in c["bins"] if b["frames"]]
        ax.plot([b["confidence"] for b in rows], [b["accuracy"] for b in rows], style, color=color,
                label=f"{name} (ECE {c['ece']:.3f}, NLL {c['nll']:.3f})")
        total = sum(b["frames"] for b in rows)
        width = rows[0]["to"] - rows[0]["from"] if rows else 0.1
        ax.bar([b["from"] + width * (0.5 + side / 4) for b in rows], [b["frames"] / total for b in rows],
               width=width * 0.45, color=color, alpha=0.25)  # goal and lane side by side in each bin
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_xlabel("top-1 probability (bars: share of frames)")
    ax.set_ylabel("top-1 recall in the bin")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(f"{result['model']} on {result['split']}: calibration\n{result['frame_window']}", fontsize=9)
    fig.tight_layout()
    _save_figure(fig, path)


def _save_figure(fig, path: Path) -> None:
    """Write a figure under a temporary name, then rename (a failed write leaves the old file), and close it."""
    import matplotlib.pyplot as plt

    from netgen.io import atomic_path

    with atomic_path(Path(path)) as tmp:
        fig.savefig(tmp, dpi=110, format=Path(path).suffix.lstrip(".") or "png")
    plt.close(fig)
