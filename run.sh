#!/usr/bin/env bash
# Sets up a fresh machine and runs pirl's main job.
#
# Today the main job shows the paper's programs, evaluates the appendix's classic-control
# programs, trains the neural oracles (into out/oracles/), and runs the benchmarks;
# `pirl reproduce` (the paper's tables) joins it as NDPS lands.
set -euo pipefail
cd "$(dirname "$0")"

command -v cargo >/dev/null || { echo "pirl needs a Rust toolchain: cargo was not found" >&2; exit 1; }
bash scripts/system-packages.sh

cargo build --release --locked -p pirl-cli
pirl=./target/release/pirl

for program in examples/policies/*.pirl; do
    echo "== $program"
    "$pirl" show --style appendix "$program"
done
echo
# The appendix's programs in today's Gymnasium dynamics (SPEC.md: they fall short of Table 6).
"$pirl" eval --policy examples/policies/cartpole.pirl --episodes 100
"$pirl" eval --policy examples/policies/acrobot.pirl --episodes 100 --max-steps 200
"$pirl" eval --policy examples/policies/mountaincar.pirl --episodes 100
echo
for env in CartPole-v0 Acrobot-v1 MountainCar-v0 Pendulum-v1; do
    "$pirl" train-oracle --env "$env" --seed 0 --out "out/oracles/$env"
done
echo
"$pirl" bench
