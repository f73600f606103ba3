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
# dev: tests/test_replay.py plays `intent replay`'s page in a real headless browser, Debian's chromium
# (Playwright's own browser download is not reachable from our machines); ~80 s on a 2-core machine.
if [ "${1:-}" = "dev" ] && [ ! -x /usr/bin/chromium ]; then
    if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
        { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium \
            >/dev/null; } || echo "setup.sh: apt-get could not install chromium; the browser test will be skipped" >&2
    else
        echo "setup.sh: no /usr/bin/chromium, so the browser test of tests/test_replay.py will be skipped;" \
            "install it as root: apt-get install --no-install-recommends chromium" >&2
    fi
fi
