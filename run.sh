#!/usr/bin/env bash
# Sets up a fresh machine and runs pirl's main job.
#
# The main job reproduces the appendix's Table 6 (oracles, NDPS with both fitters, evaluation)
# into out/, then shows the paper's programs, evaluates the appendix's classic-control programs,
# verifies the paper's properties of its racing programs, races on the paper's six tracks
# (directly and through the SCR protocol), compares the simulator with real TORCS's recorded
# races, trains the DDPG-family Pendulum oracle, runs the benchmarks, and reproduces the racing
# experiment's Tables 1–5 and Figures 3–4.
set -euo pipefail
cd "$(dirname "$0")"

command -v cargo >/dev/null || { echo "pirl needs a Rust toolchain: cargo was not found" >&2; exit 1; }
bash scripts/system-packages.sh

cargo build --release --locked -p pirl-cli
pirl=./target/release/pirl

"$pirl" reproduce table6 --out out
echo
for program in examples/policies/*.pirl; do
    echo "== $program"
    "$pirl" show --style appendix "$program"
done
echo
# The appendix's programs in today's Gymnasium dynamics (they fall short of the paper's Table 6).
"$pirl" eval --policy examples/policies/cartpole.pirl --episodes 100
"$pirl" eval --policy examples/policies/acrobot.pirl --episodes 100 --max-steps 200
"$pirl" eval --policy examples/policies/mountaincar.pirl --episodes 100
echo
# The paper's properties (section 5.5) checked on its printed racing programs; a refuted one
# exits 1 and prints its counterexample, which is a result here, not a failure.
for program in examples/policies/aalborg.pirl examples/policies/cg-speedway-1.pirl; do
    for property in bounds accel-smoothness steer-smoothness; do
        range=--smoothness
        [ "$property" = bounds ] && range=--bounds
        "$pirl" verify "$program" --property "examples/properties/$property.prop" "$range" || [ $? -eq 1 ]
    done
done
echo
# The racing simulator: the reference driver's 3-lap races on the paper's six tracks, and the
# paper's Aalborg program on Aalborg.
for track in g-track-1 aalborg g-track-2 eroad alpine-2 ruudskogen; do
    "$pirl" race --track "$track" --laps 3
done
"$pirl" race --track aalborg --driver examples/policies/aalborg.pirl
echo
# The simulator against races recorded in real TORCS, recording by recording.
"$pirl" fidelity
echo
# The SCR protocol: the reference driver through pirl's own SCR server on the loopback (a free
# port, which the server prints first).
"$pirl" scr-server --track g-track-1 --laps 3 --port 0 --timeout-ms 1000 > out/scr-server.log &
server_pid=$!
until grep -q '^listening on' out/scr-server.log 2>/dev/null; do
    kill -0 "$server_pid" 2>/dev/null || { wait "$server_pid"; exit 1; }
    sleep 0.1
done
address=$(sed -n 's/^listening on \([^ ]*\).*/\1/p' out/scr-server.log)
"$pirl" drive --scr "$address" --policy reference --track g-track-1 --laps 3
wait "$server_pid"
cat out/scr-server.log
echo
"$pirl" reproduce racing --out out
echo
"$pirl" train-oracle --env Pendulum-v1 --seed 0 --out out/oracles/Pendulum-v1
echo
"$pirl" bench
echo
# From Python: the package built into .venv, its examples, Table 6's six searches again as Ray
# tasks (which must find the programs in out/table6.json), and steps per second against
# Gymnasium's environments and EnvPool's (a target missed is reported, not a failure here).
bash scripts/python-env.sh --release
.venv/bin/python -m pip install -q --disable-pip-version-check -r python/benchmarks/requirements.txt
for example in python/examples/*.py; do
    [ "$example" = python/examples/ray_sweep.py ] && continue
    echo "== $example"
    .venv/bin/python "$example"
done
.venv/bin/python python/examples/ray_sweep.py --paper --compare out/table6.json
.venv/bin/python python/benchmarks/steps_per_second.py --json out/python-steps-per-second.json || [ $? -eq 1 ]
