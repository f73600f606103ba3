"""Per-frame top-1 recall (the paper's metric: every frame of the window counts) and its breakdowns.

Headline frame window: every frame from HEADLINE_MAX_TIME_TO_ENTRY_S (3 s) before the vehicle
enters the junction until it crosses its goal line. The paper's trajectories are about 5 s long and
start from a moving vehicle; ours are recorded from up to 20 s before the entry, queues and waits at
red lights included, where a vehicle on a lane shared by several exits has not yet shown its choice.
The 3 s window is the approach-plus-junction span a paper trajectory covers; `max_time_to_entry_s`
sets another (None: every stored frame). Whatever the window, the result also carries the
every-frame figures (`*_every_frame`) and recall binned by distance and time to the entry.
`goal_recall_before_entry` counts only frames before the entry (dist_to_entry_m > 0), where the
choice is still open. Lane recall counts only frames with a lane label; it is None where a dataset
has none. `by_open_exits` splits the window's approach frames by how many exits the lane the vehicle
is on still leads to: with one, the lane decides; with two or more, only the motion can. Its rows and
`goal_off_lane_before_entry` also give the share of those frames whose top-1 exit is one the
vehicle's lane does not lead to at all, by the map: an exit it could reach only by changing lanes
first. In a matching problem a false positive is a false negative elsewhere: recall = precision.

The scores are a distribution over the junction's goals (and lanes), so the result also says how
well they are calibrated: every row carries the mean top-1 probability (`*_confidence`) beside its
recall, and `goal_calibration` / `lane_calibration` give the window's negative log-likelihood of
the true element and the expected calibration error over CONFIDENCE_BINS equal-width bins.

How sure a figure is: frames of one trajectory are not independent, so `goal_recall_ci95` /
`lane_recall_ci95` give a 95 % interval of the window's recall from resampling whole trajectories
with replacement (BOOTSTRAP_DRAWS draws, a fixed seed: the same predictions give the same interval).
On a few dozen real tracks it is wide, and a model's figure is only known to within it.

How early the choice is known: `goal_settled` / `lane_settled` take each trajectory's frames in time
order and find the first one from which the top-1 prediction stays right to the goal line; they give
the share of trajectories settled at least 0, 1, 2 and 3 s before the junction entry, and the median
of that time (over every stored frame, whatever the window).

`by_turn` splits the window and inside-the-junction figures by the movement each trajectory makes:
left, straight or right by its heading change from the junction entry to its exit's direction
(TURN_DEG or more either way is a turn; counterclockwise, left, positive).
"""

from __future__ import annotations

import numpy as np

from intent.features import GOAL_FEATURES
from intent.reachability_metrics import format_unreachable

HEADLINE_MAX_TIME_TO_ENTRY_S = 3.0
TURN_DEG = 35.0  # a heading change of at least this from entry to exit is a turn
TURNS = ("left", "straight", "right")
DIST_EDGES_M = (-np.inf, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, np.inf)
TIME_EDGES_S = (-np.inf, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, np.inf)
CONFIDENCE_BINS = 10
SETTLED_BY_S = (0.0, 1.0, 2.0, 3.0)
BOOTSTRAP_DRAWS = 2000


def _mean(values: np.ndarray) -> float | None:
    """Mean of a stratum (recall of its correct flags, or its mean confidence); None when it is empty."""
    return float(values.mean()) if len(values) else None


def turn_classes(turn_rad: np.ndarray, threshold_deg: float = TURN_DEG) -> np.ndarray:
    """(n,) "left" / "straight" / "right" of heading changes (n,) in radians, counterclockwise positive."""
    turn_deg = np.degrees((np.asarray(turn_rad, dtype=float) + np.pi) % (2 * np.pi) - np.pi)
    return np.where(turn_deg >= threshold_deg, "left", np.where(turn_deg <= -threshold_deg, "right", "straight")
                    ).astype(object)


