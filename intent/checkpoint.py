"""Checkpoints that carry what rebuilds them: run config, feature-set version and model name, and a
content hash of their own bytes.

The hash is the sha256 of the file as torch.save wrote it, kept as the zip comment at its very end
(`intent-sha256:<hex>`): any zip reader, torch.load included, reads the file as before, and a file
whose bytes changed after it was saved is refused. A file without the comment (saved before the
hash) loads as it always did.
"""

from __future__ import annotations

import hashlib
import io
import struct
from pathlib import Path

import torch

from netgen.errors import InputError
from netgen.io import atomic_path
from intent.config import RunConfig
from intent.features import FEATURE_SET_VERSION, FeatureConfig, goal_feature_names, lane_feature_names

FORMAT = "intent-checkpoint-v1"
HASH_MARK = b"intent-sha256:"
_COMMENT_SIZE = len(HASH_MARK) + 64
_EOCD = b"PK\x05\x06"  # a zip's end-of-central-directory record: its last 22 bytes, then the comment
_EOCD_SIZE = 22


def save_checkpoint(path: Path, model: torch.nn.Module, config: RunConfig, **extra) -> None:
    write_payload(path, {
        "format": FORMAT,
        "model_name": config.model.name,
        "feature_set_version": FEATURE_SET_VERSION,
        "feature_names": _feature_names(config.features),
        "config": config.to_dict(),
        "state_dict": model.state_dict(),
        **extra,
    })


def write_payload(path: Path, payload: dict) -> None:
    """torch.save `payload` to `path` (atomically), with the sha256 of the saved bytes as its zip comment."""
    buf = io.BytesIO()
    torch.save(payload, buf)
    data = buf.getvalue()
    if not _ends_without_comment(data):
        raise RuntimeError("torch.save wrote a zip that does not end in a comment-less directory record")
    comment = HASH_MARK + hashlib.sha256(data).hexdigest().encode()
    with atomic_path(Path(path)) as tmp:
        tmp.write_bytes(data[:-2] + struct.pack("<H", len(comment)) + comment)


def _ends_without_comment(data: bytes) -> bool:
    return data[-_EOCD_SIZE:-_EOCD_SIZE + 4] == _EOCD and data[-2:] == b"\0\0"


def saved_hash_matches(data: bytes) -> bool | None:
    """Whether a checkpoint file's bytes are those it was saved with, by the content hash at its end;
    None for a file without one (saved before the hash, or not ours: torch.load decides)."""
    record = data[-(_EOCD_SIZE + _COMMENT_SIZE):]
    marked = record[_EOCD_SIZE:_EOCD_SIZE + len(HASH_MARK)] == HASH_MARK
    framed = record[:4] == _EOCD and record[20:22] == struct.pack("<H", _COMMENT_SIZE)
    if not (marked or framed):
        return None
    if not (marked and framed):  # one of the two damaged: still a file that was saved with a hash
        return False
    saved = data[:-(_COMMENT_SIZE + 2)] + b"\0\0"  # the bytes torch.save wrote: comment length 0, no comment
    return hashlib.sha256(saved).hexdigest().encode() == record[_EOCD_SIZE + len(HASH_MARK):]


def read_checkpoint(path: Path) -> dict:
    """The raw checkpoint dict, refused unless it is ours, of this feature set and (where it carries a
    content hash) unchanged since it was saved."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: checkpoint missing")
    data = path.read_bytes()
    if saved_hash_matches(data) is False:
        raise InputError(f"{path}: checkpoint damaged: its bytes do not match the content hash it was saved with")
    try:
        payload = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for foreign or damaged files
        raise InputError(f"{path}: not a readable checkpoint ({type(exc).__name__})") from None
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise InputError(f"{path}: not an intent checkpoint (format {payload.get('format') if isinstance(payload, dict) else None!r})")
    known = [_feature_names(FeatureConfig(lane_entry_s=e, reachability=r)) for e in (False, True) for r in (False, True)]
    if payload.get("feature_set_version") != FEATURE_SET_VERSION or payload.get("feature_names") not in known:
        raise InputError(f"{path}: checkpoint of feature set {payload.get('feature_set_version')!r}, "
                         f"this version computes feature set {FEATURE_SET_VERSION}")
    return payload


def _feature_names(config: FeatureConfig) -> dict:
    return {"lane": list(lane_feature_names(config)), "goal": list(goal_feature_names(config))}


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
            model = build_model(config.model, config.features)
            model.load_state_dict(payload["state_dict"])
    except (RuntimeError, KeyError) as exc:
        first = str(exc).strip().splitlines()[0]
        raise InputError(f"{path}: weights do not fit model {config.model.name!r} ({first})") from None
    model.eval()
    return model, config, payload
