"""`simgen run --backend ray`: the intersections as Ray tasks on a cluster, the dataset written here.

A task needs no filesystem shared with this process (the driver): the network file it simulates
travels with it through Ray's object store (each file put once, however many intersections it
holds), and the task simulates into a temporary folder of its own node and sends back the bytes
`write_shard` wrote there (`simgen.workers.ShippedFiles`) with its manifest entry. The driver writes them
through the same `finish` as the local backend's results, so both give the same files.

Ray reruns a task whose worker process or node died (`MAX_RETRIES`); what such a try had written lay
in its own temporary folder, never in the dataset. A task that died on every try is `WorkerLost`,
raised once every other intersection is written: the run's one line of error, exit code 2, and a
rerun of the command continues. Ctrl-C works as with local workers: the first lets the tasks in
progress finish, the second cancels them. No more than `workers` tasks are submitted at a time (by
default the cluster's CPUs, so that none waits in Ray's queue to start after a first Ctrl-C).

Ray itself is imported only here and only when used (the `[ray]` extra).
"""

from __future__ import annotations

import dataclasses
import logging
import os
import shutil
import socket
import sys
import tempfile
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy
import pyarrow

from netgen.errors import InputError
from simgen.config import RunConfig
from simgen.dataset import map_path, shard_path
from simgen.generate import IntersectionResult, generate_intersection
from simgen.library import IntersectionJob
from simgen.simulate import sumo_version
from simgen.workers import ShippedFiles, first_interrupt_deferred, generator_version

MAX_RETRIES = 3  # tries after the first, for a task whose worker process or node died
CONNECT_TIMEOUT_S = 10.0
# The start of an HTTP/2 connection and an empty SETTINGS frame: a Ray head (a gRPC server) answers
# with a SETTINGS frame of its own, anything else (an HTTP/1 server, a closed port) does not.
_H2_PREFACE = b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n" + bytes([0, 0, 0, 4, 0, 0, 0, 0, 0])
_H2_SETTINGS = 4


@dataclass(frozen=True)
class RayOptions:
    """Where the Ray tasks run: `address` of a running cluster's head (`HOST:PORT`, or `auto` for Ray's
    own discovery), None to start a local cluster; `timeout_s` for the head to answer."""

    address: str | None = None
    timeout_s: float = CONNECT_TIMEOUT_S


class WorkerLost(InputError):
    """A task whose Ray worker (process or node) died on every try; the rest of the run is written."""


# --- connecting -----------------------------------------------------------------------------------------------


@contextmanager
def connected(options: RayOptions, workers: int | None) -> Iterator[int]:
    """Ray, connected to `options.address` or to a local cluster started here (`workers` CPUs, None =
    all); yields how many tasks to keep in flight: `workers`, or the cluster's CPUs. A connection this
    process already had is used as it is and left open; one made here is closed at the end.

    InputError, before anything is written, if Ray is not installed or the address does not answer.
    """
    try:
        import ray
    except ImportError:
        raise InputError("--backend ray needs Ray: pip install 'openset-intersection-intent[ray]'") from None
    if ray.is_initialized():
        yield workers or _cluster_cpus(ray)
        return
    address = options.address or "local"  # without an address, always a cluster of our own
    shown = address
    if address == "auto":
        address = _discovered()
        shown = "auto" if address == "auto" else f"auto ({address})"
    if address not in ("local", "auto"):
        probe(address, options.timeout_s, shown)
    kwargs = {"num_cpus": workers} if address == "local" and workers else {}
    try:
        with _telling_if_created(token_file() if address == "local" else None):
            ray.init(address=address, include_dashboard=False, logging_level=logging.ERROR, log_to_driver=False,
                     **kwargs)
    except (ConnectionError, RuntimeError, ValueError) as exc:  # AuthenticationError is a ConnectionError
        where = "a local Ray cluster could not start" if address == "local" else f"--ray-address {shown}"
        raise InputError(f"{where}: {_first_line(exc)}") from None
    try:
        yield workers or _cluster_cpus(ray)
    finally:
        ray.shutdown()


def token_file() -> Path:
    """Where Ray keeps the authentication token it makes for a local cluster (Ray 2.61 and later)."""
    return Path(os.environ.get("RAY_AUTH_TOKEN_PATH") or Path.home() / ".ray" / "auth_token")


@contextmanager
def _telling_if_created(path: Path | None) -> Iterator[None]:
    """One line on stderr if the block created `path`: starting a local cluster, Ray writes a token into
    the user's home that outlives the run (and that later local clusters use)."""
    existed = path is None or path.exists()
    try:
        yield
    finally:
        if not existed and path.exists():
            print(f"simgen run: Ray created an authentication token for its local cluster in {path}; it stays "
                  "there for later Ray clusters", file=sys.stderr)


