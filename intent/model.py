"""The MAAM model (paper Sec. III-E, III-F) and its neural baselines/ablations as configurations.

Dimension legend (shape comments use only these letters):
    B batch (sequences)   T model steps   L virtual lanes   G exit goals
    F features            H hidden units  N packed real elements (lanes or goals of the whole batch)

Lanes and goals are packed (only real elements go through the encoders), so padding costs nothing
and cannot change a result. The variants (baselines, ablations) are configurations of these blocks
(intent.model_config). Per element: e = MLP(x) (eq. 1, 2), h = GRU(e) (eq. 3, 4). Lane
attention (eq. 5) scores every lane from the inputs named in `lane_inputs` and normalises across
all lanes of the intersection; goal attention (eq. 6, 7) scores every goal from `goal_inputs`,
where "P" is the alpha-weighted sum of that exit's lane hidden states. With `unmapped_lane` the lane
softmax has one more element, "the driven connector is not in the map" (not in the paper).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from intent.batch import Batch
from intent.model_config import ModelConfig
from intent.features import GOAL_FEATURES, LANE_FEATURES


def mlp(in_dim: int, units: tuple[int, ...], norm: bool, out_dim: int | None = None) -> nn.Sequential:
    layers: list[nn.Module] = []
    for u in units:
        layers += [nn.Linear(in_dim, u)] + ([nn.BatchNorm1d(u)] if norm else []) + [nn.ReLU()]
        in_dim = u
    if out_dim is not None:
        layers.append(nn.Linear(in_dim, out_dim))
    return nn.Sequential(*layers)


class ElementEncoder(nn.Module):
    """Shared MLP + GRU over every lane (or every goal): eq. (1)-(4)."""

    def __init__(self, in_features: int, config: ModelConfig, squash: tuple[tuple[int, ...], float] = ((), 0.0)):
        super().__init__()
        self.squash_cols, self.squash_scale = squash  # feature columns put through signed_log1p, and its scale
        self.register_buffer("mean", torch.zeros(in_features))
        self.register_buffer("std", torch.ones(in_features))
        self.embed = mlp(in_features, config.embed_units, config.embed_norm)
        self.embed_dim = config.embed_units[-1]
        self.gru = nn.GRU(self.embed_dim, config.hidden, batch_first=True) if config.temporal else None
        self.hidden_dim = config.hidden if config.temporal else self.embed_dim

    def forward(self, x: torch.Tensor, time_valid: torch.Tensor, h0: torch.Tensor | None = None
                ) -> tuple[torch.Tensor, torch.Tensor]:
        """x [N, T, F], time_valid [N, T], h0 [N, H] the GRU state before step 0 (None: zeros)
        -> e [N, T, H_e], h [N, T, H]."""
        N, T, _ = x.shape
        x = (self.transform(x) - self.mean) / self.std
        e = x.new_zeros(N, T, self.embed_dim)
        e[time_valid] = self.embed(x[time_valid])  # only real steps: batch norm never sees padding
        if self.gru is None:
            return e, e
        h, _ = self.gru(e, None if h0 is None else h0[None])  # causal: trailing padding cannot reach real steps
        return e, h

    def transform(self, x: torch.Tensor) -> torch.Tensor:
        """The features as standardised: x [..., F] with the squashed columns replaced (identity when off)."""
        if not self.squash_scale or not self.squash_cols:
            return x
        x = x.clone()
        cols = list(self.squash_cols)
        x[..., cols] = signed_log1p(x[..., cols], self.squash_scale)
        return x


def signed_log1p(x: torch.Tensor, scale: float) -> torch.Tensor:
    """sign(x) log(1 + |x| / scale): linear within a few scales of 0, logarithmic beyond."""
    return torch.sign(x) * torch.log1p(x.abs() / scale)


class ScoreHead(nn.Module):
    """The attention scoring MLP: concatenated inputs -> one logit per element."""

    def __init__(self, in_dim: int, units: tuple[int, ...]):
        super().__init__()
        self.net = mlp(in_dim, units, norm=False, out_dim=1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.net(x).squeeze(-1)


@dataclass
class State:
    """The GRU states after a batch's last step, packed as the forward pass packs real elements
    (batch-major, then element): what a stream carries from one model step to the next."""

    h_g: torch.Tensor | None  # [N, H] per real goal; None without a goal encoder or a GRU
    h_l: torch.Tensor | None  # [N, H] per real lane; None without a lane branch or a GRU


@dataclass
class Output:
    goal_logp: torch.Tensor  # [B, T, G] log beta; -inf on padded goals
    lane_logp: torch.Tensor | None  # [B, T, L] log alpha; None without a lane branch
    unmapped_logp: torch.Tensor | None = None  # [B, T] log alpha of the unmapped slot; None without one
    state: State | None = None  # the GRU states after the last step (every step of the batch must be real)


class IntentModel(nn.Module):
    """MAAM and its variants; which inputs feed which attention is set by ModelConfig."""

    def __init__(self, config: ModelConfig):
        super().__init__()
        self.config = config
        lateral = tuple(LANE_FEATURES.index(n) for n in ("d_m", "dd_mps"))
        self.lane_encoder = (ElementEncoder(len(LANE_FEATURES), config, (lateral, config.lane_lateral_log_m))
                             if config.uses_lanes else None)
        self.goal_encoder = ElementEncoder(len(GOAL_FEATURES), config) if config.uses_goal_encoder else None
        dims = {}
        if self.lane_encoder is not None:
            dims |= {"h_l": self.lane_encoder.hidden_dim, "e_l": self.lane_encoder.embed_dim,
                     "P": self.lane_encoder.hidden_dim}
        if self.goal_encoder is not None:
            dims |= {"h_g": self.goal_encoder.hidden_dim, "e_g": self.goal_encoder.embed_dim}
        self.lane_head = (ScoreHead(sum(dims[n] for n in config.lane_inputs), config.head_units)
                          if config.uses_lanes else None)
        self.goal_head = ScoreHead(sum(dims[n] for n in config.goal_inputs), config.head_units)
        # A constant logit is enough: every lane is scored alone, so "no lane fits" is every lane's
        # score falling below one threshold.
        self.unmapped_logit = nn.Parameter(torch.zeros(())) if config.unmapped_lane else None

    def set_normalization(self, lane_mean, lane_std, goal_mean, goal_std) -> None:
        """Feature standardisation from the training set (saved in the state dict)."""
        for enc, mean, std in ((self.lane_encoder, lane_mean, lane_std), (self.goal_encoder, goal_mean, goal_std)):
            if enc is not None:
                enc.mean.copy_(torch.as_tensor(mean))
                enc.std.copy_(torch.as_tensor(std).clamp_min(1e-3))

    def forward(self, batch: Batch, state: State | None = None) -> Output:
        """Scores of every step; `state` continues the GRUs from an earlier call's `Output.state`."""
        B, T, L, _ = batch.lane_x.shape
        G = batch.goal_x.shape[2]
        cfg = self.config
        bg, ig = batch.goal_valid.nonzero(as_tuple=True)  # [N] packed goals
        parts_g: dict[str, torch.Tensor] = {}
        if self.goal_encoder is not None:
            e_g, h_g = self.goal_encoder(batch.goal_x[bg, :, ig], batch.time_valid[bg],
                                         None if state is None else state.h_g)  # [N, T, H]
            parts_g = {"e_g": e_g, "h_g": h_g}
        lane_logp = unmapped_logp = None
        if self.lane_encoder is not None:
            bl, il = batch.lane_valid.nonzero(as_tuple=True)  # [N] packed lanes
            slot = torch.full((B, G), -1, dtype=torch.long, device=bg.device)
            slot[bg, ig] = torch.arange(len(bg), device=bg.device)
            lane_goal = slot[bl, batch.lane_goal_index[bl, il]]  # [N] packed goal of each lane
            e_l, h_l = self.lane_encoder(batch.lane_x[bl, :, il], batch.time_valid[bl],
                                         None if state is None else state.h_l)  # [N, T, H]
            parts_l = {"e_l": e_l, "h_l": h_l, **{k: v[lane_goal] for k, v in parts_g.items()}}
            score_l = self.lane_head(torch.cat([parts_l[n] for n in cfg.lane_inputs], dim=-1))  # [N, T]
            dense = score_l.new_full((B, T, L), float("-inf"))
            dense[bl, :, il] = score_l
            if self.unmapped_logit is None:
                lane_logp = torch.log_softmax(dense, dim=-1)  # [B, T, L], eq. (5): across all lanes
            else:
                logp = torch.log_softmax(torch.cat([dense, self.unmapped_logit.expand(B, T, 1)], dim=-1), dim=-1)
                lane_logp, unmapped_logp = logp[..., :L], logp[..., L]  # [B, T, L], [B, T]
            alpha = lane_logp[bl, :, il].exp()  # [N, T]
            parts_g["P"] = h_l.new_zeros(len(bg), T, h_l.shape[-1]).index_add_(0, lane_goal, alpha[..., None] * h_l)
        score_g = self.goal_head(torch.cat([parts_g[n] for n in cfg.goal_inputs], dim=-1))  # [N, T]
        dense_g = score_g.new_full((B, T, G), float("-inf"))
        dense_g[bg, :, ig] = score_g
        last = State(h_g=parts_g["h_g"][:, -1] if "h_g" in parts_g and cfg.temporal else None,
                     h_l=h_l[:, -1] if self.lane_encoder is not None and cfg.temporal else None)
        return Output(goal_logp=torch.log_softmax(dense_g, dim=-1), lane_logp=lane_logp, unmapped_logp=unmapped_logp,
                      state=last)


