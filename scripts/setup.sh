#!/usr/bin/env bash
# Create .venv (if missing) and install the project into it. `scripts/setup.sh dev` adds the test tools.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
# torch first, pinned: a plain `pip install torch` would pull a multi-GB CUDA build. On these
# machines torch==2.13.0 is a CPU build served from local disk; elsewhere, install a CPU build of
# torch (2.2 to 2.14.1) by PyTorch's own instructions before running this script.
.venv/bin/python -c "import torch" 2>/dev/null || .venv/bin/python -m pip install -q torch==2.13.0
extra=""
[ "${1:-}" = "dev" ] && extra="[dev]"
.venv/bin/python -m pip install -q -e ".${extra}"