def probe(address: str, timeout_s: float, shown: str | None = None) -> None:
    """InputError unless a Ray head (a gRPC server) answers at `address` (`HOST:PORT`, `ray://HOST:PORT`)
    within `timeout_s`: `ray.init` would wait for minutes, printing warnings, and then end the process.
    `shown`: how the message names the address (default: as given)."""
    shown = shown or address
    host, _, port = address.removeprefix("ray://").rpartition(":")
    host = host.strip("[]")
    if not host or not port.isdigit():
        raise InputError(f"--ray-address {shown!r}: expected HOST:PORT of the Ray head, as `ray start --head` "
                         "prints it (e.g. 10.0.0.5:6379)")
    try:
        with socket.create_connection((host, int(port)), timeout=timeout_s) as conn:
            if os.environ.get("RAY_USE_TLS", "0").lower() in ("1", "true"):
                return  # a TLS head does not speak plain HTTP/2: an open port is all we check
            conn.settimeout(timeout_s)
            conn.sendall(_H2_PREFACE)
            head = _read(conn, 9)
    except socket.timeout:
        raise InputError(f"--ray-address {shown}: no answer within {timeout_s:g} s "
                         "(is `ray start --head` running there, and the port open?)") from None
    except OSError as exc:
        raise InputError(f"--ray-address {shown}: no Ray head answers ({exc.strerror or exc}); "
                         "start one with `ray start --head`") from None
    if len(head) < 9 or head[3] != _H2_SETTINGS:
        raise InputError(f"--ray-address {shown}: something answers there, but not a Ray head "
                         "(give the address `ray start --head` printed, port 6379 by default)")


def _discovered() -> str:
    """What Ray's `auto` finds (RAY_ADDRESS, else the cluster `ray start` last left on this machine), so
    that it is probed like a given address: the cluster it names may have stopped since."""
    try:
        from ray._private.services import canonicalize_bootstrap_address
    except ImportError:  # another Ray layout: let ray.init look for itself
        return "auto"
    try:
        found = canonicalize_bootstrap_address("auto")
    except (ConnectionError, ValueError) as exc:
        raise InputError(f"--ray-address auto: {_first_line(exc)}") from None
    if not found:
        raise InputError("--ray-address auto: found no running Ray cluster (start one with `ray start --head`)")
    return found


def _read(conn: socket.socket, n: int) -> bytes:
    data = b""
    while len(data) < n:
        chunk = conn.recv(n - len(data))
        if not chunk:
            break
        data += chunk
    return data


def _cluster_cpus(ray) -> int:
    return max(1, int(ray.cluster_resources().get("CPU", 1)))


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    line = text[0] if text else ""
    return f"{type(exc).__name__}: {line[:300]}" if line else type(exc).__name__


# --- the task, on a worker ------------------------------------------------------------------------------------


def versions() -> tuple[str, ...]:
    """What the bytes of a shard depend on beside the seed and config: a node that differs writes other files."""
    return (f"simgen {generator_version()}", f"SUMO {sumo_version()}", f"pyarrow {pyarrow.__version__}",
            f"numpy {numpy.__version__}")


def simulate_shipped(job: IntersectionJob, net_bytes: bytes, cfg: RunConfig, target: int):
    """One intersection on a Ray worker: (result, ShippedFiles or None, versions()).

    The network is written under its own file name into a temporary folder (the map's `source` and the
    manifest's `net` name it), the intersection simulated into that folder by `generate_intersection`,
    and the files it wrote read back; nothing is left on the worker (the folder of one killed mid-task
    goes at the next task on that node).
    """
    _remove_folders_of_dead_workers()
    with tempfile.TemporaryDirectory(prefix=f"{_TMP_PREFIX}{os.getpid()}-") as tmp:
        net = Path(tmp) / "net" / job.net_path.name
        net.parent.mkdir()
        net.write_bytes(net_bytes)
        out = Path(tmp) / "data"
        result = generate_intersection(dataclasses.replace(job, net_path=net), cfg, target, out)
        if result.error is not None:  # name the network as the driver knows it, not the temporary copy
            error = result.error
            for local in {str(net.resolve()), str(net)}:
                error = error.replace(local, str(job.net_path))
            return dataclasses.replace(result, error=error), None, versions()
        iid = job.intersection_id
        shipped = ShippedFiles(map_path(out, iid).read_bytes(), shard_path(out, iid).read_bytes())
    return result, shipped, versions()


_TMP_PREFIX = "simgen-ray-"


def _remove_folders_of_dead_workers() -> None:
    """A worker killed mid-task (the OOM killer, a crash) leaves its temporary folder; the folder names its pid."""
    for folder in Path(tempfile.gettempdir()).glob(f"{_TMP_PREFIX}*-*"):
        pid = folder.name[len(_TMP_PREFIX):].split("-")[0]
        if not pid.isdigit():
            continue
        try:
            os.kill(int(pid), 0)
        except ProcessLookupError:
            shutil.rmtree(folder, ignore_errors=True)
        except OSError:
            pass  # alive, someone else's


