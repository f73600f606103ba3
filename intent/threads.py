"""How many threads a command computes on: torch's intra-op pool and numpy's BLAS pool, both.

`torch.set_num_threads` alone leaves numpy's OpenBLAS at one thread a core. The feature code's matrix
products (intent.features.project_to_segments) then run on every core, and its spinning workers starve
the other single-thread runs beside it: two `intent train --threads 1` runs on a 2-core machine got
about a quarter of a core each in the feature stage, and about 0.9 with BLAS held to one thread.
"""

from __future__ import annotations

import torch
from threadpoolctl import threadpool_limits


def use_threads(n: int) -> None:
    """Hold torch and the BLAS numpy uses to `n` threads for the rest of the process (a command's whole run)."""
    torch.set_num_threads(n)
    threadpool_limits(limits=n, user_api="blas")
