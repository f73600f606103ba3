"""Every numeric flag and output path checked before work starts; no silent NaN from data or checkpoints.

Bad input is one stderr line naming the flag, exit code 2, and nothing written.
"""

from __future__ import annotations

import contextlib
import csv
import dataclasses
import json
import math
import re
import resource
import shutil
import signal
import typing
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
import torch

from intent import cli as intent_cli
from intent.checkpoint import load_model, save_checkpoint
from intent.config import RunConfig, TrainConfig
from intent.data import load_split
from intent.evaluate import predict
from intent.features import FeatureConfig
from intent.importers.av2 import Av2Source, read_scenario_tracks
from intent.importers.config import Av2ImportConfig, InteractionImportConfig
from intent.importers.matching import MatchConfig
from intent.importers.tracks import NON_FINITE_STATE
from intent.model_config import ModelConfig
from intent_fixtures import write_fixture_dataset
from lanelet2_fixtures import write_scenario
from netgen.errors import InputError
from netgen.lanegraph import BuildConfig
from netgen import cli as netgen_cli
from simgen import cli as simgen_cli
from netgen.config import RangeError
from netgen.options import leaves
from simgen.config import RUN_RANGES, RunConfig as SimRunConfig, check_config
from simgen.dataset import read_frames, read_manifest

FAST = ["--epochs", "1", "--batch-size", "32", "--window-steps", "8", "--window-stride-steps", "8",
        "--max-windows-per-epoch", "64", "--val-max-trajectories", "8", "--threads", "1", "--no-progress"]


def _one_line_naming(capsys, flag: str) -> str:
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and flag in err, err
    return err


@pytest.fixture(scope="module")
def data(tmp_path_factory) -> Path:
    return write_fixture_dataset(tmp_path_factory.mktemp("flags_data"), n_per_lane=1)


