"""Nothing lost: every command that replaces output replaces only its own, a failed write keeps the old
output, Ctrl-C keeps what finished, and a resume compares the library's content, not its path."""

from __future__ import annotations

import errno
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import three_junction_library
from intent.cli import main as intent_main
from intent.export import write_predictions
from intent.importers import writer
from intent.importers.cli import main as import_main
from intent.importers.interaction import import_interaction
from intent_fixtures import write_fixture_dataset
from lanelet2_fixtures import write_scenario
from netgen import library as netgen_library
from netgen.errors import InputError
from netgen.io import replaced_folder
from netgen.library import LibraryConfig, build_library
from simgen.cli import main as simgen_main
from simgen.dataset import read_manifest

REPO = Path(__file__).resolve().parents[1]
TINY = ["--preset", "small", "--trajectories-train", "4", "--trajectories-test", "4", "--min-per-intersection", "4",
        "--sim-time-cap-s", "240"]


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _one_line(capsys, prefix: str) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(prefix), err
    return err[0]


# --- the shared mechanism (netgen.io.replaced_folder) -----------------------------------------------------------


def _old_output(tmp_path: Path) -> Path:
    out = tmp_path / "out"
    (out / "frames").mkdir(parents=True)
    (out / "frames" / "a.parquet").write_bytes(b"old shard")
    (out / "notes.txt").write_text("not part of the output")
    return out


def test_an_interrupted_or_failed_swap_leaves_the_old_output(tmp_path, monkeypatch):
    out = _old_output(tmp_path)
    before = _files(out)
    with pytest.raises(KeyboardInterrupt), replaced_folder(out, ("frames",)) as stage:
        (stage / "frames").mkdir()
        raise KeyboardInterrupt
    assert _files(out) == before and [p.name for p in tmp_path.iterdir()] == ["out"]

    real_replace = os.replace

    def fail_into_place(src, dst):  # the last rename, the new output onto the old one's name, fails
        if Path(dst) == out and ".new-" in str(src):
            raise OSError(errno.EIO, os.strerror(errno.EIO))
        real_replace(src, dst)

    monkeypatch.setattr(os, "replace", fail_into_place)
    with pytest.raises(OSError), replaced_folder(out, ("frames",)) as stage:
        (stage / "frames").mkdir()
    assert _files(out) == before and [p.name for p in tmp_path.iterdir()] == ["out"]
    monkeypatch.undo()
    with replaced_folder(out, ("frames",)) as stage:
        (stage / "frames").mkdir()
        (stage / "frames" / "b.parquet").write_bytes(b"new shard")
    assert _files(out) == {"frames/b.parquet": b"new shard", "notes.txt": b"not part of the output"}
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


# A run of replaced_folder that blocks inside the block, so that it can be killed there (or kept alive).
_BLOCKED_RUN = """
import sys
from netgen.io import replaced_folder
with replaced_folder(sys.argv[1], ("frames",)) as stage:
    (stage / "frames").mkdir()
    (stage / "frames" / "half.parquet").write_bytes(b"half a new shard")
    print("ready", flush=True)
    sys.stdin.read()
"""
# Leftovers of a run killed within the swap (a staging and a trash folder), or after it (a trash folder).
_LEFTOVERS = """
import sys, tempfile
from pathlib import Path
from netgen.io import _stage_prefix
target = Path(sys.argv[1])
for role in sys.argv[2:]:
    folder = Path(tempfile.mkdtemp(prefix=_stage_prefix(target, role), dir=target.parent))
    (folder / "notes.txt").write_text("carried over, or the old output")
"""


def _blocked_run(out: Path) -> subprocess.Popen:
    proc = subprocess.Popen([sys.executable, "-c", _BLOCKED_RUN, str(out)], cwd=REPO, stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True, env={**os.environ, "PYTHONPATH": str(REPO)})
    assert proc.stdout.readline().strip() == "ready"
    return proc


def _leftovers(out: Path, *roles: str) -> set[str]:
    before = {p.name for p in out.parent.iterdir()}
    subprocess.run([sys.executable, "-c", _LEFTOVERS, str(out), *roles], cwd=REPO, check=True,
                   env={**os.environ, "PYTHONPATH": str(REPO)})  # the process is gone once it returns
    return {p.name for p in out.parent.iterdir()} - before


