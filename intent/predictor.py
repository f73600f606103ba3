"""Online intention prediction: a trained model (`Predictor`) streamed over one junction (`Stream`).

    predictor = Predictor.pretrained()                # or Predictor.from_checkpoint("runs/maam/best.pt")
    stream = predictor.stream(load_intersection("net.net.xml"))
    out = stream.update(t_s, {"veh7": (x_m, y_m, heading_rad)})   # {vehicle_id: Prediction}

The model steps every 1 / model_rate_hz seconds (0.2 s), whatever the input rate. Each frame
continues the *chain* of the vehicle's frame one model step before it (the nearest one within
STEP_TOLERANCE of a step; none: the frame starts a chain, with change features 0), as evaluation
runs every phase of a trajectory. A chain keeps the GRU states of its live history chunks, exactly
the chunks `intent.batch.history_refs` cuts: one starts every `hop` steps and lives `window_steps`
steps, and a step is predicted by the oldest live one. So a prediction has seen at most the
history the model was trained on, stepping frame by frame gives the probabilities of `intent eval`,
and an update costs O(vehicles in it): features of the new frame only, one GRU step per live
chunk, all vehicles of the update in one batched forward pass (intent.model.StepNetwork: what a
vehicle's chunks share, the embeddings and GRU input projections of its frame, is computed once,
the attentions only for the chunk that counts). Where the input rate does not
divide the model step (12 Hz, jittery clocks), the chain steps at the nearest frame and the change
features divide by the true elapsed time.

A vehicle's life cycle (Prediction.state): "approaching" in the scope before the junction's outline,
"inside" from the outline on, and "exited" on the frame its motion crosses a goal line outward: that
frame's prediction is its last (with `exit_goal_id`); later frames of that id get none (counted as
"after_exit") until it leaves the scope, is not seen for `max_gap_s` or jumps, and it then comes back
as a new vehicle. A jump no vehicle can make (faster than MAX_SPEED_MPS) resets its history.
Torch's thread count is process-wide: every update runs on the predictor's `threads` and gives the
caller's setting back.

With `skip_far_lanes` (off by default: on TAF-BW a lane it skipped held up to 0.88 of the full
computation's probability, benchmarks/ab_predict_skip.py), lanes that cannot matter to a vehicle are
skipped: once it is on one entrance's approach (in a lane's scope before the entry, heading along) and in
no other entrance's lane's scope, those of every other entrance but the ones that merge with its own
before the goal line. A vehicle's lanes only ever shrink, so every lane's GRU state stays exact
(each lane's GRU runs on its own); a skipped lane gets probability 0 and the attention renormalises over
the rest. The projection onto the few lanes left goes through a spatial index
(intent.features.LaneIndex), which gives the same segments as projecting onto every segment.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path

import numpy as np
import torch

from netgen.errors import InputError
from netgen.geometry import arc_length_m
from netgen.intersection import Intersection
from netgen.reachability import ReachabilityMap
from intent.batch import Batch
from intent.features import (GOAL_STATE_ANGLES, LANE_STATE_ANGLES, JunctionArrays, LaneIndex, goal_reach, goal_state,
                             goal_vectors, lane_state, lane_vectors, project_indexed, project_to_lanes,
                             state_change_per_s)
from intent.model import State, StepNetwork, goal_log_probs
from intent.model_config import PRETRAINED, READOUTS  # PRETRAINED re-exported: intent.predictor.PRETRAINED is public

STEP_TOLERANCE = 0.3  # of a model step: how far from one step back a frame may lie to continue its chain
SCOPE_M = 5.0  # a vehicle farther than this from every virtual lane (or beyond its ends) is outside the scope
MAX_GAP_S = 1.0  # a vehicle not seen for longer is forgotten
MIN_MOTION_M = 0.3  # without a given heading, it follows the motion once the vehicle moved this far
# Faster than any road vehicle drives (324 km/h): a position farther from the vehicle's last one than this
# speed allows (plus JUMP_SLACK_M of tracker noise, for a jittery clock's tiny steps) is no motion but a
# tracker's id swap or reuse, and starts the vehicle afresh.
MAX_SPEED_MPS = 90.0
JUMP_SLACK_M = 1.0
GOAL_LINE_MARGIN_M = 1.0  # a tracked point this far beyond either end of a goal line still crosses it
BACKENDS = ("torch", "onnxruntime")
# Vehicles projected onto the lanes at a time: the [chunk, segments] temporaries of a few thousand
# densely sampled segments then stay in a core's cache (2.5x faster at 100 vehicles than all at once).
PROJECT_CHUNK = 16


def _onnx_session(model: torch.nn.Module, readout: str, threads: int):
    """An onnxruntime session of the model's step network, exported in memory, on `threads` threads."""
    import io
    import warnings

    try:
        import onnxruntime
    except ImportError:
        raise PredictionError("backend 'onnxruntime' needs the [deploy] extra (onnx, onnxruntime)") from None
    from intent.onnx_export import export_to

    buf = io.BytesIO()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        export_to(buf, model, readout)
    options = onnxruntime.SessionOptions()
    options.intra_op_num_threads, options.inter_op_num_threads = threads, 1
    return onnxruntime.InferenceSession(buf.getvalue(), options, providers=["CPUExecutionProvider"])


class PredictionError(InputError):
    """A problem with the input of a prediction (a track, a map, a checkpoint): the message says which."""


class VehicleState(str, Enum):
    """Where a vehicle is in its passage through the junction (the module docstring)."""

    APPROACHING = "approaching"  # in the scope, not yet inside the junction's outline
    INSIDE = "inside"  # inside the outline since it entered, no goal line crossed yet
    EXITED = "exited"  # crossed a goal line at this frame: the vehicle's last prediction


