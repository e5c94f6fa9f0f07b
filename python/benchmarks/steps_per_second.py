"""Environment steps per second from Python: pirl's environments beside Gymnasium's own
(single environments) and EnvPool's (64 environments at once), measured side by side.

    .venv/bin/python python/benchmarks/steps_per_second.py            # every row, a table
    .venv/bin/python python/benchmarks/steps_per_second.py --json out.json
    .venv/bin/python python/benchmarks/steps_per_second.py --only pirl --env CartPole-v1 --steps 2000000

Every contender takes the same actions (drawn once from a seeded generator) and resets its
episodes as they end; each row is the median of `--rounds` timed rounds, the contenders of a
row taking turns (A B A B …) so that a machine's drift shows in all of them alike. The
targets of the package (5× Gymnasium single-env, at least EnvPool at 64 environments,
Racing-v0 ≥ 20,000 steps/s) are printed beside the figures. EnvPool is optional: its rows
are skipped when it is not installed (`pip install -r python/benchmarks/requirements.txt`).
With `--only`, one contender runs `--steps` steps and exits: a whole process to time from
outside, against another.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from typing import Callable, Optional

import gymnasium
import numpy as np

import pirl

CLASSIC = ("CartPole-v1", "Acrobot-v1", "MountainCar-v0")
NUM_ENVS = 64


def actions_for(env_id: str, count: int, num_envs: Optional[int] = None) -> np.ndarray:
    space = gymnasium.make(env_id).action_space
    rng = np.random.default_rng(0)
    shape = (count,) if num_envs is None else (count, num_envs)
    return rng.integers(0, space.n, size=shape)


def single_gymnasium(env_id: str, actions: np.ndarray) -> Callable[[], float]:
    env = gymnasium.make(env_id)
    return lambda: _run_single(env, actions)


def single_pirl(env_id: str, actions: np.ndarray) -> Callable[[], float]:
    env = pirl.make(env_id)
    return lambda: _run_single(env, actions)


def _run_single(env: gymnasium.Env, actions: np.ndarray) -> float:
    env.reset(seed=0)
    started = time.perf_counter()
    for action in actions.tolist():
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    return len(actions) / (time.perf_counter() - started)


def racing_pirl(steps: int) -> Callable[[], float]:
    env = pirl.make("Racing-v0", track="g-track-1")
    action = np.array([0.0, 0.6, 0.0])

    def run() -> float:
        env.reset(seed=0)
        started = time.perf_counter()
        for _ in range(steps):
            _, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                env.reset()
        return steps / (time.perf_counter() - started)

    return run


def vector_pirl(env_id: str, actions: np.ndarray) -> Callable[[], float]:
    envs = pirl.make_vec(env_id, num_envs=actions.shape[1])
    return lambda: _run_vector(envs, actions)


def vector_envpool(env_id: str, actions: np.ndarray, threads: int) -> Optional[Callable[[], float]]:
    try:
        import envpool
    except ImportError:
        return None
    envs = envpool.make_gymnasium(env_id, num_envs=actions.shape[1], batch_size=actions.shape[1], num_threads=threads, seed=0)
    return lambda: _run_vector(envs, actions.astype(np.int32))


def vector_gymnasium(env_id: str, actions: np.ndarray) -> Callable[[], float]:
    envs = gymnasium.make_vec(env_id, num_envs=actions.shape[1], vectorization_mode="sync")
    return lambda: _run_vector(envs, actions)


def _run_vector(envs, actions: np.ndarray) -> float:
    # Vector environments reset their own episodes as they end.
    envs.reset(seed=0)
    started = time.perf_counter()
    for batch in actions:
        envs.step(batch)
    return actions.size / (time.perf_counter() - started)


def measure(contenders: dict[str, Optional[Callable[[], float]]], rounds: int) -> dict[str, float]:
    """Each contender's median steps per second over `rounds`, taking turns."""
    present = {name: run for name, run in contenders.items() if run is not None}
    for run in present.values():
        run()  # warm-up: caches, allocations, lazy imports
    samples: dict[str, list[float]] = {name: [] for name in present}
    for _ in range(rounds):
        for name, run in present.items():
            samples[name].append(run())
    return {name: statistics.median(values) for name, values in samples.items()}


