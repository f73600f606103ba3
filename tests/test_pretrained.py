"""The shipped pretrained model: it loads from the package and scores freshly simulated unseen junctions."""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import pytest
import torch

from intent.checkpoint import saved_hash_matches
from intent.evaluate import evaluate_checkpoint
from intent.predictor import PRETRAINED, Predictor
from simgen.cli import main as simgen_main

NETWORKS = Path(__file__).resolve().parents[1] / "networks"
UNSEEN = ("synth_0_074", "synth_0_079")  # two junctions of the library's test split: never trained on
# sha256 over the state dict (names, dtypes, shapes, bytes) of the model as trained: session 28's
# reachability run, seed 1 (runs/reach_s1/best.pt through scripts/ship_pretrained.py; the model card).
TRAINED_WEIGHTS_SHA256 = "5822687e099c55012d447aef59752a2f793161a163d4265a780fe271f4ca4011"


@pytest.mark.slow
def test_the_pretrained_model_scores_fresh_unseen_junctions_well_above_chance(tmp_path):
    catalogue = json.loads((NETWORKS / "catalogue.json").read_text())["intersections"]
    entries = [e for e in catalogue if e["id"] in UNSEEN]
    assert [e["split"] for e in entries] == ["test", "test"]
    for e in entries:
        shutil.copytree(NETWORKS / Path(e["net"]).parent, tmp_path / "lib" / Path(e["net"]).parent)
    (tmp_path / "lib" / "catalogue.json").write_text(json.dumps(entries))
    assert simgen_main(["run", "--networks", str(tmp_path / "lib"), "--out", str(tmp_path / "data"), "--preset",
                        "small", "--trajectories-test", "16", "--min-per-intersection", "8", "--sim-time-cap-s", "300",
                        "--seed", "7"]) == 0  # another seed than the paper preset's: traffic never seen either
    result, _ = evaluate_checkpoint(tmp_path / "data", "unseen", PRETRAINED, progress=False, threads=1)
    chance = sum(1 / e["exits"] for e in entries) / len(entries)  # both have 3 exits
    assert result["goal_recall"] > chance + 0.3, result["goal_recall"]
    assert result["goal_recall_in_junction"] > 0.8, result["goal_recall_in_junction"]


def test_the_pretrained_model_is_small_and_loads_from_the_package():
    assert PRETRAINED.is_file() and PRETRAINED.stat().st_size < 5e6
    predictor = Predictor.pretrained()
    assert predictor.config.model.name == "maam" and predictor.window_steps == 8


def _weights_sha256(state_dict: dict) -> str:
    h = hashlib.sha256()
    for name, t in state_dict.items():
        h.update(name.encode() + str(t.dtype).encode() + str(tuple(t.shape)).encode())
        h.update(t.contiguous().numpy().tobytes())
    return h.hexdigest()


def test_the_pretrained_model_carries_its_content_hash_and_the_weights_it_was_trained_with():
    assert saved_hash_matches(PRETRAINED.read_bytes()) is True
    payload = torch.load(PRETRAINED, map_location="cpu", weights_only=True)
    assert _weights_sha256(payload["state_dict"]) == TRAINED_WEIGHTS_SHA256
    assert payload["epoch"] == 50
