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
from intent.features import GOAL_FEATURES, LANE_FEATURES, FeatureConfig, goal_feature_names, lane_feature_names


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

    def __init__(self, config: ModelConfig, lane_features: tuple[str, ...] = LANE_FEATURES,
                 goal_features: tuple[str, ...] = GOAL_FEATURES):
        super().__init__()
        self.config = config
        lateral = tuple(lane_features.index(n) for n in ("d_m", "dd_mps"))
        self.lane_encoder = (ElementEncoder(len(lane_features), config, (lateral, config.lane_lateral_log_m))
                             if config.uses_lanes else None)
        self.goal_encoder = ElementEncoder(len(goal_features), config) if config.uses_goal_encoder else None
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

    def forward_history(self, batch: Batch, window_steps: int) -> Output:
        """Scores of every step, each from the history chunk of at most `window_steps` steps that
        intent.batch.history_refs counts there: what `forward` gives on each chunk (to float rounding),
        with what overlapping chunks share (embeddings, GRU input projections, attentions) computed
        once per step and only the GRU recurrence run per live chunk, as the stream does.

        Items must be sorted longest first, each real from step 0 on; padded steps score -inf. A chunk
        starts every hop = window_steps // 2 steps from step 0, so cut a chain only at such a step."""
        cfg = self.config
        if not cfg.temporal:
            raise ValueError(f"model {cfg.name!r} has no GRU: forward scores every step alone")
        B, T, L, _ = batch.lane_x.shape
        G = batch.goal_x.shape[2]
        steps = batch.time_valid.sum(1)  # [B]
        if bool((steps[1:] > steps[:-1]).any()) or not torch.equal(
                batch.time_valid, torch.arange(T, device=steps.device)[None] < steps[:, None]):
            raise ValueError("forward_history: items must be sorted longest first, each real from step 0 on")
        running = (steps[None, :] > torch.arange(T, device=steps.device)[:, None]).sum(1).tolist()  # [T] items
        hop = max(1, window_steps // 2)
        # Packed rows are batch-major, so the items still running (a prefix) are a prefix of the rows.
        goals = _Packed(batch.goal_valid)
        lanes = _Packed(batch.lane_valid) if self.lane_encoder is not None else None
        lane_first = _split_first_layer(self.lane_head, cfg.lane_inputs, self._input_dims()) if lanes else {}
        goal = None if self.goal_encoder is None else _ChunkHistory(self.goal_encoder, goals.of(batch.goal_x))
        lane = None
        if lanes is not None:
            slot = torch.full((B, G), -1, dtype=torch.long, device=goals.b.device)
            slot[goals.b, goals.i] = torch.arange(len(goals.b), device=goals.b.device)
            lane_goal = slot[lanes.b, batch.lane_goal_index[lanes.b, lanes.i]]  # [N] packed goal of each lane
            # the lane head's e_l block rides on the lane GRU's input projection (one product)
            e_block, head_bias = lane_first.pop("e_l", None), lane_first.pop("bias")
            lane = _ChunkHistory(self.lane_encoder, lanes.of(batch.lane_x), e_block,
                                 None if e_block is None else head_bias)
        goal_logp = batch.goal_x.new_full((B, T, G), float("-inf"))
        lane_logp = None if lane is None else batch.lane_x.new_full((B, T, L), float("-inf"))
        unmapped_logp = None if lane is None or self.unmapped_logit is None else batch.lane_x.new_full((B, T), float("-inf"))
        for t in range(T):
            b = running[t]
            # live chunks: one starts every hop steps and lives window_steps steps; one that would count
            # no step of this batch is not run
            starts = [s for s in range(t - t % hop, max(-1, t - window_steps), -hop)
                      if s == 0 or s + window_steps - hop < T]
            used = 0 if t < window_steps else ((t - window_steps) // hop + 1) * hop  # Stream._used_chunk
            n_g = goals.rows[b]
            parts_g: dict[str, torch.Tensor] = {}
            if goal is not None:
                e_g, h_g, _ = goal.step(t, n_g, starts, used)  # [N, E], [N, H]
                parts_g = {"e_g": e_g, "h_g": h_g}
            if lane is not None:
                n_l = lanes.rows[b]
                e_l, h_l, pre = lane.step(t, n_l, starts, used)  # pre [N, U]: bias and e_l block of the lane head
                pre = head_bias.expand(n_l, -1) if pre is None else pre
                to_goal = lane_goal[:n_l]
                parts_l = {"e_l": e_l, "h_l": h_l}
                for name, w in lane_first.items():  # the goal inputs per goal (G rows), not per lane (L rows)
                    pre = (torch.addmm(pre, parts_l[name], w) if name in parts_l
                           else pre + torch.mm(parts_g[name], w).index_select(0, to_goal))
                score_l = _run(self.lane_head.net[1:], pre)[:, 0]  # [N]
                logp = lanes.log_softmax(score_l, b, L, self.unmapped_logit)  # [B, L (+ 1)]
                if self.unmapped_logit is not None:
                    logp, unmapped_logp[:b, t] = logp[:, :L], logp[:, L]
                lane_logp[:b, t] = logp
                alpha = lanes.gather(logp, n_l).exp()  # [N]
                parts_g["P"] = h_l.new_zeros(n_g, h_l.shape[-1]).index_add_(0, to_goal, alpha[:, None] * h_l)
            score_g = self.goal_head(torch.cat([parts_g[n] for n in cfg.goal_inputs], dim=-1))  # [N]
            goal_logp[:b, t] = goals.log_softmax(score_g, b, G)
        return Output(goal_logp=goal_logp, lane_logp=lane_logp, unmapped_logp=unmapped_logp)

    def _input_dims(self) -> dict[str, int]:
        dims = {}
        for enc, (e, h) in ((self.lane_encoder, ("e_l", "h_l")), (self.goal_encoder, ("e_g", "h_g"))):
            if enc is not None:
                dims |= {e: enc.embed_dim, h: enc.hidden_dim}
        return dims


def _split_first_layer(head: ScoreHead, inputs: tuple[str, ...], dims: dict[str, int]) -> dict[str, torch.Tensor]:
    """The first layer of a head on cat(inputs) as one [dim, U] block per input, and its "bias" [U]:
    the layer is the sum of the blocks' products."""
    first = head.net[0]
    blocks = torch.split(first.weight, [dims[n] for n in inputs], dim=1)
    return {**{n: w.t() for n, w in zip(inputs, blocks)}, "bias": first.bias}


def _run(layers: nn.Sequential, x: torch.Tensor) -> torch.Tensor:
    """layers(x), the ReLUs in place on the fresh output of the layer before them."""
    for i, layer in enumerate(layers):
        x = torch.relu_(x) if isinstance(layer, nn.ReLU) and i > 0 else layer(x)
    return x


class _Packed:
    """The real elements (lanes or goals) of a batch packed batch-major, as IntentModel.forward packs them."""

    def __init__(self, valid: torch.Tensor):
        self.b, self.i = valid.nonzero(as_tuple=True)  # [N]
        self.rows = [0] + valid.sum(1).cumsum(0).tolist()  # [B + 1] packed rows of the first b items
        self.full = bool(valid.all())  # no padding: packed rows are the dense [B, K] row-major

    def of(self, x: torch.Tensor) -> torch.Tensor:
        """x [B, T, K, F] -> [N, T, F]."""
        return x[self.b, :, self.i]

    def log_softmax(self, score: torch.Tensor, b: int, k: int, extra: torch.Tensor | None = None) -> torch.Tensor:
        """score [N] of the first b items' elements -> [b, k (+ 1)] log-softmax across each item's elements
        (and the constant logit `extra`, last)."""
        if self.full:
            dense = score.view(b, k)
        else:
            n = self.rows[b]
            dense = score.new_full((b, k), float("-inf"))
            dense[self.b[:n], self.i[:n]] = score
        if extra is not None:
            dense = torch.cat([dense, extra.expand(b, 1)], dim=-1)
        return torch.log_softmax(dense, dim=-1)

    def gather(self, dense: torch.Tensor, n: int) -> torch.Tensor:
        """dense [b, k] -> [N] the first n packed elements' entries."""
        return dense.reshape(-1) if self.full else dense[self.b[:n], self.i[:n]]


class _ChunkHistory:
    """One element encoder stepped over a batch for IntentModel.forward_history: the embedding and the
    GRU's input projection once per step (with a head's block on the embedding, `extra`, in the same
    product), the recurrence once per live history chunk. The weights are rearranged as _StepEncoder
    rearranges them (standardisation folded into the first layer, the r and z biases summed)."""

    def __init__(self, enc: ElementEncoder, x: torch.Tensor, extra: torch.Tensor | None = None,
                 extra_bias: torch.Tensor | None = None):
        """x [N, T, F]; extra [E, U] and extra_bias [U], or neither."""
        self.x = x.transpose(0, 1)  # [T, N, F]
        self.squash_cols, self.squash_scale = list(enc.squash_cols), enc.squash_scale
        first = enc.embed[0]
        self.in_w = first.weight / enc.std  # [U, F]: W (x - mean) / std + b = (W / std) x + b - (W / std) mean
        self.in_b = first.bias - self.in_w @ enc.mean
        self.embed_rest = enc.embed[1:]
        gru, H = enc.gru, enc.gru.hidden_size
        b_ih, b_hh = gru.bias_ih_l0, gru.bias_hh_l0
        # tanh(y) = 2 sigmoid(2 y) - 1, cheaper than torch's tanh on CPU; the n gate's weights are doubled for
        # it, which is exact in floating point (a power of 2), so the product is 2 y to the bit
        gate = torch.tensor([1.0, 1.0, 2.0], dtype=b_ih.dtype, device=b_ih.device).repeat_interleave(H)  # [3H]
        w = [gru.weight_ih_l0 * gate[:, None]]  # [3H, E] gates r, z, n
        bias = [b_ih[:2 * H] + b_hh[:2 * H], 2.0 * b_ih[2 * H:]]  # r and z add both biases; n keeps b_hn inside r * (.)
        if extra is not None:
            w.append(extra.t())
            bias.append(extra_bias)
        self.proj_w, self.proj_b = torch.cat(w).t(), torch.cat(bias)  # [E, 3H (+ U)], [3H (+ U)]
        self.hid_w, self.hid_b_n = (gru.weight_hh_l0 * gate[:, None]).t(), 2.0 * b_hh[2 * H:]  # [H, 3H], [H]
        self.hidden = H
        self.states: dict[int, torch.Tensor] = {}  # first step of each live chunk -> its GRU state [N, H]

    def step(self, t: int, n: int, starts: list[int], used: int
             ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor | None]:
        """Step t of the first n rows for the chunks that start at `starts` -> e [N, E], h [N, H] of
        chunk `used`, and the `extra` block's product plus its bias [N, U] (None without)."""
        H = self.hidden
        x = self.x[t, :n]
        if self.squash_scale and self.squash_cols:
            x = x.clone()
            x[:, self.squash_cols] = signed_log1p(x[:, self.squash_cols], self.squash_scale)
        e = _run(self.embed_rest, torch.addmm(self.in_b, x, self.in_w.t()))  # [N, E]
        g = torch.addmm(self.proj_b, e, self.proj_w)  # [N, 3H (+ U)]
        g_rz, g_n = g[:, :2 * H], g[:, 2 * H:3 * H]
        states = {}
        for s in starts:
            h = self.states.get(s)
            if h is None:  # the chunk starts here from a zero state: the hidden projections are their biases
                r, z = g_rz.sigmoid().split(H, dim=1)
                new = torch.addcmul(g_n, r, self.hid_b_n).sigmoid_().mul_(2.0).sub_(1.0)  # tanh
                states[s] = torch.addcmul(new, z, new, value=-1.0)  # (1 - z) n
            else:
                h = h[:n]
                gh = torch.mm(h, self.hid_w)  # [N, 3H]
                r, z = gh[:, :2 * H].add_(g_rz).sigmoid_().split(H, dim=1)
                new = gh[:, 2 * H:].add_(self.hid_b_n).mul_(r).add_(g_n).sigmoid_().mul_(2.0).sub_(1.0)  # tanh
                states[s] = torch.lerp(new, h, z)  # (1 - z) n + z h
        self.states = states
        return e, states[used], g[:, 3 * H:] if g.shape[1] > 3 * H else None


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


def build_model(config: ModelConfig, features: FeatureConfig = FeatureConfig()) -> IntentModel:
    """The neural model `config` names, over the feature columns `features` computes."""
    if config.name == "knn":
        raise ValueError("knn is not a neural model; see intent.baselines")
    return IntentModel(config, lane_feature_names(features), goal_feature_names(features))


class StepNetwork(nn.Module):
    """One model step of an IntentModel for V vehicles at one junction, dense over its L lanes and G goals.

    A vehicle's live history chunks (intent.predictor) all see the same new frame, so what depends on
    the frame alone (the element embeddings, the GRUs' input projections) is computed once per
    vehicle, the GRUs' hidden projections once per continuing chunk (none for a chunk that starts
    here: its state is 0), and the attentions only for the chunk whose prediction counts. Inputs and
    outputs are documented in intent.onnx_export, which exports this module. The weights are
    rearranged at construction (a snapshot: build it again after changing the model).
    """

    def __init__(self, model: IntentModel, goal_readout: str):
        super().__init__()
        cfg = model.config
        if not self.supports(cfg):
            raise ValueError(f"model {cfg.name!r}: the step network needs a GRU, a lane branch and a goal encoder "
                             "(maam, stl, l-gl, gl-l)")
        model = model.eval()
        self.readout = goal_readout
        self.goal_inputs = cfg.goal_inputs
        self.lane_encoder, self.goal_encoder = _StepEncoder(model.lane_encoder), _StepEncoder(model.goal_encoder)
        self.unmapped_logit = model.unmapped_logit
        dims = {"h_l": model.lane_encoder.hidden_dim, "e_l": model.lane_encoder.embed_dim,
                "h_g": model.goal_encoder.hidden_dim, "e_g": model.goal_encoder.embed_dim}
        # The lane head's first layer on cat(inputs) is the sum of one layer per input, so the goal
        # inputs go through it per goal (G rows) rather than once copied to every lane (L rows).
        first = model.lane_head.net[0]
        cols = torch.split(first.weight.detach(), [dims[n] for n in cfg.lane_inputs], dim=1)
        self.lane_first = {n: w.t().contiguous() for n, w in zip(cfg.lane_inputs, cols)}  # input -> [dim, U]
        self.lane_first_bias = first.bias.detach()
        self.lane_rest = model.lane_head.net[1:]
        self.goal_head = model.goal_head

    @staticmethod
    def supports(config: ModelConfig) -> bool:
        return bool(config.temporal and config.uses_lanes and config.uses_goal_encoder)

    def forward(self, lane_x, goal_x, h_lane, h_goal, chunk_vehicle, fresh_vehicle, readout, lane_goal):
        # No reshapes of data-dependent sizes: every product keeps the [rows, elements, features] layout,
        # so that the exported graph has no shape arithmetic (it costs more than the math for one vehicle).
        e_l, h_l = self.lane_encoder(lane_x, h_lane, chunk_vehicle, fresh_vehicle)  # [V, L, E], [C, L, H]
        e_g, h_g = self.goal_encoder(goal_x, h_goal, chunk_vehicle, fresh_vehicle)  # [V, G, E], [C, G, H]
        lane_parts = {"e_l": e_l, "h_l": h_l.index_select(0, readout)}  # [V, L, *] of the chunk that counts
        goal_parts = {"e_g": e_g, "h_g": h_g.index_select(0, readout)}  # [V, G, *]
        pre = self.lane_first_bias  # the lane head's first layer, [V, L, U]
        for name, w in self.lane_first.items():
            if name in lane_parts:
                pre = pre + torch.matmul(lane_parts[name], w)
        per_goal = [torch.matmul(goal_parts[n], w) for n, w in self.lane_first.items() if n in goal_parts]
        if per_goal:
            pre = pre + torch.matmul(lane_goal, sum(per_goal[1:], per_goal[0]))  # [L, G] @ [V, G, U]
        score_l = self.lane_rest(pre)[..., 0]  # [V, L]
        unmapped = None
        if self.unmapped_logit is None:
            alpha = torch.softmax(score_l, dim=-1)  # [V, L]
        else:
            p = torch.softmax(torch.cat([score_l, torch.zeros_like(score_l[:, :1]) + self.unmapped_logit], dim=-1), dim=-1)
            alpha, unmapped = p[:, :-1], p[:, -1]  # [V, L], [V]
        # P: each exit's alpha-weighted sum of its lanes' states, [V, G, L] @ [V, L, H]
        goal_parts["P"] = torch.matmul((alpha[..., None] * lane_goal).transpose(1, 2), lane_parts["h_l"])
        score_g = self.goal_head(torch.cat([goal_parts[n] for n in self.goal_inputs], dim=-1))  # [V, G]
        if self.readout == "goal":
            goal = torch.softmax(score_g, dim=-1)
        else:  # goal_log_probs, densely
            goal_logp = torch.log_softmax(score_g, dim=-1)
            mass = alpha @ lane_goal  # [V, G]
            if unmapped is not None:
                mass = mass + unmapped[:, None] * goal_logp.exp()
            lanes = torch.log(mass.clamp_min(1e-12))
            goal = lanes.exp() if self.readout == "lanes" else torch.softmax(0.5 * (goal_logp + lanes), dim=-1)
        out = (goal, alpha, h_l, h_g)
        return out if unmapped is None else (*out, unmapped)


class _StepEncoder(nn.Module):
    """An ElementEncoder's MLP and one step of its GRU, with the weights rearranged for StepNetwork."""

    def __init__(self, enc: ElementEncoder):
        super().__init__()
        self.squash_scale = enc.squash_scale if enc.squash_cols else 0.0
        self.squash = torch.zeros(len(enc.mean), dtype=torch.bool)  # [F] the columns through signed_log1p
        self.squash[list(enc.squash_cols)] = True
        first = enc.embed[0]
        # the standardisation folded into the first layer: W (x - mean) / std + b = (W / std) x + b - (W / std) mean
        self.in_w = first.weight.detach() / enc.std  # [U, F]
        self.in_b = first.bias.detach() - self.in_w @ enc.mean
        self.embed_rest = enc.embed[1:]
        gru, H = enc.gru, enc.gru.hidden_size
        w_ih, w_hh = gru.weight_ih_l0.detach(), gru.weight_hh_l0.detach()  # [3H, E], [3H, H]: gates r, z, n
        b_ih, b_hh = gru.bias_ih_l0.detach(), gru.bias_hh_l0.detach()
        # r and z add the input and hidden projections, so their biases add up; n keeps b_hn inside r * (.)
        self.rz_in_w, self.rz_b = w_ih[:2 * H], b_ih[:2 * H] + b_hh[:2 * H]  # [2H, E], [2H]
        self.n_in_w, self.n_in_b = w_ih[2 * H:], b_ih[2 * H:]  # [H, E], [H]
        self.rz_hid_w = w_hh[:2 * H]  # [2H, H]
        self.n_hid_w, self.n_hid_b = w_hh[2 * H:], b_hh[2 * H:]  # [H, H], [H]
        self.hidden = H

    def forward(self, x, h, chunk_vehicle, fresh_vehicle):
        """x [V, K, F], h [B, K, H] -> e [V, K, E], the states after the step [B + F, K, H]: continuing chunks,
        then the new ones."""
        linear = nn.functional.linear
        if self.squash_scale:
            x = torch.where(self.squash, signed_log1p(x, self.squash_scale), x)
        e = self.embed_rest(linear(x, self.in_w, self.in_b))  # [V, K, E]
        gi_rz, gi_n = linear(e, self.rz_in_w, self.rz_b), linear(e, self.n_in_w, self.n_in_b)  # [V, K, 2H | H]
        H = self.hidden  # split by this constant rather than chunk(2): no size arithmetic in the exported graph
        r, z = torch.sigmoid(gi_rz.index_select(0, chunk_vehicle) + linear(h, self.rz_hid_w)).split(H, dim=-1)
        n = torch.tanh(torch.addcmul(gi_n.index_select(0, chunk_vehicle), r, linear(h, self.n_hid_w, self.n_hid_b)))
        continuing = torch.addcmul(n, z, h - n)  # (1 - z) n + z h, [B, K, H]
        r, z = torch.sigmoid(gi_rz.index_select(0, fresh_vehicle)).split(H, dim=-1)  # h = 0: the hidden projections
        n = torch.tanh(torch.addcmul(gi_n.index_select(0, fresh_vehicle), r, self.n_hid_b))  # are their biases
        return e, torch.cat([continuing, n - z * n])
