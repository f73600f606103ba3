"""The k-nearest-neighbour baseline (paper Sec. IV-B): current-frame features only, k = 9.

Two classifiers, one over (frame, goal) samples and one over (frame, lane) samples of the training
set, each labelled 1 for the true element; an element's score is the positive fraction among its
k nearest training samples (standardised features), normalised across the junction's elements.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from intent.batch import Batch
from intent.data import IntersectionFeatures
from intent.model import Output
from intent.model_config import ModelConfig

_QUERY_CHUNK = 4096


class KNNBaseline(nn.Module):
    """Fitted samples live in buffers, so the checkpoint format is the neural models' one."""

    def __init__(self, config: ModelConfig, goal_x, goal_y, lane_x, lane_y):
        super().__init__()
        self.config = config
        for name, value in (("goal_x", goal_x), ("goal_y", goal_y), ("lane_x", lane_x), ("lane_y", lane_y)):
            self.register_buffer(name, torch.as_tensor(value, dtype=torch.float32))
        self.register_buffer("goal_mean", self.goal_x.mean(0))
        self.register_buffer("goal_std", self.goal_x.std(0).clamp_min(1e-3))
        self.register_buffer("lane_mean", self.lane_x.mean(0))
        self.register_buffer("lane_std", self.lane_x.std(0).clamp_min(1e-3))

    @classmethod
    def fit(cls, config: ModelConfig, feats: list[IntersectionFeatures], seed: int) -> "KNNBaseline":
        rng = np.random.default_rng(seed)
        goal_x, goal_y, lane_x, lane_y = [], [], [], []
        for f in feats:
            frame_goal = np.repeat(f.goal_label, np.diff(f.traj_start))  # [N]
            G = f.goal_x.shape[1]
            goal_x.append(f.goal_x.reshape(-1, f.goal_x.shape[2]))
            goal_y.append((np.arange(G)[None] == frame_goal[:, None]).reshape(-1))
            labelled = f.lane_label >= 0
            L = f.lane_x.shape[1]
            lane_x.append(f.lane_x[labelled].reshape(-1, f.lane_x.shape[2]))
            lane_y.append((np.arange(L)[None] == f.lane_label[labelled][:, None]).reshape(-1))
        out = []
        for xs, ys in ((goal_x, goal_y), (lane_x, lane_y)):
            x, y = np.concatenate(xs), np.concatenate(ys)
            if len(x) > config.knn_max_samples:
                keep = rng.choice(len(x), config.knn_max_samples, replace=False)
                x, y = x[keep], y[keep]
            out += [x, y.astype(np.float32)]
        return cls(config, *out)

    @classmethod
    def from_state_dict(cls, config: ModelConfig, state: dict) -> "KNNBaseline":
        model = cls(config, state["goal_x"], state["goal_y"], state["lane_x"], state["lane_y"])
        model.load_state_dict(state)
        return model

    def _score(self, q: torch.Tensor, x: torch.Tensor, y: torch.Tensor, mean, std) -> torch.Tensor:
        """Positive fraction among the k nearest samples of each query row; q [N, F] -> [N]."""
        if len(x) == 0:
            return q.new_zeros(len(q))
        k = min(self.config.knn_k, len(x))
        xs = (x - mean) / std
        out = []
        for i in range(0, len(q), _QUERY_CHUNK):
            d = torch.cdist((q[i:i + _QUERY_CHUNK] - mean) / std, xs)  # [N, M]
            idx = d.topk(k, dim=1, largest=False).indices
            out.append(y[idx].mean(1))
        return torch.cat(out) if out else q.new_zeros(0)

    def forward(self, batch: Batch) -> Output:
        B, T, L, _ = batch.lane_x.shape
        G = batch.goal_x.shape[2]
        real = batch.time_valid  # [B, T]
        results = []
        for x, valid, feats, labels, mean, std, n in (
                (batch.goal_x, batch.goal_valid, self.goal_x, self.goal_y, self.goal_mean, self.goal_std, G),
                (batch.lane_x, batch.lane_valid, self.lane_x, self.lane_y, self.lane_mean, self.lane_std, L)):
            mask = real[:, :, None] & valid[:, None, :]  # [B, T, G or L]
            score = x.new_full((B, T, n), float("-inf"))
            # log of the vote share; a small floor keeps zero-vote elements ranked below voted ones
            score[mask] = torch.log(self._score(x[mask], feats, labels, mean, std) + 1e-3)
            score = torch.where(valid[:, None, :] & ~real[:, :, None], 0.0, score)  # padded steps: any row
            results.append(torch.log_softmax(score, dim=-1))
        return Output(goal_logp=results[0], lane_logp=results[1])
