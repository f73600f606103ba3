"""How much of the exit choice a dataset's approach frames show, whatever the model.

On a lane that leads to several exits, only the vehicle's motion can tell them apart before the
junction entry. `intent ceiling` fits a model of another family, gradient-boosted trees
(scikit-learn), on those frames of the train split and scores them on another split. Its inputs
are the vehicle's speed and acceleration every 0.4 s over the last `history_s`, its lateral offset
and heading in its lane, its distance to the entry, and each candidate exit's goal features. Every
other frame of the headline window is then counted as right, which gives a generous bound on
what any model scores over the window, given what the reference finds in the shared-lane frames.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa

from netgen.errors import InputError
from intent.data import IntersectionFeatures, frame_columns, load_split
from intent.features import FeatureConfig
from intent.metrics import HEADLINE_MAX_TIME_TO_ENTRY_S
from netgen.config import COUNT, NON_NEGATIVE, SEED, Range, check_range
from simgen.dataset import read_map
from simgen.stats import lane_codes, lane_exits

HISTORY_SPACING_S = 0.4
LANE_STATE = (1, 2, 3, 5)  # d_m, sin / cos of the relative heading, dd_mps (intent.features.LANE_FEATURES)
TIME_BINS_S = ((0.0, 1.0), (1.0, 2.0), (2.0, 3.0))


@dataclass(frozen=True)
class ChoiceRows:
    """One row per (shared-lane approach frame, exit its lane leads to); R rows over S frames."""

    x: np.ndarray  # [R, F] float32
    is_goal: np.ndarray  # [R] bool, the exit the vehicle took
    frame: np.ndarray  # [R] index of the row's frame in 0..S-1
    open_exits: np.ndarray  # [S] exits the frame's lane leads to (>= 2)
    time_to_entry_s: np.ndarray  # [S]
    window_frames: int  # frames of the headline window these frames came from, every other kind included


def source_lane_index(source_lane_id: pa.Array, from_lane_ids: list[str]) -> np.ndarray:
    """[N] index of the first virtual lane that starts on each frame's lane, -1 where none does (or null)."""
    first: dict[str, int] = {}
    for i, lane in enumerate(from_lane_ids):
        first.setdefault(lane, i)
    distinct, codes = lane_codes(source_lane_id)
    return np.array([first.get(v, -1) for v in distinct] + [-1], dtype=np.int64)[codes]  # last: null


def choice_rows(f: IntersectionFeatures, exits: np.ndarray, lane_index: np.ndarray, speed_mps: np.ndarray,
                accel_mps2: np.ndarray, *, history_s: float, max_time_to_entry_s: float) -> ChoiceRows:
    """The reference's rows of one intersection: `exits` [N, G] from simgen.stats.lane_exits, the
    rest per frame in f's frame order."""
    window = f.time_to_entry_s <= max_time_to_entry_s
    open_exits = exits.sum(1)
    sel = np.flatnonzero(window & (f.dist_to_entry_m > 0) & (open_exits >= 2))
    traj_start = np.repeat(f.traj_start[:-1], np.diff(f.traj_start))[sel]
    step = 2 * f.lag  # frames per HISTORY_SPACING_S (f.lag frames per 0.2 s model step)
    offsets = step * np.arange(int(round(history_s / HISTORY_SPACING_S)) + 1)
    past = np.maximum(sel[:, None] - offsets[None], traj_start[:, None])  # [S, H], clipped to the track's start
    vehicle = np.concatenate([speed_mps[past], accel_mps2[past], f.lane_x[sel, lane_index[sel]][:, LANE_STATE],
                              f.dist_to_entry_m[sel, None]], axis=1)  # [S, 2H + 5]
    frame, goal = np.nonzero(exits[sel])  # [R] each frame's candidate exits
    goal_label = np.repeat(f.goal_label, np.diff(f.traj_start))[sel]
    x = np.concatenate([vehicle[frame], f.goal_x[sel[frame], goal], open_exits[sel][frame, None]], axis=1)
    return ChoiceRows(x=x.astype(np.float32), is_goal=goal == goal_label[frame], frame=frame,
                      open_exits=open_exits[sel], time_to_entry_s=f.time_to_entry_s[sel],
                      window_frames=int(window.sum()))


