"""pirl from Python, step by step: pirl's environments as Gymnasium environments, many of
them stepped together in Rust, and a program of the paper driving a race.

    .venv/bin/python python/examples/environments_and_programs.py
"""

from pathlib import Path

import gymnasium
import numpy as np

import pirl

# %% Every pirl environment is a Gymnasium environment, registered as pirl/<id>.
env = gymnasium.make("pirl/CartPole-v1")
observation, info = env.reset(seed=0)
print("CartPole-v1 observes", env.unwrapped.sensors, observation)

# %% A program is text: parse it, print it in either of the paper's notations, act with it.
program = pirl.Program.parse(
    "if peek(h_theta, -1) + 0.5 * peek(h_theta_dot, -1) > 0 then 1 else 0"
)
print(program.show(style="appendix"))
policy = pirl.ProgramPolicy(program, env)
total, done = 0.0, False
while not done:
    observation, reward, terminated, truncated, info = env.step(policy(observation))
    total, done = total + reward, terminated or truncated
print("one episode:", total)

# %% Evaluation over seeded episodes runs in Rust, in parallel, as `pirl eval` does.
print("100 episodes:", pirl.evaluate(program, "CartPole-v1", episodes=100)["mean"])

# %% Many environments at once, stepped in Rust: a Gymnasium vector environment.
envs = pirl.make_vec("CartPole-v1", num_envs=64)
observations, _ = envs.reset(seed=0)
observations, rewards, terminated, truncated, _ = envs.step(np.ones(64, dtype=np.int64))
print("64 environments:", observations.shape, rewards.sum())

# %% The paper's Aalborg program races a lap of Aalborg; info holds every SCR reading.
aalborg = (Path(__file__).resolve().parents[2] / "examples" / "policies" / "aalborg.pirl").read_text()
race = gymnasium.make("pirl/Racing-v0", track="aalborg", laps=1, brake=False)
driver = pirl.ProgramPolicy(aalborg, race)
observation, info = race.reset(seed=0)
done = False
while not done:
    observation, reward, terminated, truncated, info = race.step(driver(observation))
    done = terminated or truncated
print(f"a lap of Aalborg: {info['laps'][0]:.2f} s, top gear {info['gear']:.0f}")
