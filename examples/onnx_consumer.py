"""Reference consumer of `intent export`: numpy and onnxruntime only, following docs/onnx.md to the letter.

    python examples/onnx_consumer.py --model model.onnx --map junction.json --tracks tracks.csv --out probs.json

It reads a map-model JSON (netgen/schema/intersection.schema.json), the exported step network and a
CSV of `vehicle_id,timestamp_s,x_m,y_m[,heading_rad]`, streams the frames in time order as
`intent.predictor.Stream` does, computing the feature columns the model's metadata lists (the reachability
features among them where it lists them), and writes every prediction as JSON. A C++ or ROS port follows the
same steps; the project's tests hold this file to the Predictor (tests/test_onnx_contract.py).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from dataclasses import dataclass, field

import numpy as np
import onnxruntime

FEATURE_SET_VERSION = 1  # the feature rules of docs/onnx.md; the model's metadata must name the same
MAP_SCHEMA_VERSION = 1  # the map JSON's schema_version this consumer reads
# The streaming rules (docs/onnx.md, "Streaming"): the Predictor's defaults.
STEP_TOLERANCE = 0.3  # of a model step
SCOPE_M = 5.0
MAX_GAP_S = 1.0
MIN_MOTION_M = 0.3
MAX_SPEED_MPS = 90.0
JUMP_SLACK_M = 1.0
GOAL_LINE_MARGIN_M = 1.0
TIE_REL, TIE_ABS_M2 = 1e-9, 1e-12  # squared distances this close are a tie (docs/onnx.md)
# The feature columns this consumer computes (docs/onnx.md, "The features of one frame"), optional ones last.
LANE_FEATURES = ("s_m", "d_m", "sin_rel_heading", "cos_rel_heading", "ds_mps", "dd_mps", "drel_heading_radps")
LANE_ENTRY_FEATURE = "s_entry_m"
GOAL_FEATURES = ("x_m", "y_m", "sin_rel_heading", "cos_rel_heading", "dist_m", "dx_mps", "dy_mps",
                 "drel_heading_radps", "ddist_mps")
GOAL_REACH_FEATURES = ("reach_on_lane", "reach_by_lane_change")
# The reachability rule (docs/onnx.md, "The reachability features").
HALF_LANE_M = 1.6
REACH_SCOPE_M = 5.0
LANE_CHANGE_M = 30.0


class ContractError(Exception):
    """A model or map this consumer must not run (another version, missing metadata)."""


def wrap(angle_rad):
    """Angles into [-pi, pi)."""
    return (np.asarray(angle_rad) + np.pi) % (2.0 * np.pi) - np.pi


class Junction:
    """The map JSON's geometry as the features read it (docs/onnx.md, "The map")."""

    def __init__(self, doc: dict):
        if doc.get("schema_version") != MAP_SCHEMA_VERSION:
            raise ContractError(f"map schema_version {doc.get('schema_version')!r}; this consumer reads "
                                f"{MAP_SCHEMA_VERSION}")
        goals, lanes = doc["goals"], doc["lanes"]
        self.goal_ids = [g["goal_id"] for g in goals]
        self.lane_ids = [v["lane_id"] for v in lanes]
        lines = np.array([g["line_xy_m"] for g in goals], dtype=float)  # [G, 2, 2]
        self.goal_origin = lines.mean(axis=1)  # [G, 2]
        self.goal_heading = np.array([g["heading_rad"] for g in goals], dtype=float)  # [G]
        self.exit_s = np.array([v["exit_s_m"] for v in lanes], dtype=float)  # [L]
        self.entry_s = np.array([v["entry_s_m"] for v in lanes], dtype=float)  # [L]
        self.connector = self.exit_s - self.entry_s
        goal_of_lane = [self.goal_ids.index(v["goal_id"]) for v in lanes]
        self.lane_goal = np.zeros((len(lanes), len(goals)), dtype=np.float32)  # [L, G]
        self.lane_goal[np.arange(len(lanes)), goal_of_lane] = 1.0
        # approach lanes (the distinct from_lane_id), the exits each leads to, the lane changes between them
        approach = list(dict.fromkeys(v["from_lane_id"] for v in lanes))
        self.lane_approach = np.array([approach.index(v["from_lane_id"]) for v in lanes], dtype=np.int64)  # [L]
        self.approach_goal = np.zeros((len(approach), len(goals)), dtype=bool)  # [A, G]
        self.approach_goal[self.lane_approach, goal_of_lane] = True
        self.lane_changes = np.full((len(approach), len(approach)), np.inf)  # [A, A]; inf: not on one entrance
        np.fill_diagonal(self.lane_changes, 0.0)
        for entrance in doc["entrances"]:
            at = {lane_id: k for k, lane_id in enumerate(entrance["lane_ids"])}
            for a, lane_a in enumerate(approach):
                for b, lane_b in enumerate(approach):
                    if lane_a in at and lane_b in at:
                        self.lane_changes[a, b] = abs(at[lane_a] - at[lane_b])
        self.centerlines = [np.array(v["centerline_xy_m"], dtype=float) for v in lanes]
        self.length = np.array([np.linalg.norm(np.diff(c, axis=0), axis=1).sum() for c in self.centerlines])
        outline = np.array(doc["outline_xy_m"], dtype=float).reshape(-1, 2)
        self.outline = outline if len(outline) >= 3 else np.zeros((0, 2))
        # goal lines for the exit test: start, unit vector, length, normal pointing out along the exit
        self.line_start = lines[:, 0]
        along = lines[:, 1] - lines[:, 0]
        self.line_len = np.linalg.norm(along, axis=1)
        real = self.line_len > 1e-6
        self.line_unit = np.where(real[:, None], along / np.where(real, self.line_len, 1.0)[:, None], 0.0)
        out_dir = np.stack([np.cos(self.goal_heading), np.sin(self.goal_heading)], axis=1)
        normal = np.where(real[:, None], np.stack([-self.line_unit[:, 1], self.line_unit[:, 0]], axis=1), out_dir)
        self.line_normal = normal * np.where(np.sum(normal * out_dir, axis=1) < 0, -1.0, 1.0)[:, None]

    def project(self, xy: np.ndarray):
        """Frenet s (arc length from the centerline's start), signed d (left > 0) and the tangent's heading of
        [V, 2] points on every lane: three [V, L]. The first and last segments extend to infinity."""
        n = len(xy)
        s, d, tangent = (np.zeros((n, len(self.centerlines))) for _ in range(3))
        for j, line in enumerate(self.centerlines):
            a, seg = line[:-1], np.diff(line, axis=0)  # [S, 2]
            len2 = np.sum(seg**2, axis=1)
            len2_safe = np.where(len2 > 0, len2, 1.0)
            lo, hi = np.zeros(len(seg)), np.ones(len(seg))
            lo[0], hi[-1] = -np.inf, np.inf
            rel = xy[:, None, :] - a[None]  # [V, S, 2]
            t = np.clip(np.sum(rel * seg, axis=2) / len2_safe, lo, hi)  # [V, S]
            dist2 = np.sum((rel - t[..., None] * seg) ** 2, axis=2)  # [V, S]
            # the nearest segment; on a tie (a vertex's two segments) the earliest
            k = np.argmax(dist2 <= dist2.min(axis=1, keepdims=True) * (1.0 + TIE_REL) + TIE_ABS_M2, axis=1)
            tk, sk, rk = t[np.arange(n), k], seg[k], rel[np.arange(n), k]
            s0 = np.concatenate([[0.0], np.cumsum(np.sqrt(len2))])[k]
            s[:, j] = s0 + tk * np.sqrt(len2[k])
            unit = sk / np.sqrt(len2_safe[k])[:, None]
            r = rk - tk[:, None] * sk
            d[:, j] = unit[:, 0] * r[:, 1] - unit[:, 1] * r[:, 0]
            tangent[:, j] = np.arctan2(unit[:, 1], unit[:, 0])
        return s, d, tangent

    def in_scope(self, s, d):
        return ((np.abs(d) <= SCOPE_M) & (s >= -SCOPE_M) & (s <= self.length[None] + SCOPE_M)).any(axis=1)

    def inside(self, xy: np.ndarray) -> np.ndarray:
        """[V] inside the outline, by the even-odd rule."""
        if not len(self.outline):
            return np.zeros(len(xy), dtype=bool)
        a, b = self.outline, np.roll(self.outline, -1, axis=0)
        x, y = xy[:, 0:1], xy[:, 1:2]
        straddles = (a[:, 1] > y) != (b[:, 1] > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            x_cross = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        return np.count_nonzero(straddles & (x < x_cross), axis=1) % 2 == 1

    def crossed(self, prev: np.ndarray, now: np.ndarray) -> np.ndarray:
        """[V] the goal line each step prev -> now crosses outward (the first along the step), -1 for none."""
        offset = np.sum(self.line_start * self.line_normal, axis=1)
        before, after = prev @ self.line_normal.T - offset, now @ self.line_normal.T - offset  # [V, G]
        crosses = (before <= 0) & (after > 0)
        f = np.where(crosses, -before / np.where(crosses, after - before, 1.0), np.inf)
        at = prev[:, None] + np.where(crosses, f, 0.0)[..., None] * (now - prev)[:, None]
        u = np.sum((at - self.line_start) * self.line_unit, axis=2)
        crosses &= (u >= -GOAL_LINE_MARGIN_M) & (u <= self.line_len + GOAL_LINE_MARGIN_M)
        f = np.where(crosses, f, np.inf)
        return np.where(crosses.any(axis=1), f.argmin(axis=1), -1)

    def lane_state(self, s, d, tangent, heading):
        """[V, L, 3]: s from the goal line, d, heading relative to the lane."""
        return np.stack([s - self.exit_s[None], d, wrap(heading[:, None] - tangent)], axis=-1)

    def reachability(self, s, d, tangent, heading):
        """[V, G, 2] reach_on_lane, reach_by_lane_change (1.0 or 0.0) from the projection on every lane
        (s from the centerline's start) and the heading (NaN: any direction)."""
        n_v = len(s)
        along = np.isnan(heading)[:, None] | (np.abs(wrap(tangent - heading[:, None])) <= np.pi / 2)
        dist = np.where(along, np.abs(d), np.inf)  # [V, L]
        out = np.zeros((n_v, len(self.goal_ids), 2))
        for i in range(n_v):
            nearest = int(np.argmin(dist[i]))  # the first of equal ones
            if not dist[i, nearest] <= REACH_SCOPE_M:
                continue
            holds = dist[i] <= HALF_LANE_M
            holds[nearest] = True
            left_m = self.entry_s[nearest] - s[i, nearest]
            if left_m > 0:  # before the entry: the approach lanes holding it, and those lane changes away
                held = np.unique(self.lane_approach[holds & (s[i] < self.entry_s)])
                changes_left = math.floor(left_m / LANE_CHANGE_M)
                reach = (self.lane_changes[held] <= changes_left).any(axis=0)  # [A]
                out[i, :, 0] = self.approach_goal[held].any(axis=0)
                out[i, :, 1] = self.approach_goal[reach].any(axis=0)
            else:  # inside and beyond: the exits of the virtual lanes holding it
                out[i, :, 0] = out[i, :, 1] = self.lane_goal[holds].any(axis=0)
        return out

    def goal_state(self, xy, heading):
        """[V, G, 4]: x, y in each goal frame, heading relative to the exit, distance to the goal origin."""
        c, si = np.cos(self.goal_heading), np.sin(self.goal_heading)
        rel = xy[:, None, :] - self.goal_origin[None]
        x = rel[..., 0] * c + rel[..., 1] * si
        y = -rel[..., 0] * si + rel[..., 1] * c
        return np.stack([x, y, wrap(heading[:, None] - self.goal_heading[None]), np.hypot(x, y)], axis=-1)


@dataclass
class Frame:
    t_s: float
    xy: np.ndarray
    heading: float
    lane: np.ndarray  # [L, 3]
    goal: np.ndarray  # [G, 4]
    reach: np.ndarray | None  # [G, 2] the reachability features, None where the model has none
    step: int
    chunks: dict  # first step of each live history chunk -> (h_lane [L, H], h_goal [G, H]) after this frame


@dataclass
class Vehicle:
    frames: list = field(default_factory=list)
    entered: bool = False


class Consumer:
    """The exported step network streamed over one junction: `update(t_s, {id: (x, y, heading|None)})`."""

    def __init__(self, model_path: str, junction: Junction):
        self.session = onnxruntime.InferenceSession(model_path, providers=["CPUExecutionProvider"])
        meta = self.session.get_modelmeta().custom_metadata_map
        version = meta.get("feature_set_version")
        if version != str(FEATURE_SET_VERSION):
            raise ContractError(f"{model_path}: feature_set_version {version!r}; this consumer computes "
                                f"feature set {FEATURE_SET_VERSION} (docs/onnx.md)")
        lane_columns, goal_columns = (tuple(meta.get(k, "").split(",")) for k in ("lane_features", "goal_features"))
        if lane_columns not in (LANE_FEATURES, LANE_FEATURES + (LANE_ENTRY_FEATURE,)):
            raise ContractError(f"{model_path}: lane_features {','.join(lane_columns)!r} are not columns this "
                                "consumer computes (docs/onnx.md)")
        if goal_columns not in (GOAL_FEATURES, GOAL_FEATURES + GOAL_REACH_FEATURES):
            raise ContractError(f"{model_path}: goal_features {','.join(goal_columns)!r} are not columns this "
                                "consumer computes (docs/onnx.md)")
        self.entry_s = lane_columns[-1] == LANE_ENTRY_FEATURE
        self.reach = goal_columns[-1] == GOAL_REACH_FEATURES[-1]
        self.step_s = 1.0 / float(meta["model_rate_hz"])
        self.span = int(meta["rate_span_steps"])
        self.window = int(meta["window_steps"])
        self.hop = int(meta["hop_steps"])
        self.hidden = int(meta["hidden"])
        self.outputs = [o.name for o in self.session.get_outputs()]
        self.j = junction
        self.vehicles: dict[str, Vehicle] = {}
        self.exited: dict[str, tuple[float, np.ndarray]] = {}

    def _jumped(self, t_s, last_s, last_xy, xy) -> bool:
        return bool(np.hypot(*(xy - last_xy)) > MAX_SPEED_MPS * (t_s - last_s) + JUMP_SLACK_M)

    def _back(self, vid, t_s, steps):
        """The vehicle's kept frame nearest `steps` model steps before t_s, within the tolerance; else None."""
        veh = self.vehicles.get(vid)
        if veh is None:
            return None
        want = t_s - steps * self.step_s
        tol = min(STEP_TOLERANCE * self.step_s, 0.49 * (t_s - veh.frames[-1].t_s))
        best = min(veh.frames, key=lambda f: abs(f.t_s - want))
        return best if abs(best.t_s - want) <= tol else None

    def update(self, t_s: float, states: dict) -> dict:
        """{vehicle_id: {"state", "exit_goal_id", "goal_prob" [G], "lane_prob" [L]}} for the vehicles in scope."""
        for vid in [v for v, veh in self.vehicles.items() if t_s - veh.frames[-1].t_s > MAX_GAP_S]:
            del self.vehicles[vid]
        for vid in [v for v, (seen, _) in self.exited.items() if t_s - seen > MAX_GAP_S]:
            del self.exited[vid]
        ids, xy, heading, gone = [], [], [], []
        for vid, (x, y, h) in states.items():
            if not (math.isfinite(x) and math.isfinite(y)) or (h is not None and not math.isfinite(h)):
                continue
            here = np.array([x, y])
            veh, after = self.vehicles.get(vid), self.exited.get(vid)
            last_s = veh.frames[-1].t_s if veh is not None else after[0] if after is not None else None
            if last_s is not None and t_s <= last_s:
                continue
            if veh is not None and self._jumped(t_s, last_s, veh.frames[-1].xy, here):
                del self.vehicles[vid]
                veh = None
            if after is not None:
                if not self._jumped(t_s, last_s, after[1], here):
                    gone.append((vid, here))
                    continue
                del self.exited[vid]
            if h is None and veh is not None:  # the motion's direction, once it moved MIN_MOTION_M
                step = here - veh.frames[-1].xy
                h = float(np.arctan2(step[1], step[0])) if np.hypot(*step) >= MIN_MOTION_M else veh.frames[-1].heading
            ids.append(vid)
            xy.append(here)
            heading.append(np.nan if h is None else h)
        if gone:  # after the exit: no prediction; forgotten once out of the scope
            s, d, _ = self.j.project(np.array([p for _, p in gone]))
            for (vid, p), keep in zip(gone, self.j.in_scope(s, d)):
                if keep:
                    self.exited[vid] = (t_s, p)
                else:
                    del self.exited[vid]
        if not ids:
            return {}
        xy, heading = np.array(xy), np.array(heading)
        s, d, tangent = self.j.project(xy)
        unknown = np.isnan(heading)  # a first frame without heading: the nearest lane's direction
        heading[unknown] = tangent[unknown, np.abs(d[unknown]).argmin(axis=1)]
        keep = self.j.in_scope(s, d)
        for vid in np.array(ids, dtype=object)[~keep]:
            self.vehicles.pop(vid, None)
        ids = [v for v, k in zip(ids, keep) if k]
        if not ids:
            return {}
        xy, heading, s, d, tangent = xy[keep], heading[keep], s[keep], d[keep], tangent[keep]
        lane, goal = self.j.lane_state(s, d, tangent, heading), self.j.goal_state(xy, heading)
        reach = self.j.reachability(s, d, tangent, heading) if self.reach else [None] * len(ids)
        known = [self.vehicles.get(v) for v in ids]
        prev = np.array([xy[i] if v is None else v.frames[-1].xy for i, v in enumerate(known)])
        crossed = self.j.crossed(prev, xy)
        entered = np.array([v is not None and v.entered for v in known])
        entered[~entered] = self.j.inside(xy[~entered])
        frames = []
        for i, vid in enumerate(ids):
            back = self._back(vid, t_s, 1)
            frames.append(Frame(t_s, xy[i], float(heading[i]), lane[i], goal[i], reach[i],
                                0 if back is None else back.step + 1, {} if back is None else back.chunks))
        goal_p, lane_p = self._step(ids, frames)
        out = {}
        for i, (vid, f) in enumerate(zip(ids, frames)):
            state = "exited" if crossed[i] >= 0 else "inside" if entered[i] else "approaching"
            out[vid] = {"state": state, "exit_goal_id": self.j.goal_ids[crossed[i]] if crossed[i] >= 0 else None,
                        "goal_prob": goal_p[i], "lane_prob": lane_p[i]}
            if state == "exited":
                self.vehicles.pop(vid, None)
                self.exited[vid] = (t_s, xy[i])
                continue
            veh = self.vehicles.setdefault(vid, Vehicle())
            veh.entered = state == "inside"
            veh.frames.append(f)
            veh.frames = [g for g in veh.frames if g.t_s >= t_s - (self.span + STEP_TOLERANCE) * self.step_s]
        return out

    def _step(self, ids, frames):
        """One call of the step network for every frame and its live history chunks (docs/onnx.md, "Chunks")."""
        bases = [self._back(vid, f.t_s, self.span) or f for vid, f in zip(ids, frames)]
        dt = np.array([f.t_s - b.t_s for f, b in zip(frames, bases)])
        dt = np.where(dt > 0, dt, 1.0)[:, None, None]
        lane_now, goal_now = np.array([f.lane for f in frames]), np.array([f.goal for f in frames])
        d_lane = lane_now - np.array([b.lane for b in bases])
        d_lane[..., 2] = wrap(d_lane[..., 2])
        d_goal = goal_now - np.array([b.goal for b in bases])
        d_goal[..., 2] = wrap(d_goal[..., 2])
        lane_cols = [lane_now[..., 0], lane_now[..., 1], np.sin(lane_now[..., 2]), np.cos(lane_now[..., 2]),
                     *np.moveaxis(d_lane / dt, -1, 0)]
        if self.entry_s:
            lane_cols.append(lane_now[..., 0] + self.j.connector[None])
        goal_cols = [goal_now[..., 0], goal_now[..., 1], np.sin(goal_now[..., 2]), np.cos(goal_now[..., 2]),
                     goal_now[..., 3], *np.moveaxis(d_goal / dt, -1, 0)]
        lane_x = np.stack(lane_cols, axis=-1).astype(np.float32)  # [V, L, 7|8]
        if self.reach:  # of this frame alone
            goal_cols += list(np.moveaxis(np.array([f.reach for f in frames]), -1, 0))
        goal_x = np.stack(goal_cols, axis=-1).astype(np.float32)  # [V, G, 9|11]
        continuing, fresh = [], []
        for i, f in enumerate(frames):
            continuing += [(i, c, st) for c, st in f.chunks.items() if f.step - c < self.window]
            if f.step % self.hop == 0:
                fresh.append((i, f.step))
        keys = [(i, c) for i, c, _ in continuing] + fresh
        row = {k: r for r, k in enumerate(keys)}
        used = [0 if f.step < self.window else ((f.step - self.window) // self.hop + 1) * self.hop for f in frames]
        n_l, n_g = lane_x.shape[1], goal_x.shape[1]
        feed = {"lane_x": lane_x, "goal_x": goal_x,
                "h_lane": np.array([st[0] for _, _, st in continuing], dtype=np.float32).reshape(-1, n_l, self.hidden),
                "h_goal": np.array([st[1] for _, _, st in continuing], dtype=np.float32).reshape(-1, n_g, self.hidden),
                "chunk_vehicle": np.array([i for i, _, _ in continuing], dtype=np.int64),
                "fresh_vehicle": np.array([i for i, _ in fresh], dtype=np.int64),
                "readout": np.array([row[(i, c)] for i, c in enumerate(used)], dtype=np.int64),
                "lane_goal": self.j.lane_goal}
        res = dict(zip(self.outputs, self.session.run(None, feed)))
        for f in frames:
            f.chunks = {}
        for r, (i, c) in enumerate(keys):
            frames[i].chunks[c] = (res["h_lane_next"][r], res["h_goal_next"][r])
        return res["goal_prob"], res["lane_prob"]


def read_tracks(path: str) -> list[tuple[float, dict]]:
    """(t_s, {vehicle_id: (x_m, y_m, heading_rad | None)}) per timestamp, in time order, vehicles by id."""
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            h = r.get("heading_rad")
            rows.append((float(r["timestamp_s"]), r["vehicle_id"], float(r["x_m"]), float(r["y_m"]),
                         float(h) if h not in (None, "") else None))
    rows.sort(key=lambda r: (r[0], r[1]))
    frames: list[tuple[float, dict]] = []
    for t, vid, x, y, h in rows:
        if not frames or frames[-1][0] != t:
            frames.append((t, {}))
        frames[-1][1][vid] = (x, y, h)
    return frames


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", required=True, help="ONNX file of intent export")
    ap.add_argument("--map", required=True, help="map-model JSON of the junction")
    ap.add_argument("--tracks", required=True, help="CSV: vehicle_id,timestamp_s,x_m,y_m[,heading_rad]")
    ap.add_argument("--out", required=True, help="JSON file of the predictions")
    args = ap.parse_args(argv)
    try:
        with open(args.map) as f:
            junction = Junction(json.load(f))
        consumer = Consumer(args.model, junction)
    except ContractError as exc:
        print(f"onnx_consumer: error: {exc}", file=sys.stderr)
        return 2
    predictions = []
    for t_s, states in read_tracks(args.tracks):
        for vid, p in consumer.update(t_s, states).items():
            predictions.append({"vehicle_id": vid, "timestamp_s": t_s, "state": p["state"],
                                "exit_goal_id": p["exit_goal_id"], "goal_prob": p["goal_prob"].tolist(),
                                "lane_prob": p["lane_prob"].tolist()})
    with open(args.out, "w") as f:
        json.dump({"goal_ids": junction.goal_ids, "lane_ids": junction.lane_ids, "predictions": predictions}, f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
