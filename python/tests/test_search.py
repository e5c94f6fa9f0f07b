"""NDPS from Python, on an environment pirl does not ship and an oracle written with NumPy."""

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.envs.classic_control.cartpole import CartPoleEnv

import pirl

SENSORS = ["x", "x_dot", "theta", "theta_dot"]


class LongPole(CartPoleEnv):
    """Gymnasium's cart-pole with a pole twice as long."""

    def __init__(self):
        super().__init__()
        self.length = 1.0
        self.polemass_length = self.masspole * self.length


def long_pole():
    return gymnasium.wrappers.TimeLimit(LongPole(), max_episode_steps=200)


WEIGHTS = np.array([0.0, 0.3, 8.0, 1.5])


def linear_oracle(observation):
    """A hand-set linear controller, in NumPy."""
    return int(observation @ WEIGHTS > 0)


def test_a_search_on_a_users_environment_and_oracle_reaches_the_oracles_return():
    steps = []
    result = pirl.search(
        long_pole,
        linear_oracle,
        sensors=SENSORS,
        fitter="bayes",
        max_return=200,
        seed=0,
        on_iteration=steps.append,
    )
    assert isinstance(result.program, pirl.Program)
    assert [s["iteration"] for s in steps] == [s["iteration"] for s in result.log]
    unseen = dict(episodes=50, seed=1000, sensors=SENSORS)
    program = pirl.evaluate(result.program, long_pole(), **unseen)["mean"]
    oracle = pirl.evaluate(
        "if 0.3 * peek(h_x_dot, -1) + 8 * peek(h_theta, -1) + 1.5 * peek(h_theta_dot, -1) > 0 then 1 else 0",
        long_pole(),
        **unseen,
    )["mean"]
    assert oracle == 200
    assert program >= 0.95 * oracle, result.program
    assert pirl.evaluate(result.rounded, long_pole(), **unseen)["mean"] >= 0.95 * oracle


def test_a_python_environments_search_finds_the_same_program_on_one_thread():
    script = textwrap.dedent(
        f"""
        import sys
        sys.path.insert(0, {str(Path(__file__).resolve().parent)!r})
        import test_search
        print(repr(test_search.search_once()))
        """
    )
    env = {**os.environ, "RAYON_NUM_THREADS": "1"}
    one = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=600)
    assert one.returncode == 0, one.stderr
    assert one.stdout.strip() == repr(search_once())


def search_once():
    """The smoke search on the long pole, as a one-thread process runs it."""
    found = pirl.search(long_pole, linear_oracle, sensors=SENSORS, budget="smoke", fitter="bayes", seed=5)
    return found.program.show(), found.reward


def test_the_same_seed_finds_the_same_program_on_pirls_own_environment():
    def run():
        return pirl.search("CartPole-v0", linear_oracle, budget="smoke", fitter="bayes", seed=3)

    first, second = run(), run()
    assert first.program == second.program and first.reward == second.reward
    assert first.stop in ("budget", "patience", "ceiling")


class PredictingModel:
    """What Stable-Baselines3's models offer: `predict(observation, deterministic)` giving the
    action and a recurrent state."""

    def __init__(self):
        self.deterministic = []

    def predict(self, observation, deterministic=False):
        self.deterministic.append(deterministic)
        return np.array(linear_oracle(observation)), None


def test_a_model_with_predict_is_asked_for_its_deterministic_action():
    model = PredictingModel()
    by_model = pirl.search("CartPole-v0", model, budget="smoke", fitter="bayes", seed=3)
    by_callable = pirl.search("CartPole-v0", linear_oracle, budget="smoke", fitter="bayes", seed=3)
    assert model.deterministic and all(model.deterministic)
    assert by_model.program == by_callable.program


def test_the_search_stops_when_the_hook_says_so_and_raises_the_oracles_errors():
    result = pirl.search(
        "CartPole-v0", linear_oracle, budget="smoke", fitter="bayes", on_iteration=lambda step: False
    )
    assert result.stop == "interrupted" and len(result.log) == 1

    def broken(observation):
        raise RuntimeError("the oracle's own failure")

    with pytest.raises(RuntimeError, match="the oracle's own failure"):
        pirl.search("CartPole-v0", broken, budget="smoke", fitter="bayes")
    with pytest.raises(pirl.PirlError, match="unknown fitter `z3`"):
        pirl.search("CartPole-v0", linear_oracle, fitter="z3")
    with pytest.raises(pirl.PirlError, match="name the 4 observation channels"):
        pirl.search(long_pole, linear_oracle)
    with pytest.raises(pirl.PirlError, match="say where episodes end"):
        pirl.search(LongPole, linear_oracle, sensors=SENSORS)
    with pytest.raises(pirl.PirlError, match="unknown override `iterations`"):
        pirl.search("CartPole-v0", linear_oracle, overrides={"iterations": 3})
    with pytest.raises(pirl.PirlError, match="override `window` must be a whole number up to"):
        pirl.search("CartPole-v0", linear_oracle, overrides={"window": 10**12})
    with pytest.raises(pirl.PirlError, match="`window` must be at most 10000"):
        pirl.search("CartPole-v0", linear_oracle, overrides={"window": 10**6})


def test_a_tuned_search_reports_its_tuning_as_one_more_step_and_does_no_worse():
    plain = pirl.search("CartPole-v0", linear_oracle, budget="smoke", fitter="bayes", seed=3)
    tuned = pirl.search(
        "CartPole-v0", linear_oracle, budget="smoke", fitter="bayes", seed=3, overrides={"tuning": 6}
    )
    assert len(tuned.log) == len(plain.log) + 1
    assert tuned.log[-1]["candidates"] == 6 and tuned.log[-1]["tuned"]
    assert tuned.reward >= plain.reward
    untuned = pirl.search(
        "CartPole-v0", linear_oracle, budget="smoke", fitter="bayes", seed=3, overrides={"tuning": 0}
    )
    assert untuned.program == plain.program


def test_ctrl_c_stops_a_search_and_the_session_searches_again():
    script = textwrap.dedent(
        """
        import signal
        import numpy as np
        import pirl

        # Python leaves SIGINT ignored if it started so (a background job of a shell).
        signal.signal(signal.SIGINT, signal.default_int_handler)

        started = False

        def oracle(observation):
            global started
            if not started:
                started = True
                print("searching", flush=True)
            return int(observation @ np.array([0.0, 0.3, 8.0, 1.5]) > 0)

        try:
            result = pirl.search("CartPole-v1", oracle, budget="paper", fitter="bayes")
            print("stopped:", result.stop, flush=True)
        except KeyboardInterrupt:
            print("stopped: KeyboardInterrupt", flush=True)
        again = pirl.search("CartPole-v0", oracle, budget="smoke", fitter="bayes")
        print("again:", again.stop, flush=True)
        """
    )
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "searching"
    child.send_signal(subprocess.signal.SIGINT)
    out, _ = child.communicate(timeout=300)
    assert child.returncode == 0
    lines = out.strip().splitlines()
    assert lines[0] in ("stopped: interrupted", "stopped: KeyboardInterrupt"), out
    assert lines[1] in ("again: budget", "again: patience", "again: ceiling"), out