def trajectory_turns_rad(goal_x: np.ndarray, traj_start: np.ndarray, goal_label: np.ndarray,
                         dist_to_entry_m: np.ndarray) -> np.ndarray:
    """(n,) each trajectory's heading change from the junction entry to its goal's direction: minus its
    heading relative to its goal (a goal feature) at its last frame before the entry (its first frame
    where it is first seen inside). goal_x: [N, G, F]; traj_start: [n+1]; dist_to_entry_m: [N]."""
    sin_k, cos_k = GOAL_FEATURES.index("sin_rel_heading"), GOAL_FEATURES.index("cos_rel_heading")
    before = dist_to_entry_m > 0
    rows = []
    for a, b in zip(traj_start[:-1], traj_start[1:]):
        ahead = np.flatnonzero(before[a:b])
        rows.append(a + (ahead[-1] if len(ahead) else 0))
    rows = np.array(rows, dtype=np.int64)
    rel = goal_x[rows, goal_label]  # [n, F]
    return -np.arctan2(rel[:, sin_k], rel[:, cos_k])


def frame_outcomes(predictions) -> dict[str, np.ndarray]:
    """Stack per-frame outcomes over intersections: correctness, labels' strata and distances."""
    cols: dict[str, list] = {k: [] for k in ("goal_ok", "lane_ok", "lane_labelled", "curved", "dist", "time",
                                              "junction", "traj", "open_exits", "goal_off_lane", "goal_ok_lane_exits",
                                              "goal_conf", "goal_p_true", "lane_conf", "lane_p_true", "turn")}
    for p in predictions:
        f = p.feats
        per_frame = np.diff(f.traj_start)
        goal_label = np.repeat(f.goal_label, per_frame)
        rows = np.arange(len(goal_label))
        top_goal = p.goal_prob.argmax(1)
        cols["goal_ok"].append(top_goal == goal_label)
        cols["goal_conf"].append(p.goal_prob.max(1))
        cols["goal_p_true"].append(p.goal_prob[rows, goal_label])
        labelled = f.lane_label >= 0
        lane_ok = np.zeros(len(labelled), dtype=bool)
        lane_conf = np.full(len(labelled), np.nan)
        lane_p_true = np.full(len(labelled), np.nan)
        if p.lane_prob is not None:
            lane_ok = p.lane_prob.argmax(1) == f.lane_label
            lane_conf = p.lane_prob.max(1)
            lane_p_true = np.where(labelled, p.lane_prob[rows, f.lane_label.clip(0)], np.nan)
        cols["lane_conf"].append(lane_conf)
        cols["lane_p_true"].append(lane_p_true)
        cols["lane_ok"].append(lane_ok)
        cols["lane_labelled"].append(labelled)
        cols["curved"].append(np.repeat(f.is_curved, per_frame))
        known = f.n_trajectories and f.goal_x.shape[-1] >= len(GOAL_FEATURES)  # hand-made features may lack it
        turns = turn_classes(trajectory_turns_rad(f.goal_x, f.traj_start, f.goal_label, f.dist_to_entry_m)) \
            if known else np.full(f.n_trajectories, "unknown", dtype=object)
        cols["turn"].append(np.repeat(turns, per_frame))
        cols["dist"].append(f.dist_to_entry_m)
        cols["time"].append(f.time_to_entry_s)
        cols["junction"].append(np.full(len(labelled), f.intersection_id, dtype=object))
        cols["traj"].append(np.repeat(np.arange(f.n_trajectories), per_frame))
        if p.lane_exits is None:  # no lane recorded: no frame counts as on a lane
            cols["open_exits"].append(np.zeros(len(rows), dtype=np.int64))
            cols["goal_off_lane"].append(np.zeros(len(rows), dtype=bool))
            cols["goal_ok_lane_exits"].append(np.zeros(len(rows), dtype=bool))
        else:
            cols["open_exits"].append(p.lane_exits.sum(1))
            cols["goal_off_lane"].append(p.lane_exits.any(1) & ~p.lane_exits[rows, top_goal])
            # the top-1 among the exits the lane leads to: the choice intent ceiling's reference is scored on
            among = np.where(p.lane_exits, p.goal_prob, -1.0).argmax(1)
            cols["goal_ok_lane_exits"].append(p.lane_exits.any(1) & (among == goal_label))
    return {k: np.concatenate(v) for k, v in cols.items()}


