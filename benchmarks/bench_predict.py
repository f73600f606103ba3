"""Latency of the streaming predictor: microseconds per vehicle per frame, features and network together.

    python benchmarks/bench_predict.py [--checkpoint CK] [--vehicles 1,10,100,1000] [--backends torch,onnxruntime]
                                       [--frames 60] [--repeats 1] [--skip-far-lanes] [--json OUT]

For a 4-arm junction (synth_0_000, 20 virtual lanes) and a 6-arm one (synth_0_004, 42) of the
shipped library, V vehicles drive along random virtual lanes at 8 to 14 m/s, fed to
`Stream.update` at 25 Hz, one update per frame with every vehicle in it. Prints p50 and p99 of
(update wall time / V) over the timed frames, on 1 thread, after a warm-up of 10 frames, for the
torch backend and the exported step network in onnxruntime. The JSON also has the p50 of the
update's CPU time (of this thread): on a machine shared with other work, wall time includes the
time the OS gave to other processes, CPU time only the update's own work. With --repeats N every
figure is the median over N runs (a fresh stream each), and `runs_p50_us_per_vehicle` lists them.
Without --checkpoint a freshly initialised MAAM of the default configuration is timed (the same
arithmetic as a trained one).
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

# 1 thread throughout: numpy's BLAS (the feature projection) reads these when it loads, torch is set in main()
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np
import torch

from intent.checkpoint import load_model
from intent.config import resolve
from intent.model import build_model
from intent.predictor import Predictor
from netgen.load import load_intersection

ROOT = Path(__file__).resolve().parents[1]
JUNCTIONS = {"4-arm": ROOT / "networks/synth/synth_0_000/net.net.xml", "6-arm": ROOT / "networks/synth/synth_0_004/net.net.xml"}
STEP_S = 0.04
WARMUP = 10


def traffic(junction, n: int, frames: int, seed: int = 0) -> np.ndarray:
    """[frames, n, 3] x, y, heading of n vehicles driving along random virtual lanes from their entry area."""
    rng = np.random.default_rng(seed)
    out = np.zeros((frames, n, 3))
    for v in range(n):
        lane = junction.lanes[rng.integers(len(junction.lanes))]
        line = lane.centerline_xy_m
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(line, axis=0), axis=1))])
        start = rng.uniform(max(0.0, lane.entry_s_m - 40.0), max(0.1, lane.entry_s_m - 5.0))
        q = start + rng.uniform(8.0, 14.0) * STEP_S * np.arange(frames)
        x, y = np.interp(q, s, line[:, 0]), np.interp(q, s, line[:, 1])
        k = np.clip(np.searchsorted(s, q), 1, len(s) - 1)
        d = line[k] - line[k - 1]
        out[:, v] = np.stack([x, y, np.arctan2(d[:, 1], d[:, 0])], axis=1)
    return out


def bench(predictor: Predictor, junction, n: int, frames: int) -> dict:
    states = traffic(junction, n, frames + WARMUP)
    stream = predictor.stream(junction)
    ids = [f"v{k}" for k in range(n)]
    per_vehicle_us, cpu_us, predicted = [], [], []
    for f in range(frames + WARMUP):
        frame = {vid: tuple(states[f, k]) for k, vid in enumerate(ids)}
        t0, c0 = time.perf_counter(), time.thread_time()
        out = stream.update(f * STEP_S, frame)
        dt, dc = time.perf_counter() - t0, time.thread_time() - c0
        if f >= WARMUP:
            per_vehicle_us.append(dt / n * 1e6)
            cpu_us.append(dc / n * 1e6)
            predicted.append(len(out))
    return {"vehicles": n, "p50_us_per_vehicle": float(np.percentile(per_vehicle_us, 50)),
            "p99_us_per_vehicle": float(np.percentile(per_vehicle_us, 99)),
            "p50_cpu_us_per_vehicle": float(np.percentile(cpu_us, 50)),
            "p50_ms_per_update": float(np.percentile(per_vehicle_us, 50) * n / 1e3),
            "mean_predicted": float(np.mean(predicted))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", type=Path, help="a run's best.pt (default: a fresh default MAAM)")
    ap.add_argument("--vehicles", default="1,10,100,1000", help="comma-separated vehicle counts")
    ap.add_argument("--backends", default="torch,onnxruntime", help="comma-separated: torch, onnxruntime")
    ap.add_argument("--frames", type=int, default=60, help="timed frames per count")
    ap.add_argument("--repeats", type=int, default=1, help="runs per count; the figures are their medians")
    ap.add_argument("--skip-far-lanes", action=argparse.BooleanOptionalAction, default=False,
                    help="score only the lanes that can matter to each vehicle (Predictor skip_far_lanes)")
    ap.add_argument("--json", type=Path, help="write the figures here")
    args = ap.parse_args()
    torch.set_num_threads(1)
    if args.checkpoint is not None:
        model, config = load_model(args.checkpoint)[:2]
    else:
        config = resolve("maam", None)
        torch.manual_seed(0)
        model = build_model(config.model)
    rows = []
    for backend in (b for b in args.backends.split(",") if b):
        predictor = Predictor(model, config, backend=backend, skip_far_lanes=args.skip_far_lanes)
        for name, path in JUNCTIONS.items():
            junction = load_intersection(path)
            for n in (int(v) for v in args.vehicles.split(",") if v):
                runs = [bench(predictor, junction, n, args.frames) for _ in range(args.repeats)]
                row = {"backend": backend, "junction": name, "lanes": len(junction.lanes), "goals": len(junction.goals),
                       "vehicles": n, **{k: float(np.median([r[k] for r in runs])) for k in runs[0] if k != "vehicles"},
                       "runs_p50_us_per_vehicle": [r["p50_us_per_vehicle"] for r in runs]}
                rows.append(row)
                print(f"{backend:12s} {name} ({row['lanes']} lanes, {row['goals']} exits) {n:5d} vehicles: "
                      f"p50 {row['p50_us_per_vehicle']:8.1f} us, p99 {row['p99_us_per_vehicle']:8.1f} us per vehicle "
                      f"(CPU p50 {row['p50_cpu_us_per_vehicle']:8.1f} us) "
                      f"({row['p50_ms_per_update']:.2f} ms per update)", flush=True)
    if args.json is not None:
        args.json.write_text(json.dumps({"threads": 1, "repeats": args.repeats, "frames": args.frames,
                                         "skip_far_lanes": args.skip_far_lanes, "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
