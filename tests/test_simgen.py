"""simgen end to end with the real libsumo on two tiny junctions: labels, determinism, resume,
validate, bad inputs. The whole file runs in well under a minute on one core."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from conftest import junction

from simgen.cli import main
from simgen.dataset import read_manifest, read_map, trajectories
from simgen.label import goal_crossings

REPO = Path(__file__).resolve().parents[1]
# A tiny run: few trajectories, a short time cap, perception noise on so that its path is tested.
TINY = ["--preset", "small", "--trajectories-train", "4", "--trajectories-test", "4", "--min-per-intersection", "4",
        "--sim-time-cap-s", "240"]


def _net(folder: Path, name: str, arms: list[tuple[str, float, float]], control: str) -> Path:
    """A one-junction network: node C at the origin, one lane each way to every arm end."""
    return junction(folder, name, [(a, x, y, 1, 1) for a, x, y in arms], control)


@pytest.fixture(scope="module")
def library(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("networks")
    _net(root / "tee", "tee", [("E", 80, 0), ("W", -80, 0), ("S", 0, -80)], "priority")
    _net(root / "skew", "skew", [("E", 90, 0), ("W", -90, 0), ("S", -40, -75)], "traffic_light")
    (root / "catalogue.json").write_text(json.dumps([
        {"id": "a_tee", "net": "tee/tee.net.xml", "junction": "C", "split": "train"},
        {"id": "b_skew", "net": "skew/skew.net.xml", "junction": "C", "split": "test"},
    ]))
    return root


@pytest.fixture(scope="module")
def dataset(library, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("data") / "tiny"
    assert main(["run", "--networks", str(library), "--out", str(out), *TINY, "--noise.enabled"]) == 0
    return out


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.mark.slow
def test_labels_agree_with_where_each_vehicle_drove(dataset):
    manifest = read_manifest(dataset)
    assert manifest.step_length_s == 0.04 and manifest.sumo_version and manifest.seed == 0
    assert {i: info["split"] for i, info in manifest.intersections.items()} == {"a_tee": "train", "b_skew": "test"}
    assert manifest.config["run"]["noise"]["enabled"] is True
    for iid in manifest.intersections:
        intersection = read_map(dataset, iid)
        lanes = {v.lane_id: v for v in intersection.lanes}
        table = pq.read_table(dataset / "frames" / f"{iid}.parquet")
        trajs = trajectories(table)
        assert len(trajs) == manifest.intersections[iid]["trajectories"] >= 4
        # every virtual lane of the junction was driven
        assert {t.lane_label_id for t in trajs} == set(lanes)
        cols = table.sort_by([("trajectory_id", "ascending"), ("frame", "ascending")]).to_pydict()
        for t in trajs:
            lane = lanes[t.lane_label_id]
            assert t.goal_id == lane.goal_id
            rows = [k for k, x in enumerate(cols["trajectory_id"]) if x == t.trajectory_id]
            seen = list(dict.fromkeys(cols["source_lane_id"][k] for k in rows))
            # it was on the lane's from-lane, then only on the lane's own connector, then its to-lane
            i, j = seen.index(lane.from_lane_id), seen.index(lane.to_lane_id)
            assert i < j and all(x in lane.via_ids for x in seen[i + 1:j])
            true_xy = np.array([[cols["x_true_m"][k], cols["y_true_m"][k]] for k in rows])
            goal = intersection.goals[intersection.goal_index(t.goal_id)]
            crossings = np.flatnonzero(goal_crossings(true_xy, goal))
            assert len(crossings) == 1 and crossings[0] == len(rows) - 2  # ends just past its goal line
            # the window starts >= 5 s and >= 60 m before entry where the road allows, but <= 20 s
            assert 5.0 - 1e-3 <= t.time_to_entry_s[0] <= 20.0 + 0.04 or t.dist_to_entry_m[0] < 60.0
            assert t.dist_to_entry_m[0] >= 60.0 - 1e-3 or t.time_to_entry_s[0] >= 20.0 - 0.04 \
                or t.time_to_entry_s[0] < 5.0
            assert np.all(np.diff(t.time_to_entry_s) < 0) and t.time_to_entry_s[-1] < 0
            # noise on: the recorded state differs from the truth, by about the configured amount
            err = np.hypot(t.xy_m[:, 0] - true_xy[:, 0], t.xy_m[:, 1] - true_xy[:, 1])
            assert 0.05 < float(np.median(err)) < 0.5


@pytest.mark.slow
def test_validate_and_stats_pass_on_a_fresh_run(dataset, capsys):
    assert main(["validate", str(dataset)]) == 0
    assert "OK" in capsys.readouterr().out
    assert main(["stats", str(dataset)]) == 0
    out = capsys.readouterr().out
    assert "straight" in out and "train" in out and "test" in out


@pytest.mark.slow
def test_same_seed_same_files_whatever_the_worker_count(library, dataset, tmp_path):
    out = tmp_path / "two_workers"
    assert main(["run", "--networks", str(library), "--out", str(out), *TINY, "--noise.enabled", "--workers", "2"]) == 0
    assert _files(out) == _files(dataset)


def _listed(data: Path, iid: str) -> bool:
    try:
        return iid in json.loads((data / "manifest.json").read_text())["intersections"]
    except (FileNotFoundError, json.JSONDecodeError):
        return False


@pytest.mark.slow
def test_a_killed_run_resumes_to_the_same_files(library, dataset, tmp_path):
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "simgen.cli", "run", "--networks", str(library), "--out", str(out), *TINY,
           "--noise.enabled"]
    proc = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env={**os.environ, "PYTHONPATH": str(REPO)})
    first = out / "frames" / "a_tee.parquet"
    deadline = time.monotonic() + 60
    while not _listed(out, "a_tee") and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert first.exists() and not (out / "frames" / "b_skew.parquet").exists(), "the kill came too late"
    assert not any(p.suffix == ".parquet" and p.name.startswith(".") for p in out.rglob("*"))
    kept = first.stat().st_mtime_ns
    assert main(["run", "--networks", str(library), "--out", str(out), *TINY, "--noise.enabled"]) == 0
    assert first.stat().st_mtime_ns == kept  # only what was missing was made
    assert _files(out) == _files(dataset)


@pytest.mark.slow
def test_validate_names_a_corrupted_shard(dataset, tmp_path, capsys):
    def copy(name: str) -> Path:
        dst = tmp_path / name
        shutil.copytree(dataset, dst)
        return dst

    garbled = copy("garbled")
    shard = garbled / "frames" / "b_skew.parquet"
    shard.write_bytes(shard.read_bytes()[: shard.stat().st_size // 2])
    assert main(["validate", str(garbled)]) == 1
    assert "b_skew.parquet" in capsys.readouterr().err

    jumped = copy("jumped")
    shard = jumped / "frames" / "a_tee.parquet"
    table = pq.read_table(shard)
    x = table.column("x_true_m").to_numpy().copy()
    x[len(x) // 2] += 8.0  # a teleport in the middle of some trajectory
    pq.write_table(table.set_column(table.schema.get_field_index("x_true_m"), "x_true_m", pa.array(x)), shard)
    assert main(["validate", str(jumped)]) == 1
    err = capsys.readouterr().err
    assert "a_tee.parquet" in err and "jumps" in err

    relabelled = copy("relabelled")
    shard = relabelled / "frames" / "a_tee.parquet"
    table = pq.read_table(shard)
    goals = table.column("goal_id").to_pylist()
    other = sorted(set(goals))
    swapped = [other[(other.index(g) + 1) % len(other)] for g in goals]
    pq.write_table(table.set_column(table.schema.get_field_index("goal_id"), "goal_id",
                                    pa.array(swapped, pa.string())), shard)
    assert main(["validate", str(relabelled)]) == 1
    assert "leads to" in capsys.readouterr().err

    # a vehicle standing 0.16 s inside the junction, in a run that allowed 0.1 s
    stalled = copy("stalled")
    manifest = json.loads((stalled / "manifest.json").read_text())
    manifest["config"]["run"]["max_junction_standing_s"] = 0.1
    (stalled / "manifest.json").write_text(json.dumps(manifest))
    assert main(["validate", str(stalled)]) == 0
    capsys.readouterr()
    shard = stalled / "frames" / "a_tee.parquet"
    table = pq.read_table(shard)
    speed = table.column("speed_mps").to_numpy().copy()
    k = int(np.flatnonzero(table.column("dist_to_entry_m").to_numpy() <= 0)[0])
    speed[k:k + 5] = 0.0
    pq.write_table(table.set_column(table.schema.get_field_index("speed_mps"), "speed_mps",
                                    pa.array(speed, pa.float32())), shard)
    assert main(["validate", str(stalled)]) == 1
    assert "stands 0.2 s inside the junction" in capsys.readouterr().err


@pytest.mark.slow
def test_a_failing_intersection_is_reported_and_the_others_complete(library, tmp_path, capsys):
    root = tmp_path / "nets"
    shutil.copytree(library, root)
    (root / "catalogue.json").write_text(json.dumps([
        {"id": "a_tee", "net": "tee/tee.net.xml", "junction": "C", "split": "train"},
        {"id": "z_bad", "net": "tee/tee.net.xml", "junction": "NOPE", "split": "test"},
    ]))
    out = tmp_path / "data"
    assert main(["run", "--networks", str(root), "--out", str(out), *TINY]) == 1
    captured = capsys.readouterr()
    assert "z_bad" in captured.err and "NOPE" in captured.err
    assert "1 failed" in captured.out
    assert set(read_manifest(out).intersections) == {"a_tee"}


def _one_line_exit_2(argv, capsys, expect: str) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("simgen: error:") and expect in err[0], err


def test_bad_inputs_give_one_line_and_exit_2(tmp_path, capsys):
    _one_line_exit_2(["run", "--networks", str(tmp_path / "missing"), "--out", str(tmp_path / "o")], capsys,
                     "no such network folder")
    road = tmp_path / "road"
    _net(road, "road", [("E", 100, 0), ("W", -100, 0)], "priority")  # a bend in a road: no choice
    _one_line_exit_2(["run", "--networks", str(road), "--out", str(tmp_path / "o")], capsys, "no intersection")
    _one_line_exit_2(["run", "--networks", str(road), "--out", str(tmp_path / "o"), "--preset", "huge"], capsys,
                     "unknown preset")
    _one_line_exit_2(["validate", str(tmp_path / "nothing")], capsys, "manifest")
    assert not (tmp_path / "o").exists()
