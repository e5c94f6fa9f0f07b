#!/usr/bin/env bash
# Sets up a fresh machine and runs pirl's main job.
#
# Today the main job shows the paper's programs in both notations and measures the batch
# evaluator; `pirl reproduce` (the paper's tables) joins it as the environments, oracles and
# NDPS land.
set -euo pipefail
cd "$(dirname "$0")"

command -v cargo >/dev/null || { echo "pirl needs a Rust toolchain: cargo was not found" >&2; exit 1; }

cargo build --release --locked -p pirl-cli
pirl=./target/release/pirl

for program in examples/policies/*.pirl; do
    echo "== $program"
    "$pirl" show --style appendix "$program"
done
echo
"$pirl" bench
