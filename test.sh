#!/usr/bin/env bash
# Runs every test: the Rust workspace's, then the Python package's (built into .venv by
# scripts/python-env.sh, which makes .venv the first time). Installs the system packages the
# build needs first. Arguments go to `cargo test`.
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/system-packages.sh
cargo test --workspace --locked "$@"
bash scripts/python-env.sh
.venv/bin/python -m pytest -q python/tests
