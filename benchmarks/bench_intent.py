"""Throughput of the intent models on CPU: training steps and inference on synthetic batches.

    python benchmarks/bench_intent.py [--threads 2] [--batch 512] [--steps 8] [--lanes 16] [--goals 4]
    python benchmarks/bench_intent.py --data DATA [--noise-share 0.3]

Prints the best-of-N seconds per training step (forward + backward + Adam) and per forward pass,
and the implied windows per second; real features are not needed (shapes are what costs).
With --data it also times cutting a training batch from DATA's train split, without and with
perception noise on a share of its windows (intent.augment recomputes their features).
"""

from __future__ import annotations

import argparse
import time

from pathlib import Path

import numpy as np
import torch

from intent.augment import add_perception_noise, load_tracks
from intent.batch import Batch, collate, training_windows, window_ref
from intent.config import TrainConfig, resolve
from intent.data import load_split
from intent.features import FeatureConfig
from intent.model import build_model
from intent.train import intent_loss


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


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--batch", type=int, default=512)
    p.add_argument("--steps", type=int, default=TrainConfig().window_steps, help="model steps per window (T)")
    p.add_argument("--lanes", type=int, default=16)
    p.add_argument("--goals", type=int, default=4)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--models", default="maam,mlp,goal-only")
    p.add_argument("--data", type=Path, help="also time batch assembly on this dataset's train split")
    p.add_argument("--noise-share", type=float, default=0.3, help="share of a batch's windows made noisy")
    args = p.parse_args()
    torch.set_num_threads(args.threads)
    if args.data is not None:
        bench_batches(args.data, args.batch, args.noise_share, args.repeats)
    batch = synthetic_batch(args.batch, args.steps, args.lanes, args.goals)
    for name in args.models.split(","):
        config = resolve(name, None)
        model = build_model(config.model)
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
              f"forward {min(fwd_s):.3f} s, {args.batch / best:.0f} windows/s")


if __name__ == "__main__":
    main()
