"""What the workers of a run share, local or on Ray: the version they stamp, the files a remote worker
sends back, how a first Ctrl-C is deferred so that the intersections in progress finish, and how a
local worker dies with its parent."""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass


def generator_version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("openset-intersection-intent")
    except PackageNotFoundError:
        return "0.1.0"


@dataclass(frozen=True)
class ShippedFiles:
    """An intersection's files as a worker without our filesystem sends them back: the bytes its
    `write_shard` wrote (the map JSON, the frames Parquet), for this process to put in the dataset."""

    map_json: bytes
    shard_parquet: bytes


@contextmanager
def first_interrupt_deferred(on_first: Callable[[], None] | None = None) -> Iterator[Callable[[], bool]]:
    """Inside: a first Ctrl-C only sets the flag the yielded callable reads (and calls `on_first`); a second
    raises KeyboardInterrupt."""
    hits: list[int] = []

    def handler(signum, frame) -> None:
        hits.append(signum)
        if len(hits) > 1:
            raise KeyboardInterrupt
        if on_first is not None:
            on_first()

    if threading.current_thread() is not threading.main_thread():  # only the main thread gets signals
        yield lambda: False
        return
    previous = signal.signal(signal.SIGINT, handler)
    try:
        yield lambda: bool(hits)
    finally:
        signal.signal(signal.SIGINT, previous if previous is not None else signal.default_int_handler)


_interrupts = 0


def init_worker(parent_pid: int) -> None:
    """Initializer of a local worker process: it dies with its parent, and stops at a second Ctrl-C only."""
    die_with_parent(parent_pid)
    signal.signal(signal.SIGINT, _count_interrupt)


_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def die_with_parent(parent_pid: int) -> None:
    """Have the kernel SIGKILL this process when its parent dies (Linux), and exit now if it already has: a
    worker of a killed run would otherwise simulate on and write a shard that no manifest lists."""
    if sys.platform.startswith("linux"):
        libc = ctypes.CDLL(None, use_errno=True)
        if libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), "prctl(PR_SET_PDEATHSIG) failed")
    if os.getppid() != parent_pid:  # the parent died before the prctl: this process was handed to init
        os._exit(1)


def _count_interrupt(signum, frame) -> None:
    global _interrupts
    _interrupts += 1
    if _interrupts > 1:
        raise KeyboardInterrupt
