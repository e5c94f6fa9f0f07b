"""pirl's own oracles and verification from Python: train a DQN oracle, find a program that
imitates it, and prove what the paper's racing program does.

    .venv/bin/python python/examples/oracles_and_verification.py
"""

from pathlib import Path

import numpy as np

import pirl

# %% A dueling double DQN on CartPole-v0, trained in Rust as `pirl train-oracle` trains it.
oracle = pirl.train_oracle("CartPole-v0", seed=0, steps=5_000)
print(oracle, "greedy return:", oracle.evaluation["mean"])
observation = np.array([0.0, 0.1, 0.02, -0.1])
print("action", oracle(observation), "Q-values", oracle.q_values(observation))

# %% NDPS imitates it in Rust, weighing each disagreement by the oracle's Q-values.
result = pirl.search("CartPole-v0", oracle, fitter="bayes", budget="smoke", seed=0)
print(result.rounded.show(), "reward", result.reward)

# %% Save it for the command line (`pirl search --oracle DIR`), or pickle it to other processes.
# oracle.save("cartpole-oracle"); pirl.load_oracle("cartpole-oracle")

# %% The paper's properties of its Aalborg program (section 5.5), proved with Z3.
aalborg = pirl.Program.parse((Path(__file__).resolve().parents[2] / "examples" / "policies" / "aalborg.pirl").read_text())
bounds = pirl.verify(
    aalborg,
    """
    assume forall i: 0 <= h_RPM[i] <= 1 and -1 <= h_TrackPos[i] <= 1
    prove -101.08 <= steer <= 101.08
    prove -54.53 < accel < 53.03
    """,
    bounds=True,
)
for goal in bounds.goals:
    print(goal["result"], goal["goal"])
for output in bounds.bounds:
    print(f"{output['quantity']} in [{output['low']}, {output['high']}]")

# %% A property that fails comes back with a history that breaks it, replayable as is.
refuted = pirl.verify(aalborg, "assume forall i: -1 <= h_TrackPos[i] <= 1\nprove |steer' - steer| < 0.11")
goal = refuted.goals[0]
track_pos = [s.lower() for s in refuted.sensors].index("trackpos")
print(goal["result"], "- TrackPos readings:", np.round(goal["readings"][track_pos], 4))
