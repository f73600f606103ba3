"""Throughput of the intent models on CPU: training steps and evaluated frames per second.

    python benchmarks/bench_intent.py [--threads 2] [--batch 512] [--steps 8] [--lanes 16] [--goals 4]
    python benchmarks/bench_intent.py --data DATA [--noise-share 0.3] [--split unseen]

Prints the best-of-N seconds per training step (forward + backward + Adam) and per forward pass,
the implied steps and windows per second, and the frames per second of `intent.evaluate.predict`
(every phase of every trajectory, each frame from its bounded history) on a synthetic junction of
--lanes lanes and --goals goals: real features are not needed (shapes are what costs). With --data
it also times cutting a training batch from DATA's train split, without and with perception noise
on a share of its windows (intent.augment recomputes their features), whole training steps on it
(the batch cut, drop_driven_lane, forward, backward, Adam), and predict on its --split.

The figures of the code on PYTHONPATH: `git worktree add /tmp/base REV` and PYTHONPATH=/tmp/base
time an earlier revision with this same script (it uses only what both have).
"""

from __future__ import annotations

import argparse
import time

from pathlib import Path

import numpy as np
import torch

from intent.augment import add_perception_noise, load_tracks
from intent.batch import Batch, collate, drop_driven_lane, training_windows, window_ref
from intent.config import TrainConfig, resolve
from intent.data import IntersectionFeatures, load_split
from intent.evaluate import predict
from intent.features import FeatureConfig
from intent.model import build_model
from intent.train import intent_loss

try:
    from intent.train import backward_in_parts
except ImportError:  # revisions before it ran every batch whole
    backward_in_parts = None

EVAL_LAG = 5  # frames per model step: 25 Hz frames, the 5 Hz model


def synthetic_batch(b: int, t: int, n_lanes: int, n_goals: int, seed: int = 0) -> Batch:
    g = torch.Generator().manual_seed(seed)
    return Batch(
        lane_x=torch.randn(b, t, n_lanes, 7, generator=g), goal_x=torch.randn(b, t, n_goals, 9, generator=g),
        lane_valid=torch.ones(b, n_lanes, dtype=torch.bool), goal_valid=torch.ones(b, n_goals, dtype=torch.bool),
        lane_goal_index=torch.randint(0, n_goals, (b, n_lanes), generator=g),
        time_valid=torch.ones(b, t, dtype=torch.bool), goal_label=torch.randint(0, n_goals, (b,), generator=g),
        lane_label=torch.randint(0, n_lanes, (b, t), generator=g),
        lane_unmapped=torch.zeros(b, t, dtype=torch.bool), before_entry=torch.zeros(b, t, dtype=torch.bool))


def bench_batches(data_dir: Path, batch_size: int, noise_share: float, repeats: int) -> None:
    """Best-of-N seconds to assemble one training batch from real windows, clean and with noise."""
    tc = TrainConfig()
    feats = load_split(data_dir, "train", FeatureConfig(), progress=False)
    tracks = load_tracks(data_dir, feats)
    rows = training_windows(feats, tc.window_steps, tc.window_stride_steps)
    rng = np.random.default_rng(0)
    clean_s, noisy_s = [], []
    for _ in range(repeats):
        picked = rows[rng.choice(len(rows), batch_size, replace=False)]
        t0 = time.perf_counter()
        refs = [window_ref(feats, r, tc.window_steps, 0) for r in picked]
        batch = collate(refs)
        clean_s.append(time.perf_counter() - t0)
        noisy = rng.random(len(refs)) < noise_share
        t0 = time.perf_counter()
        add_perception_noise(batch, refs, noisy, tracks, rng, max_position_sigma_m=tc.noise_max_position_sigma_m,
                             max_heading_sigma_deg=tc.noise_max_heading_sigma_deg)
        noisy_s.append(time.perf_counter() - t0)
    print(f"batch of {batch_size} from {data_dir} ({len(feats)} junctions): cut and collate {min(clean_s):.3f} s, "
          f"perception noise on {noise_share:.0%} of it +{min(noisy_s):.3f} s (best of {repeats})")


def synthetic_junction(n_lanes: int, n_goals: int, n_trajectories: int, frames: int, seed: int = 0
                       ) -> IntersectionFeatures:
    """A junction of n_trajectories trajectories of `frames` 25 Hz frames each, random features."""
    rng = np.random.default_rng(seed)
    n = n_trajectories * frames
    return IntersectionFeatures(
        intersection_id="synthetic", lane_x=rng.normal(size=(n, n_lanes, 7)).astype(np.float32),
        goal_x=rng.normal(size=(n, n_goals, 9)).astype(np.float32),
        lane_goal_index=np.arange(n_lanes) % n_goals, traj_start=np.arange(n_trajectories + 1) * frames,
        trajectory_ids=np.array([f"t{k}" for k in range(n_trajectories)]),
        goal_label=rng.integers(0, n_goals, n_trajectories), lane_label=rng.integers(0, n_lanes, n),
        is_curved=np.zeros(n_trajectories, dtype=bool), dist_to_entry_m=np.zeros(n, dtype=np.float32),
        time_to_entry_s=np.zeros(n, dtype=np.float32), lag=EVAL_LAG)


