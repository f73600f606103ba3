"""--threads N holds torch and numpy's BLAS to N threads (in a fresh process: the setting is process-wide)."""

from __future__ import annotations

import json
import subprocess
import sys

CHILD = """
import json, torch
from threadpoolctl import threadpool_info
from intent.threads import use_threads
before = [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]
use_threads(1)
print(json.dumps({"before": before, "blas": [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"],
                  "torch": torch.get_num_threads()}))
"""


def test_use_threads_holds_torch_and_the_blas_numpy_uses_to_one_thread():
    env_free = {k: v for k, v in __import__("os").environ.items()
                if k not in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}
    out = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, env=env_free, check=True)
    got = json.loads(out.stdout)
    assert got["blas"] and all(n == 1 for n in got["blas"]) and got["torch"] == 1
