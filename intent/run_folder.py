"""What a training run's folder is, told without torch: `intent train` refuses a folder not its own at once."""

from __future__ import annotations

from pathlib import Path

from netgen.errors import InputError
from netgen.io import holds_output
from netgen.safe_read import load_json

LOCK_NAME = ".intent-train.lock"


def check_run_out(out_dir: Path, resume: bool = False) -> None:
    """InputError unless out_dir is absent, empty or a training run (a run's config.json, checkpoints or lock)."""
    out_dir = Path(out_dir)
    if not (resume or (out_dir / "last.pt").exists() or (out_dir / "best.pt").exists()):
        # a folder that is not a run is never written into, not even the lock file
        holds_output(out_dir, holds_run_config_or_lock, "training run (config.json + last.pt)")


def holds_run_config_or_lock(out_dir: Path) -> bool:
    """A run's config.json, or what a run killed before writing it leaves: the lock file alone."""
    return holds_run_config(out_dir) or [p.name for p in Path(out_dir).iterdir()] == [LOCK_NAME]


def holds_run_config(out_dir: Path) -> bool:
    """Whether out_dir holds a run's config.json: a run stopped before its first checkpoint starts over there."""
    try:
        data = load_json(Path(out_dir) / "config.json")  # bounded, UTF-8, nesting checked
    except InputError:
        return False
    return isinstance(data, dict) and {"model", "train", "features"} <= set(data)
