"""The processes of a long command: one writer per output at a time, Ctrl-C with one worker finishes the
intersection in progress, and the workers of a `simgen run` killed with SIGKILL die with it.

Each test runs the real `simgen` on the tiny library of tests/conftest.py, in its own session, and ends
only the processes it started (by pid).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import pytest

from conftest import three_junction_library
from netgen.errors import InputError
from netgen.io import writer_lock
from simgen import cli as simgen_cli
from simgen.dataset import read_manifest
from simgen.run import LOCK_NAME

SIMGEN = Path(sys.executable).with_name("simgen")
# Some 2 s an intersection with one worker (80 trajectories, 3 of them in the library): long enough to act
# on a run in progress, short enough for a test that waits for one.
SLOW = ["--preset", "small", "--sim-time-cap-s", "900", "--stall-s", "900"]


@pytest.fixture(scope="module")
def library(tmp_path_factory) -> Path:
    return three_junction_library(tmp_path_factory.mktemp("nets") / "library")


def _start(library: Path, out: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([str(SIMGEN), "run", "--networks", str(library), "--out", str(out), *SLOW, *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)


def _wait_for(condition: Callable[[], bool], timeout_s: float, what: str) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, f"no {what} within {timeout_s} s"
        time.sleep(0.01)


def _kill(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.kill()
    proc.communicate(timeout=30)


def _children(pid: int) -> list[int]:
    """The pids whose parent is `pid`, from /proc."""
    out = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = Path(f"/proc/{entry}/stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(entry))
    return out


def _cmdline(pid: int) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


# --- one writer at a time ------------------------------------------------------------------------------------


def test_a_second_simgen_run_into_a_folder_being_written_is_one_line_and_exit_2(library, tmp_path, capsys):
    out = tmp_path / "data"
    first = _start(library, out, "--min-per-intersection", "400")
    try:
        _wait_for(lambda: (out / "manifest.json").is_file(), 60, "manifest of the first run")
        assert simgen_cli.main(["run", "--networks", str(library), "--out", str(out), *SLOW,
                                "--min-per-intersection", "8"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and f"{out}: another simgen run is writing there now (process {first.pid})" in err[0]
        assert read_manifest(out).config["run"]["min_per_intersection"] == 400  # the first run's, untouched
    finally:
        _kill(first)


def test_the_lock_left_by_a_killed_run_stops_neither_a_rerun_nor_validate(library, tmp_path):
    out = tmp_path / "data"
    out.mkdir()
    (out / LOCK_NAME).write_text("999999\n")  # a run killed before its first manifest leaves only this
    assert simgen_cli.main(["run", "--networks", str(library), "--out", str(out), "--preset", "small",
                            "--max-intersections", "1"]) == 0
    assert not (out / LOCK_NAME).exists()
    (out / LOCK_NAME).write_text("999999\n")  # ... and one killed later, beside its shards
    assert simgen_cli.main(["validate", str(out)]) == 0


def test_writer_lock_is_held_once_and_released(tmp_path):
    lock = tmp_path / ".lock"
    with writer_lock(lock, "test writer"):
        assert lock.read_text() == f"{os.getpid()}\n"
        probe = subprocess.run([sys.executable, "-c", "import sys; from netgen.io import writer_lock\n"
                                f"with writer_lock({str(lock)!r}, 'test writer'): pass"],
                               capture_output=True, text=True)
        assert probe.returncode != 0 and "another test writer is writing there now" in probe.stderr
    assert not lock.exists()
    with writer_lock(lock, "test writer"):  # free again
        pass


def test_a_second_intent_train_into_a_run_folder_being_written_is_refused(tmp_path, capsys):
    from intent import cli as intent_cli
    from intent.train import LOCK_NAME as RUN_LOCK

    run = tmp_path / "run"
    run.mkdir()
    with writer_lock(run / RUN_LOCK, "intent train"):  # refused before the data is looked at
        assert intent_cli.main(["train", "--data", str(tmp_path / "none"), "--out", str(run), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"{run}: another intent train is writing there now" in err[0], err
    assert list(run.iterdir()) == []


def test_netgen_multinode_refuses_while_another_build_of_the_library_runs(tmp_path):
    from netgen.multinode_library import MultinodeLibraryConfig, build_multinode_library

    out = tmp_path / "multinode"
    with writer_lock(tmp_path / ".multinode.lock", "netgen multinode", out):
        with pytest.raises(InputError, match=f"^{out}: another netgen multinode is writing"):
            build_multinode_library(MultinodeLibraryConfig(out=out, roundabouts=1, splits=0, train=1, val=0, test=0),
                                    progress=False)
    assert not out.exists()


# --- Ctrl-C and SIGKILL ------------------------------------------------------------------------------------


def test_ctrl_c_with_one_worker_finishes_the_intersection_in_progress(library, tmp_path):
    out = tmp_path / "data"
    run = _start(library, out, "--workers", "1", "--min-per-intersection", "40")
    try:
        _wait_for(lambda: (out / "manifest.json").is_file(), 60, "manifest")
        time.sleep(0.3)  # into the first intersection's simulation (some 1 s)
        assert not read_manifest(out).intersections
        run.send_signal(signal.SIGINT)
        _, err = run.communicate(timeout=60)
    finally:
        _kill(run)
    assert run.returncode == 130, err
    assert list(read_manifest(out).intersections) == ["a_tee"], err  # finished and recorded, and nothing after it
    assert [p.name for p in (out / "frames").iterdir()] == ["a_tee.parquet"]
    assert "finishing the intersection in progress" in err


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG and /proc are Linux's")
def test_the_workers_of_a_killed_run_die_with_it_and_write_nothing(library, tmp_path):
    out = tmp_path / "data"
    run = _start(library, out, "--workers", "2", "--min-per-intersection", "400")  # some 10 s an intersection
    workers: list[int] = []
    try:
        def two_workers() -> bool:
            workers[:] = [p for p in _children(run.pid) if b"spawn_main" in _cmdline(p)]
            return len(workers) == 2

        _wait_for(two_workers, 60, "two workers")
        time.sleep(1.5)  # both inside their first simulation
        run.kill()
        run.wait(timeout=30)  # not communicate(): a surviving worker would hold its pipes open
        _wait_for(lambda: not any(map(_alive, workers)), 5, "end of the workers")
        assert not list((out / "frames").glob("*.parquet"))
    finally:
        for pid in workers:  # the old behaviour: they would simulate on
            if _alive(pid):
                os.kill(pid, signal.SIGKILL)
        _kill(run)


# --- Ray's token ---------------------------------------------------------------------------------------------


def test_the_token_ray_creates_for_a_local_cluster_is_told_in_one_line(tmp_path, capsys):
    """What `ray.init` of a local cluster does first (Ray 2.61: create ~/.ray/auth_token where none is), run
    inside the wrapper `connected` puts around it; in a fresh process, since Ray caches the token it loads."""
    pytest.importorskip("ray")
    from simgen.ray_backend import _telling_if_created

    env = {k: v for k, v in os.environ.items() if not k.startswith("RAY_AUTH_TOKEN")}
    env.update(HOME=str(tmp_path), RAY_AUTH_MODE="token")
    code = ("from ray._private.authentication.authentication_token_setup import ensure_token_if_auth_enabled\n"
            "from simgen.ray_backend import _telling_if_created, token_file\n"
            "with _telling_if_created(token_file()):\n"
            "    ensure_token_if_auth_enabled(None, create_token_if_missing=True)\n")
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    token = tmp_path / ".ray" / "auth_token"
    assert token.is_file()
    assert [line for line in proc.stderr.splitlines() if line.startswith("simgen run:")] == [
        f"simgen run: Ray created an authentication token for its local cluster in {token}; it stays there for "
        "later Ray clusters"]
    with _telling_if_created(token):  # there already: nothing to tell
        pass
    assert capsys.readouterr().err == ""


def test_netgen_library_harvest_and_large_refuse_while_another_writes_the_same_output(tmp_path):
    from netgen.harvest import harvest
    from netgen.library import LibraryConfig, build_library
    from netgen.library_large import LargeLibraryConfig, build_large_library

    for name, what, build in (
            ("lib", "netgen library", lambda out: build_library(
                LibraryConfig(out=out, synthetic_count=1, real_count=0, train=1, val=0, test=0), progress=False)),
            ("large", "netgen library --preset large", lambda out: build_large_library(
                LargeLibraryConfig(out=out, total=1, val_share=0, test_share=0, exclude_library=()), progress=False)),
            ("city", "netgen harvest", lambda out: harvest(tmp_path / "city.net.xml", out))):
        out = tmp_path / name
        with writer_lock(tmp_path / f".{name}.lock", what, out):
            with pytest.raises(InputError, match=f"^{out}: another {what} is writing there now"):
                build(out)
        assert not out.exists()
