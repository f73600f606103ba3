"""`intent compare`: two recipes, several seeds each, on the same frames: is B better than A?

Each checkpoint predicts the same split of one dataset (each with its own feature set), so frame i of
every run is the same frame. A recipe's recall is the mean over its seeds of the per-frame hit (top-1
exit right), in the approach window (3 s before the entry to the goal line) and inside the junction.
The interval of each recall, and of B minus A, comes from resampling whole trajectories, the same draw
for both recipes: the difference's interval is paired, so it is far narrower than two separate ones
where the recipes miss the same frames. Seeds vary the training only; the interval is over traffic.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from netgen.errors import InputError
from intent.metrics import BOOTSTRAP_DRAWS, HEADLINE_MAX_TIME_TO_ENTRY_S, frame_outcomes

WINDOWS = ("approach", "inside")  # the two frame windows every accuracy figure names


@dataclass(frozen=True)
class RunFrames:
    """One checkpoint's per-frame outcome on a split, in the split's frame order."""

    goal_ok: np.ndarray  # [N] bool: top-1 exit right
    trajectory: np.ndarray  # [N] int: one code per (intersection, trajectory), 0..n-1
    time_to_entry_s: np.ndarray  # [N]
    dist_to_entry_m: np.ndarray  # [N] > 0 before the entry


def run_frames(predictions) -> RunFrames:
    """The per-frame outcomes of intent.evaluate.predict's output."""
    o = frame_outcomes(predictions)
    new = np.r_[True, (o["junction"][1:] != o["junction"][:-1]) | (o["traj"][1:] != o["traj"][:-1])]
    return RunFrames(o["goal_ok"].astype(bool), np.cumsum(new) - 1, o["time"].astype(float), o["dist"].astype(float))


def window_mask(r: RunFrames, window: str, max_time_to_entry_s: float = HEADLINE_MAX_TIME_TO_ENTRY_S) -> np.ndarray:
    """[N] the frames of a window: `approach` (at most max_time_to_entry_s before the entry) or `inside`."""
    if window == "approach":
        return r.time_to_entry_s <= max_time_to_entry_s
    if window == "inside":
        return r.dist_to_entry_m <= 0
    raise ValueError(window)


def paired_comparison(a: list[RunFrames], b: list[RunFrames], *, draws: int = BOOTSTRAP_DRAWS, seed: int = 0,
                      max_time_to_entry_s: float = HEADLINE_MAX_TIME_TO_ENTRY_S) -> dict:
    """Per window: each recipe's recall (mean over its seeds) and each seed's, B - A, and their 95 % intervals
    from one trajectory resampling shared by both recipes."""
    runs = a + b
    if not a or not b:
        raise ValueError("each recipe needs at least one run")
    ref = runs[0]
    for r in runs[1:]:
        if len(r.goal_ok) != len(ref.goal_ok) or not np.array_equal(r.trajectory, ref.trajectory):
            raise InputError("the runs did not predict the same frames: give checkpoints of one dataset and split")
    out = {"frames_total": int(len(ref.goal_ok)), "seeds_a": len(a), "seeds_b": len(b)}
    rng = np.random.default_rng(seed)
    for window in WINDOWS:
        sel = window_mask(ref, window, max_time_to_entry_s)
        traj = ref.trajectory[sel]
        if not sel.any():
            out[window] = None
            continue
        codes, traj = np.unique(traj, return_inverse=True)
        frames = np.bincount(traj, minlength=len(codes)).astype(float)  # [n]
        hits = np.stack([np.bincount(traj, weights=r.goal_ok[sel], minlength=len(codes)) for r in runs])  # [R, n]
        pick = rng.integers(0, len(codes), size=(draws, len(codes)))  # [draws, n] the same draw for every run
        per_run = hits[:, pick].sum(axis=2) / frames[pick].sum(axis=1)  # [R, draws]
        boot_a, boot_b = per_run[:len(a)].mean(0), per_run[len(a):].mean(0)  # [draws]
        point = hits.sum(axis=1) / frames.sum()  # [R]
        pa, pb = float(point[:len(a)].mean()), float(point[len(a):].mean())
        out[window] = {
            "frames": int(sel.sum()), "trajectories": int(len(codes)),
            "a": pa, "a_ci95": _ci(boot_a), "a_seeds": [float(v) for v in point[:len(a)]],
            "b": pb, "b_ci95": _ci(boot_b), "b_seeds": [float(v) for v in point[len(a):]],
            "b_minus_a": pb - pa, "b_minus_a_ci95": _ci(boot_b - boot_a),
        }
    return out


def _ci(values: np.ndarray) -> list[float]:
    return [float(v) for v in np.percentile(values, [2.5, 97.5])]


def compare_checkpoints(data_dir: Path, split: str, a: list[Path], b: list[Path], *, progress: bool = True,
                        max_time_to_entry_s: float = HEADLINE_MAX_TIME_TO_ENTRY_S) -> dict:
    """paired_comparison of checkpoints `a` and `b` on one split of one dataset."""
    from intent.checkpoint import load_model
    from intent.data import load_split
    from intent.evaluate import predict
    from intent.threads import use_threads

    def frames_of(path: Path) -> RunFrames:
        model, config, _ = load_model(path)
        use_threads(config.train.threads)
        feats = load_split(data_dir, split, config.features, progress=progress)
        return run_frames(predict(model, feats, history_steps=config.train.window_steps, progress=progress))

    result = paired_comparison([frames_of(p) for p in a], [frames_of(p) for p in b],
                               max_time_to_entry_s=max_time_to_entry_s)
    return {"data": str(data_dir), "split": split, "a": [str(p) for p in a], "b": [str(p) for p in b],
            "max_time_to_entry_s": max_time_to_entry_s, **result}


def format_comparison(result: dict) -> str:
    """The comparison as a few lines of text."""
    lines = [f"{result['data']} ({result['split']}): A = {len(result['a'])} runs, B = {len(result['b'])} runs"]
    for window in WINDOWS:
        w = result[window]
        if w is None:
            lines.append(f"  {window}: no frames")
            continue
        lines.append(f"  {window:8s} ({w['trajectories']} trajectories, {w['frames']} frames): "
                     f"A {w['a']:.3f} ({w['a_ci95'][0]:.3f}-{w['a_ci95'][1]:.3f})  "
                     f"B {w['b']:.3f} ({w['b_ci95'][0]:.3f}-{w['b_ci95'][1]:.3f})  "
                     f"B-A {w['b_minus_a']:+.3f} ({w['b_minus_a_ci95'][0]:+.3f} to {w['b_minus_a_ci95'][1]:+.3f})")
        lines.append(f"           seeds A {', '.join(f'{v:.3f}' for v in w['a_seeds'])}; "
                     f"B {', '.join(f'{v:.3f}' for v in w['b_seeds'])}")
    return "\n".join(lines)
