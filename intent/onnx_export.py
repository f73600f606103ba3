"""`intent export`: the per-step network as ONNX, for a C++ or ROS consumer that streams it.

One call is one model step (0.2 s) for B items at one junction of L virtual lanes and G exits:

    inputs   lane_x [B, L, 7], goal_x [B, G, 9]   the features of the new frame (intent.features)
             h_lane [B, L, H], h_goal [B, G, H]   each item's GRU states before it (zeros at a chain's start)
             lane_goal [L, G]                     1 where lane l leads to exit g (the junction's map)
    outputs  goal_prob [B, G], lane_prob [B, L]   as the run's goal readout gives them
             h_lane_next, h_goal_next             the states to feed back at the next step
             unmapped_prob [B]                    only for a model with the unmapped-lane slot

The same modules and weights as `IntentModel.forward`, written densely for one junction (every lane
and goal real) so that the graph has no data-dependent shapes. The streaming rules (which frame
continues which chain, history chunks of `window_steps` started every `hop` steps) are those of
intent.predictor; the file's metadata carries what a consumer needs to follow them.
"""

from __future__ import annotations

import json
from pathlib import Path

import torch
from torch import nn

from netgen.errors import InputError
from netgen.io import atomic_path
from intent.features import GOAL_FEATURES, LANE_FEATURES
from intent.model import ElementEncoder, IntentModel, signed_log1p

OPSET = 17


