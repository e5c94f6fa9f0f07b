#!/usr/bin/env python3
"""Record reference trajectories of Gymnasium's classic-control environments.

Writes crates/pirl-envs/tests/fixtures/<id>.json. Each episode starts from the state Gymnasium's
own reset gives, replays actions chosen by a fixed script (random ones, and a simple controller
so that some episodes end by termination and others by truncation), and records after every
step the float64 state, the float32 observation, the reward and both flags. pirl's tests replay
the actions and compare; they do not need Python.

    pip install gymnasium==1.4.0 && python3 scripts/gymnasium_fixtures.py
"""

import json
import pathlib
import random

import gymnasium
import numpy as np

assert gymnasium.__version__ == "1.4.0", gymnasium.__version__
# MountainCarContinuous computes in float32 by NumPy 2's promotion rules (NEP 50).
assert int(np.__version__.split(".")[0]) >= 2, np.__version__

OUT = pathlib.Path(__file__).resolve().parent.parent / "crates/pirl-envs/tests/fixtures"


def cartpole_controller(obs, rng):
    return int(obs[2] + 0.5 * obs[3] > 0)


def mountain_car_controller(obs, rng):
    return 2 if obs[1] >= 0 else 0


def acrobot_controller(obs, rng):
    return 0 if obs[4] > 0 else 2


def random_discrete(n):
    return lambda obs, rng: rng.randrange(n)


def random_force(obs, rng):
    # float32, as the action space samples it; beyond [-1, 1] now and then, to exercise the clip.
    return np.array([rng.uniform(-1.5, 1.5)], dtype=np.float32)


def bang_bang_force(obs, rng):
    # Full throttle along the velocity: reaches the flag, and the left wall on the way.
    return np.array([1.0 if obs[1] >= 0 else -1.0], dtype=np.float32)


def proportional_force(obs, rng):
    return np.array([60.0 * obs[1] + rng.uniform(-0.2, 0.2)], dtype=np.float32)


def random_torque(obs, rng):
    # Beyond the [-2, 2] bound now and then, to exercise the clipping.
    return np.array([rng.uniform(-2.5, 2.5)], dtype=np.float64)


CASES = {
    "CartPole-v0": [random_discrete(2), cartpole_controller, random_discrete(2)],
    "CartPole-v1": [cartpole_controller, random_discrete(2)],
    "Acrobot-v1": [acrobot_controller, random_discrete(3)],
    "MountainCar-v0": [mountain_car_controller, random_discrete(3), mountain_car_controller],
    "MountainCarContinuous-v0": [bang_bang_force, random_force, proportional_force, bang_bang_force],
    "Pendulum-v1": [random_torque, random_torque],
}


def floats(values):
    return [float(v) for v in np.asarray(values, dtype=np.float64).ravel()]


def record(env_id, policies):
    env = gymnasium.make(env_id)
    episodes = []
    for seed, policy in enumerate(policies):
        rng = random.Random(seed)
        obs, _ = env.reset(seed=seed)
        episode = {
            "initial_state": floats(env.unwrapped.state),
            "initial_observation": floats(obs),
            "steps": [],
        }
        while True:
            action = policy(obs, rng)
            obs, reward, terminated, truncated, _ = env.step(action)
            episode["steps"].append(
                {
                    "action": floats(action) if isinstance(action, np.ndarray) else action,
                    "state": floats(env.unwrapped.state),
                    "observation": floats(obs),
                    "reward": float(reward),
                    "terminated": bool(terminated),
                    "truncated": bool(truncated),
                }
            )
            if terminated or truncated:
                break
        episodes.append(episode)
    return {"id": env_id, "gymnasium": gymnasium.__version__, "episodes": episodes}


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    for env_id, policies in CASES.items():
        fixture = record(env_id, policies)
        ends = [
            "terminated" if e["steps"][-1]["terminated"] else "truncated" for e in fixture["episodes"]
        ]
        (OUT / f"{env_id}.json").write_text(json.dumps(fixture, separators=(",", ":")) + "\n")
        print(env_id, [len(e["steps"]) for e in fixture["episodes"]], ends)


if __name__ == "__main__":
    main()
