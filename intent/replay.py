"""`intent replay`: a recording and its predictions as one self-contained HTML page that plays the scene.

The page holds everything inline (the data as JSON, the script, the style) and loads nothing else. It
draws the junction (outline, virtual lanes' centerlines, goal lines named by their exit ids) as SVG in
map coordinates under one `scale(1,-1)` (north up): each vehicle is a `<circle data-vehicle=ID>` at its
recorded (x_m, y_m) of the frame shown, filled with the colour of its top exit (that exit's goal line's),
labelled with that exit's probability. Clicking a vehicle plots its exit probabilities over time in the side
panel.
"""

from __future__ import annotations

import html
import json
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from netgen.errors import InputError
from netgen.intersection import Intersection
from netgen.io import OutputKind, atomic_path

GENERATOR = "intent replay"
MARKER = f'<meta name="generator" content="{GENERATOR}">'  # by which a rerun knows a page of ours
NO_PREDICTION_COLOUR = "#9e9e9e"
# Exit colours (matplotlib's tab10 less its grey, which means "no prediction"), repeated past nine exits
PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#bcbd22", "#17becf")
VIEW_RADIUS_M = 120.0  # the first view holds the map and the vehicles this near the junction's centre
TIME_TOLERANCE_S = 1e-6  # a prediction's timestamp_s and its track row's are the same float written twice


def is_replay(path: Path) -> bool:
    """Whether a file is a page this command wrote: its head carries MARKER."""
    try:
        with open(path, "rb") as f:
            head = f.read(4096)
    except OSError:
        return False
    return MARKER.encode() in head


REPLAY = OutputKind("page of intent replay", is_replay, lambda: {".html"})


@dataclass(frozen=True, eq=False)
class ReplayPredictions:
    """A row per predicted frame: vehicle, its row number in the track file, time, every exit's probability
    (NaN where unknown: a wide table knows only the top exit), and where known the state and exit taken."""

    vehicle_id: np.ndarray  # [N] str
    frame: np.ndarray  # [N] int, counts the vehicle's rows in the track file from 0
    timestamp_s: np.ndarray  # [N]
    goal_prob: np.ndarray  # [N, G] in the junction's goal order
    state: np.ndarray | None = None  # [N] approaching | inside | exited, None where unknown
    exit_goal_id: np.ndarray | None = None  # [N] the goal line crossed, on an "exited" row


def predictions_from_tables(junction: Intersection, long: pa.Table | None, wide: pa.Table | None,
                            source: str) -> ReplayPredictions:
    """The rows of `intent predict`'s long table (every exit's probability) and/or its wide one (the state
    and the top exit); InputError naming `source` where they are of another junction."""
    goal_ids = [g.goal_id for g in junction.goals]
    index = {g: k for k, g in enumerate(goal_ids)}

    def goal_index(ids: np.ndarray) -> np.ndarray:
        unknown = sorted(set(ids.tolist()) - set(index))
        if unknown:
            raise InputError(f"{source}: names exit(s) {', '.join(map(str, unknown[:5]))} that junction "
                             f"{junction.intersection_id} of the map lacks (it has {', '.join(goal_ids)})")
        return np.array([index[g] for g in ids], dtype=np.int64)

    if long is not None:
        others = set(long.column("intersection_id").unique().to_pylist()) - {junction.intersection_id}
        if others:
            raise InputError(f"{source}: predictions for intersection {sorted(map(str, others))[0]!r}, not the "
                             f"map's {junction.intersection_id!r} (give --junction or the map they were made on)")
        goals = long.filter(pc.equal(long.column("kind"), "goal"))
        vid = goals.column("trajectory_id").to_numpy(zero_copy_only=False).astype(str)
        frame = goals.column("frame").to_numpy().astype(np.int64)
        keys, inv = _keys(vid, frame)
        n = len(keys[0])
        goal_prob = np.full((n, len(goal_ids)), np.nan)
        goal_prob[inv, goal_index(goals.column("candidate_id").to_numpy(zero_copy_only=False))] = \
            goals.column("prob").to_numpy()
        timestamp_s = np.empty(n)
        timestamp_s[inv] = goals.column("timestamp_s").to_numpy()
        rows = ReplayPredictions(keys[0], keys[1], timestamp_s, goal_prob)
    elif wide is not None:
        vid = wide.column("vehicle_id").to_numpy(zero_copy_only=False).astype(str)
        frame = wide.column("frame").to_numpy().astype(np.int64)
        top = wide.column("top_goal_id").to_numpy(zero_copy_only=False)
        known = np.array([t is not None for t in top], dtype=bool)
        goal_prob = np.full((len(vid), len(goal_ids)), np.nan)
        goal_prob[np.flatnonzero(known), goal_index(top[known])] = wide.column("top_goal_prob").to_numpy(
            zero_copy_only=False)[known]
        rows = ReplayPredictions(vid, frame, wide.column("timestamp_s").to_numpy(), goal_prob)
    else:
        raise ValueError("predictions_from_tables needs the long or the wide table")
    if wide is None:
        return rows
    at = {(v, int(f)): k for k, (v, f) in enumerate(zip(
        wide.column("vehicle_id").to_numpy(zero_copy_only=False).astype(str), wide.column("frame").to_numpy()))}
    states = wide.column("state").to_numpy(zero_copy_only=False)
    exits = wide.column("exit_goal_id").to_numpy(zero_copy_only=False)
    where = [at.get((v, int(f))) for v, f in zip(rows.vehicle_id, rows.frame)]
    state = np.array([None if k is None else states[k] for k in where], dtype=object)
    exit_goal = np.array([None if k is None else exits[k] for k in where], dtype=object)
    return ReplayPredictions(rows.vehicle_id, rows.frame, rows.timestamp_s, rows.goal_prob, state, exit_goal)