def table(rounds: int, steps: int) -> list[dict]:
    rows = []
    for env_id in CLASSIC:
        actions = actions_for(env_id, steps)
        speeds = measure(
            {"gymnasium": single_gymnasium(env_id, actions), "pirl": single_pirl(env_id, actions)}, rounds
        )
        rows.append(
            {
                "row": f"{env_id}, one env",
                "speeds": speeds,
                "ratio": speeds["pirl"] / speeds["gymnasium"],
                "target": "pirl ≥ 5× gymnasium",
                "met": speeds["pirl"] >= 5 * speeds["gymnasium"],
            }
        )
    speeds = measure({"pirl": racing_pirl(steps // 10)}, rounds)
    rows.append(
        {
            "row": "Racing-v0, one env",
            "speeds": speeds,
            "ratio": None,
            "target": "pirl ≥ 20,000",
            "met": speeds["pirl"] >= 20_000,
        }
    )
    for env_id in CLASSIC:
        actions = actions_for(env_id, max(steps // NUM_ENVS, 100), NUM_ENVS)
        contenders = {
            "gymnasium": vector_gymnasium(env_id, actions[: len(actions) // 10]),
            "envpool-1": vector_envpool(env_id, actions, 1),
            "envpool-2": vector_envpool(env_id, actions, 2),
            "pirl": vector_pirl(env_id, actions),
        }
        speeds = measure(contenders, rounds)
        envpool = max((v for k, v in speeds.items() if k.startswith("envpool")), default=None)
        rows.append(
            {
                "row": f"{env_id}, {NUM_ENVS} envs",
                "speeds": speeds,
                "ratio": None if envpool is None else speeds["pirl"] / envpool,
                "target": "pirl ≥ envpool (its best thread count)",
                "met": None if envpool is None else speeds["pirl"] >= envpool,
            }
        )
    return rows


def only(contender: str, env_id: str, steps: int) -> None:
    """One contender, `steps` steps, nothing printed but its figure."""
    if env_id == "Racing-v0":
        speed = racing_pirl(steps)()
    elif contender.endswith("-vec"):
        actions = actions_for(env_id, steps // NUM_ENVS, NUM_ENVS)
        make = {
            "pirl-vec": lambda: vector_pirl(env_id, actions),
            "envpool-vec": lambda: vector_envpool(env_id, actions, 2),
            "gymnasium-vec": lambda: vector_gymnasium(env_id, actions),
        }[contender]
        speed = make()()
    else:
        actions = actions_for(env_id, steps)
        speed = {"pirl": single_pirl, "gymnasium": single_gymnasium}[contender](env_id, actions)()
    print(f"{contender} {env_id}: {speed:,.0f} steps/s")


def main() -> None:
    parser = argparse.ArgumentParser(description="Environment steps per second from Python.")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--steps", type=int, default=200_000, help="steps per round (Racing: a tenth)")
    parser.add_argument("--json", help="also write the rows to this file")
    parser.add_argument(
        "--only", choices=["pirl", "gymnasium", "pirl-vec", "envpool-vec", "gymnasium-vec"], help="run one contender"
    )
    parser.add_argument("--env", default="CartPole-v1", help="with --only: the environment")
    args = parser.parse_args()
    if args.only:
        only(args.only, args.env, args.steps)
        return
    rows = table(args.rounds, args.steps)
    for row in rows:
        figures = ", ".join(f"{name} {speed:,.0f}" for name, speed in row["speeds"].items())
        ratio = "" if row["ratio"] is None else f" ({row['ratio']:.1f}×)"
        verdict = {True: "met", False: "NOT MET", None: "not measured"}[row["met"]]
        print(f"{row['row']:26} {figures}{ratio}  [{row['target']}: {verdict}]")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"rounds": args.rounds, "steps": args.steps, "rows": rows}, f, indent=2)
    if any(row["met"] is False for row in rows):
        sys.exit(1)


if __name__ == "__main__":
    main()
