"""What the workers of a run share, local or on Ray: the version they stamp, the files a remote worker
sends back, and how a first Ctrl-C is deferred so that the intersections in progress finish."""

from __future__ import annotations

import signal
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
def first_interrupt_deferred() -> Iterator[Callable[[], bool]]:
    """Inside: a first Ctrl-C only sets the flag the yielded callable reads; a second raises KeyboardInterrupt."""
    hits: list[int] = []

    def handler(signum, frame) -> None:
        hits.append(signum)
        if len(hits) > 1:
            raise KeyboardInterrupt

    if threading.current_thread() is not threading.main_thread():  # only the main thread gets signals
        yield lambda: False
        return
    previous = signal.signal(signal.SIGINT, handler)
    try:
        yield lambda: bool(hits)
    finally:
        signal.signal(signal.SIGINT, previous if previous is not None else signal.default_int_handler)


_interrupts = 0


def stop_at_second_interrupt() -> None:
    """Worker initializer: a Ctrl-C (which reaches the whole process group) stops a worker only the second time."""
    signal.signal(signal.SIGINT, _count_interrupt)


def _count_interrupt(signum, frame) -> None:
    global _interrupts
    _interrupts += 1
    if _interrupts > 1:
        raise KeyboardInterrupt