class StepNetwork(nn.Module):
    """One model step of an IntentModel over dense per-junction tensors (shapes in the module docstring)."""

    def __init__(self, model: IntentModel, goal_readout: str):
        super().__init__()
        cfg = model.config
        if not (cfg.temporal and cfg.uses_lanes and model.goal_encoder is not None):
            raise InputError(f"model {cfg.name!r}: export needs a GRU, a lane branch and a goal encoder "
                             "(maam, stl, l-gl, gl-l)")
        self.model = model.eval()
        self.readout = goal_readout

    @staticmethod
    def _encode(enc: ElementEncoder, x: torch.Tensor, h0: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """x [B, K, F], h0 [B, K, H] -> e [B, K, H_e], h [B, K, H] (one GRU step)."""
        B, K, F = x.shape
        if enc.squash_scale and enc.squash_cols:
            cols = torch.zeros(F, dtype=torch.bool)
            cols[list(enc.squash_cols)] = True
            x = torch.where(cols, signed_log1p(x, enc.squash_scale), x)
        z = (x - enc.mean) / enc.std
        e = enc.embed(z.reshape(B * K, F)).reshape(B, K, -1)
        h, _ = enc.gru(e.reshape(B * K, 1, -1), h0.reshape(1, B * K, -1))
        return e, h.reshape(B, K, -1)

    def forward(self, lane_x, goal_x, h_lane, h_goal, lane_goal):
        m, cfg = self.model, self.model.config
        B, L, _ = lane_x.shape
        e_g, h_g = self._encode(m.goal_encoder, goal_x, h_goal)  # [B, G, H]
        e_l, h_l = self._encode(m.lane_encoder, lane_x, h_lane)  # [B, L, H]
        parts_l = {"e_l": e_l, "h_l": h_l, "e_g": torch.einsum("bgh,lg->blh", e_g, lane_goal),
                   "h_g": torch.einsum("bgh,lg->blh", h_g, lane_goal)}
        score_l = m.lane_head(torch.cat([parts_l[n] for n in cfg.lane_inputs], dim=-1))  # [B, L]
        unmapped = None
        if m.unmapped_logit is None:
            lane_logp = torch.log_softmax(score_l, dim=-1)
        else:
            logp = torch.log_softmax(torch.cat([score_l, m.unmapped_logit.expand(B, 1)], dim=-1), dim=-1)
            lane_logp, unmapped = logp[:, :L], logp[:, L].exp()
        alpha = lane_logp.exp()  # [B, L]
        parts_g = {"e_g": e_g, "h_g": h_g, "P": torch.einsum("bl,blh,lg->bgh", alpha, h_l, lane_goal)}
        goal_logp = torch.log_softmax(m.goal_head(torch.cat([parts_g[n] for n in cfg.goal_inputs], dim=-1)), dim=-1)
        if self.readout != "goal":  # intent.model.goal_log_probs, densely
            mass = alpha @ lane_goal  # [B, G]
            if unmapped is not None:
                mass = mass + unmapped[:, None] * goal_logp.exp()
            lanes = torch.log(mass.clamp_min(1e-12))
            goal_logp = lanes if self.readout == "lanes" else torch.log_softmax(0.5 * (goal_logp + lanes), dim=-1)
        out = (goal_logp.exp(), alpha, h_l, h_g)
        return out if unmapped is None else (*out, unmapped)


def export_to(f, model: IntentModel, goal_readout: str) -> list[str]:
    """Export the step network of `model` to a path or binary file object; returns its output names."""
    net = StepNetwork(model, goal_readout)
    H, L, G, B = model.config.hidden, 5, 3, 2
    lane_goal = torch.zeros(L, G)
    lane_goal[torch.arange(L), torch.arange(L) % G] = 1.0
    args = (torch.zeros(B, L, len(LANE_FEATURES)), torch.zeros(B, G, len(GOAL_FEATURES)), torch.zeros(B, L, H),
            torch.zeros(B, G, H), lane_goal)
    outputs = ["goal_prob", "lane_prob", "h_lane_next", "h_goal_next"] + (
        ["unmapped_prob"] if model.config.unmapped_lane else [])
    axes = {"lane_x": {0: "B", 1: "L"}, "goal_x": {0: "B", 1: "G"}, "h_lane": {0: "B", 1: "L"},
            "h_goal": {0: "B", 1: "G"}, "lane_goal": {0: "L", 1: "G"}, "goal_prob": {0: "B", 1: "G"},
            "lane_prob": {0: "B", 1: "L"}, "h_lane_next": {0: "B", 1: "L"}, "h_goal_next": {0: "B", 1: "G"},
            "unmapped_prob": {0: "B"}}
    torch.onnx.export(net, args, f, dynamo=False, opset_version=OPSET,
                      input_names=["lane_x", "goal_x", "h_lane", "h_goal", "lane_goal"], output_names=outputs,
                      dynamic_axes={k: v for k, v in axes.items() if k in outputs or k in (
                          "lane_x", "goal_x", "h_lane", "h_goal", "lane_goal")})
    return outputs


def export_onnx(checkpoint: Path, out_path: Path, *, goal_readout: str | None = None) -> dict:
    """Write the checkpoint's step network as ONNX (atomically); returns what the file's metadata says."""
    import warnings

    from intent.checkpoint import load_model

    try:
        import onnx
    except ImportError:
        raise InputError("intent export needs the onnx package: pip install 'openset-intersection-intent[deploy]'") from None
    model, config, _ = load_model(Path(checkpoint))
    if not isinstance(model, IntentModel):
        raise InputError(f"{checkpoint}: model {config.model.name!r} is not a neural network; nothing to export")
    readout = goal_readout or config.model.goal_readout
    StepNetwork(model, readout)  # refuses what cannot be exported before anything is written
    meta = {"intent_model": config.model.name, "goal_readout": readout, "hidden": str(config.model.hidden),
            "lane_features": ",".join(LANE_FEATURES), "goal_features": ",".join(GOAL_FEATURES),
            "model_rate_hz": str(config.features.model_rate_hz), "rate_span_steps": str(config.features.rate_span_steps),
            "window_steps": str(config.train.window_steps), "hop_steps": str(max(1, config.train.window_steps // 2)),
            "intent_config": json.dumps(config.to_dict())}
    with atomic_path(Path(out_path)) as tmp, warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the TorchScript exporter's deprecation notices
        export_to(str(tmp), model, readout)
        proto = onnx.load(str(tmp))
        for key, value in meta.items():
            proto.metadata_props.add(key=key, value=value)
        onnx.save(proto, str(tmp))
    return {k: v for k, v in meta.items() if k != "intent_config"}
