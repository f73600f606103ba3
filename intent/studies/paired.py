"""`intent compare`: two recipes, several seeds each, on the same frames: is B better than A?

Each checkpoint predicts the same split of one dataset (each with its own feature set), so frame i of
every run is the same frame. A recipe's recall is the mean over its seeds of the per-frame hit (top-1
exit right), in the approach window (3 s before the entry to the goal line) and inside the junction.
The interval of each recall, and of B minus A, comes from resampling whole trajectories, the same draw
for both recipes: the difference's interval is paired, so it is far narrower than two separate ones
where the recipes miss the same frames. Seeds vary the training only; the interval is over traffic.
Beside recall, the same for the share of frames before the entry whose top-1 exit the lane the vehicle
is on cannot reach (intent.reachability_metrics: the lane from position, heading and map).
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
    top_unreachable: np.ndarray | None = None  # [N] bool: the top-1 exit is not one the frame's lane leads to
    on_a_lane: np.ndarray | None = None  # [N] bool: the frame is on a lane of the junction (reachability rule)


def run_frames(predictions, on_lane: list[np.ndarray] | None = None) -> RunFrames:
    """The per-frame outcomes of intent.evaluate.predict's output; `on_lane`, each intersection's [N, G]
    exits the frames' lanes lead to (netgen.reachability), adds the unreachable top-1 exits."""
    o = frame_outcomes(predictions)
    new = np.r_[True, (o["junction"][1:] != o["junction"][:-1]) | (o["traj"][1:] != o["traj"][:-1])]
    top_off = on_a_lane = None
    if on_lane is not None:
        top_off = np.concatenate([~on[np.arange(len(on)), p.goal_prob.argmax(axis=1)]
                                  for p, on in zip(predictions, on_lane)])
        on_a_lane = np.concatenate([on.any(axis=1) for on in on_lane])
    return RunFrames(o["goal_ok"].astype(bool), np.cumsum(new) - 1, o["time"].astype(float), o["dist"].astype(float),
                     top_off, on_a_lane)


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
    for window in WINDOWS:
        sel = window_mask(ref, window, max_time_to_entry_s)
        out[window] = _paired(np.stack([r.goal_ok for r in runs]), sel, ref.trajectory, len(a), draws, seed)
    if all(r.top_unreachable is not None for r in runs):
        sel = window_mask(ref, "approach", max_time_to_entry_s) & (ref.dist_to_entry_m > 0) & ref.on_a_lane
        out["top1_unreachable_before_entry"] = _paired(np.stack([r.top_unreachable for r in runs]), sel,
                                                       ref.trajectory, len(a), draws, seed)
    return out


def _paired(values: np.ndarray, sel: np.ndarray, trajectory: np.ndarray, n_a: int, draws: int, seed: int
            ) -> dict | None:
    """The frame share of `values` [R, N] (runs A first, n_a of them) over the frames `sel`, per recipe, and B - A."""
    if not sel.any():
        return None
    codes, traj = np.unique(trajectory[sel], return_inverse=True)
    frames = np.bincount(traj, minlength=len(codes)).astype(float)  # [n]
    hits = np.stack([np.bincount(traj, weights=v[sel], minlength=len(codes)) for v in values])  # [R, n]
    pick = np.random.default_rng(seed).integers(0, len(codes), size=(draws, len(codes)))  # [draws, n] one draw for all
    per_run = hits[:, pick].sum(axis=2) / frames[pick].sum(axis=1)  # [R, draws]
    boot_a, boot_b = per_run[:n_a].mean(0), per_run[n_a:].mean(0)  # [draws]
    point = hits.sum(axis=1) / frames.sum()  # [R]
    pa, pb = float(point[:n_a].mean()), float(point[n_a:].mean())
    return {"frames": int(sel.sum()), "trajectories": int(len(codes)),
            "a": pa, "a_ci95": _ci(boot_a), "a_seeds": [float(v) for v in point[:n_a]],
            "b": pb, "b_ci95": _ci(boot_b), "b_seeds": [float(v) for v in point[n_a:]],
            "b_minus_a": pb - pa, "b_minus_a_ci95": _ci(boot_b - boot_a)}


def _ci(values: np.ndarray) -> list[float]:
    return [float(v) for v in np.percentile(values, [2.5, 97.5])]


def compare_checkpoints(data_dirs: list[Path], split: str, a: list[Path], b: list[Path], *, progress: bool = True,
                        max_time_to_entry_s: float = HEADLINE_MAX_TIME_TO_ENTRY_S) -> dict:
    """paired_comparison of checkpoints `a` and `b` on one split of one dataset, or of several pooled."""
    from intent.checkpoint import load_model
    from intent.data import load_split
    from intent.evaluate import predict
    from intent.threads import use_threads

    on_lane: list[np.ndarray] = []  # the same frames for every run: the rule runs once

    def frames_of(path: Path) -> RunFrames:
        model, config, _ = load_model(path)
        use_threads(config.train.threads)
        first, preds = not on_lane, []
        for data_dir in data_dirs:
            feats = load_split(data_dir, split, config.features, progress=progress)
            if first:
                on_lane.extend(frame_on_lane(data_dir, f) for f in feats)
            preds += predict(model, feats, history_steps=config.train.window_steps, progress=progress)
        return run_frames(preds, on_lane)

    result = paired_comparison([frames_of(p) for p in a], [frames_of(p) for p in b],
                               max_time_to_entry_s=max_time_to_entry_s)
    return {"data": " + ".join(map(str, data_dirs)), "split": split, "a": [str(p) for p in a],
            "b": [str(p) for p in b], "max_time_to_entry_s": max_time_to_entry_s, **result}


def frame_on_lane(data_dir: Path, f) -> np.ndarray:
    """[N, G] the exits each frame's lane leads to, from its recorded position and heading on the map."""
    from intent.data import frame_columns
    from netgen.reachability import reachable_exits
    from simgen.dataset import read_map

    col = frame_columns(data_dir, f, ("x_m", "y_m", "heading_rad"))
    xy_m = np.stack([col["x_m"], col["y_m"]], axis=1).astype(float)
    on, _ = reachable_exits(read_map(data_dir, f.intersection_id), xy_m, col["heading_rad"].astype(float))
    return on


def format_comparison(result: dict) -> str:
    """The comparison as a few lines of text."""
    lines = [f"{result['data']} ({result['split']}): A = {len(result['a'])} runs, B = {len(result['b'])} runs"]
    names = {"approach": "approach", "inside": "inside", "top1_unreachable_before_entry": "top-1 exit the lane "
             "cannot reach, before the entry (share)"}
    for window in (*WINDOWS, "top1_unreachable_before_entry"):
        w = result.get(window)
        if w is None:
            lines.append(f"  {names[window]}: no frames")
            continue
        lines.append(f"  {names[window]:8s} ({w['trajectories']} trajectories, {w['frames']} frames): "
                     f"A {w['a']:.3f} ({w['a_ci95'][0]:.3f}-{w['a_ci95'][1]:.3f})  "
                     f"B {w['b']:.3f} ({w['b_ci95'][0]:.3f}-{w['b_ci95'][1]:.3f})  "
                     f"B-A {w['b_minus_a']:+.3f} ({w['b_minus_a_ci95'][0]:+.3f} to {w['b_minus_a_ci95'][1]:+.3f})")
        lines.append(f"           seeds A {', '.join(f'{v:.3f}' for v in w['a_seeds'])}; "
                     f"B {', '.join(f'{v:.3f}' for v in w['b_seeds'])}")
    return "\n".join(lines)
