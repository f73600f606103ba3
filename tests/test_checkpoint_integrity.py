"""A checkpoint carries the sha256 of its own bytes: a changed byte anywhere is refused at load (one
line, exit code 2, naming the file); a file saved before the hash still loads."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from intent import cli as intent_cli
from intent.checkpoint import load_model, read_checkpoint, save_checkpoint, saved_hash_matches
from intent.config import resolve
from intent.model import build_model
from netgen.errors import InputError
from tests.intent_fixtures import write_fixture_dataset


@pytest.fixture
def small_checkpoint(tmp_path) -> Path:
    """A MAAM of 8 units everywhere, some 16 kB."""
    config = resolve("maam", None)
    config = replace(config, model=replace(config.model, embed_units=(8,), hidden=8, head_units=(8,)))
    torch.manual_seed(0)
    save_checkpoint(tmp_path / "small.pt", build_model(config.model), config, epoch=1)
    return tmp_path / "small.pt"


def _flipped(path: Path, at: int, out: Path) -> Path:
    data = bytearray(path.read_bytes())
    data[at] ^= 0x08  # one bit
    out.write_bytes(bytes(data))
    return out


def test_every_one_of_twelve_bit_flips_spread_over_a_checkpoint_is_refused(small_checkpoint, tmp_path):
    model, _, _ = load_model(small_checkpoint)  # as saved, it loads
    size = small_checkpoint.stat().st_size
    for at in np.linspace(0, size - 1, 12).astype(int):  # the first byte, the last, and ten between
        bad = _flipped(small_checkpoint, int(at), tmp_path / f"flip_{at}.pt")
        with pytest.raises(InputError) as exc:
            load_model(bad)
        assert str(exc.value) == f"{bad}: checkpoint damaged: its bytes do not match the content hash it was saved with"


def test_a_damaged_checkpoint_is_one_line_and_exit_2_on_the_command_line(small_checkpoint, tmp_path, capsys):
    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1)
    bad = _flipped(small_checkpoint, small_checkpoint.stat().st_size // 2, tmp_path / "bad.pt")
    assert intent_cli.main(["eval", "--data", str(data), "--split", "all", "--checkpoint", str(bad),
                            "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"{bad}: checkpoint damaged" in err[0], err


def test_a_checkpoint_saved_before_the_hash_still_loads(small_checkpoint, tmp_path):
    payload = torch.load(small_checkpoint, weights_only=True)
    old = tmp_path / "old.pt"
    torch.save(payload, old)  # what save_checkpoint wrote before the hash
    assert saved_hash_matches(old.read_bytes()) is None
    assert saved_hash_matches(small_checkpoint.read_bytes()) is True
    model, _, loaded = load_model(old)
    assert loaded["epoch"] == 1
    assert all(torch.equal(v, payload["state_dict"][k]) for k, v in model.state_dict().items())


def test_torch_load_reads_a_hashed_checkpoint_as_any_other(small_checkpoint):
    # the hash is the zip's comment: plain torch.load (and any zip reader) sees the same payload
    assert torch.load(small_checkpoint, weights_only=True).keys() == read_checkpoint(small_checkpoint).keys()


def test_a_checkpoint_trained_before_the_reachability_features_loads_with_nine_goal_features(tmp_path):
    from intent.features import FeatureConfig, GOAL_FEATURES

    config = resolve("maam", None)
    config = replace(config, model=replace(config.model, embed_units=(8,), hidden=8, head_units=(8,)),
                     features=FeatureConfig(reachability=False))
    save_checkpoint(tmp_path / "nine.pt", build_model(config.model, config.features), config, epoch=1)
    payload = torch.load(tmp_path / "nine.pt", weights_only=True)
    del payload["config"]["features"]["reachability"]  # as saved before the field existed
    torch.save(payload, tmp_path / "old.pt")
    model, loaded, _ = load_model(tmp_path / "old.pt")
    assert loaded.features.reachability is False and FeatureConfig().reachability is True
    assert len(model.goal_encoder.mean) == len(GOAL_FEATURES)
