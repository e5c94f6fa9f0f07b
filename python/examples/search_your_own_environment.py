"""NDPS on your own things: a Gymnasium environment pirl does not ship (a cart-pole under the
Moon's gravity), and an oracle that is any callable, here a linear controller in NumPy. The
same call takes a Stable-Baselines3 model (anything with `predict`), shown at the end when
Stable-Baselines3 is installed.

    .venv/bin/python python/examples/search_your_own_environment.py
"""

import importlib.util

import gymnasium
import numpy as np
from gymnasium.envs.classic_control.cartpole import CartPoleEnv

import pirl


# %% Your environment: Gymnasium's cart-pole on the Moon.
def moon_pole():
    env = CartPoleEnv()
    env.gravity = 1.62
    return gymnasium.wrappers.TimeLimit(env, max_episode_steps=200)


# Programs read the observation's channels by name.
SENSORS = ["x", "x_dot", "theta", "theta_dot"]


# %% Your oracle: from an observation to an action.
def oracle(observation):
    return int(observation @ np.array([0.0, 0.3, 8.0, 1.5]) > 0)


# %% The search steps your environment (one copy per thread) and asks your oracle; it stops
# at the first program that reaches the highest return.
result = pirl.search(moon_pole, oracle, sensors=SENSORS, fitter="bayes", max_return=200, seed=0)
print(result.program.show())
print("stopped by", result.stop, "after", len(result.log), "steps")

# %% Judged on episodes the search never saw, beside the oracle.
unseen = dict(episodes=50, seed=1000, sensors=SENSORS)
print("program:", pirl.evaluate(result.program, moon_pole(), **unseen)["mean"])
print("rounded:", pirl.evaluate(result.rounded, moon_pole(), **unseen)["mean"], result.rounded.show())

# %% A program acts on your environment's observations, keeping its own history.
env = moon_pole()
policy = pirl.ProgramPolicy(result.program, env, sensors=SENSORS)
observation, _ = env.reset(seed=5)
policy.reset()
total, done = 0.0, False
while not done:
    observation, reward, terminated, truncated, _ = env.step(policy(observation))
    total, done = total + reward, terminated or truncated
print("one episode of your environment:", total)

# %% With Stable-Baselines3, its model is the oracle as it is: `search` asks its `predict`
# for the deterministic action. (Skipped when Stable-Baselines3 is not installed.)
if importlib.util.find_spec("stable_baselines3") is not None:
    from stable_baselines3 import PPO

    model = PPO("MlpPolicy", moon_pole(), seed=0, verbose=0).learn(total_timesteps=50_000)
    found = pirl.search(moon_pole, model, sensors=SENSORS, fitter="bayes", max_return=200, seed=0)
    print("imitating PPO:", found.program.show())