def _pair(o: dict, sel: np.ndarray, has_lane: bool) -> dict:
    lane_sel = sel & o["lane_labelled"]
    return {"goal_recall": _mean(o["goal_ok"][sel]),
            "lane_recall": _mean(o["lane_ok"][lane_sel]) if has_lane else None,
            "frames": int(sel.sum()),
            "goal_confidence": _mean(o["goal_conf"][sel]),
            "lane_confidence": _mean(o["lane_conf"][lane_sel]) if has_lane else None}


def calibration(correct: np.ndarray, confidence: np.ndarray, p_true: np.ndarray, bins: int = CONFIDENCE_BINS) -> dict | None:
    """Top-1 confidence against accuracy (N,): NLL of the true element, ECE and the reliability bins."""
    if not len(correct):
        return None
    edges = np.linspace(0.0, 1.0, bins + 1)
    k = np.clip(np.searchsorted(edges, confidence, side="right") - 1, 0, bins - 1)  # a confidence of 1 joins the top bin
    n = np.bincount(k, minlength=bins)
    conf = np.bincount(k, confidence, minlength=bins) / np.maximum(n, 1)
    acc = np.bincount(k, correct.astype(float), minlength=bins) / np.maximum(n, 1)
    return {"nll": float(np.mean(-np.log(np.clip(p_true, 1e-12, 1.0)))),
            "ece": float(np.sum(n * np.abs(acc - conf)) / len(correct)),
            "mean_confidence": float(confidence.mean()), "accuracy": float(correct.mean()),
            "bins": [{"from": float(lo), "to": float(hi), "confidence": float(c) if m else None,
                      "accuracy": float(a) if m else None, "frames": int(m)}
                     for lo, hi, c, a, m in zip(edges[:-1], edges[1:], conf, acc, n)]}


def settled_time_to_entry_s(ok: np.ndarray, time_to_entry_s: np.ndarray, new_trajectory: np.ndarray) -> np.ndarray:
    """Per trajectory (frames contiguous, in time order; `new_trajectory` True at each one's first frame):
    the time to entry of the first frame from which every prediction is right; NaN if the last is wrong."""
    starts = np.flatnonzero(new_trajectory)
    ends = np.r_[starts[1:], len(ok)]
    wrong_at = np.where(ok, -1, np.arange(len(ok)))
    last_wrong = np.maximum.reduceat(wrong_at, starts) if len(starts) else starts
    first_right = np.where(last_wrong < starts, starts, last_wrong + 1)
    out = np.full(len(starts), np.nan)
    settled = first_right < ends
    out[settled] = time_to_entry_s[first_right[settled]]
    return out


def trajectory_bootstrap_ci(ok: np.ndarray, trajectory: np.ndarray, *, draws: int = BOOTSTRAP_DRAWS,
                            level: float = 0.95, seed: int = 0) -> list[float] | None:
    """[lo, hi] of the recall of frames `ok` when whole trajectories (codes 0..n-1) are resampled; None without frames."""
    if len(ok) == 0:
        return None
    n = int(trajectory.max()) + 1
    right = np.bincount(trajectory, weights=ok, minlength=n)  # [n]
    frames = np.bincount(trajectory, minlength=n).astype(float)
    keep = frames > 0
    right, frames = right[keep], frames[keep]
    pick = np.random.default_rng(seed).integers(0, len(frames), size=(draws, len(frames)))  # [draws, n]
    recall = right[pick].sum(axis=1) / frames[pick].sum(axis=1)
    tail = 50.0 * (1.0 - level)
    return [float(v) for v in np.percentile(recall, [tail, 100.0 - tail])]


def _settled(settled_s: np.ndarray) -> dict | None:
    if not len(settled_s):
        return None
    known = settled_s[np.isfinite(settled_s)]
    return {"trajectories": int(len(settled_s)),
            "median_s_before_entry": float(np.median(np.where(np.isfinite(settled_s), settled_s, -np.inf)))
            if len(known) * 2 > len(settled_s) else None,
            "share_settled_by_s": {f"{t:g}": float(np.mean(np.nan_to_num(settled_s, nan=-np.inf) >= t))
                                   for t in SETTLED_BY_S}}


def _binned(o: dict, key: str, edges, has_lane: bool) -> list[dict]:
    rows = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (o[key] >= lo) & (o[key] < hi)
        rows.append({"from": None if np.isinf(lo) else lo, "to": None if np.isinf(hi) else hi,
                     **_pair(o, sel, has_lane)})
    return rows