@dataclass(frozen=True)
class Prediction:
    """One vehicle at one frame: probabilities over the junction's exits and virtual lanes."""

    t_s: float
    goals: dict[str, float]  # goal id -> probability, sums to 1
    lanes: dict[str, float]  # virtual lane id -> probability; empty for a model without a lane branch
    unmapped: float | None = None  # mass of "the driven connector is not in the map", for a model with that slot
    state: VehicleState = VehicleState.APPROACHING
    exit_goal_id: str | None = None  # the goal line it crossed, on its "exited" prediction


@contextmanager
def torch_threads(n: int | None) -> Iterator[None]:
    """Torch's process-wide thread count set to `n` for the block, the caller's given back after (None: as it is)."""
    before = torch.get_num_threads()
    if n is None or n == before:
        yield
        return
    torch.set_num_threads(n)
    try:
        yield
    finally:
        torch.set_num_threads(before)


@dataclass
class _Frame:
    """What later frames of a vehicle need of this one: its time, state and chain."""

    t_s: float
    xy_m: np.ndarray  # [2]
    heading_rad: float
    lane: np.ndarray  # [L, 3] LANE_STATE, NaN on the lanes not projected at this frame
    goal: np.ndarray  # [G, 4] GOAL_STATE
    step: int  # model steps since the chain began
    chunks: dict[int, tuple]  # first step of each live history chunk -> its GRU states after this frame,
    # (h_lane [L', H] | None, h_goal [G, H] | None) float32 over the frame's `lanes`
    lanes: np.ndarray | None = None  # [L'] the lanes scored at this frame, ascending (None: all)
    reach: np.ndarray | None = None  # [G, 2] GOAL_REACH_FEATURES of this frame; None where the model has none


@dataclass
class _Plan:
    """The history chunks one update steps, as the step network's index inputs (intent.onnx_export)."""

    keys: list[tuple[int, int]]  # (frame index, chunk start) of each row of the states out: continuing, then new
    states: list[tuple]  # the continuing chunks' states before the step: (h_lane [L', H], h_goal [G, H], lanes)
    chunk_vehicle: np.ndarray  # [B] frame index of each continuing chunk
    fresh_vehicle: np.ndarray  # [F] frame index of each chunk that starts here
    readout: np.ndarray  # [V] row of the states out whose prediction counts for each frame


@dataclass
class _Vehicle:
    frames: list[_Frame] = field(default_factory=list)  # the last model step or so, oldest first
    entered: bool = False  # has been inside the junction's outline
    lanes: np.ndarray | None = None  # [L] bool, the lanes it may still drive (skip_far_lanes); None: all


@dataclass(frozen=True, eq=False)
class Outline:
    """A polygon's P edges as the even-odd point test reads them, computed once (no edges: nothing is inside)."""

    start_m: np.ndarray  # [P, 2] each edge's first corner
    end_y_m: np.ndarray  # [P] its second corner's y
    dx_per_dy: np.ndarray  # [P] inf or NaN on horizontal edges, which the test never reads

    @classmethod
    def of(cls, polygon_xy_m: np.ndarray) -> "Outline":
        """From [P, 2] corners (Intersection.outline_xy_m); fewer than 3 are no area."""
        a = np.asarray(polygon_xy_m, dtype=float).reshape(-1, 2)
        if len(a) < 3:
            a = np.zeros((0, 2))
        b = np.roll(a, -1, axis=0)
        with np.errstate(divide="ignore", invalid="ignore"):
            return cls(a, b[:, 1], (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1]))

    def contains(self, xy_m: np.ndarray) -> np.ndarray:
        """[V] whether each of the [V, 2] points lies inside (even-odd rule)."""
        if not len(self.start_m) or not len(xy_m):
            return np.zeros(len(xy_m), dtype=bool)
        x, y = xy_m[:, 0:1], xy_m[:, 1:2]  # [V, 1]
        a_x, a_y = self.start_m[:, 0], self.start_m[:, 1]
        straddles = (a_y > y) != (self.end_y_m > y)  # [V, P]; where True, the edge is not horizontal
        return np.count_nonzero(straddles & (x < a_x + (y - a_y) * self.dx_per_dy), axis=1) % 2 == 1


@dataclass(frozen=True, eq=False)
class GoalLines:
    """A junction's G goal lines as the life cycle tests them, computed once: each line's start, its unit
    vector and length, and its unit normal pointing out of the junction (along the exit's heading)."""

    start_m: np.ndarray  # [G, 2]
    unit: np.ndarray  # [G, 2] along the line from row 0 (zero for a line of no length)
    length_m: np.ndarray  # [G]
    normal: np.ndarray  # [G, 2]
    margin_m: float = GOAL_LINE_MARGIN_M  # a line counts this far beyond either end

    @classmethod
    def of(cls, lines_xy_m: np.ndarray, heading_rad: np.ndarray, margin_m: float = GOAL_LINE_MARGIN_M
           ) -> "GoalLines":
        """From [G, 2, 2] lines (ExitGoal.line_xy_m) and the exits' [G] headings."""
        start, along = lines_xy_m[:, 0], lines_xy_m[:, 1] - lines_xy_m[:, 0]
        length = np.linalg.norm(along, axis=1)
        real = length > 1e-6
        unit = np.where(real[:, None], along / np.where(real, length, 1.0)[:, None], 0.0)
        out_dir = np.stack([np.cos(heading_rad), np.sin(heading_rad)], axis=1)
        normal = np.where(real[:, None], np.stack([-unit[:, 1], unit[:, 0]], axis=1), out_dir)
        normal *= np.where(np.sum(normal * out_dir, axis=1) < 0, -1.0, 1.0)[:, None]
        return cls(start, unit, length, normal, margin_m)

    def crossed(self, prev_xy_m: np.ndarray, xy_m: np.ndarray) -> np.ndarray:
        """[V] index of the line each step prev -> now ([V, 2] each) crosses outward, the first along the step
        if several; -1 for none."""
        offset = np.sum(self.start_m * self.normal, axis=1)  # [G]
        side_before = prev_xy_m @ self.normal.T - offset  # [V, G] > 0: beyond the line
        side_now = xy_m @ self.normal.T - offset
        crosses = (side_before <= 0) & (side_now > 0)
        if not crosses.any():  # nearly every step: none near a goal line
            return np.full(len(xy_m), -1)
        f = np.where(crosses, -side_before / np.where(crosses, side_now - side_before, 1.0), np.inf)  # of the step
        at = prev_xy_m[:, None] + np.where(crosses, f, 0.0)[..., None] * (xy_m - prev_xy_m)[:, None]  # [V, G, 2]
        u = np.sum((at - self.start_m) * self.unit, axis=2)  # [V, G] along the line from its row 0
        crosses &= (u >= -self.margin_m) & (u <= self.length_m + self.margin_m)
        f = np.where(crosses, f, np.inf)
        return np.where(crosses.any(axis=1), f.argmin(axis=1), -1)