def _keys(vid: np.ndarray, frame: np.ndarray) -> tuple[tuple[np.ndarray, np.ndarray], np.ndarray]:
    """The distinct (vehicle, frame) pairs, sorted, and each row's index into them."""
    names, code = np.unique(vid, return_inverse=True)
    span = int(frame.max()) + 1 if len(frame) else 1
    keys, inv = np.unique(code.astype(np.int64) * span + frame, return_inverse=True)
    return (names[keys // span], keys % span), inv.reshape(-1)


def read_predictions(path: Path, junction: Intersection) -> ReplayPredictions:
    """A predictions file of `intent predict --out`: the long table (with the wide one beside it, where
    that is there, for the states) or the wide one alone (the top exit only)."""
    from intent.export import is_predictions
    from intent.track_files import is_wide, wide_path

    path = Path(path)
    if not path.is_file():
        raise InputError(f"--predictions {path}: no such file")
    if is_predictions(path):
        beside = wide_path(path)
        return predictions_from_tables(junction, pq.read_table(path), pq.read_table(beside) if is_wide(beside)
                                       else None, f"--predictions {path}")
    if is_wide(path):
        return predictions_from_tables(junction, None, pq.read_table(path), f"--predictions {path}")
    raise InputError(f"--predictions {path}: not a predictions file of intent predict (its --out Parquet, or the "
                     ".wide.parquet beside it)")


def _round(values: np.ndarray, digits: int) -> list:
    """JSON numbers, None where NaN (JSON has no NaN)."""
    return [None if v != v else round(v, digits) for v in np.asarray(values, dtype=float).tolist()]


def track_frames(tracks: dict[str, np.ndarray]) -> np.ndarray:
    """[N] each track row's number among its vehicle's rows in time order, from 0 (the `frame` of intent predict)."""
    vid, t = tracks["vehicle_id"], tracks["timestamp_s"]
    by_vehicle = np.lexsort((t, vid))
    first = np.r_[True, vid[by_vehicle][1:] != vid[by_vehicle][:-1]]
    start = np.maximum.accumulate(np.where(first, np.arange(len(vid)), 0))
    frame = np.empty(len(vid), dtype=np.int64)
    frame[by_vehicle] = np.arange(len(vid)) - start
    return frame


def scene_data(junction: Intersection, tracks: dict[str, np.ndarray], predictions: ReplayPredictions | None,
               title: str, source: str = "") -> dict:
    """What the page draws, as JSON-ready values: the map, the recording's timestamps and per vehicle its rows
    (index into the timestamps, x_m, y_m, top exit index or -1, every exit's probability or None, state).

    `tracks`: read_tracks columns. A prediction must name a row of the tracks (the same vehicle, row number
    and time): InputError otherwise, as for predictions made from other tracks."""
    vid = np.asarray(tracks["vehicle_id"]).astype(str)
    t = np.asarray(tracks["timestamp_s"], dtype=float)
    times = np.unique(t)
    frame = track_frames({"vehicle_id": vid, "timestamp_s": t})
    n_goals = len(junction.goals)
    prob = np.full((len(vid), n_goals), np.nan)
    state = np.full(len(vid), None, dtype=object)
    exit_goal = np.full(len(vid), None, dtype=object)
    goal_index = {g.goal_id: k for k, g in enumerate(junction.goals)}
    if predictions is not None:
        row_of = {(v, int(f)): k for k, (v, f) in enumerate(zip(vid.tolist(), frame.tolist()))}
        for k, (v, f, ts) in enumerate(zip(predictions.vehicle_id.tolist(), predictions.frame.tolist(),
                                           predictions.timestamp_s.tolist())):
            row = row_of.get((v, int(f)))
            if row is None or abs(t[row] - ts) > TIME_TOLERANCE_S:
                raise InputError(f"{source or 'predictions'}: vehicle {v!r} row {f} at {ts:g} s is not a row of the "
                                 "tracks (predictions made from other tracks?)")
            prob[row] = predictions.goal_prob[k]
            if predictions.state is not None:
                state[row] = predictions.state[k]
                exit_goal[row] = predictions.exit_goal_id[k]
        unknown = {g for g in exit_goal.tolist() if g is not None} - set(goal_index)
        if unknown:
            raise InputError(f"{source or 'predictions'}: exit {sorted(unknown)[0]!r} is not one of junction "
                             f"{junction.intersection_id}'s")
    known = ~np.all(np.isnan(prob), axis=1)
    top = np.where(known, np.argmax(np.nan_to_num(prob, nan=-1.0), axis=1), -1)
    names, first, code = np.unique(vid, return_index=True, return_inverse=True)
    by_vehicle = np.lexsort((t, code))
    bounds = np.searchsorted(code[by_vehicle], np.arange(len(names) + 1))
    vehicles = []
    for c in np.argsort(first, kind="stable"):  # in order of first appearance
        rows = by_vehicle[bounds[c]:bounds[c + 1]]  # in time order
        vehicles.append({
            "id": str(names[c]), "k": np.searchsorted(times, t[rows]).tolist(),
            "x": _round(tracks["x_m"][rows], 3), "y": _round(tracks["y_m"][rows], 3),
            "top": top[rows].tolist(),
            "probs": [_round(prob[r], 4) if known[r] else None for r in rows],
            "state": state[rows].tolist(),
            "exit": [-1 if g is None else goal_index[g] for g in exit_goal[rows].tolist()]})
    goals = [{"id": g.goal_id, "xy": [_round(p, 2) for p in g.line_xy_m], "heading_rad": round(g.heading_rad, 4),
              "colour": PALETTE[k % len(PALETTE)]} for k, g in enumerate(junction.goals)]
    lanes = [{"id": v.lane_id, "goal": junction.goal_index(v.goal_id),
              "xy": [_round(p, 2) for p in v.centerline_xy_m]} for v in junction.lanes]
    return {"generator": GENERATOR, "title": title, "source": source, "junction": junction.intersection_id,
            "map": {"outline": [_round(p, 2) for p in junction.outline_xy_m], "goals": goals, "lanes": lanes,
                    "center": _round(junction.center_xy_m, 2)}, "view_radius_m": VIEW_RADIUS_M,
            "times": _round(times, 4), "vehicles": vehicles, "no_prediction_colour": NO_PREDICTION_COLOUR}


def embedded_json(data: dict) -> str:
    """JSON that is safe inside a <script> element: no '<', '>' or '&' that could end it or open a comment."""
    text = json.dumps(data, separators=(",", ":"), allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def replay_html(junction: Intersection, tracks: dict[str, np.ndarray], predictions: ReplayPredictions | None,
                title: str, source: str = "") -> str:
    """The whole page: map, tracks and predictions inline, with the player's script and style."""
    fill = {"TITLE": html.escape(title), "DATA": embedded_json(scene_data(junction, tracks, predictions, title,
                                                                          source))}
    return re.sub(r"@@(TITLE|DATA)@@", lambda m: fill[m.group(1)], _PAGE)  # one pass: no value is re-read


def write_replay(path: Path, page: str) -> None:
    """The page under a temporary name, then renamed."""
    with atomic_path(Path(path)) as tmp:
        tmp.write_text(page, encoding="utf-8")


_PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
""" + MARKER + """
<meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="icon" href="data:,">
<title>@@TITLE@@</title>
<style>
html, body { margin: 0; height: 100%; }
body { display: flex; font: 13px/1.4 system-ui, sans-serif; color: #222; }
#main { flex: 1; display: flex; flex-direction: column; min-width: 0; }
#bar { display: flex; gap: 10px; align-items: center; padding: 6px 10px; background: #f4f4f4;
       border-bottom: 1px solid #ccc; }
#bar button { width: 64px; }
#time { flex: 1; }
#clock { font-variant-numeric: tabular-nums; min-width: 150px; }
#scene { flex: 1; width: 100%; min-height: 0; background: #fff; touch-action: none; }
#side { width: 340px; border-left: 1px solid #ccc; padding: 8px 12px; overflow: auto; }
#side h1 { font-size: 15px; margin: 4px 0 8px; word-break: break-all; }
#side h2 { font-size: 14px; margin: 12px 0 4px; word-break: break-all; }
#hint, #state { color: #555; }
table { border-collapse: collapse; }
td { padding: 1px 6px 1px 0; font-variant-numeric: tabular-nums; }
.swatch { display: inline-block; width: 12px; height: 12px; border-radius: 2px; vertical-align: -2px; }
/* strokes in screen pixels, whatever the zoom */
.outline, .lane, .goal, .vehicle { vector-effect: non-scaling-stroke; }
.outline { fill: #eef0f3; stroke: #9aa3ad; stroke-width: 1; }
.lane { fill: none; stroke: #b8bec6; stroke-width: 1; }
.goal { stroke-width: 4; stroke-linecap: round; }
.goal-label { font-size: 3.2px; font-weight: 600; paint-order: stroke; stroke: #fff; stroke-width: 0.6px; }
.vehicle { stroke: #222; stroke-width: 1; cursor: pointer; }
.vehicle.selected { stroke: #000; stroke-width: 3; }
.vehicle-label { font-size: 2.2px; paint-order: stroke; stroke: #fff; stroke-width: 0.4px; pointer-events: none; }
#chart text { font-size: 10px; fill: #555; }
</style>
</head>
<body>
<div id="main">
  <div id="bar">
    <button id="play" type="button">Play</button>
    <input id="time" type="range" min="0" max="0" step="1" value="0" aria-label="frame">
    <span id="clock"></span>
    <label>speed <select id="speed">
      <option value="0.25">0.25x</option><option value="0.5">0.5x</option><option value="1" selected>1x</option>
      <option value="2">2x</option><option value="4">4x</option><option value="8">8x</option>
    </select></label>
    <label><input id="labels" type="checkbox" checked> labels</label>
  </div>
  <svg id="scene" role="img" aria-label="the junction and its vehicles">
    <g id="world" transform="scale(1,-1)">
      <g id="outline"></g><g id="lanes"></g><g id="goals"></g><g id="vehicles"></g><g id="labels-layer"></g>
    </g>
  </svg>
</div>
<div id="side">
  <h1 id="title"></h1>
  <div id="summary"></div>
  <h2 id="vehicle-id">No vehicle selected</h2>
  <div id="hint">Click a vehicle to see its exit probabilities over time. Drag to pan, wheel to zoom,
    space to play or pause, arrow keys to step.</div>
  <div id="state"></div>
  <svg id="chart" width="316" height="190"></svg>
  <table id="probs"></table>
  <h2>Exits</h2>
  <table id="legend"></table>
</div>
<script type="application/json" id="scene-data">@@DATA@@</script>
<script>
"use strict";
const DATA = JSON.parse(document.getElementById("scene-data").textContent);
const NS = "http://www.w3.org/2000/svg";
const T = DATA.times, G = DATA.map.goals, V = DATA.vehicles;
const svg = document.getElementById("scene"), slider = document.getElementById("time");
const playButton = document.getElementById("play"), speedSelect = document.getElementById("speed");
const labelsBox = document.getElementById("labels");
let frame = 0, selected = -1, playing = false, simT = 0, lastNow = 0;

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}
function pts(xy) { return xy.filter(p => p[0] !== null && p[1] !== null).map(p => p[0] + "," + p[1]).join(" "); }
function colour(top) { return top >= 0 ? G[top].colour : DATA.no_prediction_colour; }
function uprightText(parent, cls, x, y, text, fill) {
  const t = el("text", {class: cls, transform: `translate(${x},${y}) scale(1,-1)`}, parent);
  if (fill) t.setAttribute("fill", fill);
  t.textContent = text;
  return t;
}

// The map, in map coordinates (the world group flips y so that north is up)
el("polygon", {class: "outline", points: pts(DATA.map.outline)}, document.getElementById("outline"));
for (const lane of DATA.map.lanes)
  el("polyline", {class: "lane", points: pts(lane.xy), "data-lane": lane.id}, document.getElementById("lanes"));
const goalLayer = document.getElementById("goals");
for (const g of G) {
  el("line", {class: "goal", x1: g.xy[0][0], y1: g.xy[0][1], x2: g.xy[1][0], y2: g.xy[1][1], stroke: g.colour,
              "data-goal": g.id}, goalLayer);
  const mx = (g.xy[0][0] + g.xy[1][0]) / 2 + 4 * Math.cos(g.heading_rad);
  const my = (g.xy[0][1] + g.xy[1][1]) / 2 + 4 * Math.sin(g.heading_rad);
  uprightText(goalLayer, "goal-label", mx, my, g.id, g.colour).setAttribute("text-anchor", "middle");
}

// The view: the map and the vehicles near it, padded; drag pans, the wheel zooms about the pointer
const xs = [], ys = [], [cx, cy] = DATA.map.center;
for (const p of [...DATA.map.outline, ...G.flatMap(g => g.xy), ...DATA.map.lanes.flatMap(l => l.xy)])
  if (p[0] !== null && p[1] !== null) { xs.push(p[0]); ys.push(-p[1]); }
for (const v of V) v.x.forEach((x, j) => {
  const y = v.y[j];  // a vehicle far off (a long corridor, a misplaced track) would shrink the junction to a dot
  if (x !== null && y !== null && Math.hypot(x - cx, y - cy) < DATA.view_radius_m) { xs.push(x); ys.push(-y); }
});
if (!xs.length) { xs.push(cx); ys.push(-cy); }
const pad = 8, vb = {x: Math.min(...xs) - pad, y: Math.min(...ys) - pad};
vb.w = Math.max(...xs) + pad - vb.x; vb.h = Math.max(...ys) + pad - vb.y;
function setView() { svg.setAttribute("viewBox", `${vb.x} ${vb.y} ${vb.w} ${vb.h}`); }
setView();
function svgPoint(e) {
  const p = svg.createSVGPoint(); p.x = e.clientX; p.y = e.clientY;
  return p.matrixTransform(svg.getScreenCTM().inverse());
}
svg.addEventListener("wheel", e => {
  e.preventDefault();
  const f = Math.exp(Math.max(-1, Math.min(1, e.deltaY * 0.002))), p = svgPoint(e);
  vb.x = p.x - (p.x - vb.x) * f; vb.y = p.y - (p.y - vb.y) * f; vb.w *= f; vb.h *= f;
  setView();
}, {passive: false});
let drag = null;
svg.addEventListener("pointerdown", e => { drag = {x: e.clientX, y: e.clientY, vx: vb.x, vy: vb.y, moved: false}; });
svg.addEventListener("pointermove", e => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  if (!drag.moved && Math.hypot(dx, dy) < 3) return;
  drag.moved = true;
  const scale = svg.getScreenCTM().a;
  vb.x = drag.vx - dx / scale; vb.y = drag.vy - dy / scale;
  setView();
});
addEventListener("pointerup", () => { drag = null; });

// The vehicles: one circle and one label each, shown at the frames where the vehicle has a row
const vehicleLayer = document.getElementById("vehicles"), labelLayer = document.getElementById("labels-layer");
const circles = V.map((v, i) => {
  const c = el("circle", {class: "vehicle", r: 1.6, cx: 0, cy: 0, "data-vehicle": v.id, display: "none"}, vehicleLayer);
  c.addEventListener("click", e => { if (!(drag && drag.moved)) select(i); e.stopPropagation(); });
  return c;
});
const labels = V.map(() => uprightText(labelLayer, "vehicle-label", 0, 0, ""));
function rowAt(v, k) {  // the vehicle's row at frame k, or -1
  let lo = 0, hi = v.k.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (v.k[mid] === k) return mid;
    if (v.k[mid] < k) lo = mid + 1; else hi = mid - 1;
  }
  return -1;
}
function pct(p) { return p === null ? "" : (100 * p).toFixed(p >= 0.995 || p < 0.1 ? 1 : 0) + " %"; }
function show(k) {
  frame = k;
  slider.value = k;
  let n = 0;
  V.forEach((v, i) => {
    const j = rowAt(v, k), c = circles[i], lab = labels[i];
    if (j < 0 || v.x[j] === null || v.y[j] === null) {
      c.setAttribute("display", "none"); lab.setAttribute("display", "none"); return;
    }
    n++;
    const top = v.top[j];
    c.setAttribute("cx", v.x[j]); c.setAttribute("cy", v.y[j]); c.setAttribute("display", "inline");
    c.setAttribute("fill", colour(top));
    c.setAttribute("fill-opacity", top >= 0 ? 0.35 + 0.65 * v.probs[j][top] : 0.6);
    c.setAttribute("data-top", top >= 0 ? G[top].id : "");
    lab.setAttribute("transform", `translate(${v.x[j] + 2},${v.y[j] + 1.4}) scale(1,-1)`);
    lab.textContent = top >= 0 ? pct(v.probs[j][top]) : "";  // the exit is the colour
    lab.setAttribute("display", labelsBox.checked && top >= 0 ? "inline" : "none");
  });
  document.getElementById("clock").textContent =
    `t = ${T.length ? T[k].toFixed(2) : "-"} s, frame ${k + 1}/${T.length}, ${n} vehicles`;
  drawPanel();
}

// The side panel: the selected vehicle's exit probabilities over its rows, a cursor at the frame shown
const chart = document.getElementById("chart"), W = 316, H = 190, L = 30, R = 8, TOP = 8, B = 22;
function select(i) {
  selected = i;
  circles.forEach((c, j) => c.classList.toggle("selected", j === i));
  const v = V[i];
  document.getElementById("vehicle-id").textContent = v.id;
  document.getElementById("hint").textContent = "";
  chart.replaceChildren();
  const t0 = T[v.k[0]], t1 = Math.max(T[v.k[v.k.length - 1]], t0 + 1e-3);
  const px = t => L + (W - L - R) * (t - t0) / (t1 - t0), py = p => TOP + (H - TOP - B) * (1 - p);
  el("rect", {x: L, y: TOP, width: W - L - R, height: H - TOP - B, fill: "#fafafa", stroke: "#ccc"}, chart);
  for (const p of [0, 0.5, 1]) {
    el("line", {x1: L, x2: W - R, y1: py(p), y2: py(p), stroke: "#e3e3e3"}, chart);
    el("text", {x: L - 4, y: py(p) + 3, "text-anchor": "end"}, chart).textContent = p.toFixed(1);
  }
  el("text", {x: L, y: H - 6}, chart).textContent = t0.toFixed(1) + " s";
  el("text", {x: W - R, y: H - 6, "text-anchor": "end"}, chart).textContent = t1.toFixed(1) + " s";
  G.forEach((g, gi) => {
    let run = [];
    const flush = () => {
      if (run.length) el("polyline", {points: run.join(" "), fill: "none", stroke: g.colour, "stroke-width": 1.6,
                                      "data-goal": g.id}, chart);
      run = [];
    };
    v.k.forEach((k, j) => {
      const p = v.probs[j] ? v.probs[j][gi] : null;
      if (p === null) flush(); else run.push(px(T[k]).toFixed(2) + "," + py(p).toFixed(2));
    });
    flush();
  });
  el("line", {id: "cursor", y1: TOP, y2: H - B, stroke: "#222", "stroke-dasharray": "3,2"}, chart);
  drawPanel();
}
function drawPanel() {
  if (selected < 0) return;
  const v = V[selected], j = rowAt(v, frame), cursor = document.getElementById("cursor");
  const t0 = T[v.k[0]], t1 = Math.max(T[v.k[v.k.length - 1]], t0 + 1e-3);
  const inside = T.length && T[frame] >= t0 && T[frame] <= t1;
  cursor.setAttribute("display", inside ? "inline" : "none");
  if (inside) {
    const x = L + (W - L - R) * (T[frame] - t0) / (t1 - t0);
    cursor.setAttribute("x1", x); cursor.setAttribute("x2", x);
  }
  let text;
  if (j < 0) text = "not in this frame";
  else if (!v.probs[j]) text = "no prediction in this frame (outside the junction's scope, or after its exit)";
  else text = (v.state[j] || "predicted") + (v.exit[j] >= 0 ? " through " + G[v.exit[j]].id : "");
  document.getElementById("state").textContent = text;
  const table = document.getElementById("probs");
  table.replaceChildren();
  if (j >= 0 && v.probs[j]) G.forEach((g, gi) => {
    const tr = table.insertRow(), sw = document.createElement("span");
    sw.className = "swatch"; sw.style.background = g.colour;
    tr.insertCell().appendChild(sw);
    tr.insertCell().textContent = g.id;
    tr.insertCell().textContent = v.probs[j][gi] === null ? "?" : pct(v.probs[j][gi]);
  });
}

// Summary and legend
document.getElementById("title").textContent = DATA.title;
document.getElementById("summary").textContent =
  `${V.length} vehicles, ${T.length} frames` +
  (T.length ? `, ${T[0].toFixed(1)} to ${T[T.length - 1].toFixed(1)} s` : "") +
  (DATA.source ? `; predictions: ${DATA.source}` : "; no predictions");
const legend = document.getElementById("legend");
for (const g of [...G, {id: "no prediction", colour: DATA.no_prediction_colour}]) {
  const tr = legend.insertRow(), sw = document.createElement("span");
  sw.className = "swatch"; sw.style.background = g.colour;
  tr.insertCell().appendChild(sw);
  tr.insertCell().textContent = g.id;
}

// Playing: the recording's own time, times the speed; it stops at the last frame
function tick(now) {
  if (!playing) return;
  simT += (now - lastNow) / 1000 * Number(speedSelect.value);
  lastNow = now;
  let k = frame;
  while (k + 1 < T.length && T[k + 1] <= simT) k++;
  if (k !== frame) show(k);
  if (k >= T.length - 1) pause(); else requestAnimationFrame(tick);
}
function play() {
  if (T.length < 2) return;
  if (frame >= T.length - 1) show(0);
  playing = true; playButton.textContent = "Pause";
  simT = T[frame]; lastNow = performance.now();
  requestAnimationFrame(tick);
}
function pause() { playing = false; playButton.textContent = "Play"; }
playButton.addEventListener("click", () => playing ? pause() : play());
slider.max = Math.max(T.length - 1, 0);
slider.addEventListener("input", () => { show(Number(slider.value)); simT = T[frame]; });
labelsBox.addEventListener("change", () => show(frame));
addEventListener("keydown", e => {
  const tag = e.target.tagName;  // a focused control keeps its own keys (space on a button clicks it)
  if (tag === "BUTTON" || tag === "SELECT" || tag === "INPUT" && (e.key !== " " || e.target.type !== "range")) return;
  if (e.key === " ") { e.preventDefault(); playing ? pause() : play(); }
  else if (e.key === "ArrowRight" && frame + 1 < T.length) { show(frame + 1); simT = T[frame]; }
  else if (e.key === "ArrowLeft" && frame > 0) { show(frame - 1); simT = T[frame]; }
});
show(0);
</script>
</body>
</html>
"""