def test_the_next_run_removes_what_a_killed_run_left_and_nothing_else(tmp_path):
    out = _old_output(tmp_path)
    killed = _blocked_run(out)
    killed.kill()
    killed.wait()
    (killed_stage,) = {p.name for p in tmp_path.iterdir()} - {"out"}
    assert killed_stage.startswith(".out.new-")
    after_swap = _leftovers(out, "old")  # killed after the swap, before the old output was deleted
    mid_swap = _leftovers(out, "new", "old")  # killed within the swap: the staging folder may hold the user's
    # a name from before the pid was in it, another target's, another host's
    others = {".out.new-abc123", ".other.new-host-1-abc", ".out.new-elsewhere-1-abc"}
    for name in others:
        (tmp_path / name).mkdir()
    live = _blocked_run(out)  # the next run: it removes the killed runs' leftovers it can tell apart
    try:
        (live_stage,) = {p.name for p in tmp_path.iterdir()} - {"out", killed_stage, *after_swap, *mid_swap, *others}
        assert {p.name for p in tmp_path.iterdir()} == {"out", live_stage, *mid_swap, *others}
        with replaced_folder(out, ("frames",)) as stage:  # a run beside it keeps the live run's staging folder
            (stage / "frames").mkdir()
            (stage / "frames" / "b.parquet").write_bytes(b"new shard")
        assert _files(out) == {"frames/b.parquet": b"new shard", "notes.txt": b"not part of the output"}
        assert {p.name for p in tmp_path.iterdir()} == {"out", live_stage, *mid_swap, *others}
    finally:
        live.kill()
        live.wait()


# --- intent import --overwrite ---------------------------------------------------------------------------------


def test_overwrite_refuses_a_folder_that_holds_no_dataset(tmp_path, capsys):
    """--out pointing at the INTERACTION source folder: refused, its .osm maps survive."""
    maps, tracks, _ = write_scenario(tmp_path / "interaction")
    before = _files(tmp_path / "interaction")
    assert import_main(["import", "interaction", "--maps", str(maps), "--tracks", str(tracks),
                        "--out", str(tmp_path / "interaction"), "--overwrite", "--no-progress"]) == 2
    assert "holds no dataset" in _one_line(capsys, "intent: error:")
    assert _files(tmp_path / "interaction") == before