def layout_of(meta: dict) -> str:
    """The class an intersection is reported in: one node, a roundabout, or another cluster of nodes."""
    return {"roundabout": "roundabout", None: "single node"}.get(meta.get("cluster"), "multi-node")


def summarize(predictions, *, split: str, model: str,
              max_time_to_entry_s: float | None = HEADLINE_MAX_TIME_TO_ENTRY_S,
              layouts: dict[str, str] | None = None) -> dict:
    """The evaluation result (the --json content); `layouts` ({intersection id: `layout_of`}) adds
    `by_layout`, the window and inside-the-junction figures per class."""
    o = frame_outcomes(predictions)
    has_lane = bool(o["lane_labelled"].any()) and all(p.lane_prob is not None for p in predictions)
    every_frame = _pair(o, np.ones(len(o["goal_ok"]), dtype=bool), has_lane)
    new_trajectory = np.r_[True, (o["junction"][1:] != o["junction"][:-1]) | (o["traj"][1:] != o["traj"][:-1])]
    goal_settled = _settled(settled_time_to_entry_s(o["goal_ok"], o["time"], new_trajectory))
    # frames without a lane label neither break nor make a lane streak
    lane_settled = _settled(settled_time_to_entry_s(o["lane_ok"] | ~o["lane_labelled"], o["time"], new_trajectory)) \
        if has_lane else None
    o["trajectory"] = np.cumsum(new_trajectory) - 1  # one code per (intersection, trajectory)
    if max_time_to_entry_s is not None:
        keep = o["time"] <= max_time_to_entry_s
        o = {k: v[keep] for k, v in o.items()}
    window = ("every stored frame of every trajectory" if max_time_to_entry_s is None else
              f"frames from {max_time_to_entry_s:g} s before the junction entry to the goal line")
    every = np.ones(len(o["goal_ok"]), dtype=bool)
    head = _pair(o, every, has_lane)
    straight = _pair(o, ~o["curved"], has_lane)
    curved = _pair(o, o["curved"], has_lane)
    before = _pair(o, o["dist"] > 0, has_lane)
    in_j = o["dist"] <= 0
    inside = _pair(o, in_j, has_lane)
    approach = o["dist"] > 0
    on_lane = approach & (o["open_exits"] > 0)  # off-lane shares count these frames only
    open_exits = [{"exits": name, **_pair(o, approach & sel, has_lane),
                   "goal_off_lane": _mean(o["goal_off_lane"][on_lane & sel]),
                   "goal_recall_among_lane_exits": _mean(o["goal_ok_lane_exits"][on_lane & sel])}
                  for name, sel in (("1", o["open_exits"] == 1), ("2", o["open_exits"] == 2),
                                    ("3+", o["open_exits"] >= 3), ("unknown or upstream", o["open_exits"] == 0))]
    lab = o["lane_labelled"]
    per_junction = {}
    for jid in sorted(set(o["junction"])):
        per_junction[jid] = _pair(o, o["junction"] == jid, has_lane)
    by_layout = []
    if layouts is not None:
        layout = np.array([layouts.get(j, "single node") for j in o["junction"]], dtype=object)
        for name in sorted(set(layout)):
            sel = layout == name
            by_layout.append({"layout": name, "intersections": len(set(o["junction"][sel])), **_pair(o, sel, has_lane),
                              "goal_recall_ci95": trajectory_bootstrap_ci(o["goal_ok"][sel], o["trajectory"][sel]),
                              "inside": _pair(o, sel & in_j, has_lane),
                              "goal_recall_in_junction_ci95": trajectory_bootstrap_ci(o["goal_ok"][sel & in_j],
                                                                                      o["trajectory"][sel & in_j])})
    by_turn = []
    for name in TURNS:
        sel = o["turn"] == name
        by_turn.append({"turn": name, "trajectories": len(set(o["trajectory"][sel])), **_pair(o, sel, has_lane),
                        "goal_recall_ci95": trajectory_bootstrap_ci(o["goal_ok"][sel], o["trajectory"][sel]),
                        "inside": _pair(o, sel & in_j, has_lane),
                        "goal_recall_in_junction_ci95": trajectory_bootstrap_ci(o["goal_ok"][sel & in_j],
                                                                                o["trajectory"][sel & in_j])})
    return {
        "split": split, "model": model,
        "goal_recall": head["goal_recall"], "lane_recall": head["lane_recall"],
        "goal_recall_ci95": trajectory_bootstrap_ci(o["goal_ok"], o["trajectory"]),
        "lane_recall_ci95": trajectory_bootstrap_ci(o["lane_ok"][lab], o["trajectory"][lab]) if has_lane else None,
        "goal_recall_straight": straight["goal_recall"], "goal_recall_curved": curved["goal_recall"],
        "lane_recall_straight": straight["lane_recall"], "lane_recall_curved": curved["lane_recall"],
        "goal_recall_before_entry": before["goal_recall"], "lane_recall_before_entry": before["lane_recall"],
        "goal_off_lane_before_entry": _mean(o["goal_off_lane"][on_lane]),
        "frames": head["frames"], "frames_straight": straight["frames"], "frames_curved": curved["frames"],
        "frames_lane_labelled": int(o["lane_labelled"].sum()),
        "trajectories": int(len(set(zip(o["junction"], o["traj"])))),
        "intersections": len(predictions),
        "frame_window": window, "max_time_to_entry_s": max_time_to_entry_s,
        "goal_recall_every_frame": every_frame["goal_recall"], "lane_recall_every_frame": every_frame["lane_recall"],
        "frames_every_frame": every_frame["frames"],
        "goal_recall_in_junction": inside["goal_recall"], "lane_recall_in_junction": inside["lane_recall"],
        "goal_recall_in_junction_ci95": trajectory_bootstrap_ci(o["goal_ok"][in_j], o["trajectory"][in_j]),
        "lane_recall_in_junction_ci95": trajectory_bootstrap_ci(o["lane_ok"][lab & in_j], o["trajectory"][lab & in_j])
        if has_lane else None,
        "per_intersection": per_junction,
        "by_layout": by_layout,
        "by_turn": by_turn,
        "by_dist_to_entry_m": _binned(o, "dist", DIST_EDGES_M, has_lane),
        "by_time_to_entry_s": _binned(o, "time", TIME_EDGES_S, has_lane),
        "by_open_exits": open_exits,
        "goal_settled": goal_settled, "lane_settled": lane_settled,
        "goal_calibration": calibration(o["goal_ok"], o["goal_conf"], o["goal_p_true"]),
        "lane_calibration": calibration(o["lane_ok"][lab], o["lane_conf"][lab], o["lane_p_true"][lab]) if has_lane else None,
    }