def goal_log_probs(out: Output, batch: Batch, readout: str) -> torch.Tensor:
    """[B, T, G] log-probabilities of the exits as `readout` reads them (ModelConfig.goal_readout).

    "lanes" sums the lane attention alpha over each exit's lanes: alpha is normalised across all lanes
    of the junction, so this is a distribution over its exits too. The unmapped slot's mass, where the
    model has one, is spread over the exits as the goal attention spreads it.
    """
    if readout == "goal" or out.lane_logp is None:
        return out.goal_logp
    alpha = out.lane_logp.exp()  # [B, T, L], 0 on padded lanes
    index = batch.lane_goal_index[:, None, :].expand_as(alpha)
    mass = torch.zeros_like(out.goal_logp).scatter_add_(2, index, alpha)  # [B, T, G]
    if out.unmapped_logp is not None:
        mass = mass + out.unmapped_logp.exp()[..., None] * out.goal_logp.exp()
    # the floor keeps an exit whose lanes all left the map finite, so "both" can still rank it
    lanes = torch.log(mass.clamp_min(1e-12)).masked_fill(~batch.goal_valid[:, None, :], float("-inf"))
    if readout == "lanes":
        return lanes
    return torch.log_softmax(0.5 * (out.goal_logp + lanes), dim=-1)


def build_model(config: ModelConfig) -> IntentModel:
    if config.name == "knn":
        raise ValueError("knn is not a neural model; see intent.baselines")
    return IntentModel(config)
