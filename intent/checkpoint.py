"""Checkpoints that carry what rebuilds them: run config, feature-set version and model name."""

from __future__ import annotations

from pathlib import Path

import torch

from netgen.errors import InputError
from netgen.io import atomic_path
from intent.config import RunConfig
from intent.features import FEATURE_SET_VERSION, GOAL_FEATURES, FeatureConfig, lane_feature_names

FORMAT = "intent-checkpoint-v1"


def save_checkpoint(path: Path, model: torch.nn.Module, config: RunConfig, **extra) -> None:
    payload = {
        "format": FORMAT,
        "model_name": config.model.name,
        "feature_set_version": FEATURE_SET_VERSION,
        "feature_names": _feature_names(config.features),
        "config": config.to_dict(),
        "state_dict": model.state_dict(),
        **extra,
    }
    with atomic_path(Path(path)) as tmp:
        torch.save(payload, tmp)


def read_checkpoint(path: Path) -> dict:
    """The raw checkpoint dict, refused unless it is ours and of this feature set."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: checkpoint missing")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for foreign or damaged files
        raise InputError(f"{path}: not a readable checkpoint ({type(exc).__name__})") from None
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise InputError(f"{path}: not an intent checkpoint (format {payload.get('format') if isinstance(payload, dict) else None!r})")
    known = [_feature_names(FeatureConfig(lane_entry_s=e)) for e in (False, True)]
    if payload.get("feature_set_version") != FEATURE_SET_VERSION or payload.get("feature_names") not in known:
        raise InputError(f"{path}: checkpoint of feature set {payload.get('feature_set_version')!r}, "
                         f"this version computes feature set {FEATURE_SET_VERSION}")
    return payload


def _feature_names(config: FeatureConfig) -> dict:
    return {"lane": list(lane_feature_names(config)), "goal": list(GOAL_FEATURES)}


def check_finite_weights(path: Path, state_dict) -> None:
    """InputError unless state_dict maps names to tensors and every floating-point one is finite."""
    if not isinstance(state_dict, dict) or not all(isinstance(v, torch.Tensor) for v in state_dict.values()):
        raise InputError(f"{path}: checkpoint weights are not a mapping of tensors")
    bad = [k for k, v in state_dict.items() if v.is_floating_point() and not torch.isfinite(v).all()]
    if bad:
        raise InputError(f"{path}: non-finite weights (NaN or inf) in {bad[0]}"
                         + (f" and {len(bad) - 1} more tensors" if len(bad) > 1 else "")
                         + "; the checkpoint is damaged or its training diverged")


def load_model(path: Path) -> tuple[torch.nn.Module, RunConfig, dict]:
    """Rebuild the model a checkpoint describes and load its weights; (model, config, payload)."""
    from intent.baselines import KNNBaseline
    from intent.model import build_model
    from intent.model_config import VARIANTS

    payload = read_checkpoint(path)
    try:  # also bounds the sizes the config declares, before a model of that size is built
        config = RunConfig.from_saved(payload.get("config"))
    except InputError as exc:
        raise InputError(f"{path}: checkpoint config does not fit this version ({exc})") from None
    if config.model.name not in VARIANTS or payload.get("model_name") != config.model.name:
        raise InputError(f"{path}: checkpoint of unknown model {payload.get('model_name')!r}")
    if payload["feature_names"] != _feature_names(config.features):
        raise InputError(f"{path}: checkpoint's feature names do not match its feature config")
    check_finite_weights(path, payload.get("state_dict"))
    try:
        if config.model.name == "knn":
            model = KNNBaseline.from_state_dict(config.model, payload["state_dict"])
        else:
            model = build_model(config.model, lane_feature_names(config.features))
            model.load_state_dict(payload["state_dict"])
    except (RuntimeError, KeyError) as exc:
        first = str(exc).strip().splitlines()[0]
        raise InputError(f"{path}: weights do not fit model {config.model.name!r} ({first})") from None
    model.eval()
    return model, config, payload