def _fmt(v) -> str:
    return "   -  " if v is None else f"{v:.4f}"


def _interval(ci) -> str:
    return "-" if ci is None else f"{ci[0]:.3f}-{ci[1]:.3f}"


def _group_row(row: dict, name: str, count: str) -> str:
    """One line of a by-layout or by-turn table: both windows' recall and intervals."""
    inner = row["inside"]
    return (f"  {row[name] + ' (' + str(row[count]) + ')':22s} {_fmt(row['goal_recall']):>7s} "
            f"{_fmt(row['lane_recall']):>7s} {row['frames']:>9d}  {_interval(row['goal_recall_ci95'])} | "
            f"{_fmt(inner['goal_recall'])} {_fmt(inner['lane_recall'])} {_interval(row['goal_recall_in_junction_ci95'])}")


def format_summary(r: dict) -> str:
    """A plain-text table of an evaluation result."""
    lines = [f"model {r['model']}  split {r['split']}  intersections {r['intersections']}  "
             f"trajectories {r['trajectories']}  frames {r['frames']}",
             f"frame window: {r['frame_window']}",
             f"{'':24s} {'goal':>7s} {'lane':>7s} {'frames':>9s}",
             f"{'window':24s} {_fmt(r['goal_recall']):>7s} {_fmt(r['lane_recall']):>7s} {r['frames']:>9d}",
             f"{'... 95 % interval':24s} goal {_interval(r['goal_recall_ci95'])}, lane {_interval(r['lane_recall_ci95'])}"
             " (whole trajectories resampled)",
             f"{'straight':24s} {_fmt(r['goal_recall_straight']):>7s} {_fmt(r['lane_recall_straight']):>7s} "
             f"{r['frames_straight']:>9d}",
             f"{'curved':24s} {_fmt(r['goal_recall_curved']):>7s} {_fmt(r['lane_recall_curved']):>7s} "
             f"{r['frames_curved']:>9d}",
             f"{'before junction entry':24s} {_fmt(r['goal_recall_before_entry']):>7s} "
             f"{_fmt(r['lane_recall_before_entry']):>7s}",
             f"{'inside the junction':24s} {_fmt(r['goal_recall_in_junction']):>7s} "
             f"{_fmt(r['lane_recall_in_junction']):>7s}",
             f"{'... 95 % interval':24s} goal {_interval(r.get('goal_recall_in_junction_ci95'))}, "
             f"lane {_interval(r.get('lane_recall_in_junction_ci95'))}",
             f"{'every stored frame':24s} {_fmt(r['goal_recall_every_frame']):>7s} "
             f"{_fmt(r['lane_recall_every_frame']):>7s} {r['frames_every_frame']:>9d}", ""]
    for key, title, name, count in (("by_layout", "by layout", "layout", "intersections"),
                                     ("by_turn", "by turn (trajectories)", "turn", "trajectories")):
        if r.get(key):
            lines += [f"{title:24s} {'goal':>7s} {'lane':>7s} {'frames':>9s}  goal 95 % | inside: goal, lane, 95 %",
                      *map(_group_row, r[key], [name] * len(r[key]), [count] * len(r[key])), ""]
    for key, unit in (("by_dist_to_entry_m", "m"), ("by_time_to_entry_s", "s")):
        lines.append(f"{key.replace('_', ' ')} (> 0: before entry)")
        for row in r[key]:
            lo = "-inf" if row["from"] is None else f"{row['from']:g}"
            hi = "inf" if row["to"] is None else f"{row['to']:g}"
            lines.append(f"  [{lo:>5s}, {hi:>4s}) {unit}        {_fmt(row['goal_recall']):>7s} "
                         f"{_fmt(row['lane_recall']):>7s} {row['frames']:>9d}")
        lines.append("")
    lines.append(f"before entry, by the exits the current lane still leads to {'':3s}(p: mean top-1 goal probability;"
                 " off lane: top-1 exit not one the lane leads to)")
    for row in r["by_open_exits"]:
        lines.append(f"  {row['exits']:22s} {_fmt(row['goal_recall']):>7s} {_fmt(row['lane_recall']):>7s} "
                     f"{row['frames']:>9d}  p {_fmt(row['goal_confidence'])}"
                     + ("" if row["goal_off_lane"] is None else f"  off lane {_fmt(row['goal_off_lane'])}, "
                        f"among its exits {_fmt(row['goal_recall_among_lane_exits'])}"))
    lines.append("")
    if r.get("unreachable_exit"):  # the lane from position and map, beside by_open_exits' recorded lane
        lines += format_unreachable(r["unreachable_exit"])
    lines.append(f"calibration of the top-1 probability in the window {'':2s}{'NLL':>7s} {'ECE':>7s} {'mean p':>7s} {'recall':>7s}")
    for name in ("goal", "lane"):
        c = r[f"{name}_calibration"]
        if c is not None:
            lines.append(f"  {name:50s} {c['nll']:7.4f} {c['ece']:7.4f} {c['mean_confidence']:7.4f} {c['accuracy']:7.4f}")
    lines.append("")
    lines.append("share of trajectories whose top-1 is right from then on to the goal line (every stored frame)")
    lines.append(f"{'':24s} " + " ".join(f"{'at entry' if t == 0 else f'{t:g} s before':>10s}" for t in SETTLED_BY_S)
                 + f" {'median s before entry':>22s}")
    for name in ("goal", "lane"):
        st = r[f"{name}_settled"]
        if st is not None:
            med = st["median_s_before_entry"]
            lines.append(f"  {name:22s} " + " ".join(f"{v:10.3f}" for v in st["share_settled_by_s"].values())
                         + f" {'-' if med is None else f'{med:.2f}':>22s}")
    lines.append("")
    lines.append("per intersection")
    for jid, row in r["per_intersection"].items():
        lines.append(f"  {jid:22s} {_fmt(row['goal_recall']):>7s} {_fmt(row['lane_recall']):>7s} {row['frames']:>9d}")
    return "\n".join(lines)