def concat(rows: list[ChoiceRows]) -> ChoiceRows:
    """Rows of several intersections as one set (frame indices offset)."""
    sizes = np.cumsum([0] + [len(r.open_exits) for r in rows[:-1]])
    return ChoiceRows(x=np.concatenate([r.x for r in rows]), is_goal=np.concatenate([r.is_goal for r in rows]),
                      frame=np.concatenate([r.frame + k for r, k in zip(rows, sizes)]),
                      open_exits=np.concatenate([r.open_exits for r in rows]),
                      time_to_entry_s=np.concatenate([r.time_to_entry_s for r in rows]),
                      window_frames=sum(r.window_frames for r in rows))


def load_rows(data_dir: Path, split: str, *, history_s: float, max_time_to_entry_s: float,
              progress: bool = True) -> ChoiceRows:
    """The reference's rows of every intersection of a split (features from intent's cache)."""
    out = []
    for f in load_split(data_dir, split, FeatureConfig(), progress=progress):
        col = frame_columns(data_dir, f, ("source_lane_id", "speed_mps", "accel_mps2"))
        intersection = read_map(data_dir, f.intersection_id)
        source = pa.array(col["source_lane_id"], type=pa.string())
        exits = lane_exits(source, intersection)
        index = source_lane_index(source, [v.from_lane_id for v in intersection.lanes])
        out.append(choice_rows(f, exits, index, col["speed_mps"].astype(np.float32),
                               col["accel_mps2"].astype(np.float32), history_s=history_s,
                               max_time_to_entry_s=max_time_to_entry_s))
    return concat(out)


def frame_correct(rows: ChoiceRows, score: np.ndarray) -> np.ndarray:
    """[S] True where the row scored highest among its frame's candidates is the exit taken (ties: first)."""
    if not len(rows.frame):
        return np.zeros(0, dtype=bool)
    order = np.lexsort((-score, rows.frame))  # by frame, best first
    first = np.r_[True, rows.frame[order][1:] != rows.frame[order][:-1]]
    return rows.is_goal[order][first]


def _trees():
    try:
        from sklearn.ensemble import HistGradientBoostingClassifier
    except ImportError:
        raise InputError("intent ceiling needs scikit-learn: pip install -e '.[study]'") from None
    return HistGradientBoostingClassifier


def fit_reference(train: ChoiceRows, *, seed: int, max_train_frames: int):
    """Gradient-boosted trees on at most max_train_frames frames of `train` (all of a frame's rows kept)."""
    HistGradientBoostingClassifier = _trees()
    n_frames = len(train.open_exits)
    keep = np.ones(len(train.is_goal), dtype=bool)
    if max_train_frames and n_frames > max_train_frames:
        chosen = np.zeros(n_frames, dtype=bool)
        chosen[np.random.default_rng(seed).choice(n_frames, max_train_frames, replace=False)] = True
        keep = chosen[train.frame]
    clf = HistGradientBoostingClassifier(max_iter=200, learning_rate=0.1, max_leaf_nodes=31,
                                         early_stopping=False, random_state=seed)
    return clf.fit(train.x[keep], train.is_goal[keep])