@pytest.fixture(scope="module")
def checkpoint(data, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("flags_run") / "maam"
    assert intent_cli.main(["train", "--data", str(data), "--out", str(out), *FAST]) == 0
    return out / "best.pt"


# --- simgen run ---------------------------------------------------------------------------------


@pytest.mark.parametrize("flag, value", [
    ("--step-length-s", "nan"), ("--step-length-s", "0"), ("--sim-time-cap-s", "0"), ("--sim-time-cap-s", "-1"),
    ("--trajectories-train", "-5"), ("--min-per-intersection", "-5"), ("--max-intersections", "-1"),
    ("--stall-s", "inf"), ("--seed", "-1"), ("--traffic.sigma-max", "1.5"), ("--noise.drop-prob", "1"),
    ("--traffic.demand-window-s", "nan"),
    # in range once, but they blew up: 497 GiB of demand, a step SUMO refuses or rounds, 10^12 vehicles an hour
    ("--sim-time-cap-s", "1e12"), ("--step-length-s", "1e-9"), ("--step-length-s", "0.0015"),
    ("--traffic.flow-per-movement-vph-max", "1e12"), ("--traffic.demand-window-s", "1e-300"),
])
def test_simgen_run_refuses_a_number_out_of_range_before_writing(tmp_path, capsys, flag, value):
    out = tmp_path / "out"
    assert simgen_cli.main(["run", "--networks", str(tmp_path), "--out", str(out), flag, value]) == 2
    assert "must be" in _one_line_naming(capsys, flag)
    assert not out.exists()


@pytest.mark.parametrize("flag", ["--seq-len-s", "--seq-stride-s", "--choice-window-s"])
def test_simgen_stats_refuses_a_window_that_is_not_positive(tmp_path, capsys, flag):
    assert simgen_cli.main(["stats", str(tmp_path), flag, "0"]) == 2
    assert "must be a finite number > 0" in _one_line_naming(capsys, flag)


def test_simgen_run_refuses_a_minimum_above_its_maximum(tmp_path, capsys):
    assert simgen_cli.main(["run", "--networks", str(tmp_path), "--out", str(tmp_path / "out"),
                            "--traffic.tau-s-min", "2.0"]) == 2
    assert "--traffic.tau-s-min must be <= --traffic.tau-s-max" in _one_line_naming(capsys, "--traffic.tau-s-min")


def test_every_numeric_simgen_field_has_a_range_that_refuses_nan():
    numeric = [leaf.name for leaf in leaves(SimRunConfig(), skip={"preset"}) if leaf.kind is not bool]
    assert sorted(numeric) == sorted(RUN_RANGES)
    for name in numeric:
        group, _, key = name.rpartition(".")
        cfg = SimRunConfig()
        if group:
            cfg = dataclasses.replace(cfg, **{group: dataclasses.replace(getattr(cfg, group), **{key: math.nan})})
        else:
            cfg = dataclasses.replace(cfg, **{key: math.nan})
        with pytest.raises(RangeError, match="--" + name.replace("_", "-")):
            check_config(cfg)


# --- intent train and the config dataclasses -----------------------------------------------------


@pytest.mark.parametrize("flag, value", [
    ("--batch-size", "0"), ("--lr", "nan"), ("--lr", "inf"), ("--window-steps", "0"), ("--threads", "0"),
    ("--epochs", "0"), ("--epochs", "-1"), ("--focus-time-to-entry-s", "-1"), ("--seed", "-3"),
    ("--arch-hidden", "0"), ("--arch-embed-units", "64,0"), ("--arch-knn-k", "0"), ("--feat-model-rate-hz", "nan"),
    ("--feat-rate-span-steps", "0"), ("--lr", "1e300"), ("--feat-model-rate-hz", "1e-300"),
])
def test_intent_train_refuses_a_number_out_of_range_before_writing(data, tmp_path, capsys, flag, value):
    out = tmp_path / "run"
    assert intent_cli.main(["train", "--data", str(data), "--out", str(out), flag, value, "--no-progress"]) == 2
    assert "must be" in _one_line_naming(capsys, flag)
    assert not out.exists()


@pytest.mark.parametrize("argv, message", [
    (["--sim-time-cap-s", "1e12"], "--sim-time-cap-s must be in (0, 86400], got 1000000000000.0"),
    (["--step-length-s", "1e-9"], "--step-length-s must be in [0.001, 1], got 1e-09"),
    (["--traffic.flow-per-movement-vph-max", "1e12"],
     "--traffic.flow-per-movement-vph-max must be in (0, 3600], got 1000000000000.0"),
])
def test_simgen_run_names_the_bound_a_number_broke(tmp_path, capsys, argv, message):
    assert simgen_cli.main(["run", "--networks", str(tmp_path), "--out", str(tmp_path / "out"), *argv]) == 2
    assert capsys.readouterr().err.strip() == f"simgen: error: {message}"


@pytest.mark.parametrize("argv, message", [
    (["--roundabouts", "1000000000"], "--roundabouts must be an integer in [0, 10000], got 1000000000"),
    (["--roundabouts", "0", "--splits", "0", "--train", "0", "--val", "0", "--test", "0"],
     "--roundabouts and --splits are both 0: no junction to build"),
    (["--roundabouts", "2", "--splits", "0"],
     "--train + --val + --test must be the 2 junctions built (--roundabouts 2 + --splits 0), got 24+12+12"),
])
def test_netgen_multinode_counts_are_one_clear_line(tmp_path, capsys, argv, message):
    out = tmp_path / "lib"
    assert netgen_cli.main(["multinode", "--out", str(out), "--no-progress", *argv]) == 2
    assert capsys.readouterr().err.strip() == f"netgen: error: {message}"
    assert not out.exists()


def test_intent_train_names_the_flag_and_its_range(data, tmp_path, capsys):
    assert intent_cli.main(["train", "--data", str(data), "--out", str(tmp_path / "r"), "--batch-size", "0"]) == 2
    assert capsys.readouterr().err.strip() == "intent: error: --batch-size must be an integer >= 1, got 0"
    assert intent_cli.main(["train", "--data", str(data), "--out", str(tmp_path / "r"), "--lr", "1e300"]) == 2
    assert capsys.readouterr().err.strip() == "intent: error: --lr must be in (0, 1], got 1e+300"


def test_a_bad_value_from_the_config_file_names_the_file_and_key(data, tmp_path, capsys):
    toml = tmp_path / "c.toml"
    toml.write_text("[model]\nhidden = -4\n")
    assert intent_cli.main(["train", "--data", str(data), "--out", str(tmp_path / "r"), "--config", str(toml)]) == 2
    assert "c.toml: [model] hidden must be an integer in [1, 2048], got -4" in _one_line_naming(capsys, "c.toml")


def _numeric_fields(cls):
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        kind = hints[f.name]
        if kind in (int, float) or (typing.get_origin(kind) is tuple and typing.get_args(kind)[0] in (int, float)):
            yield f.name, typing.get_origin(kind) is tuple


@pytest.mark.parametrize("cls", [TrainConfig, ModelConfig, FeatureConfig])
def test_every_numeric_intent_field_refuses_nan_and_inf(cls):
    fields = list(_numeric_fields(cls))
    assert fields
    for name, is_tuple in fields:
        for bad in (math.nan, math.inf):
            with pytest.raises(RangeError, match=f"^{name} must be"):
                cls(**{name: (bad,) if is_tuple else bad})


@pytest.mark.parametrize("cls", [InteractionImportConfig, Av2ImportConfig])
def test_every_numeric_importer_field_refuses_nan(cls):
    for group, sub in (("build", BuildConfig), ("match", MatchConfig)):
        for name, _ in _numeric_fields(sub):
            with pytest.raises(RangeError, match="--" + name.replace("_", "-")):
                cls(**{group: sub(**{name: math.nan})})


@pytest.mark.parametrize("flag, value", [("--near-m", "-1"), ("--step-m", "0"), ("--min-frames", "0"),
                                         ("--max-heading-err-deg", "nan")])
def test_intent_import_refuses_a_number_out_of_range_before_writing(tmp_path, capsys, flag, value):
    maps, tracks, _ = write_scenario(tmp_path / "src")
    out = tmp_path / "out"
    assert intent_cli.main(["import", "interaction", "--maps", str(maps), "--tracks", str(tracks), "--out", str(out),
                            "--no-progress", flag, value]) == 2
    assert "must be" in _one_line_naming(capsys, flag)
    assert not out.exists()


# --- intent eval, robust, ceiling, report: options and output paths ------------------------------


@pytest.mark.parametrize("argv, flag", [
    (["eval", "--max-time-to-entry-s", "-5"], "--max-time-to-entry-s"),
    (["eval", "--max-time-to-entry-s", "nan"], "--max-time-to-entry-s"),
    (["eval", "--threads", "0"], "--threads"),
    (["robust", "--drop-prob", "1"], "--drop-prob"),
    (["robust", "--position-sigma-m", "nan"], "--position-sigma-m"),
    (["robust", "--heading-sigma-deg", "-1"], "--heading-sigma-deg"),
    (["robust", "--seed", "-1"], "--seed"),
    (["robust", "--max-time-to-entry-s", "inf"], "--max-time-to-entry-s"),
])
def test_eval_and_robust_refuse_a_number_out_of_range_before_loading(checkpoint, data, tmp_path, capsys, argv, flag):
    js = tmp_path / "out" / "r.json"
    assert intent_cli.main([*argv, "--data", str(data), "--checkpoint", str(checkpoint), "--json", str(js),
                            "--no-progress"]) == 2
    assert "must be" in _one_line_naming(capsys, flag)
    assert not js.parent.exists()


@pytest.mark.parametrize("flag, value", [("--history-s", "nan"), ("--max-train-frames", "-1"), ("--seed", "-2"),
                                         ("--max-time-to-entry-s", "-5")])
def test_ceiling_refuses_a_number_out_of_range_before_loading(tmp_path, capsys, flag, value):
    # --data does not exist: a check made only after loading would name the folder, not the flag
    assert intent_cli.main(["ceiling", "--data", str(tmp_path / "none"), flag, value, "--no-progress"]) == 2
    assert "must be" in _one_line_naming(capsys, flag)


def test_report_refuses_a_negative_seed(data, tmp_path, capsys):
    out = tmp_path / "report"
    assert intent_cli.main(["report", "--data", str(data), "--out", str(out), "--models", "mlp", "--seeds", "0,-1",
                            *FAST]) == 2
    _one_line_naming(capsys, "--seeds")
    assert not out.exists()


@pytest.mark.parametrize("command, flag", [("eval", "--json"), ("eval", "--plot"), ("eval", "--calibration-plot"),
                                           ("eval", "--roundabout-plot"), ("eval", "--predictions"),
                                           ("robust", "--json")])
def test_an_unwritable_output_fails_before_the_data_is_read(tmp_path, capsys, command, flag):
    folder = tmp_path / "a_folder"
    folder.mkdir()
    a_file = tmp_path / "a_file"
    a_file.write_text("keep")
    missing = ["--data", str(tmp_path / "no_data"), "--checkpoint", str(tmp_path / "no.pt"), "--no-progress"]
    for target, words in ((folder, "is a folder"), (a_file / "sub" / "x.out", "is a file, not a folder")):
        assert intent_cli.main([command, *missing, flag, str(target)]) == 2
        assert words in _one_line_naming(capsys, flag)
    assert a_file.read_text() == "keep" and not any(folder.iterdir())


def test_ceiling_and_show_check_their_output_first(tmp_path, capsys):
    (tmp_path / "d").mkdir()
    assert intent_cli.main(["ceiling", "--data", str(tmp_path / "none"), "--json", str(tmp_path / "d"),
                            "--no-progress"]) == 2
    assert "is a folder" in _one_line_naming(capsys, "--json")
    assert intent_cli.main(["show", "--data", str(tmp_path / "none"), "--trajectory", "t", "--checkpoint",
                            str(tmp_path / "no.pt"), "-o", str(tmp_path / "d")]) == 2
    assert "is a folder" in _one_line_naming(capsys, "--output")


def test_an_output_below_folders_yet_to_be_made_is_fine(checkpoint, data, tmp_path, capsys):
    js = tmp_path / "new" / "deeper" / "r.json"
    assert intent_cli.main(["eval", "--data", str(data), "--checkpoint", str(checkpoint), "--json", str(js),
                            "--no-progress"]) == 0
    assert js.is_file()


# --- intent train: a torn log, a full disk ---------------------------------------------------------


def test_resume_after_a_log_line_cut_off_by_a_kill_rewrites_it_whole(checkpoint, data, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(checkpoint.parent, run)
    log = run / "metrics.jsonl"
    whole = log.read_text()
    log.write_text(whole[: len(whole) // 2])  # killed while appending epoch 1's row
    assert intent_cli.main(["train", "--data", str(data), "--out", str(run), "--resume", *FAST[:1], "2",
                            *FAST[2:]]) == 0
    rows = [json.loads(line) for line in log.read_text().splitlines()]
    assert [r["epoch"] for r in rows] == [1, 2]
    assert rows[0] == json.loads(whole)  # the cut-off row, from the checkpoint of its epoch
    assert log.read_text().endswith("\n")


def test_a_log_line_broken_before_the_last_is_one_line(checkpoint, data, tmp_path, capsys):
    run = tmp_path / "run"
    shutil.copytree(checkpoint.parent, run)
    (run / "metrics.jsonl").write_text("{not json\n" + (run / "metrics.jsonl").read_text())
    assert intent_cli.main(["train", "--data", str(data), "--out", str(run), "--resume", *FAST[:1], "2",
                            *FAST[2:]]) == 2
    assert "metrics.jsonl: line 1 is not an epoch's row" in _one_line_naming(capsys, "metrics.jsonl")


@contextlib.contextmanager
def files_of_at_most_1_mb_now():
    """Writes past 1 MB fail in this process as on a full disk (EFBIG, SIGXFSZ ignored), reads do not."""
    soft, hard = resource.getrlimit(resource.RLIMIT_FSIZE)
    previous = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (2**20, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_FSIZE, (soft, hard))
        signal.signal(signal.SIGXFSZ, previous)


def test_a_checkpoint_the_disk_cannot_hold_is_one_line_and_exit_1(checkpoint, data, tmp_path, capsys):
    run = tmp_path / "run"
    with files_of_at_most_1_mb_now():
        code = intent_cli.main(["train", "--data", str(data), "--out", str(run), *FAST])  # a checkpoint is 2 MB
    assert code == 1
    err = _one_line_naming(capsys, str(run / "best.pt"))
    assert err == f"intent: error: {run / 'best.pt'}: File too large (writing the checkpoint); finished files are kept"
    assert not list(run.glob("*.pt")) and not list(run.glob(".*.tmp"))  # nothing half-written


# --- checkpoints ---------------------------------------------------------------------------------


def _rewrite(checkpoint: Path, out: Path, change) -> Path:
    """A copy of the checkpoint with `change(payload)` applied, saved as torch.save would."""
    payload = torch.load(checkpoint, weights_only=True)
    change(payload)
    torch.save(payload, out)
    return out


def test_a_checkpoint_with_nan_weights_is_refused_at_load(checkpoint, data, tmp_path, capsys):
    model, config, _ = load_model(checkpoint)
    name, weight = next((k, v) for k, v in model.state_dict().items() if v.is_floating_point())
    weight[0] = math.nan
    bad = tmp_path / "nan.pt"
    save_checkpoint(bad, model, config)
    with pytest.raises(InputError, match=f"non-finite weights .* in {name}"):
        load_model(bad)
    js = tmp_path / "r.json"
    assert intent_cli.main(["eval", "--data", str(data), "--checkpoint", str(bad), "--json", str(js),
                            "--no-progress"]) == 2
    assert "non-finite weights" in _one_line_naming(capsys, str(bad))
    assert not js.exists()


def test_non_finite_probabilities_are_refused_in_predict(checkpoint, data):
    model, config, _ = load_model(checkpoint)
    feats = load_split(data, "unseen", config.features, progress=False)
    assert predict(model, feats, history_steps=config.train.window_steps, progress=False)  # finite: fine
    with torch.no_grad():
        next(model.parameters()).fill_(math.nan)  # a model gone bad after its load
    with pytest.raises(InputError, match="non-finite .* probabilities"):
        predict(model, feats, history_steps=config.train.window_steps, progress=False)


@pytest.mark.parametrize("change, words", [
    (lambda p: p.update(config=[1, 2]), "config is a list, not a mapping"),
    (lambda p: p.update(config=None), "config is a NoneType, not a mapping"),
    (lambda p: p["config"].update(model="big"), "config section 'model' is a str, not a mapping"),
    (lambda p: p["config"].pop("features"), "config lacks its 'features' section"),
    (lambda p: p["config"]["model"].update(hidden=10**9), "model.hidden must be an integer in [1, 2048]"),
    (lambda p: p["config"]["model"].update(embed_units=[64] * 100), "model.embed_units must be 1 to 8 values"),
    (lambda p: p["config"]["model"].update(embed_units=64), "ModelConfig"),
    (lambda p: p["config"]["train"].update(window_steps=10**7), "train.window_steps must be an integer in [1, 128]"),
    (lambda p: p["config"]["train"].update(threads=10**6), "train.threads must be an integer in [1, 256]"),
    (lambda p: p["config"]["features"].update(rate_span_steps=10**6), "features.rate_span_steps"),
    (lambda p: p.update(state_dict=[1]), "weights are not a mapping of tensors"),
])
def test_a_crafted_checkpoint_config_is_one_line(checkpoint, data, tmp_path, capsys, change, words):
    bad = _rewrite(checkpoint, tmp_path / "bad.pt", change)
    with pytest.raises(InputError, match="^" + re.escape(str(bad))):
        load_model(bad)
    assert intent_cli.main(["eval", "--data", str(data), "--checkpoint", str(bad), "--no-progress"]) == 2
    assert words in _one_line_naming(capsys, str(bad))


def test_a_saved_config_is_read_back_only_as_mappings():
    saved = RunConfig.from_saved(RunConfig(ModelConfig(), TrainConfig(), FeatureConfig()).to_dict())
    assert saved.train == TrainConfig()
    with pytest.raises(InputError, match="section 'train' is a list"):
        RunConfig.from_saved({"model": {}, "features": {}, "train": []})


# --- importers: NaN in the source -----------------------------------------------------------------


def _poison_csv(path: Path, column: str, tracks: int) -> list[str]:
    """Blank (NaN) one value of `column` in each of the first `tracks` track ids; returns those ids."""
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    col = rows[0].index(column)
    poisoned: list[str] = []
    for row in rows[1:]:
        if row[0] not in poisoned and len(poisoned) < tracks:
            poisoned.append(row[0])
            row[col] = "nan" if len(poisoned) % 2 else ""  # both read as a missing number
    with open(path, "w", newline="") as fh:
        csv.writer(fh).writerows(rows)
    return poisoned


def test_interaction_tracks_with_nan_are_dropped_by_their_own_reason(tmp_path):
    clean_maps, clean_tracks, _ = write_scenario(tmp_path / "clean")
    maps, tracks, _ = write_scenario(tmp_path / "nan")
    poisoned = _poison_csv(next(tracks.rglob("vehicle_tracks_*.csv")), "x", 6)
    for src, out in (((clean_maps, clean_tracks), tmp_path / "clean_out"), ((maps, tracks), tmp_path / "nan_out")):
        assert intent_cli.main(["import", "interaction", "--maps", str(src[0]), "--tracks", str(src[1]),
                                "--out", str(out), "--no-progress"]) == 0
    clean, nan = read_manifest(tmp_path / "clean_out"), read_manifest(tmp_path / "nan_out")
    assert nan.dropped[NON_FINITE_STATE] == len(poisoned) == 6
    assert {k: v for k, v in nan.dropped.items() if k != NON_FINITE_STATE} == clean.dropped  # no other count moved
    for iid in nan.intersections:
        frames = read_frames(tmp_path / "nan_out", iid)
        for column in ("x_m", "y_m", "heading_rad", "speed_mps"):
            assert np.isfinite(frames.column(column).to_numpy()).all()
        assert not {t.rsplit("/", 1)[1] for t in frames.column("trajectory_id").to_pylist()} & set(poisoned)


def test_av2_tracks_with_nan_are_dropped_by_their_own_reason(tmp_path):
    n = 30
    xy = np.stack([np.linspace(0.0, 30.0, n), np.zeros(n)], axis=1)
    rows = {"track_id": [], "object_type": [], "timestep": [], "position_x": [], "position_y": [], "heading": [],
            "velocity_x": [], "velocity_y": []}
    for track, bad_column in (("ok", None), ("nan_x", "position_x"), ("nan_heading", "heading"),
                              ("inf_speed", "velocity_x")):
        values = {"position_x": xy[:, 0].copy(), "position_y": xy[:, 1], "heading": np.zeros(n),
                  "velocity_x": np.full(n, 10.0), "velocity_y": np.zeros(n)}
        if bad_column:
            values[bad_column][n // 2] = math.inf if bad_column == "velocity_x" else math.nan
        rows["track_id"] += [track] * n
        rows["object_type"] += ["vehicle"] * n
        rows["timestep"] += list(range(n))
        for k, v in values.items():
            rows[k] += v.tolist()
    path = tmp_path / "scenario_x.parquet"
    pq.write_table(pa.table(rows), path)
    dropped: dict[str, int] = {}
    tracks = read_scenario_tracks(Av2Source("x", "scenario", path, tmp_path / "map.json"), dropped)
    assert [t.track_id for t in tracks] == ["ok"] and dropped == {NON_FINITE_STATE: 3}