def bench_eval(model, feats: list[IntersectionFeatures], history_steps: int, repeats: int
               ) -> tuple[float, float, int]:
    """(best-of-N wall seconds of predict over feats, best-of-N CPU seconds of this process, frames).
    On a machine busy with other work the CPU time is the fairer figure: wall time includes the
    time the OS gave to other processes."""
    wall, cpu = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        predict(model, feats, history_steps=history_steps, progress=False)
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return min(wall), min(cpu), sum(len(f.lane_x) for f in feats)


def bench_train_steps(data_dir: Path, name: str, batch_size: int, repeats: int) -> None:
    """Best-of-N and median seconds of whole training steps on DATA's train split, as intent.train runs them."""
    config = resolve(name, None)
    tc = config.train
    feats = load_split(data_dir, "train", config.features, progress=False)
    rows = training_windows(feats, tc.window_steps, tc.window_stride_steps)
    torch.manual_seed(0)
    model = build_model(config.model).train()
    opt = torch.optim.Adam(model.parameters(), lr=tc.lr)
    rng = np.random.default_rng(0)
    seconds, cpu = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        picked = rows[rng.choice(len(rows), min(batch_size, len(rows)), replace=False)]
        refs = [window_ref(feats, r, tc.window_steps, int(rng.integers(feats[r[0]].lag))) for r in picked]
        batch = collate(refs, release=True)
        if config.model.uses_lanes:
            batch = drop_driven_lane(batch, rng.random(len(refs)) < tc.drop_driven_lane_share)
        opt.zero_grad(set_to_none=True)
        if backward_in_parts is None:  # an earlier revision on PYTHONPATH: the batch whole
            loss, _ = intent_loss(model(batch), batch, config)
            loss.backward()
        else:
            backward_in_parts(model, batch, config)
        opt.step()
        seconds.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    best, median, cpu_best = min(seconds), sorted(seconds)[len(seconds) // 2], min(cpu)
    print(f"{name:10s} training steps of {batch_size} windows on {data_dir}: {best:.3f} s (median {median:.3f}), "
          f"{1 / best:.3f} steps/s; CPU {cpu_best:.3f} s, {1 / cpu_best:.3f} steps/s of CPU time")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--batch", type=int, default=512)
    p.add_argument("--steps", type=int, default=TrainConfig().window_steps, help="model steps per window (T)")
    p.add_argument("--lanes", type=int, default=16)
    p.add_argument("--goals", type=int, default=4)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--models", default="maam,mlp,goal-only")
    p.add_argument("--data", type=Path, help="also time batch assembly, training steps and evaluation on this dataset")
    p.add_argument("--split", default="test", help="the split of --data evaluated")
    p.add_argument("--noise-share", type=float, default=0.3, help="share of a batch's windows made noisy")
    p.add_argument("--eval-trajectories", type=int, default=40, help="trajectories of the synthetic junction evaluated")
    p.add_argument("--eval-frames", type=int, default=250, help="25 Hz frames per trajectory (10 s)")
    p.add_argument("--no-train", action="store_true", help="time evaluation only")
    p.add_argument("--no-eval", action="store_true", help="time training only")
    args = p.parse_args()
    torch.set_num_threads(args.threads)
    if args.data is not None:
        bench_batches(args.data, args.batch, args.noise_share, args.repeats)
    junction = synthetic_junction(args.lanes, args.goals, args.eval_trajectories, args.eval_frames)
    batch = synthetic_batch(args.batch, args.steps, args.lanes, args.goals)
    for name in args.models.split(","):
        config = resolve(name, None)
        torch.manual_seed(0)
        model = build_model(config.model)
        if not args.no_train:
            opt = torch.optim.Adam(model.parameters(), lr=1e-3)
            train_s, fwd_s = [], []
            for _ in range(args.repeats):
                t0 = time.perf_counter()
                loss, _ = intent_loss(model(batch), batch, config)
                opt.zero_grad()
                loss.backward()
                opt.step()
                train_s.append(time.perf_counter() - t0)
                with torch.no_grad():
                    t0 = time.perf_counter()
                    model(batch)
                    fwd_s.append(time.perf_counter() - t0)
            best = min(train_s)
            print(f"{name:10s} B={args.batch} T={args.steps} L={args.lanes} G={args.goals} threads={args.threads}: "
                  f"train step {best:.3f} s (median {sorted(train_s)[len(train_s) // 2]:.3f}), "
                  f"{1 / best:.2f} steps/s, forward {min(fwd_s):.3f} s, {args.batch / best:.0f} windows/s")
            if args.data is not None:
                bench_train_steps(args.data, name, args.batch, args.repeats)
        if args.no_eval:
            continue
        window = config.train.window_steps
        wall, cpu, frames = bench_eval(model, [junction], window, args.repeats)
        print(f"{name:10s} predict, {frames} frames of L={args.lanes} G={args.goals} threads={args.threads}: "
              f"{wall:.3f} s, {frames / wall:.0f} frames/s ({1e3 * wall / frames:.3f} ms a frame); "
              f"CPU {cpu:.3f} s, {frames / cpu:.0f} frames/s of CPU time")
        if args.data is not None:
            feats = load_split(args.data, args.split, config.features, progress=False)
            wall, cpu, frames = bench_eval(model, feats, window, args.repeats)
            print(f"{name:10s} predict, {args.data} {args.split} ({frames} frames): {wall:.3f} s, "
                  f"{frames / wall:.0f} frames/s; CPU {cpu:.3f} s, {frames / cpu:.0f} frames/s of CPU time")


if __name__ == "__main__":
    main()
