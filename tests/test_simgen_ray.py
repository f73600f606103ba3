"""`simgen run --backend ray` on a real Ray cluster of this machine (`ray start --head`, 2 CPUs): the
same bytes as local workers, a worker killed mid-task rerun, one that dies on every try one line and
exit code 2 with nothing half-written, a rerun that continues, and an address that does not answer.

The cluster's workers share this machine's disk, but nothing relies on it: a task gets its network
file through Ray's object store and sends its shard back the same way (see simgen/ray_backend.py).
"""

from __future__ import annotations

import os
import secrets
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import pytest

import ray  # noqa: F401  (the [ray] extra; `dev` holds it, so CI runs these tests)

from conftest import three_junction_library
from simgen import ray_backend
from simgen.cli import main
from simgen.dataset import read_manifest

REPO = Path(__file__).resolve().parents[1]
SMALL = ["--preset", "small"]
TASK_TITLE = b"ray::" + ray_backend.simulate_shipped.__name__.encode()  # a Ray worker's title while it runs one


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _one_line(capsys, expect: str) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("simgen: error:") and expect in err[0], err
    return err[0]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def library(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("nets") / "library"
    return three_junction_library(root)


@pytest.fixture(scope="module")
def reference(library, tmp_path_factory) -> Path:
    """The small preset with two local worker processes."""
    out = tmp_path_factory.mktemp("local") / "data"
    assert main(["run", "--networks", str(library), "--out", str(out), *SMALL, "--workers", "2"]) == 0
    return out


@dataclass(frozen=True)
class Cluster:
    address: str
    session: int  # the session of `ray start`, and of every process of the cluster (a worker has its own group)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory) -> Iterator[Cluster]:
    """A Ray head of 2 CPUs, as the README starts one; stopped (its process group only) at the end.

    Ray 2.61 and later refuse to start a cluster without an authentication token: the head and this
    process (the client) get one through the environment, not the user's ~/.ray."""
    log = tmp_path_factory.mktemp("ray") / "head.log"
    port = _free_port()
    auth = {"RAY_AUTH_MODE": "token", "RAY_AUTH_TOKEN": secrets.token_hex(32)}
    env = pytest.MonkeyPatch()
    for name, value in auth.items():
        env.setenv(name, value)
    with log.open("w") as sink:
        proc = subprocess.Popen([str(Path(sys.executable).with_name("ray")), "start", "--head", f"--port={port}",
                                 "--num-cpus=2", "--include-dashboard=false", "--disable-usage-stats", "--block"],
                                stdout=sink, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.monotonic() + 90
        while "Ray runtime started" not in log.read_text():
            assert proc.poll() is None and time.monotonic() < deadline, log.read_text()
            time.sleep(0.1)
        yield Cluster(f"127.0.0.1:{port}", proc.pid)  # its own session: sid = pid
    finally:
        proc.terminate()  # `ray start --block` stops what it started
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            pass
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # whatever of its own group is left
        except ProcessLookupError:
            pass
        env.undo()


@contextmanager
def killing_tasks(session: int, times: int) -> Iterator[list[int]]:
    """SIGKILL, as an OOM killer or a crash would, the first `times` workers of the cluster seen running
    a task (just started: mid-task); yields the list of the pids killed."""
    killed: list[int] = []
    stop = threading.Event()

    def hunt() -> None:
        while not stop.is_set() and len(killed) < times:
            for pid in (int(p) for p in os.listdir("/proc") if p.isdigit()):
                try:
                    title = Path(f"/proc/{pid}/cmdline").read_bytes()
                    if os.getsid(pid) != session or not title.startswith(TASK_TITLE):
                        continue
                    os.kill(pid, signal.SIGKILL)
                except (OSError, ProcessLookupError):
                    continue
                killed.append(pid)
                break
            time.sleep(0.01)

    hunter = threading.Thread(target=hunt, daemon=True)
    hunter.start()
    try:
        yield killed
    finally:
        stop.set()
        hunter.join(timeout=5)


def _ray(library: Path, out: Path, cluster: Cluster) -> list[str]:
    return ["run", "--networks", str(library), "--out", str(out), *SMALL, "--backend", "ray",
            "--ray-address", cluster.address]


@pytest.mark.slow
def test_ray_writes_the_bytes_of_local_workers(library, reference, cluster, tmp_path):
    out = tmp_path / "ray"
    assert main(_ray(library, out, cluster)) == 0
    files = _files(out)
    assert {"manifest.json", "frames/a_tee.parquet", "maps/a_tee.json", "frames/c_wye.parquet"} <= set(files)
    assert files == _files(reference)


@pytest.mark.slow
def test_a_dead_worker_is_rerun_and_one_dead_on_every_try_is_one_line(library, reference, cluster, tmp_path,
                                                                    monkeypatch, capsys):
    out = tmp_path / "killed"
    monkeypatch.setattr(ray_backend, "MAX_RETRIES", 0)  # one try: the killed task is lost
    with killing_tasks(cluster.session, times=1) as killed:
        assert main(_ray(library, out, cluster)) == 2
    assert len(killed) == 1
    captured = capsys.readouterr()
    assert captured.out == ""  # nor Ray's own notices of the dead worker
    err = captured.err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("simgen: error:") and "died on every try (1;" in err[0], err
    assert "rerun the command to continue" in err[0]
    line = err[0]
    listed = set(read_manifest(out).intersections)
    shards = {p.stem for p in (out / "frames").iterdir()}
    assert len(listed) == 2 and shards == listed == {p.stem for p in (out / "maps").iterdir()}, line
    assert not [p for p in out.rglob(".*")]  # no temporary of a write left
    kept = {i: (out / "frames" / f"{i}.parquet").stat().st_mtime_ns for i in listed}

    monkeypatch.undo()  # Ray's retries again: this time the killed task is rerun
    with killing_tasks(cluster.session, times=1) as killed:
        assert main(_ray(library, out, cluster)) == 0
    assert len(killed) == 1
    assert "(2 already there), 0 failed" in capsys.readouterr().out
    assert {i: (out / "frames" / f"{i}.parquet").stat().st_mtime_ns for i in listed} == kept  # not redone
    assert _files(out) == _files(reference)


def _shards(data: Path) -> set[str]:
    return {p.stem for p in (data / "frames").glob("*.parquet") if not p.name.startswith(".")}


@pytest.mark.slow
def test_without_an_address_a_local_cluster_runs_it_and_ctrl_c_keeps_what_finished(library, reference, cluster,
                                                                                  tmp_path):
    out = tmp_path / "interrupted"
    cmd = [sys.executable, "-m", "simgen.cli", "run", "--networks", str(library), "--out", str(out), *SMALL,
           "--backend", "ray", "--workers", "2"]
    proc = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONPATH": str(REPO)}, start_new_session=True)
    deadline = time.monotonic() + 120
    while not _shards(out) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    os.killpg(proc.pid, signal.SIGINT)  # a terminal's Ctrl-C: the local cluster it started gets it too
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err  # interrupted, not finished before the signal
    assert "finishing the" in err
    listed = set(read_manifest(out).intersections)
    assert _shards(out) and _shards(out) == listed, err
    assert main(_ray(library, out, cluster)) == 0
    assert _files(out) == _files(reference)


def test_a_ray_address_that_does_not_answer_is_one_line_and_exit_2(library, tmp_path, capsys, monkeypatch):
    out = tmp_path / "out"

    def refused(address: str, expect: str, *extra: str) -> None:
        assert main(["run", "--networks", str(library), "--out", str(out), *SMALL, "--backend", "ray",
                     "--ray-address", address, *extra]) == 2
        _one_line(capsys, expect)
        assert not out.exists()

    refused(f"127.0.0.1:{_free_port()}", "no Ray head answers")  # nothing listens
    refused("no-port-here", "expected HOST:PORT")
    monkeypatch.setenv("RAY_ADDRESS", f"127.0.0.1:{_free_port()}")  # where `auto` looks first
    refused("auto", "no Ray head answers")
    monkeypatch.delenv("RAY_ADDRESS")
    with socket.socket() as silent:  # listens, never says a word
        silent.bind(("127.0.0.1", 0))
        silent.listen(1)
        refused(f"127.0.0.1:{silent.getsockname()[1]}", "no answer within 0.5 s", "--ray-timeout-s", "0.5")

    with socket.socket() as web:  # answers, but as an HTTP/1 server
        web.bind(("127.0.0.1", 0))
        web.listen(1)

        def answer() -> None:
            conn, _ = web.accept()
            with conn:
                conn.recv(64)
                conn.sendall(b"HTTP/1.1 400 Bad Request\r\n\r\n")

        threading.Thread(target=answer, daemon=True).start()
        refused(f"127.0.0.1:{web.getsockname()[1]}", "not a Ray head")

    assert main(["run", "--networks", str(library), "--out", str(out), "--ray-address", "127.0.0.1:6379"]) == 2
    _one_line(capsys, "--ray-address needs --backend ray")
    assert main(["run", "--networks", str(library), "--out", str(out), "--backend", "ray",
                 "--ray-timeout-s", "0"]) == 2
    _one_line(capsys, "--ray-timeout-s must be")
    assert not out.exists()
