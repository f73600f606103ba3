"""How much of the exit choice a dataset's approach frames show, whatever the model.

On a lane that leads to several exits, only the vehicle's motion can tell them apart before the
junction entry. `intent ceiling` fits a model of another family, gradient-boosted trees
(scikit-learn), on those frames of the train split and scores them on another split. Its inputs
are the vehicle's speed and acceleration every 0.4 s over the last `history_s`, its lateral offset
and heading in its lane, its distance to the entry, and each candidate exit's goal features. Every
other frame of the headline window is then counted as right, which gives a generous bound on
what any model scores over the window, given what the reference finds in the shared-lane frames.

`inputs` picks the trees' inputs by group (INPUT_GROUPS); MODEL_INPUTS are what MAAM itself reads
per candidate, so fitting on them and on them plus one group tells which inputs the model lacks.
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
from simgen.stats import candidate_lanes

HISTORY_SPACING_S = 0.4
LANE_STATE = (1, 2, 3, 5)  # d_m, sin / cos of the relative heading, dd_mps (intent.features.LANE_FEATURES)
TIME_BINS_S = ((0.0, 1.0), (1.0, 2.0), (2.0, 3.0))
# Input groups, per (frame, candidate exit) row: speed and acceleration every 0.4 s; the frame's lane
# state now (LANE_STATE); its distance to the entry; the candidate's goal features now; how many exits
# the lane leads to; the candidate's own virtual lane (the one from the frame's lane to that exit):
# all 7 lane features and all 9 goal features every 0.4 s, as MAAM's encoders see them; that
# connector's length (entry to goal line).
INPUT_GROUPS = ("speed", "lane", "entry", "goal", "open", "lane_history", "goal_history", "connector")
DEFAULT_INPUTS = ("speed", "lane", "entry", "goal", "open")
MODEL_INPUTS = ("lane_history", "goal_history", "open")


@dataclass(frozen=True)
class ChoiceRows:
    """One row per (shared-lane approach frame, exit its lane leads to); R rows over S frames."""

    x: np.ndarray  # [R, F] float32
    is_goal: np.ndarray  # [R] bool, the exit the vehicle took
    frame: np.ndarray  # [R] index of the row's frame in 0..S-1
    open_exits: np.ndarray  # [S] exits the frame's lane leads to (>= 2)
    time_to_entry_s: np.ndarray  # [S]
    window_frames: int  # frames of the headline window these frames came from, every other kind included


def choice_rows(f: IntersectionFeatures, cand_lane: np.ndarray, connector_m: np.ndarray, speed_mps: np.ndarray,
                accel_mps2: np.ndarray, *, history_s: float, max_time_to_entry_s: float,
                inputs: tuple[str, ...] = DEFAULT_INPUTS) -> ChoiceRows:
    """The reference's rows of one intersection: `cand_lane` [N, G] from candidate_lanes and the rest
    per frame in f's frame order; `connector_m` [L] each lane's entry-to-goal-line length."""
    window = f.time_to_entry_s <= max_time_to_entry_s
    exits = cand_lane >= 0
    open_exits = exits.sum(1)
    sel = np.flatnonzero(window & (f.dist_to_entry_m > 0) & (open_exits >= 2))
    traj_start = np.repeat(f.traj_start[:-1], np.diff(f.traj_start))[sel]
    step = 2 * f.lag  # frames per HISTORY_SPACING_S (f.lag frames per 0.2 s model step)
    offsets = step * np.arange(int(round(history_s / HISTORY_SPACING_S)) + 1)
    past = np.maximum(sel[:, None] - offsets[None], traj_start[:, None])  # [S, H], clipped to the track's start
    frame, goal = np.nonzero(exits[sel])  # [R] each frame's candidate exits
    # the frame's own lane: the first virtual lane from it (the lane features' d and heading are alike on all)
    lane_index = np.where(exits, cand_lane, len(f.lane_goal_index)).min(1)
    lane = cand_lane[sel[frame], goal]  # [R] the candidate's virtual lane

    def history(x: np.ndarray, element: np.ndarray) -> np.ndarray:  # x [N, K, F] -> [R, H * F]
        return x[past[frame], element[:, None]].reshape(len(frame), past.shape[1] * x.shape[2])

    parts = {
        "speed": lambda: np.concatenate([speed_mps[past], accel_mps2[past]], axis=1)[frame],  # [R, 2H]
        "lane": lambda: f.lane_x[sel, lane_index[sel]][:, LANE_STATE][frame],
        "entry": lambda: f.dist_to_entry_m[sel, None][frame],
        "goal": lambda: f.goal_x[sel[frame], goal],
        "open": lambda: open_exits[sel][frame, None],
        "lane_history": lambda: history(f.lane_x, lane),  # [R, 7H]
        "goal_history": lambda: history(f.goal_x, goal),  # [R, 9H]
        "connector": lambda: connector_m[lane, None],
    }
    x = np.concatenate([parts[g]() for g in inputs], axis=1)
    goal_label = np.repeat(f.goal_label, np.diff(f.traj_start))[sel]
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
              inputs: tuple[str, ...] = DEFAULT_INPUTS, progress: bool = True) -> ChoiceRows:
    """The reference's rows of every intersection of a split (features from intent's cache)."""
    out = []
    for f in load_split(data_dir, split, FeatureConfig(), progress=progress):
        col = frame_columns(data_dir, f, ("source_lane_id", "speed_mps", "accel_mps2"))
        intersection = read_map(data_dir, f.intersection_id)
        source = pa.array(col["source_lane_id"], type=pa.string())
        connector_m = np.array([v.connector_m for v in intersection.lanes])
        out.append(choice_rows(f, candidate_lanes(source, intersection), connector_m,
                               col["speed_mps"].astype(np.float32), col["accel_mps2"].astype(np.float32),
                               history_s=history_s, max_time_to_entry_s=max_time_to_entry_s, inputs=inputs))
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
                max_train_frames: int = 200_000, fit_data_dir: Path | None = None,
                inputs: tuple[str, ...] = DEFAULT_INPUTS, progress: bool = True) -> dict:
    """Fit the reference on the train split of fit_data_dir (default: data_dir) and score `split` of data_dir."""
    unknown = [g for g in inputs if g not in INPUT_GROUPS]
    if unknown or not inputs or len(set(inputs)) != len(inputs):
        raise InputError(f"--inputs: {','.join(inputs) or 'nothing'} is not a list of distinct groups of "
                         f"{', '.join(INPUT_GROUPS)}")
    for name, value in (("history_s", history_s), ("max_time_to_entry_s", max_time_to_entry_s),
                        ("max_train_frames", max_train_frames), ("seed", seed)):
        check_range("--" + name.replace("_", "-"), value, CEILING_RANGES[name])
    _trees()  # a missing install fails before the features are read
    kw = dict(history_s=history_s, max_time_to_entry_s=max_time_to_entry_s, inputs=inputs, progress=progress)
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
            "max_train_frames": max_train_frames, "train_frames": fitted, "seed": seed, "inputs": list(inputs)}


def format_ceiling(r: dict) -> str:
    def cell(s):
        if s["goal_recall"] is None:
            return "   -  "
        return f"{s['goal_recall']:.3f} (chance {s['chance']:.3f}, {s['frames']} frames)"

    lines = [f"reference: gradient-boosted trees on {'+'.join(r['inputs'])}, {r['history_s']:g} s of history, fitted "
             f"on {r['train_frames']} shared-lane approach frames of train; split {r['split']}",
             f"lane leads to 2 exits:    {cell(r['by_open_exits']['2'])}",
             f"lane leads to 3 or more:  {cell(r['by_open_exits']['3+'])}"]
    for b in r["by_time_to_entry_s"]:
        lines.append(f"  {b['from']:g} to {b['to']:g} s before entry: 2 exits {cell(b['2'])}; 3+ {cell(b['3+'])}")
    bound = r["window_recall_if_every_other_frame_right"]
    lines.append(f"window ({r['window_frames']} frames from {r['max_time_to_entry_s']:g} s before the entry): "
                 f"goal recall {'-' if bound is None else f'{bound:.3f}'} if every other frame were right")
    return "\n".join(lines)