def summarize_ceiling(rows: ChoiceRows, correct: np.ndarray, *, split: str, history_s: float,
                      max_time_to_entry_s: float) -> dict:
    """Reference recall by open exits and time to entry, and the window's recall if every other frame were right."""
    def share(sel):
        return {"frames": int(sel.sum()), "goal_recall": float(correct[sel].mean()) if sel.any() else None,
                "chance": float(np.mean(1.0 / rows.open_exits[sel])) if sel.any() else None}

    two, more = rows.open_exits == 2, rows.open_exits >= 3
    t = rows.time_to_entry_s
    wrong = int((~correct).sum())
    return {
        "split": split, "history_s": history_s, "max_time_to_entry_s": max_time_to_entry_s,
        "shared_lane_frames": share(np.ones(len(correct), dtype=bool)),
        "by_open_exits": {"2": share(two), "3+": share(more)},
        "by_time_to_entry_s": [{"from": lo, "to": hi, "2": share(two & (t > lo) & (t <= hi)),
                                "3+": share(more & (t > lo) & (t <= hi))} for lo, hi in TIME_BINS_S],
        "window_frames": rows.window_frames,
        "window_recall_if_every_other_frame_right": 1.0 - wrong / rows.window_frames if rows.window_frames else None,
    }


CEILING_RANGES: dict[str, Range] = {"history_s": Range(0.0, 60.0), "max_time_to_entry_s": NON_NEGATIVE,
                                    "max_train_frames": COUNT, "seed": SEED}


def run_ceiling(data_dir: Path, split: str, *, history_s: float = 1.6,
                max_time_to_entry_s: float = HEADLINE_MAX_TIME_TO_ENTRY_S, seed: int = 0,
                max_train_frames: int = 200_000, fit_data_dir: Path | None = None, progress: bool = True) -> dict:
    """Fit the reference on the train split of fit_data_dir (default: data_dir) and score `split` of data_dir."""
    for name, value in (("history_s", history_s), ("max_time_to_entry_s", max_time_to_entry_s),
                        ("max_train_frames", max_train_frames), ("seed", seed)):
        check_range("--" + name.replace("_", "-"), value, CEILING_RANGES[name])
    _trees()  # a missing install fails before the features are read
    kw = dict(history_s=history_s, max_time_to_entry_s=max_time_to_entry_s, progress=progress)
    test = load_rows(data_dir, split, **kw)  # first: a bad split fails before the train split is read
    train = load_rows(fit_data_dir or data_dir, "train", **kw)
    if progress:
        print(f"fitting on {len(train.open_exits)} shared-lane frames of train", file=sys.stderr)
    if not train.is_goal.any() or train.is_goal.all():
        raise InputError(f"{fit_data_dir or data_dir}: the train split holds no approach frames on a lane that "
                         "leads to several exits")
    clf = fit_reference(train, seed=seed, max_train_frames=max_train_frames)
    score = clf.predict_proba(test.x)[:, 1] if len(test.x) else np.zeros(0)
    result = summarize_ceiling(test, frame_correct(test, score), split=split, history_s=history_s,
                               max_time_to_entry_s=max_time_to_entry_s)
    fitted = min(len(train.open_exits), max_train_frames or len(train.open_exits))
    return {**result, "data": str(data_dir), "fit_data": str(fit_data_dir or data_dir),
            "max_train_frames": max_train_frames, "train_frames": fitted, "seed": seed}


def format_ceiling(r: dict) -> str:
    def cell(s):
        if s["goal_recall"] is None:
            return "   -  "
        return f"{s['goal_recall']:.3f} (chance {s['chance']:.3f}, {s['frames']} frames)"

    lines = [f"reference: gradient-boosted trees, {r['history_s']:g} s of history, fitted on {r['train_frames']} "
             f"shared-lane approach frames of train; split {r['split']}",
             f"lane leads to 2 exits:    {cell(r['by_open_exits']['2'])}",
             f"lane leads to 3 or more:  {cell(r['by_open_exits']['3+'])}"]
    for b in r["by_time_to_entry_s"]:
        lines.append(f"  {b['from']:g} to {b['to']:g} s before entry: 2 exits {cell(b['2'])}; 3+ {cell(b['3+'])}")
    bound = r["window_recall_if_every_other_frame_right"]
    lines.append(f"window ({r['window_frames']} frames from {r['max_time_to_entry_s']:g} s before the entry): "
                 f"goal recall {'-' if bound is None else f'{bound:.3f}'} if every other frame were right")
    return "\n".join(lines)
