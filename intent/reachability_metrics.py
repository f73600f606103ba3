"""How often the top-1 exit before the entry is one the vehicle's lane cannot reach (netgen.reachability).

The lane is found from the recorded position and heading against the map, as a user's would be, not
from the recorded lane id (`by_open_exits` in intent.metrics uses that). Frames: the evaluation's
window before the entry (dist_to_entry_m > 0), split by how many exits the lane leads to (1, 2, 3+);
frames on no lane of the junction within netgen.reachability.SCOPE_M are counted apart. Beside the
share of top-1 exits the lane cannot reach, the share the allowed lane changes cannot reach either,
and the share of frames whose true exit the lane does not lead to (the vehicle changed lanes later,
or the map's lanes are not where it drove).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from netgen.reachability import LANE_CHANGE_M, reachable_exits

EXIT_CLASSES = ("1", "2", "3+")


def exits_class(n_exits: np.ndarray) -> np.ndarray:
    """(N,) "1" / "2" / "3+" of how many exits each frame's lane leads to; "none" where it is on no lane."""
    return np.select([n_exits == 0, n_exits == 1, n_exits == 2], ["none", "1", "2"], "3+").astype(object)


def frame_flags(on_lane: np.ndarray, by_lane_change: np.ndarray, top_goal: np.ndarray,
                goal_label: np.ndarray) -> dict[str, np.ndarray]:
    """Per frame (N,) from its reachable exits (N, G) and its top-1 and true goal indices (N,): how many
    exits its lane leads to, and whether the top-1 exit (after lane changes too) and the true one are among them."""
    rows = np.arange(len(top_goal))
    return {"lane_exits": on_lane.sum(axis=1), "top_on_lane": on_lane[rows, top_goal],
            "top_by_lane_change": by_lane_change[rows, top_goal], "truth_on_lane": on_lane[rows, goal_label]}


def unreachable_summary(flags: dict[str, np.ndarray]) -> dict:
    """The diagnostic of frames given their frame_flags: counts and shares per class of lane, and overall."""
    cls = exits_class(flags["lane_exits"])

    def counts(sel: np.ndarray) -> dict:
        frames = int(sel.sum())
        off, off_change, truth_off = (int((sel & ~flags[k]).sum())
                                      for k in ("top_on_lane", "top_by_lane_change", "truth_on_lane"))
        share = (lambda c: c / frames if frames else None)
        return {"frames": frames, "top1_unreachable": off, "top1_unreachable_share": share(off),
                "top1_unreachable_after_lane_changes": off_change,
                "top1_unreachable_after_lane_changes_share": share(off_change),
                "truth_unreachable": truth_off, "truth_unreachable_share": share(truth_off)}

    on = cls != "none"
    return {"frames": int(len(cls)), "frames_on_no_lane": int((~on).sum()), "on_a_lane": counts(on),
            "by_lane_exits": [{"exits": name, **counts(cls == name)} for name in EXIT_CLASSES]}


def unreachable_exit(data_dir: Path, predictions, *, max_time_to_entry_s: float | None) -> dict:
    """The diagnostic over an evaluation's predictions (intent.evaluate.FramePredictions) of dataset data_dir."""
    from intent.data import frame_columns
    from simgen.dataset import read_map

    parts = []
    for p in predictions:
        f = p.feats
        window = f.dist_to_entry_m > 0
        if max_time_to_entry_s is not None:
            window &= f.time_to_entry_s <= max_time_to_entry_s
        frames = np.flatnonzero(window)
        col = frame_columns(data_dir, f, ("x_m", "y_m", "heading_rad"))
        xy_m = np.stack([col["x_m"][frames], col["y_m"][frames]], axis=1).astype(float)
        on, by = reachable_exits(read_map(data_dir, f.intersection_id), xy_m, col["heading_rad"][frames].astype(float))
        truth = np.repeat(f.goal_label, np.diff(f.traj_start))[frames]
        parts.append(frame_flags(on, by, p.goal_prob[frames].argmax(axis=1), truth))
    flags = {k: np.concatenate([x[k] for x in parts]) if parts else np.zeros(0, dtype=bool)
             for k in ("lane_exits", "top_on_lane", "top_by_lane_change", "truth_on_lane")}
    return {"rule": _rule(), **unreachable_summary(flags)}


def _rule() -> str:
    return (f"lane from position and heading on the map (netgen.reachability); one lane change per "
            f"{LANE_CHANGE_M:g} m left to the entry; frames of the window before the entry")


def format_unreachable(u: dict) -> list[str]:
    """Lines of the printout: the share of top-1 exits the current lane cannot reach, per lane class."""
    def pct(v) -> str:
        return "   -  " if v is None else f"{100 * v:5.1f} %"

    lines = ["before entry, top-1 exit the lane cannot reach (lane from position and map; "
             f"after: with one lane change per {LANE_CHANGE_M:g} m left)",
             f"  {'lane leads to':22s} {'frames':>9s} {'cannot':>9s} {'share':>8s} {'after':>8s} {'truth off':>9s}"]
    for row in u["by_lane_exits"]:
        lines.append(f"  {row['exits'] + ' exit' + ('' if row['exits'] == '1' else 's'):22s} {row['frames']:>9d} "
                     f"{row['top1_unreachable']:>9d} {pct(row['top1_unreachable_share']):>8s} "
                     f"{pct(row['top1_unreachable_after_lane_changes_share']):>8s} {pct(row['truth_unreachable_share']):>9s}")
    a = u["on_a_lane"]
    lines.append(f"  {'any':22s} {a['frames']:>9d} {a['top1_unreachable']:>9d} {pct(a['top1_unreachable_share']):>8s} "
                 f"{pct(a['top1_unreachable_after_lane_changes_share']):>8s} {pct(a['truth_unreachable_share']):>9s}"
                 f"  ({u['frames_on_no_lane']} frames on no lane)")
    return lines + [""]
