#!/usr/bin/env bash
# Makes the checkout's Python environment, .venv (once), with the Python package's
# requirements (python/requirements.txt), and builds the `pirl` package into it.
#   scripts/python-env.sh            a development build, as the tests use it
#   scripts/python-env.sh --release  an optimised build, for the main job and the benchmarks
# Afterwards `.venv/bin/python -c "import pirl"` works; the Python sources are installed
# editable, so changing them needs no rebuild (changing crates/pirl-py does).
set -euo pipefail
cd "$(dirname "$0")/.."
python=${PYTHON:-python3}
command -v "$python" >/dev/null || { echo "pirl's Python package needs $python (3.9 or later)" >&2; exit 1; }
if [ ! -x .venv/bin/python ]; then
    if ! "$python" -m venv .venv 2>/dev/null; then
        # Debian's Python makes virtual environments only with python3-venv.
        rm -rf .venv
        sudo=""
        [ "$(id -u)" -eq 0 ] || sudo="sudo"
        $sudo apt-get update -qq
        DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq python3-venv
        "$python" -m venv .venv
    fi
fi
.venv/bin/python -m pip install -q --disable-pip-version-check -r python/requirements.txt
# maturin finds patchelf (a requirement) on the PATH.
PATH="$PWD/.venv/bin:$PATH" VIRTUAL_ENV="$PWD/.venv" .venv/bin/maturin develop --locked -q "$@"