def test_a_failed_overwrite_keeps_the_old_dataset(tmp_path, monkeypatch):
    maps, tracks, _ = write_scenario(tmp_path / "src", name="DR_TEST_Intersection_FX")
    write_scenario(tmp_path / "src", name="DR_TEST_Intersection_FY")
    out = tmp_path / "data"
    first = import_interaction(maps, tracks, out)
    assert len(first.intersections) == 2
    (out / "notes.txt").write_text("mine")
    before = _files(out)

    real_write_shard, calls = writer.write_shard, []

    def disk_full_after_one_shard(*args, **kwargs):
        calls.append(1)
        if len(calls) > 1:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        real_write_shard(*args, **kwargs)

    monkeypatch.setattr(writer, "write_shard", disk_full_after_one_shard)
    with pytest.raises(OSError, match="No space left"):
        import_interaction(maps, tracks, out, overwrite=True)
    assert len(calls) == 2
    assert _files(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["data", "src"]  # no staging folder left

    monkeypatch.setattr(writer, "write_shard", real_write_shard)
    (out / "frames" / "stale.parquet").write_bytes(b"from an older import")
    import_interaction(maps, tracks, out, overwrite=True)
    assert not (out / "frames" / "stale.parquet").exists()  # the dataset is replaced as a whole
    assert (out / "notes.txt").read_text() == "mine"  # what is not part of it is carried over
    assert read_manifest(out).intersections == first.intersections


# --- simgen run --------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def library(tmp_path_factory) -> Path:
    """Three tiny junctions: with two workers, one is still waiting when the first finishes."""
    root = tmp_path_factory.mktemp("nets") / "library"
    return three_junction_library(root)


@pytest.fixture(scope="module")
def reference(library, tmp_path_factory) -> Path:
    """The library's dataset from one uninterrupted run."""
    out = tmp_path_factory.mktemp("reference") / "data"
    assert simgen_main(["run", "--networks", str(library), "--out", str(out), *TINY]) == 0
    return out


@pytest.mark.slow
def test_simgen_run_refuses_a_folder_that_holds_no_dataset(library, tmp_path, capsys):
    out = tmp_path / "mine"
    (out / "frames").mkdir(parents=True)
    (out / "frames" / ".draft.tmp").write_text("not a shard of ours")
    (out / "notes.txt").write_text("mine")
    before = _files(out)
    assert simgen_main(["run", "--networks", str(library), "--out", str(out), *TINY]) == 2
    assert "holds no dataset" in _one_line(capsys, "simgen: error:")
    assert _files(out) == before


def _shards(data: Path) -> set[str]:
    return {p.stem for p in (data / "frames").glob("*.parquet") if not p.name.startswith(".")}


@pytest.mark.slow
@pytest.mark.parametrize("to_group", [False, True], ids=["kill -INT parent", "Ctrl-C to the process group"])
def test_sigint_with_two_workers_lists_every_finished_shard(library, reference, tmp_path, to_group):
    out = tmp_path / "interrupted"
    cmd = [sys.executable, "-m", "simgen.cli", "run", "--networks", str(library), "--out", str(out), *TINY,
           "--workers", "2"]
    proc = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONPATH": str(REPO)}, start_new_session=to_group)
    deadline = time.monotonic() + 120
    while not _shards(out) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    if to_group:
        os.killpg(proc.pid, signal.SIGINT)
    else:
        proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err  # interrupted, not finished before the signal
    listed = set(read_manifest(out).intersections)
    assert _shards(out) and _shards(out) == listed, err
    kept = {i: (out / "frames" / f"{i}.parquet").stat().st_mtime_ns for i in listed}
    assert simgen_main(["run", "--networks", str(library), "--out", str(out), *TINY]) == 0
    assert {i: (out / "frames" / f"{i}.parquet").stat().st_mtime_ns for i in listed} == kept  # not redone
    assert _files(out) == _files(reference)


@pytest.mark.slow
def test_resume_compares_the_library_content_not_its_path(library, reference, tmp_path, monkeypatch, capsys):
    data = tmp_path / "data"
    shutil.copytree(reference, data)
    monkeypatch.chdir(library.parent)
    assert simgen_main(["run", "--networks", library.name, "--out", str(data), *TINY]) == 0  # a relative path
    assert "(3 already there)" in capsys.readouterr().out
    assert _files(data) == _files(reference)

    copy = tmp_path / "copy"
    shutil.copytree(library, copy)
    assert simgen_main(["run", "--networks", str(copy), "--out", str(data), *TINY]) == 0  # same content elsewhere
    # then an entry added behind that same path
    catalogue = json.loads((copy / "catalogue.json").read_text())
    catalogue.append({"id": "d_tee", "net": "tee/tee.net.xml", "junction": "C", "split": "test"})
    (copy / "catalogue.json").write_text(json.dumps(catalogue))
    assert simgen_main(["run", "--networks", str(copy), "--out", str(data), *TINY]) == 2
    assert "differs in catalogue.json content" in _one_line(capsys, "simgen: error:")

    shutil.copy(library / "catalogue.json", copy / "catalogue.json")
    net = copy / "skew" / "skew.net.xml"
    net.write_text(net.read_text() + "<!-- edited -->\n")
    assert simgen_main(["run", "--networks", str(copy), "--out", str(data), *TINY]) == 2
    assert "network files skew/skew.net.xml" in _one_line(capsys, "simgen: error:")
    assert _files(data) == _files(reference)


@pytest.mark.slow
def test_a_manifest_from_before_the_hashes_resumes_from_the_same_folder_only(library, reference, tmp_path,
                                                                            monkeypatch, capsys):
    """The documented rule: a path-only manifest resumes when its path names the same folder, and gains the hashes."""
    data = tmp_path / "old"
    shutil.copytree(reference, data)
    manifest = json.loads((data / "manifest.json").read_text())
    del manifest["config"]["library"]
    (data / "manifest.json").write_text(json.dumps(manifest))
    copy = tmp_path / "copy"
    shutil.copytree(library, copy)
    assert simgen_main(["run", "--networks", str(copy), "--out", str(data), *TINY]) == 2
    assert "older simgen" in _one_line(capsys, "simgen: error:")
    monkeypatch.chdir(library.parent)
    assert simgen_main(["run", "--networks", library.name, "--out", str(data), *TINY]) == 0
    assert read_manifest(data).config == read_manifest(reference).config


# --- netgen library ----------------------------------------------------------------------------------------------


ONE_SYNTH = dict(seed=3, synthetic_count=1, real_count=0, train=1, val=0, test=0)


def test_library_refuses_a_folder_that_is_not_a_library(library, tmp_path, capsys):
    from netgen.cli import main as netgen_main

    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("mine")
    hand_made = tmp_path / "hand_made"
    shutil.copytree(library, hand_made)
    for folder in (mine, hand_made):  # a hand-made catalogue is not one `netgen library` may replace
        before = _files(folder)
        assert netgen_main(["library", "--out", str(folder), "--synthetic-count", "1", "--real-count", "0",
                            "--train", "1", "--val", "0", "--test", "0", "--no-progress"]) == 2
        assert "holds no network library" in _one_line(capsys, "netgen: error:")
        assert _files(folder) == before


def test_library_rebuild_keeps_the_old_one_on_failure_and_its_readme(tmp_path, monkeypatch):
    out = tmp_path / "lib"
    build_library(LibraryConfig(out=out, **ONE_SYNTH), progress=False)
    (out / "README.md").write_text("about this library")
    before = _files(out)

    def disk_full(*args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(netgen_library, "_entries_real", disk_full)
    with pytest.raises(OSError):
        build_library(LibraryConfig(out=out, **{**ONE_SYNTH, "seed": 4}), progress=False)
    assert _files(out) == before
    monkeypatch.undo()
    build_library(LibraryConfig(out=out, **{**ONE_SYNTH, "seed": 4}), progress=False)
    assert (out / "README.md").read_text() == "about this library"
    assert json.loads((out / "catalogue.json").read_text())["config"]["seed"] == 4
    assert [p.name for p in tmp_path.iterdir()] == ["lib"]


# --- intent train and intent eval --predictions -----------------------------------------------------------------


FAST = ["--model", "knn", "--epochs", "1", "--window-steps", "8", "--val-max-trajectories", "12", "--threads", "1",
        "--no-progress"]


def test_train_refuses_a_folder_that_is_not_a_run(tmp_path, capsys):
    data = write_fixture_dataset(tmp_path / "data", n_per_lane=2)
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "metrics.jsonl").write_text("my own log\n")
    assert intent_main(["train", "--data", str(data), "--out", str(mine), *FAST]) == 2
    assert "holds no training run" in _one_line(capsys, "intent: error:")
    assert _files(mine) == {"metrics.jsonl": b"my own log\n"}
    # a run stopped before its first checkpoint (its config.json only) starts over where it was
    run = tmp_path / "run"
    run.mkdir()
    (run / "config.json").write_text(json.dumps({"model": {}, "train": {}, "features": {}}))
    assert intent_main(["train", "--data", str(data), "--out", str(run), *FAST]) == 0
    assert (run / "last.pt").is_file() and json.loads((run / "config.json").read_text())["model"]["name"] == "knn"


def test_predictions_replace_only_a_predictions_file(tmp_path):
    data = write_fixture_dataset(tmp_path / "data", n_per_lane=1)
    ours = tmp_path / "preds.parquet"
    assert write_predictions(ours, data, [], {"split": "unseen"}) == 0
    assert write_predictions(ours, data, [], {"split": "val"}) == 0  # ours: replaced
    shard = next((data / "frames").glob("*.parquet")).read_bytes()  # Parquet, but not predictions
    for name, content in (("notes.parquet", b"my notes"), ("table.csv", b"a,b\n1,2\n"), ("shard.parquet", shard)):
        foreign = tmp_path / name
        foreign.write_bytes(content)
        with pytest.raises(InputError, match="not a predictions file"):
            write_predictions(foreign, data, [], {})
        assert foreign.read_bytes() == content