class Predictor:
    """A trained model and the feature and history settings it was trained with."""

    def __init__(self, model: torch.nn.Module, config, *, goal_readout: str | None = None, backend: str = "torch",
                 threads: int | None = 1, skip_far_lanes: bool = False, spatial_index: bool | None = None):
        """`backend`: "torch", or "onnxruntime" (the exported step network, intent.onnx_export; the
        [deploy] extra), the faster: 2 to 4 times on one vehicle (less overhead a call), 1.2 to 1.5 times
        on a hundred (benchmarks/bench_predict.py). `threads`: torch's threads during each update (the
        caller's are given back after; one step is a few small matrices, and more threads only spin on a
        busy machine); None leaves torch's setting as it is. `skip_far_lanes`: score only the lanes that can
        matter to each vehicle (the module docstring; the skipped ones get 0; the others move by at most
        1e-3 on Argoverse 2 and NGSIM but not on TAF-BW, hence off by default; needs the step network: a
        GRU, a lane branch and a goal encoder). `spatial_index`: project through intent.features.LaneIndex
        (the same values) rather than onto every segment (None: with skip_far_lanes)."""
        from intent.baselines import KNNBaseline

        if isinstance(model, KNNBaseline):
            raise PredictionError("the kNN baseline has no streaming predictor; use a neural model")
        if backend not in BACKENDS:
            raise PredictionError(f"backend {backend!r}: choose from {', '.join(BACKENDS)}")
        if goal_readout is not None and goal_readout not in READOUTS:
            raise PredictionError(f"goal_readout {goal_readout!r}: choose from {', '.join(READOUTS)}")
        if threads is not None and (isinstance(threads, bool) or not isinstance(threads, numbers.Integral)
                                    or threads < 1):
            raise PredictionError(f"threads {threads!r}: a whole number of at least 1, or None")
        self.threads = None if threads is None else int(threads)
        self.model = model.eval()
        self.config = config
        self.readout = goal_readout or config.model.goal_readout
        # The step network computes one step of the live history chunks with what they share computed once
        # (intent.model.StepNetwork); the variants it does not cover run the model's own forward pass.
        self.step_network = StepNetwork(model, self.readout) if StepNetwork.supports(config.model) else None
        if backend == "onnxruntime" and self.step_network is None:
            raise PredictionError(f"model {config.model.name!r}: backend 'onnxruntime' needs a GRU, a lane branch "
                                  "and a goal encoder; use backend 'torch'")
        self.session = (_onnx_session(model, self.readout, self.threads or torch.get_num_threads())
                        if backend == "onnxruntime" else None)
        self.step_s = 1.0 / config.features.model_rate_hz
        self.span_steps = config.features.rate_span_steps
        self.entry_s = config.features.lane_entry_s
        self.reachability = config.features.reachability
        self.window_steps = config.train.window_steps
        self.hop = max(1, self.window_steps // 2)
        self.temporal = bool(config.model.temporal)
        self.skip_far_lanes = bool(skip_far_lanes) and self.step_network is not None
        # The index pays only where few lanes are projected: over every lane, or for one vehicle, its extra numpy
        # calls cost more than the segments they spare (benchmarks/bench_predict.py, this machine).
        self.spatial_index = self.skip_far_lanes if spatial_index is None else bool(spatial_index)

    @classmethod
    def from_checkpoint(cls, path: str | Path, *, goal_readout: str | None = None, backend: str = "torch",
                        threads: int | None = 1, skip_far_lanes: bool = False, spatial_index: bool | None = None
                        ) -> "Predictor":
        from intent.checkpoint import load_model

        model, config, _ = load_model(Path(path))
        return cls(model, config, goal_readout=goal_readout, backend=backend, threads=threads,
                   skip_far_lanes=skip_far_lanes, spatial_index=spatial_index)

    @classmethod
    def pretrained(cls, *, backend: str = "torch", threads: int | None = 1, skip_far_lanes: bool = False,
                   spatial_index: bool | None = None) -> "Predictor":
        """The model shipped with the package (intent/models/, see its model card)."""
        if not PRETRAINED.is_file():
            raise PredictionError(f"{PRETRAINED}: the pretrained model is not installed with this package")
        return cls.from_checkpoint(PRETRAINED, backend=backend, threads=threads, skip_far_lanes=skip_far_lanes,
                                   spatial_index=spatial_index)

    def stream(self, junction: Intersection, *, scope_m: float = SCOPE_M, max_gap_s: float = MAX_GAP_S) -> "Stream":
        return Stream(self, junction, scope_m=scope_m, max_gap_s=max_gap_s)

    def predict_track(self, junction: Intersection, timestamps_s, xy_m, heading_rad=None
                      ) -> tuple[np.ndarray, np.ndarray]:
        """One vehicle's whole track, `xy_m` [N, 2]: [N, G] goal and [N, L] lane probabilities (NaN rows
        outside the scope and after the frame that crosses a goal line)."""
        t = _numeric("timestamps_s", timestamps_s)
        xy = _numeric("xy_m", xy_m)
        h = None if heading_rad is None else _numeric("heading_rad", heading_rad)
        if t.ndim != 1 or (h is not None and h.ndim != 1):
            raise PredictionError(f"track: timestamps_s {t.shape} and heading_rad {None if h is None else h.shape} "
                                  "must be one-dimensional, one value a frame")
        if xy.ndim != 2 or xy.shape[1] != 2:
            hint = " (transposed? give one (x_m, y_m) row per frame)" if xy.ndim == 2 and xy.shape[0] == 2 else ""
            raise PredictionError(f"track: xy_m has shape {xy.shape}, expected (N, 2){hint}")
        if len(t) != len(xy) or (h is not None and len(h) != len(t)):
            raise PredictionError(f"track: {len(t)} timestamps, {len(xy)} positions"
                                  + ("" if h is None else f", {len(h)} headings") + ": they must be as many")
        if np.any(np.diff(t) <= 0):
            raise PredictionError("track: timestamps must increase strictly")
        stream = self.stream(junction, max_gap_s=math.inf)
        goals = np.full((len(t), len(junction.goals)), np.nan)
        lanes = np.full((len(t), len(junction.lanes)), np.nan)
        for k in range(len(t)):
            state = (xy[k, 0], xy[k, 1]) if h is None else (xy[k, 0], xy[k, 1], h[k])
            out = stream.update(float(t[k]), {"track": state}).get("track")
            if out is not None:
                goals[k] = list(out.goals.values())
                lanes[k] = list(out.lanes.values()) if out.lanes else np.nan
        return goals, lanes


def _numeric(name: str, values) -> np.ndarray:
    """`values` as a float array; PredictionError for strings, objects or what is not numbers."""
    arr = np.asarray(values)
    if arr.dtype.kind not in "iuf":
        raise PredictionError(f"track: {name} must be numbers (seconds, metres, radians), got {arr.dtype} values")
    return arr.astype(float)


def _entrance_keeps(junction: Intersection, arrays: JunctionArrays, lane_entrance: np.ndarray, scope_m: float
                    ) -> np.ndarray:
    """[E, L] the lanes a vehicle matched to each entrance keeps: its own, and every other lane that comes
    within twice the scope of one of them before both reach their goal lines, heading within 60 degrees
    (connectors that merge inside the junction, where the model may take one for the other)."""
    n_l = len(junction.lanes)
    near = np.eye(n_l, dtype=bool)  # [L, L] lane l passes lane m
    for l, lane in enumerate(junction.lanes):
        xy = lane.centerline_xy_m
        s_l = arc_length_m(xy)
        q = np.arange(0.0, lane.exit_s_m, 2.0)
        pts = np.stack([np.interp(q, s_l, xy[:, 0]), np.interp(q, s_l, xy[:, 1])], axis=1)
        s_m, d_m, tangent = project_to_lanes(arrays, pts)  # [Q, L]
        along = np.cos(tangent - tangent[:, l:l + 1]) > 0.5
        near[l] |= np.any((np.abs(d_m) <= 2 * scope_m) & (s_m <= arrays.exit_s_m[None] + scope_m) & along, axis=0)
    own = np.eye(lane_entrance.max() + 1, dtype=bool)[lane_entrance].T  # [E, L]
    return own | ((own.astype(np.int64) @ near) > 0)


class Stream:
    """Frame-by-frame predictions for the vehicles at one junction (see the module docstring)."""

    def __init__(self, predictor: Predictor, junction: Intersection, *, scope_m: float, max_gap_s: float):
        if not junction.lanes or not junction.goals:
            raise PredictionError(f"{junction.intersection_id}: an intersection without virtual lanes or goals")
        self.p = predictor
        self.junction = junction
        self.arrays = JunctionArrays.of(junction)
        self.reach_map = ReachabilityMap.of(junction) if predictor.reachability else None
        self.goal_ids = [g.goal_id for g in junction.goals]
        self.lane_ids = [v.lane_id for v in junction.lanes]
        self.lane_goal_index = torch.as_tensor(junction.lane_goal_index, dtype=torch.long)
        self.lane_goal = np.eye(len(junction.goals), dtype=np.float32)[junction.lane_goal_index]  # [L, G] one-hot
        self.lane_goal_t = torch.from_numpy(self.lane_goal)
        self.lane_length_m = np.array([arc_length_m(v.centerline_xy_m)[-1] for v in junction.lanes])  # [L]
        self.entry_s_m = np.array([v.entry_s_m for v in junction.lanes])  # [L]
        self.index = LaneIndex.of(self.arrays.segments) if predictor.spatial_index else None
        entrances = list(dict.fromkeys(v.entrance_id for v in junction.lanes))
        self.lane_entrance = np.array([entrances.index(v.entrance_id) for v in junction.lanes])  # [L]
        self.lane_entrance_1hot = np.eye(len(entrances), dtype=np.int64)[self.lane_entrance]  # [L, E]
        self._lane_goal_of: dict[bytes, tuple[np.ndarray, torch.Tensor]] = {}  # lane subset -> its lane_goal
        self._lane_sets: dict[bytes, np.ndarray] = {}  # [L] bool row -> the lanes it marks
        self.entrance_keeps = (_entrance_keeps(junction, self.arrays, self.lane_entrance, scope_m)
                               if predictor.skip_far_lanes else None)  # [E, L]
        self.outline = Outline.of(junction.outline_xy_m)
        self.goal_lines = GoalLines.of(np.stack([g.line_xy_m for g in junction.goals]),
                                       np.array([g.heading_rad for g in junction.goals]))
        self.scope_m = scope_m
        self.max_gap_s = max_gap_s
        self.vehicles: dict[str, _Vehicle] = {}
        self.exited: dict[str, tuple[float, np.ndarray]] = {}  # vehicle -> time and position last seen after its exit
        self.skipped: dict[str, int] = {}  # reason -> updates of a vehicle that gave no prediction
        self.resets: dict[str, int] = {}  # reason -> vehicles whose history was dropped, their frame predicted afresh
        self.t_s: float | None = None

    def update(self, t_s: float, states: Mapping[str, tuple]) -> dict[str, Prediction]:
        """Predict every vehicle of this frame in the junction's scope: {vehicle_id: (x_m, y_m[, heading_rad])}.

        A vehicle with a bad state (not finite, time not after its last frame) is skipped and counted
        in `skipped`, as are frames after its exit; vehicles outside the scope get no prediction and are
        forgotten, as are vehicles not seen for `max_gap_s`; a jump faster than MAX_SPEED_MPS starts the
        vehicle afresh, counted in `resets`. PredictionError for a time or `states` of the wrong type.
        """
        if isinstance(t_s, bool) or not isinstance(t_s, numbers.Real):
            raise PredictionError(f"update: timestamp {t_s!r} is not a number of seconds")
        t_s = float(t_s)
        if not math.isfinite(t_s):
            raise PredictionError(f"update: timestamp {t_s} is not finite")
        if not isinstance(states, Mapping):
            raise PredictionError(f"update: states must be a mapping {{vehicle_id: (x_m, y_m[, heading_rad])}}, "
                                  f"got {type(states).__name__}")
        for vid, state in states.items():  # before any vehicle's history changes
            if isinstance(state, (Mapping, str, bytes)):
                raise PredictionError(f"update: vehicle {str(vid)!r}: state {state!r} is a {type(state).__name__}; "
                                      "give a sequence (x_m, y_m[, heading_rad])")
        self.t_s = t_s
        for vid in [v for v, veh in self.vehicles.items() if t_s - veh.frames[-1].t_s > self.max_gap_s]:
            del self.vehicles[vid]
        for vid in [v for v, (seen_s, _) in self.exited.items() if t_s - seen_s > self.max_gap_s]:
            del self.exited[vid]
        ids, xy, heading, gone = self._accept(t_s, states)
        if gone:
            self._after_exit(t_s, gone)
        if not ids:
            return {}
        with torch_threads(self.p.threads):
            return self._predict(t_s, ids, xy, heading)

    def _predict(self, t_s: float, ids: list[str], xy: np.ndarray, heading: np.ndarray) -> dict[str, Prediction]:
        """The predictions of the accepted vehicles of an update in the scope; the others are forgotten."""
        allowed = None
        if self.p.skip_far_lanes:
            full = np.ones(len(self.lane_ids), dtype=bool)
            allowed = np.array([full if veh is None or veh.lanes is None else veh.lanes
                                for veh in map(self.vehicles.get, ids)])  # [V, L]
        s_m, d_m, tangent = projected = self._project(xy, allowed)  # [V, L] each, NaN off `allowed`
        unknown = np.isnan(heading)
        if unknown.any():  # a first frame without a heading (a new vehicle: every lane projected): the nearest
            heading[unknown] = tangent[unknown, np.abs(d_m[unknown]).argmin(axis=1)]  # virtual lane's direction
        inside = self._in_scope(s_m, d_m)
        if allowed is not None and not inside.all():  # out of the scope of its own lanes; of another's?
            again = np.flatnonzero(~inside & ~allowed.all(axis=1))
            if len(again):
                inside[again] = self._in_scope(*self._project(xy[again])[:2])
        for vid in np.array(ids, dtype=object)[~inside]:
            self.vehicles.pop(vid, None)
            self._skip("outside_scope")
        ids = [v for v, k in zip(ids, inside) if k]
        if not ids:
            return {}
        xy, heading = xy[inside], heading[inside]
        projected = tuple(a[inside] for a in projected)
        lane = lane_state(self.arrays, xy, heading, projected)  # [V, L, 3]
        goal = goal_state(self.arrays, xy, heading)  # [V, G, 4]
        states, exit_goal = self._life_cycle(ids, xy)
        frames = [self._frame(vid, t_s, xy[i], heading[i], lane[i], goal[i]) for i, vid in enumerate(ids)]
        if self.reach_map is not None:  # the one rule of netgen.reachability, on the projection made above
            for f, r in zip(frames, goal_reach(self.reach_map, projected, heading)):
                f.reach = r
        if allowed is not None:
            allowed = self._narrow(allowed[inside], *projected, heading)
            every = allowed.all(axis=1)
            for f, row, all_lanes in zip(frames, allowed, every):
                f.lanes = None if all_lanes else self._lane_set(row)
        probs = self._forward(ids, frames)
        out = {}
        for i, (vid, frame, (g, l, u)) in enumerate(zip(ids, frames, probs)):
            out[vid] = Prediction(t_s, dict(zip(self.goal_ids, g.tolist())),
                                  dict(zip(self.lane_ids, l.tolist())) if l is not None else {},
                                  None if u is None else float(u), states[i],
                                  None if exit_goal[i] < 0 else self.goal_ids[exit_goal[i]])
            if states[i] is VehicleState.EXITED:  # its last prediction: later frames of this id get none
                self.vehicles.pop(vid, None)
                self.exited[vid] = (t_s, xy[i])
                continue
            veh = self.vehicles.setdefault(vid, _Vehicle())
            veh.entered = states[i] is VehicleState.INSIDE
            if allowed is not None:
                veh.lanes = allowed[i]
            veh.frames.append(frame)
            keep = t_s - (self.p.span_steps + STEP_TOLERANCE) * self.p.step_s
            veh.frames = [f for f in veh.frames if f.t_s >= keep]
        return out

    def _project(self, xy: np.ndarray, wanted: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """[V, L] s, d and tangent heading of [V, 2] positions on the lanes `wanted` marks ([V, L]; None: all),
        NaN on the others (without the spatial index every lane is projected)."""
        if self.index is None:
            return project_to_lanes(self.arrays, xy, PROJECT_CHUNK)
        return project_indexed(xy, self.arrays.segments, self.index, wanted)

    def _narrow(self, allowed: np.ndarray, s_m: np.ndarray, d_m: np.ndarray, tangent: np.ndarray,
                heading: np.ndarray) -> np.ndarray:
        """[V, L] the lanes each vehicle may still drive, of its `allowed` [V, L]: those of the one entrance
        whose approach it is on (in a lane's scope before its entry, heading along it) where no other
        entrance's lane has it in scope (and the lanes merging with them: entrance_keeps), else all; where
        that leaves none, `allowed` as it was. From [V, L] projections."""
        near = (np.abs(d_m) <= self.scope_m) & (s_m >= -self.scope_m) & (s_m <= self.lane_length_m + self.scope_m)
        ahead = near & (s_m <= self.entry_s_m) & (np.cos(heading[:, None] - tangent) > 0)
        on_approach = (ahead @ self.lane_entrance_1hot) > 0  # [V, E]
        near_entrance = (near @ self.lane_entrance_1hot) > 0
        # one approach, and no other entrance's lane near (real maps' entrances can share a road)
        matched = (on_approach.sum(axis=1) == 1) & (near_entrance.sum(axis=1) == 1)
        entrance = on_approach.argmax(axis=1)  # [V] where matched
        narrowed = allowed & np.where(matched[:, None], self.entrance_keeps[entrance], True)
        none = ~narrowed.any(axis=1)
        narrowed[none] = allowed[none]
        return narrowed

    def _in_scope(self, s_m: np.ndarray, d_m: np.ndarray) -> np.ndarray:
        """[V] within scope_m of some virtual lane, between its ends (which reach up- and downstream of the
        connector: the map's extension, netgen.sumo_net.UPSTREAM_M and DOWNSTREAM_M for SUMO), from [V, L] s and d."""
        return ((np.abs(d_m) <= self.scope_m) & (s_m >= -self.scope_m)
                & (s_m <= self.lane_length_m[None] + self.scope_m)).any(axis=1)

    def _life_cycle(self, ids: list[str], xy: np.ndarray) -> tuple[list[VehicleState], np.ndarray]:
        """Each vehicle's state at this frame and the index of the goal line it crossed since its last frame
        (-1: none), from its [V, 2] positions."""
        known = [self.vehicles.get(vid) for vid in ids]
        prev = np.array([xy[i] if veh is None else veh.frames[-1].xy_m for i, veh in enumerate(known)])
        crossed = self.goal_lines.crossed(prev, xy)  # [V]
        entered = np.array([veh is not None and veh.entered for veh in known])
        entered[~entered] = self.outline.contains(xy[~entered])
        states = [VehicleState.EXITED if c >= 0 else VehicleState.INSIDE if e else VehicleState.APPROACHING
                  for c, e in zip(crossed, entered)]
        return states, crossed

    def _after_exit(self, t_s: float, gone: list[tuple[str, np.ndarray]]) -> None:
        """Frames of vehicles that crossed a goal line: no prediction; one that left the scope is forgotten."""
        xy = np.array([p for _, p in gone])
        s_m, d_m, _ = self._project(xy)
        for (vid, p), in_scope in zip(gone, self._in_scope(s_m, d_m)):
            if in_scope:
                self.exited[vid] = (t_s, p)
                self._skip("after_exit")
            else:
                del self.exited[vid]
                self._skip("outside_scope")

    def _skip(self, reason: str) -> None:
        self.skipped[reason] = self.skipped.get(reason, 0) + 1

    def _jumped(self, t_s: float, last_s: float, last_xy: np.ndarray, xy: np.ndarray) -> bool:
        """Whether the vehicle moved farther since its last frame than MAX_SPEED_MPS allows; counted in `resets`."""
        if np.hypot(*(xy - last_xy)) <= MAX_SPEED_MPS * (t_s - last_s) + JUMP_SLACK_M:
            return False
        self.resets["jump"] = self.resets.get("jump", 0) + 1
        return True

    def _accept(self, t_s: float, states: Mapping[str, tuple]
                ) -> tuple[list[str], np.ndarray, np.ndarray, list[tuple[str, np.ndarray]]]:
        """The vehicles of an update that get a prediction, their positions [V, 2] and headings [V]
        (NaN: unknown); and the (vehicle, position) of those past their exit."""
        ids, xy, heading, gone = [], [], [], []
        for vid, state in states.items():
            vid = str(vid)
            try:
                x, y = float(state[0]), float(state[1])
                h = float(state[2]) if len(state) > 2 and state[2] is not None else None
            except (TypeError, ValueError, IndexError, KeyError):
                self._skip("malformed_state")
                continue
            if not (math.isfinite(x) and math.isfinite(y)) or (h is not None and not math.isfinite(h)):
                self._skip("non_finite_state")
                continue
            here = np.array([x, y])
            veh, after = self.vehicles.get(vid), self.exited.get(vid)
            last_s = veh.frames[-1].t_s if veh is not None else after[0] if after is not None else None
            if last_s is not None and t_s <= last_s:
                self._skip("time_not_increasing")
                continue
            if veh is not None and self._jumped(t_s, last_s, veh.frames[-1].xy_m, here):
                del self.vehicles[vid]  # its chain and GRU states belong to another vehicle
                veh = None
            if after is not None:
                if not self._jumped(t_s, last_s, after[1], here):
                    gone.append((vid, here))
                    continue
                del self.exited[vid]  # not the vehicle that left: a new one under its id
            if h is None:
                h = self._heading_from_motion(veh, here)
            ids.append(vid)
            xy.append((x, y))
            heading.append(np.nan if h is None else h)
        if not ids:
            return [], np.zeros((0, 2)), np.zeros(0), gone
        return ids, np.array(xy, dtype=float), np.array(heading, dtype=float), gone

    def _heading_from_motion(self, veh: _Vehicle | None, xy: np.ndarray) -> float | None:
        """The direction of the motion since the last frame; the last heading while standing; None for a new vehicle."""
        if veh is None:
            return None
        last = veh.frames[-1]
        d = xy - last.xy_m
        return float(np.arctan2(d[1], d[0])) if np.hypot(*d) >= MIN_MOTION_M else last.heading_rad

    def _back(self, vid: str, t_s: float, steps: int) -> _Frame | None:
        """The vehicle's frame nearest `steps` model steps before t_s, if one lies within the tolerance:
        STEP_TOLERANCE of a step, and less than half the time since its last frame (so at 25 Hz a frame
        4 input periods back does not pass for 5)."""
        veh = self.vehicles.get(vid)
        if veh is None:
            return None
        want = t_s - steps * self.p.step_s
        tol = min(STEP_TOLERANCE * self.p.step_s, 0.49 * (t_s - veh.frames[-1].t_s))
        best = min(veh.frames, key=lambda f: abs(f.t_s - want))
        return best if abs(best.t_s - want) <= tol else None

    def _frame(self, vid, t_s, xy, heading, lane, goal) -> _Frame:
        prev = self._back(vid, t_s, 1)
        step = 0 if prev is None else prev.step + 1
        return _Frame(t_s, xy, float(heading), lane, goal, step, {} if prev is None else prev.chunks)

    def _forward(self, ids: list[str], frames: list[_Frame]) -> list[tuple]:
        """One batched model step for every vehicle and its live history chunks; each frame's probabilities."""
        p = self.p
        # The change features of every vehicle at once: now against its frame span_steps back (itself, i.e.
        # change 0, where it has none).
        bases = [self._back(vid, f.t_s, p.span_steps) or f for vid, f in zip(ids, frames)]
        dt = np.array([f.t_s - b.t_s for f, b in zip(frames, bases)])
        dt = np.where(dt > 0, dt, 1.0)[:, None, None]  # [V, 1, 1]
        # (np.array of a list of arrays: np.stack's own overhead is most of the cost for a few vehicles)
        lane_now, goal_now = np.array([f.lane for f in frames]), np.array([f.goal for f in frames])  # [V, L|G, Q]
        lane_x = lane_vectors(lane_now, state_change_per_s(lane_now, np.array([b.lane for b in bases]), dt,
                                                           LANE_STATE_ANGLES),
                              self.arrays.connector_m if p.entry_s else None).astype(np.float32)  # [V, L, F]
        goal_x = goal_vectors(goal_now, state_change_per_s(goal_now, np.array([b.goal for b in bases]), dt,
                                                           GOAL_STATE_ANGLES),
                              np.array([f.reach for f in frames]) if p.reachability else None
                              ).astype(np.float32)  # [V, G, F]
        run = self._run_model if p.step_network is None else self._run_onnx if p.session is not None else self._run_step
        out: list[tuple] = [()] * len(frames)
        for rows, lanes in self._groups(frames):  # one batched step per set of lanes scored (one: all of them)
            group = [frames[i] for i in rows]
            plan = self._plan(group)
            lane_goal, lane_goal_t = self._lane_goal_for(lanes)
            if lanes is None:
                x_l = lane_x if len(rows) == len(frames) else lane_x[rows]
            else:
                x_l = lane_x[rows[:, None], lanes]  # [V', L', F]
            x_g = goal_x if lanes is None and len(rows) == len(frames) else goal_x[rows]
            goal, lane, slot, h_l, h_g = run(x_l, x_g, plan, lanes, lane_goal, lane_goal_t)
            for f in group:
                f.chunks = {}
            if p.temporal:
                for r, (i, c) in enumerate(plan.keys):
                    group[i].chunks[c] = (None if h_l is None else h_l[r], None if h_g is None else h_g[r], lanes)
            if not np.all(np.isfinite(goal)):
                raise PredictionError(f"{self.junction.intersection_id}: the model gave non-finite probabilities")
            if lane is not None and lanes is not None:  # the skipped lanes' probability is 0
                full = np.zeros((len(rows), len(self.lane_ids)), dtype=lane.dtype)
                full[:, lanes] = lane
                lane = full
            for k, i in enumerate(rows):
                out[i] = (goal[k], None if lane is None else lane[k], None if slot is None else slot[k])
        return out

    def _groups(self, frames: list[_Frame]) -> list[tuple[np.ndarray, np.ndarray | None]]:
        """The frames' indices per set of lanes scored, with that set ([L'] ascending; None: every lane)."""
        if all(f.lanes is None for f in frames):
            return [(np.arange(len(frames)), None)]
        by_key: dict[bytes | None, list[int]] = {}
        for i, f in enumerate(frames):
            by_key.setdefault(None if f.lanes is None else f.lanes.tobytes(), []).append(i)
        return [(np.array(rows), frames[rows[0]].lanes) for rows in by_key.values()]

    def _lane_set(self, row: np.ndarray) -> np.ndarray:
        """[L'] the lanes a [L] bool row marks, one array per set (so chunks of one set are told by identity)."""
        key = row.tobytes()
        if key not in self._lane_sets:
            self._lane_sets[key] = np.flatnonzero(row)
        return self._lane_sets[key]

    def _lane_goal_for(self, lanes: np.ndarray | None) -> tuple[np.ndarray, torch.Tensor]:
        """The [L', G] lane -> exit one-hot of a set of lanes, as numpy and torch (kept per set)."""
        if lanes is None:
            return self.lane_goal, self.lane_goal_t
        key = lanes.tobytes()
        if key not in self._lane_goal_of:
            sub = np.ascontiguousarray(self.lane_goal[lanes])
            self._lane_goal_of[key] = (sub, torch.from_numpy(sub))
        return self._lane_goal_of[key]

    def _plan(self, frames: list[_Frame]) -> _Plan:
        """Which history chunks this update steps: those of each frame's chain still live, and one that starts
        every `hop` steps (without a GRU, every frame is a chunk of its own)."""
        p = self.p
        continuing, fresh = [], []
        for i, f in enumerate(frames):
            if p.temporal:
                continuing += [(i, c, st) for c, st in f.chunks.items() if f.step - c < p.window_steps]
                if f.step % p.hop == 0:
                    fresh.append((i, f.step))
            else:
                fresh.append((i, 0))
        keys = [(i, c) for i, c, _ in continuing] + fresh
        row = {k: r for r, k in enumerate(keys)}
        used = [(i, self._used_chunk(f.step) if p.temporal else 0) for i, f in enumerate(frames)]
        return _Plan(keys, [st for _, _, st in continuing], np.array([i for i, _, _ in continuing], dtype=np.int64),
                     np.array([i for i, _ in fresh], dtype=np.int64), np.array([row[k] for k in used], dtype=np.int64))

    def _states_before(self, plan: _Plan, part: int, n: int, lanes: np.ndarray | None = None) -> np.ndarray:
        """[B, n, H] the continuing chunks' states of one element kind (0 lanes, 1 goals); of lanes, those of
        `lanes` (None: all), which a chunk's lanes always hold (a vehicle's lanes only shrink)."""
        hidden = self.p.config.model.hidden
        if not plan.states:
            return np.zeros((0, n, hidden), dtype=np.float32)
        if part == 1:
            return np.array([st[1] for st in plan.states])
        return np.array([st[0] if held is lanes or held is not None and np.array_equal(held, lanes)
                         else st[0][lanes] if held is None else st[0][np.searchsorted(held, lanes)]
                         for *st, held in plan.states])

    def _run_step(self, lane_x: np.ndarray, goal_x: np.ndarray, plan: _Plan, lanes: np.ndarray | None,
                  lane_goal: np.ndarray, lane_goal_t: torch.Tensor) -> tuple:
        """(goal [V, G], lane [V, L] | None, slot [V] | None, h_l [C, L, H] | None, h_g [C, G, H] | None) of
        the step network (intent.model.StepNetwork) in torch, over the lanes `lanes` (L of them; None: all);
        C = continuing chunks, then new ones."""
        inputs = (lane_x, goal_x, self._states_before(plan, 0, lane_x.shape[1], lanes),
                  self._states_before(plan, 1, goal_x.shape[1]), plan.chunk_vehicle, plan.fresh_vehicle, plan.readout)
        with torch.inference_mode():
            goal, lane, h_l, h_g, *slot = self.p.step_network(*map(torch.from_numpy, inputs), lane_goal_t)
        return goal.numpy(), lane.numpy(), slot[0].numpy() if slot else None, h_l.numpy(), h_g.numpy()

    def _run_onnx(self, lane_x: np.ndarray, goal_x: np.ndarray, plan: _Plan, lanes: np.ndarray | None,
                  lane_goal: np.ndarray, lane_goal_t: torch.Tensor) -> tuple:
        """As _run_step, through the exported step network (intent.onnx_export) in onnxruntime, whose lane axis
        is dynamic."""
        feed = {"lane_x": lane_x, "goal_x": goal_x, "h_lane": self._states_before(plan, 0, lane_x.shape[1], lanes),
                "h_goal": self._states_before(plan, 1, goal_x.shape[1]), "chunk_vehicle": plan.chunk_vehicle,
                "fresh_vehicle": plan.fresh_vehicle, "readout": plan.readout, "lane_goal": lane_goal}
        goal, lane, h_l, h_g, *slot = self.p.session.run(None, feed)
        return goal, lane, slot[0] if slot else None, h_l, h_g

    def _run_model(self, lane_x: np.ndarray, goal_x: np.ndarray, plan: _Plan, lanes: np.ndarray | None,
                   lane_goal: np.ndarray, lane_goal_t: torch.Tensor) -> tuple:
        """As _run_step, through the model's own forward pass, for the variants the step network does not
        cover (no GRU, no lane branch or no goal encoder): every chunk is an item of its own, every lane
        scored (`lanes` is None)."""
        p, rows = self.p, np.concatenate([plan.chunk_vehicle, plan.fresh_vehicle])
        lane_x, goal_x = lane_x[rows][:, None], goal_x[rows][:, None]  # [C, 1, L|G, F]
        c, n_l, n_g = len(rows), lane_x.shape[2], goal_x.shape[2]
        batch = Batch(
            lane_x=torch.from_numpy(lane_x), goal_x=torch.from_numpy(goal_x),
            lane_valid=torch.ones(c, n_l, dtype=torch.bool), goal_valid=torch.ones(c, n_g, dtype=torch.bool),
            lane_goal_index=self.lane_goal_index.expand(c, n_l), time_valid=torch.ones(c, 1, dtype=torch.bool),
            goal_label=torch.zeros(c, dtype=torch.long), lane_label=torch.full((c, 1), -1, dtype=torch.long),
            lane_unmapped=torch.zeros(c, 1, dtype=torch.bool), before_entry=torch.zeros(c, 1, dtype=torch.bool))
        state = self._model_state(plan, n_l, n_g) if p.temporal else None
        with torch.no_grad():
            out = p.model(batch, state)
            goal = goal_log_probs(out, batch, p.readout)[plan.readout, 0].exp().numpy()  # [V, G]
        lane = None if out.lane_logp is None else out.lane_logp[plan.readout, 0].exp().numpy()  # [V, L]
        slot = None if out.unmapped_logp is None else out.unmapped_logp[plan.readout, 0].exp().numpy()  # [V]
        h = out.state if p.temporal else State(None, None)
        return (goal, lane, slot, None if h.h_l is None else h.h_l.reshape(c, n_l, -1).numpy(),
                None if h.h_g is None else h.h_g.reshape(c, n_g, -1).numpy())

    def _model_state(self, plan: _Plan, n_l: int, n_g: int) -> State:
        """The chunks' GRU states packed as the model packs elements ([C * L|G, H]); zeros where a chunk starts."""
        def part(k: int, n: int, present: bool) -> torch.Tensor | None:
            if not present:
                return None
            new = np.zeros((len(plan.fresh_vehicle), n, self.p.config.model.hidden), dtype=np.float32)
            return torch.from_numpy(np.concatenate([self._states_before(plan, k, n), new]).reshape(-1, new.shape[-1]))

        model = self.p.model
        return State(h_g=part(1, n_g, model.goal_encoder is not None), h_l=part(0, n_l, model.lane_encoder is not None))

    def _used_chunk(self, step: int) -> int:
        """The history chunk whose prediction counts at chain step `step` (intent.batch.history_refs)."""
        w, hop = self.p.window_steps, self.p.hop
        return 0 if step < w else ((step - w) // hop + 1) * hop