# --- the driver -----------------------------------------------------------------------------------------------


def execute(todo: list[IntersectionJob], cfg: RunConfig, wanted: dict[str, int], in_flight: int,
            finish: Callable[..., None]) -> None:
    """Run every job as a Ray task, at most `in_flight` at once, and `finish(result, shipped)` each as it
    completes; WorkerLost at the end if some task's worker died on every try."""
    import ray
    from ray.exceptions import RayError, RayTaskError

    task = ray.remote(simulate_shipped).options(num_cpus=1, max_retries=MAX_RETRIES, retry_exceptions=False)
    here = versions()
    nets: dict[Path, object] = {}  # net path -> object ref of its bytes, put once
    waiting = list(reversed(todo))
    pending: dict[object, IntersectionJob] = {}
    lost: dict[str, str] = {}
    n_done = 0
    told = ended = False
    with first_interrupt_deferred() as interrupted, _without_ray_notices():
        try:
            while pending or (waiting and not interrupted()):
                while waiting and len(pending) < in_flight and not interrupted():
                    job = waiting.pop()
                    if job.net_path not in nets:
                        nets[job.net_path] = _put_net(ray, job.net_path)
                    if nets[job.net_path] is None:  # as the local backend reports it
                        finish(IntersectionResult(job.intersection_id, job.split,
                                                  error=f"InputError: {job.net_path}: no such file"))
                        continue
                    pending[task.remote(job, nets[job.net_path], cfg, wanted[job.intersection_id])] = job
                if interrupted() and pending and not told:
                    told = True
                    print(f"simgen run: interrupted; finishing the {len(pending)} intersection(s) in progress "
                          "(Ctrl-C again to stop them)", file=sys.stderr)
                if not pending:
                    continue
                done, _ = ray.wait(list(pending), num_returns=1, timeout=0.2)
                for ref in done:
                    job = pending.pop(ref)
                    try:
                        result, shipped, there = ray.get(ref)
                    except RayTaskError as exc:  # our own code raised on the worker: that intersection failed
                        cause = getattr(exc, "cause", None) or exc
                        finish(IntersectionResult(job.intersection_id, job.split,
                                                  error=f"on a Ray worker: {_first_line(cause)}"))
                        continue
                    except RayError as exc:  # the worker or its node died on every try
                        lost[job.intersection_id] = _first_line(exc)
                        continue
                    if there != here:
                        finish(IntersectionResult(job.intersection_id, job.split, error=(
                            f"the Ray node runs {', '.join(there)}, this driver {', '.join(here)}: its files "
                            "would differ; install the same versions on every node")))
                        continue
                    finish(result, shipped)
                    n_done += 1
            ended = True
        finally:
            if not ended:  # a second Ctrl-C or an error here: stop what still runs
                for ref in pending:
                    try:
                        ray.cancel(ref, force=True)
                    except (RayError, ValueError):
                        pass
    if interrupted():
        raise KeyboardInterrupt
    if lost:
        names = sorted(lost)
        listed = ", ".join(names[:3]) + (f" and {len(names) - 3} more" if len(names) > 3 else "")
        raise WorkerLost(f"{listed}: the Ray worker died on every try ({MAX_RETRIES + 1}; {lost[names[0]]}); "
                         f"nothing of {'it' if len(names) == 1 else 'them'} written, {n_done} other "
                         "intersection(s) written this run: rerun the command to continue")


@contextmanager
def _without_ray_notices() -> Iterator[None]:
    """sys.stdout and sys.stderr less what Ray's error-listener thread prints on the driver: its notices
    of a dead worker are several lines each, in colour, whatever `log_to_driver` says. A task that died
    is tried again anyway, and one that died on every try is WorkerLost's one line."""
    previous = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = (_Unless(stream, _RAY_LISTENER_THREAD) for stream in previous)
    try:
        yield
    finally:
        sys.stdout, sys.stderr = previous


_RAY_LISTENER_THREAD = "ray_listen_error_messages"  # ray._private.worker names it so


class _Unless:
    """A text stream that drops what one thread writes and passes on the rest."""

    def __init__(self, stream, thread_name: str) -> None:
        self._stream, self._thread_name = stream, thread_name

    def write(self, text: str) -> int:
        if threading.current_thread().name == self._thread_name:
            return len(text)
        return self._stream.write(text)

    def __getattr__(self, name: str):
        return getattr(self._stream, name)


def _put_net(ray, net_path: Path):
    """The object ref of a network file's bytes, or None if the driver cannot read it."""
    try:
        return ray.put(Path(net_path).read_bytes())
    except (FileNotFoundError, IsADirectoryError):
        return None
