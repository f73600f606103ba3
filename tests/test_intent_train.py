"""The commands end to end on a tiny fixture dataset: train, resume, eval, show, report, bad input."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq
import pytest
import torch

from intent.checkpoint import load_model
from intent.cli import main
from intent.config import RunConfig, TrainConfig, resolve
from intent.train import WeightAverage
from intent_fixtures import write_fixture_dataset
from netgen.errors import InputError
from simgen.dataset import shard_path

FAST = ["--epochs", "2", "--batch-size", "32", "--window-steps", "8", "--window-stride-steps", "8",
        "--max-windows-per-epoch", "96", "--val-max-trajectories", "12", "--threads", "1", "--no-progress"]


@pytest.fixture(scope="module")
def data(tmp_path_factory) -> Path:
    return write_fixture_dataset(tmp_path_factory.mktemp("intent_data"), n_per_lane=2, step_s=0.04)


@pytest.fixture(scope="module")
def run(data, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("runs") / "maam"
    assert main(["train", "--data", str(data), "--out", str(out), *FAST]) == 0
    return out


def test_train_logs_one_line_per_epoch_without_progress_bars(data, tmp_path, capsys):
    assert main(["train", "--data", str(data), "--out", str(tmp_path / "r"), *FAST]) == 0
    lines = [l for l in capsys.readouterr().err.splitlines() if l.startswith("epoch ")]
    assert [l.split(":")[0] for l in lines] == ["epoch 1", "epoch 2"] and all("val goal" in l for l in lines)


def test_train_writes_checkpoints_config_and_log(run):
    assert (run / "best.pt").is_file() and (run / "last.pt").is_file()
    config = json.loads((run / "config.json").read_text())
    assert config["train"]["epochs"] == 2 and config["train"]["lr"] == 0.001 and config["model"]["name"] == "maam"
    rows = [json.loads(l) for l in (run / "metrics.jsonl").read_text().splitlines()]
    assert [r["epoch"] for r in rows] == [1, 2] and all(np.isfinite(r["loss"]) for r in rows)
    model, cfg, payload = load_model(run / "best.pt")
    assert cfg.model.name == "maam" and payload["feature_set_version"] == 1


def test_resume_continues_and_rerun_refuses(run, data, capsys):
    assert main(["train", "--data", str(data), "--out", str(run), *FAST]) == 2  # would overwrite
    assert "already holds a run" in capsys.readouterr().err
    args = [a if a != "2" else "3" for a in FAST]  # --epochs 3
    assert main(["train", "--data", str(data), "--out", str(run), *args, "--resume"]) == 0
    rows = [json.loads(l) for l in (run / "metrics.jsonl").read_text().splitlines()]
    assert [r["epoch"] for r in rows] == [1, 2, 3]
    assert main(["train", "--data", str(data), "--out", str(run), *args, "--resume", "--lr", "0.01"]) == 2


def test_two_datasets_train_together_and_a_shared_id_is_refused(data, tmp_path, capsys):
    other = write_fixture_dataset(tmp_path / "other", n_per_lane=1, id_prefix="b_")
    out = tmp_path / "both"
    assert main(["train", "--data", str(data), "--data", str(other), "--out", str(out), *FAST]) == 0
    model, cfg, _ = load_model(out / "best.pt")
    assert cfg.model.name == "maam"
    assert json.loads((out / "data.json").read_text())["data"] == [str(data.resolve()), str(other.resolve())]
    # resuming on other data would mix them: refused
    assert main(["train", "--data", str(data), "--out", str(out), *FAST, "--resume"]) == 2
    assert "other --data than the run was trained on" in capsys.readouterr().err
    # the pooled training split: both datasets' train intersections
    from intent.data import load_split
    from intent.train import _pooled
    pooled = _pooled([(d, load_split(d, "train", cfg.features, progress=False)) for d in (data, other)])
    assert sorted(f.intersection_id for f in pooled) == ["b_t3a", "b_x4a", "t3a", "x4a"]
    capsys.readouterr()
    assert main(["train", "--data", str(data), "--data", str(data), "--out", str(tmp_path / "twice"), *FAST]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "intersection 't3a' is also in" in err


def test_weight_average_follows_the_weights_with_a_ramped_decay():
    raw = torch.nn.Linear(1, 1)
    with torch.no_grad():
        raw.weight.zero_()
    average = WeightAverage(raw, decay=0.2)
    with torch.no_grad():
        raw.weight.fill_(1.0)
    average.update(raw)  # step 1 keeps min(0.2, 2/11) of the old value
    assert average.model.weight.item() == pytest.approx(1.0 - 2 / 11)
    for _ in range(3):  # from step 2 on, the ramp (3/12, ...) is above the decay
        average.update(raw)
    assert average.model.weight.item() == pytest.approx(1.0 - 2 / 11 * 0.2 ** 3)
    assert raw.weight.item() == 1.0 and WeightAverage(raw, decay=0.0).model is raw


def test_an_averaged_run_saves_the_average_and_resumes_exactly(data, tmp_path):
    ema = [*FAST, "--ema-decay", "0.9"]
    three = [a if a != "2" else "3" for a in ema]  # --epochs 3
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    assert main(["train", "--data", str(data), "--out", str(straight), *three]) == 0
    assert main(["train", "--data", str(data), "--out", str(resumed), *ema]) == 0
    assert main(["train", "--data", str(data), "--out", str(resumed), *three, "--resume"]) == 0
    a, b = (torch.load(r / "last.pt", weights_only=True) for r in (straight, resumed))
    assert a["ema_steps"] == b["ema_steps"] == 3 * 3  # 96 windows in batches of 32, three epochs
    for key in ("state_dict", "train_state_dict"):
        assert all(torch.equal(a[key][k], b[key][k]) for k in a[key])
    assert not all(torch.equal(a["state_dict"][k], a["train_state_dict"][k]) for k in a["state_dict"])
    model, config, _ = load_model(straight / "best.pt")  # what was validated is what eval loads
    assert config.train.ema_decay == 0.9


def test_eval_json_and_plot(run, data, tmp_path, capsys):
    js, png, cal = tmp_path / "r.json", tmp_path / "r.png", tmp_path / "cal.png"
    assert main(["eval", "--data", str(data), "--split", "unseen", "--checkpoint", str(run / "best.pt"),
                 "--json", str(js), "--plot", str(png), "--calibration-plot", str(cal), "--no-progress"]) == 0
    r = json.loads(js.read_text())
    for key in ("goal_recall", "lane_recall", "goal_recall_straight", "goal_recall_curved", "frames",
                "trajectories", "split", "model"):
        assert key in r
    assert r["split"] == "unseen" and r["model"] == "maam" and r["trajectories"] == 12
    assert 0.0 <= r["goal_recall"] <= 1.0 and r["frames"] == r["frames_straight"] + r["frames_curved"]
    for name in ("goal", "lane"):
        lo, hi = r[f"{name}_recall_ci95"]
        assert lo <= r[f"{name}_recall"] <= hi and hi - lo < 0.5
    assert r["max_time_to_entry_s"] == 3.0 and r["frames"] < r["frames_every_frame"]  # the headline window
    assert sum(b["frames"] for b in r["by_dist_to_entry_m"]) == r["frames"]
    # the unseen junction has three arms: every approach lane leads to the two other exits
    approach = sum(b["frames"] for b in r["by_dist_to_entry_m"] if b["from"] is not None and b["from"] >= 0)
    assert {b["exits"]: b["frames"] for b in r["by_open_exits"]} == {"1": 0, "2": approach, "3+": 0,
                                                                      "unknown or upstream": 0}
    assert png.stat().st_size > 10_000 and cal.stat().st_size > 10_000
    for name in ("goal", "lane"):
        c = r[f"{name}_calibration"]
        assert sum(b["frames"] for b in c["bins"]) == r["frames"]  # every frame is lane-labelled here
        assert c["accuracy"] == pytest.approx(r[f"{name}_recall"]) and 0.0 <= c["ece"] <= 1.0
    assert 0.0 < r["by_open_exits"][1]["goal_confidence"] <= 1.0
    # fixture vehicles keep their lane, so a top-1 exit off that lane is a wrong one
    two = r["by_open_exits"][1]
    assert 0.0 <= two["goal_off_lane"] <= 1.0 - two["goal_recall"] + 1e-9
    assert r["goal_off_lane_before_entry"] == pytest.approx(two["goal_off_lane"])
    shares = list(r["goal_settled"]["share_settled_by_s"].values())
    assert r["goal_settled"]["trajectories"] == r["trajectories"] and shares == sorted(shares, reverse=True)
    out = capsys.readouterr().out
    assert "per intersection" in out and "calibration of the top-1 probability" in out
    near = tmp_path / "near.json"
    assert main(["eval", "--data", str(data), "--checkpoint", str(run / "best.pt"), "--json", str(near),
                 "--max-time-to-entry-s", "1", "--no-progress"]) == 0
    n = json.loads(near.read_text())
    assert n["max_time_to_entry_s"] == 1.0 and 0 < n["frames"] < r["frames"]
    assert all(b["frames"] == 0 for b in n["by_time_to_entry_s"] if b["from"] is not None and b["from"] >= 1.0)
    assert main(["eval", "--data", str(data), "--checkpoint", str(run / "best.pt"), "--json", str(near),
                 "--every-frame", "--no-progress"]) == 0
    e = json.loads(near.read_text())
    assert e["max_time_to_entry_s"] is None and e["frames"] == e["frames_every_frame"] == r["frames_every_frame"]


def _per_frame(table, *kinds: str):
    """(sum of prob, the true candidate's prob, the frame's top prob, time to entry) per frame, over `kinds`."""
    rows = table.filter(pc.is_in(table["kind"], pa.array(kinds)))
    keys = ["trajectory_id", "frame"]
    top = rows.group_by(keys).aggregate([("prob", "sum"), ("prob", "max"), ("time_to_entry_s", "min")])
    true = rows.filter(pc.fill_null(rows["is_label"], False)).select(keys + ["prob"]).rename_columns(keys + ["p_true"])
    return top.join(true, keys)


def test_eval_writes_every_frames_predictions(run, data, tmp_path):
    js, out = tmp_path / "r.json", tmp_path / "pred.parquet"
    assert main(["eval", "--data", str(data), "--checkpoint", str(run / "best.pt"), "--json", str(js),
                 "--predictions", str(out), "--no-progress"]) == 0
    r, table = json.loads(js.read_text()), pq.read_table(out)
    assert json.loads(table.schema.metadata[b"intent"])["model"] == "maam"
    assert set(table["kind"].to_pylist()) == {"goal", "lane"}  # no unmapped slot in this model
    for kind in ("goal", "lane"):
        f = _per_frame(table, kind)
        assert f.num_rows == r["frames_every_frame"]  # every stored frame has exactly one true candidate
        assert np.allclose(f["prob_sum"].to_numpy(), 1.0, atol=1e-5)
        in_window = f["time_to_entry_s_min"].to_numpy() <= r["max_time_to_entry_s"]
        right = f["p_true"].to_numpy() == f["prob_max"].to_numpy()
        assert in_window.sum() == r["frames"] and right[in_window].mean() == pytest.approx(r[f"{kind}_recall"])
    lanes = table.filter(pc.equal(table["kind"], "lane"))
    assert all(lane.endswith(goal + "_0") for lane, goal in zip(lanes["candidate_id"].to_pylist(),
                                                                lanes["goal_id"].to_pylist()))  # its exit
    # on_lane: the true exit is on the vehicle's lane (fixture vehicles keep it), and the window's
    # approach frames whose top-1 goal row is not on the lane are the JSON's off-lane share
    keys = ["trajectory_id", "frame"]
    goals = table.filter(pc.equal(table["kind"], "goal"))
    goals = goals.append_column("on", pc.cast(goals["on_lane"], pa.int8()))
    assert pc.all(goals.filter(pc.fill_null(goals["is_label"], False))["on_lane"]).as_py()
    per_frame = goals.filter(pc.is_valid(goals["on_lane"])).group_by(keys).aggregate([("on", "sum")])
    assert per_frame.num_rows and pc.all(pc.equal(per_frame["on_sum"], 2)).as_py()  # three arms: two exits each
    top = goals.join(goals.group_by(keys).aggregate([("prob", "max")]), keys)
    top = top.filter(pc.equal(top["prob"], top["prob_max"]))
    approach = top.filter(pc.and_(pc.and_(pc.less_equal(top["time_to_entry_s"], r["max_time_to_entry_s"]),
                                          pc.greater(top["dist_to_entry_m"], 0)), pc.is_valid(top["on_lane"])))
    off = 1.0 - pc.mean(approach["on"]).as_py()
    assert approach.num_rows and off == pytest.approx(r["goal_off_lane_before_entry"])


def test_eval_reads_goals_out_as_asked(run, data, tmp_path, capsys):
    lane_recall = set()
    for readout in ("goal", "lanes", "both"):
        js = tmp_path / f"{readout}.json"
        assert main(["eval", "--data", str(data), "--checkpoint", str(run / "best.pt"), "--json", str(js),
                     "--goal-readout", readout, "--no-progress"]) == 0
        r = json.loads(js.read_text())
        assert r["goal_readout"] == readout
        lane_recall.add(r["lane_recall"])
    assert len(lane_recall) == 1  # the lanes are read out one way only
    unmapped = tmp_path / "unmapped"
    assert main(["train", "--data", str(data), "--out", str(unmapped), "--arch-unmapped-lane", *FAST,
                 "--epochs", "1"]) == 0
    model, _, _ = load_model(unmapped / "best.pt")
    assert model.config.unmapped_lane and model.unmapped_logit is not None
    pred = tmp_path / "unmapped.parquet"
    assert main(["eval", "--data", str(data), "--checkpoint", str(unmapped / "best.pt"), "--goal-readout", "both",
                 "--predictions", str(pred), "--no-progress"]) == 0
    lanes_and_slot = _per_frame(pq.read_table(pred), "lane", "unmapped_lane")
    assert np.allclose(lanes_and_slot["prob_sum"].to_numpy(), 1.0, atol=1e-5)  # the slot holds what lanes leave
    assert main(["show", "--data", str(data), "--trajectory", "y3t-0003", "--checkpoint", str(unmapped / "best.pt"),
                 "-o", str(tmp_path / "unmapped.png")]) == 0
    goal_only = tmp_path / "goal-only"
    assert main(["train", "--data", str(data), "--out", str(goal_only), "--model", "goal-only", *FAST,
                 "--epochs", "1"]) == 0
    capsys.readouterr()
    assert main(["eval", "--data", str(data), "--checkpoint", str(goal_only / "best.pt"), "--goal-readout", "lanes",
                 "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert "needs a lane branch" in err and len(err.splitlines()) == 1


def test_show_draws_a_figure(run, data, tmp_path):
    png = tmp_path / "fig.png"
    assert main(["show", "--data", str(data), "--trajectory", "y3t-0003", "--checkpoint", str(run / "best.pt"),
                 "-o", str(png)]) == 0
    assert png.stat().st_size > 20_000
    assert main(["show", "--data", str(data), "--trajectory", "nope", "--checkpoint", str(run / "best.pt"),
                 "-o", str(tmp_path / "x.png")]) == 2


def test_knn_and_mlp_through_the_same_command(data, tmp_path):
    for name in ("knn", "mlp"):
        out = tmp_path / name
        assert main(["train", "--data", str(data), "--out", str(out), "--model", name, *FAST]) == 0
        js = tmp_path / f"{name}.json"
        assert main(["eval", "--data", str(data), "--checkpoint", str(out / "best.pt"), "--json", str(js),
                     "--no-progress"]) == 0
        assert json.loads(js.read_text())["model"] == name


def test_the_entry_feature_trains_evaluates_and_predicts_from_its_checkpoint(data, tmp_path):
    out = tmp_path / "entry"
    assert main(["train", "--data", str(data), "--out", str(out), *FAST, "--epochs", "1", "--noise-share", "0.5",
                 "--feat-lane-entry-s"]) == 0
    model, config, _ = load_model(out / "best.pt")
    assert config.features.lane_entry_s and model.lane_encoder.mean.shape == (8,)
    js = tmp_path / "entry.json"
    assert main(["eval", "--data", str(data), "--checkpoint", str(out / "best.pt"), "--json", str(js),
                 "--no-progress"]) == 0
    assert json.loads(js.read_text())["frames"] > 0
    payload = torch.load(out / "best.pt", weights_only=True)
    payload["feature_names"]["lane"] = payload["feature_names"]["lane"][:7]  # names of the other feature set
    torch.save(payload, tmp_path / "mixed.pt")
    with pytest.raises(InputError, match="feature names"):
        load_model(tmp_path / "mixed.pt")


def test_training_with_perception_noise_learns_from_other_features(data, tmp_path):
    loss = {}
    for share in ("0", "1"):
        out = tmp_path / f"noise{share}"
        assert main(["train", "--data", str(data), "--out", str(out), "--model", "mlp", *FAST, "--epochs", "1",
                     "--noise-share", share]) == 0
        loss[share] = json.loads((out / "metrics.jsonl").read_text().splitlines()[0])["loss"]
    assert json.loads((tmp_path / "noise1" / "config.json").read_text())["train"]["noise_share"] == 1.0
    assert loss["0"] != loss["1"]  # same seed, same windows: only the noise differs


def test_report_prints_the_tables(data, run, tmp_path, capsys):
    out = tmp_path / "report"
    (out / "maam").mkdir(parents=True)
    for f in ("best.pt", "last.pt"):  # reuse the trained run: report loads what exists
        (out / "maam" / f).write_bytes((run / f).read_bytes())
    assert main(["report", "--data", str(data), "--out", str(out), "--models", "knn,maam", *FAST]) == 0
    text = capsys.readouterr().out
    assert "Table II" in text and "Table III" in text and "Table IV" in text
    r = json.loads((out / "report.json").read_text())
    assert r["models"]["knn"]["split"] == "unseen"
    # the ablation table on the simulated set holds the models of Table IV that ran: maam
    ablations = text.split("Table IV: ablations on the simulated test set")[1]
    assert f"| Goal intention | {r['models']['maam']['goal_recall']:.3f} |" in ablations
    assert f"| Goal top-1 off the vehicle's lane, before entry | {r['models']['maam']['goal_off_lane_before_entry']:.3f} |" \
        in ablations


def test_report_over_seeds_gives_mean_and_spread(data, tmp_path, capsys):
    out = tmp_path / "report"
    assert main(["report", "--data", str(data), "--out", str(out), "--models", "mlp", "--seeds", "0,1", *FAST]) == 0
    assert (out / "mlp" / "seed0" / "best.pt").is_file() and (out / "mlp" / "seed1" / "best.pt").is_file()
    m = json.loads((out / "report.json").read_text())["models"]["mlp"]
    assert m["seeds"] == [0, 1] and [r["seed"] for r in m["runs"]] == [0, 1]
    runs = [r["goal_recall"] for r in m["runs"]]
    assert m["goal_recall"] == pytest.approx(np.mean(runs)) and m["goal_recall_std"] == pytest.approx(np.std(runs, ddof=1))
    assert json.loads((out / "mlp" / "seed1" / "config.json").read_text())["train"]["seed"] == 1
    text = capsys.readouterr().out
    assert "over seeds 0,1" in text and f"{m['goal_recall']:.3f} ± {m['goal_recall_std']:.3f}" in text
    assert main(["report", "--data", str(data), "--out", str(out), "--models", "mlp", "--seeds", "0,x", *FAST]) == 2


def test_config_file_and_flags(tmp_path):
    toml = tmp_path / "c.toml"
    toml.write_text("epochs = 7\nlr = 0.01\n[model]\nhidden = 32\n")
    config = resolve("stl", toml)
    assert config.train.epochs == 7 and config.model.hidden == 32 and config.model.lane_loss is False
    assert TrainConfig().batch_size == 512 and TrainConfig().goal_pos_weight == 4.0
    toml.write_text("epoch = 7\n")
    with pytest.raises(InputError, match="unknown keys"):
        resolve("maam", toml)
    toml.write_text("[model]\nwidth = 3\n")
    with pytest.raises(InputError, match="unknown keys"):
        resolve("maam", toml)
    toml.write_text("drop_driven_lane_share = 1.5\n")
    with pytest.raises(InputError, match=r"drop_driven_lane_share must be in \[0, 1\]"):
        resolve("maam", toml)


def test_every_config_flag_says_what_it_sets(capsys):
    with pytest.raises(SystemExit):
        main(["train", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    for flag, words in (("--feat-model-rate-hz FLOAT", "the GRU's step rate [Hz]"),
                        ("--arch-lane-inputs A,B,..", "lane attention inputs (eq. 5)"),
                        ("--drop-driven-lane-share FLOAT", "driven virtual lane removed from the map (default 0.2)")):
        assert words in text.rsplit(flag, 1)[1].split(" --", 1)[0]  # the last mention is the option's own line


def test_a_saved_config_from_before_a_field_reads_as_it_was_trained():
    saved = resolve("maam", None).to_dict()
    del saved["train"]["drop_driven_lane_share"]  # a checkpoint written before the lane-dropout draw
    assert RunConfig.from_saved(saved).train.drop_driven_lane_share == 0.0
    assert resolve("maam", None).train.drop_driven_lane_share == TrainConfig().drop_driven_lane_share > 0


def test_bad_input_one_line_exit_2(run, data, tmp_path, capsys):
    ckpt = str(run / "best.pt")
    js = tmp_path / "keep.json"
    js.write_text('{"generator": "intent eval", "untouched": true}')  # an earlier result: only bad data may stop it
    # another schema version
    other = tmp_path / "v99"
    other.mkdir()
    manifest = json.loads((data / "manifest.json").read_text())
    (other / "manifest.json").write_text(json.dumps({**manifest, "schema_version": 99}))
    assert main(["eval", "--data", str(other), "--checkpoint", ckpt, "--json", str(js), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "schema version 99" in err and len(err.strip().splitlines()) == 1
    # a split with no intersections
    nosplit = write_fixture_dataset(tmp_path / "nosplit", n_per_lane=1)
    m = json.loads((nosplit / "manifest.json").read_text())
    for info in m["intersections"].values():
        info["split"] = "train"
    (nosplit / "manifest.json").write_text(json.dumps(m))
    assert main(["eval", "--data", str(nosplit), "--checkpoint", ckpt, "--json", str(js), "--no-progress"]) == 2
    assert "split 'unseen' has no intersections" in capsys.readouterr().err
    # a checkpoint of another feature set, and a file that is no checkpoint
    payload = torch.load(run / "best.pt", weights_only=True)
    payload["feature_set_version"] = 0
    torch.save(payload, tmp_path / "old.pt")
    assert main(["eval", "--data", str(data), "--checkpoint", str(tmp_path / "old.pt"), "--no-progress"]) == 2
    assert "feature set" in capsys.readouterr().err
    payload["feature_set_version"] = 1
    payload["state_dict"] = {k: v for k, v in payload["state_dict"].items() if "goal_head" not in k}
    torch.save(payload, tmp_path / "other.pt")
    assert main(["eval", "--data", str(data), "--checkpoint", str(tmp_path / "other.pt"), "--no-progress"]) == 2
    assert "weights do not fit" in capsys.readouterr().err
    (tmp_path / "junk.pt").write_text("not a checkpoint")
    assert main(["eval", "--data", str(data), "--checkpoint", str(tmp_path / "junk.pt"), "--no-progress"]) == 2
    capsys.readouterr()
    # NaN positions
    nan = write_fixture_dataset(tmp_path / "nan", n_per_lane=1)
    table = pq.read_table(shard_path(nan, "y3t"))
    x = table.column("x_m").to_numpy().copy()
    x[5] = np.nan
    pq.write_table(table.set_column(table.column_names.index("x_m"), "x_m", [x]), shard_path(nan, "y3t"))
    assert main(["eval", "--data", str(nan), "--checkpoint", ckpt, "--json", str(js), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "NaN" in err and "y3t-0000" in err and len(err.strip().splitlines()) == 1
    # an empty shard (no trajectories at all in the split)
    empty = write_fixture_dataset(tmp_path / "empty", n_per_lane=1)
    table = pq.read_table(shard_path(empty, "y3t"))
    pq.write_table(table.slice(0, 0), shard_path(empty, "y3t"))
    assert main(["eval", "--data", str(empty), "--checkpoint", ckpt, "--json", str(js), "--no-progress"]) == 2
    assert "no trajectories" in capsys.readouterr().err
    assert js.read_text() == '{"generator": "intent eval", "untouched": true}'


def test_cache_dir_keeps_the_dataset_untouched(tmp_path, monkeypatch):
    from intent.data import load_split
    from intent.features import FeatureConfig

    data = write_fixture_dataset(tmp_path / "ro", n_per_lane=1)
    monkeypatch.setenv("INTENT_CACHE_DIR", str(tmp_path / "cache"))
    first = load_split(data, "test", FeatureConfig(), progress=False)
    again = load_split(data, "test", FeatureConfig(), progress=False)  # from the cache
    assert not (data / ".intent_cache").exists() and list((tmp_path / "cache").rglob("*.npy"))
    np.testing.assert_array_equal(first[0].lane_x, again[0].lane_x)


def test_report_tables_give_roundabouts_their_own_rows():
    from intent.studies.report import format_report, layout_figures

    def result(single, ring):
        r = {"frame_window": "w", "goal_recall": 0.5, "by_layout": [
            {"layout": "single node", "goal_recall": single, "inside": {"goal_recall": single + 0.1}},
            {"layout": "roundabout", "goal_recall": ring, "inside": {"goal_recall": ring + 0.1}}]}
        return {**r, **layout_figures(r)}

    text = format_report({"data": "d", "split": "unseen", "real": {},
                          "models": {"maam": result(0.8, 0.4), "goal-only": result(0.7, 0.3)}})
    assert "| | goal-only | maam |" in text  # the ablation table, Table IV
    assert "| Goal, roundabout | 0.300 | 0.400 |" in text
    assert "| Goal inside the junction, roundabout | 0.400 | 0.500 |" in text
    assert "| Goal, single node | 0.700 | 0.800 |" in text
    # single-node data only: no layout rows
    plain = format_report({"data": "d", "split": "unseen", "real": {}, "models": {"maam": {"frame_window": "w"}}})
    assert "roundabout" not in plain and "single node" not in plain


def test_a_dataset_without_a_val_split_trains_only_beside_one_that_has_it(data, tmp_path, capsys):
    from simgen.dataset import read_manifest

    only_train = write_fixture_dataset(tmp_path / "only_train", n_per_lane=1, id_prefix="t_")
    manifest = read_manifest(only_train)
    manifest.intersections = {i: v for i, v in manifest.intersections.items() if v["split"] == "train"}
    (only_train / "manifest.json").write_text(manifest.to_json())
    assert main(["train", "--data", str(only_train), "--out", str(tmp_path / "alone"), *FAST]) == 2
    assert "split 'val' has no intersections" in capsys.readouterr().err
    assert main(["train", "--data", str(data), "--data", str(only_train), "--out", str(tmp_path / "both"), *FAST]) == 0
