"""`intent export`: the per-step network as ONNX, for a C++ or ROS consumer that streams it.

One call is one model step (0.2 s) of V vehicles at one junction of L virtual lanes and G exits,
whose B continuing history chunks (GRU states) go on and F new ones start at this frame:

    inputs   lane_x [V, L, 7], goal_x [V, G, 9]   each vehicle's features of the new frame (intent.features),
                                                  the columns the metadata's lane_features, goal_features
                                                  list: lane_x [V, L, 8] with s_entry_m, goal_x [V, G, 11]
                                                  with reach_on_lane, reach_by_lane_change (docs/onnx.md)
             h_lane [B, L, H], h_goal [B, G, H]   the GRU states of the continuing chunks before the step
             chunk_vehicle [B] int64              the vehicle (row of lane_x) of each continuing chunk
             fresh_vehicle [F] int64              the vehicle of each chunk that starts here (state 0)
             readout [V] int64                    each vehicle's chunk whose prediction counts, a row of
                                                  the states out (continuing chunks first, then new ones)
             lane_goal [L, G]                     1 where lane l leads to exit g (the junction's map)
    outputs  goal_prob [V, G], lane_prob [V, L]   as the run's goal readout gives them
             h_lane_next [B + F, L, H],           the states after the step, to feed back at the
             h_goal_next [B + F, G, H]            chunk's next step
             unmapped_prob [V]                    only for a model with the unmapped-lane slot

The same modules and weights as `IntentModel.forward` (intent.model.StepNetwork), written densely
for one junction (every lane and goal real) so that the graph has no data-dependent shapes. The
streaming rules (which frame continues which chain, history chunks of `window_steps` started every
`hop` steps, the oldest live one read out) are those of intent.predictor; the file's metadata carries
what a consumer needs to follow them, and `feature_set_version` (intent.features.FEATURE_SET_VERSION),
the version of the contract in docs/onnx.md that the features follow (a consumer refuses another).
"""

from __future__ import annotations

import json
from pathlib import Path

import torch

from netgen.errors import InputError
from netgen.io import OutputKind, atomic_path, check_output_file
from intent.features import FEATURE_SET_VERSION, goal_feature_names, lane_feature_names
from netgen.intersection import MAP_SCHEMA_VERSION
from intent.model import IntentModel, StepNetwork

OPSET = 17


def is_exported(path: Path) -> bool:
    """Whether a file is an ONNX model this export wrote: its metadata names the intent model."""
    try:
        import onnx

        proto = onnx.load_model(str(path), load_external_data=False)
    except Exception:  # onnx raises protobuf's DecodeError, ValueError, ... for what is no ONNX model
        return False
    return any(p.key == "intent_model" for p in proto.metadata_props)


ONNX_MODEL = OutputKind("ONNX model of intent export", is_exported, lambda: {".onnx"})


def export_to(f, model: IntentModel, goal_readout: str) -> list[str]:
    """Export the step network of `model` to a path or binary file object; returns its output names."""
    net = StepNetwork(model, goal_readout)
    H, L, G, V = model.config.hidden, 5, 3, 2
    lane_goal = torch.zeros(L, G)
    lane_goal[torch.arange(L), torch.arange(L) % G] = 1.0
    chunk_vehicle, fresh_vehicle = torch.tensor([0, 1, 1]), torch.tensor([0])  # B = 3 continuing chunks, F = 1 new
    args = (torch.zeros(V, L, len(model.lane_encoder.mean)), torch.zeros(V, G, len(model.goal_encoder.mean)), torch.zeros(3, L, H),
            torch.zeros(3, G, H), chunk_vehicle, fresh_vehicle, torch.tensor([3, 1]), lane_goal)
    inputs = ["lane_x", "goal_x", "h_lane", "h_goal", "chunk_vehicle", "fresh_vehicle", "readout", "lane_goal"]
    outputs = ["goal_prob", "lane_prob", "h_lane_next", "h_goal_next"] + (
        ["unmapped_prob"] if model.config.unmapped_lane else [])
    axes = {"lane_x": {0: "V", 1: "L"}, "goal_x": {0: "V", 1: "G"}, "h_lane": {0: "B", 1: "L"},
            "h_goal": {0: "B", 1: "G"}, "chunk_vehicle": {0: "B"}, "fresh_vehicle": {0: "F"}, "readout": {0: "V"},
            "lane_goal": {0: "L", 1: "G"}, "goal_prob": {0: "V", 1: "G"}, "lane_prob": {0: "V", 1: "L"},
            "h_lane_next": {0: "C", 1: "L"}, "h_goal_next": {0: "C", 1: "G"}, "unmapped_prob": {0: "V"}}
    torch.onnx.export(net, args, f, dynamo=False, opset_version=OPSET, input_names=inputs, output_names=outputs,
                      dynamic_axes={k: v for k, v in axes.items() if k in outputs or k in inputs})
    return outputs


def export_onnx(checkpoint: Path, out_path: Path, *, goal_readout: str | None = None) -> dict:
    """Write the checkpoint's step network as ONNX (atomically); returns what the file's metadata says."""
    import warnings

    from intent.checkpoint import load_model

    try:
        import onnx
    except ImportError:
        raise InputError("intent export needs the onnx package: pip install 'openset-intersection-intent[deploy]'") from None
    check_output_file(out_path, ONNX_MODEL, inputs=(checkpoint,))
    model, config, _ = load_model(Path(checkpoint))
    if not isinstance(model, IntentModel):
        raise InputError(f"{checkpoint}: model {config.model.name!r} is not a neural network; nothing to export")
    readout = goal_readout or config.model.goal_readout
    if not StepNetwork.supports(config.model):  # refused before anything is written
        raise InputError(f"model {config.model.name!r}: export needs a GRU, a lane branch and a goal encoder "
                         "(maam, stl, l-gl, gl-l)")
    meta = {"intent_model": config.model.name, "feature_set_version": str(FEATURE_SET_VERSION),
            "map_schema_version": str(MAP_SCHEMA_VERSION), "goal_readout": readout, "hidden": str(config.model.hidden),
            "lane_features": ",".join(lane_feature_names(config.features)), "goal_features": ",".join(goal_feature_names(config.features)),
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
