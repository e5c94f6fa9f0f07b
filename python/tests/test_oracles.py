"""pirl's neural oracles from Python: trained, saved, loaded, called, and imitated."""

import pickle
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import pirl


@pytest.fixture(scope="module")
def oracle():
    return pirl.train_oracle("CartPole-v0", steps=3000, seed=1)


def test_a_trained_oracle_acts_on_observations_and_records_its_training(oracle):
    assert (oracle.env, oracle.algo, oracle.seed) == ("CartPole-v0", "dqn", 1)
    assert 0 < oracle.steps <= 3000
    assert oracle.evaluation["episodes"] == 100 and oracle.curve
    observation = np.array([0.0, 0.1, 0.05, -0.2], dtype=np.float32)
    action = oracle(observation)
    q = oracle.q_values(observation)
    assert action in (0, 1) and q.shape == (2,) and action == int(np.argmax(q))
    with pytest.raises(pirl.PirlError, match="reads 4 observation values, not 3"):
        oracle(np.zeros(3))


def test_the_same_seed_trains_the_same_network_and_a_saved_one_loads_back(oracle, tmp_path):
    again = pirl.train_oracle("CartPole-v0", steps=3000, seed=1, dir=tmp_path / "run")
    observations = np.random.default_rng(0).normal(size=(20, 4))
    assert all(np.array_equal(oracle.q_values(o), again.q_values(o)) for o in observations)
    oracle.save(tmp_path / "saved")
    loaded = pirl.load_oracle(tmp_path / "saved")
    assert loaded.evaluation is None and loaded.steps == oracle.steps
    assert all(np.array_equal(oracle.q_values(o), loaded.q_values(o)) for o in observations)


def test_a_search_imitates_a_trained_oracle_in_rust(oracle):
    result = pirl.search("CartPole-v0", oracle, budget="smoke", fitter="bayes", seed=0)
    assert result.program.env == "CartPole-v0" and result.log
    with pytest.raises(pirl.PirlError, match="does not fit"):
        pirl.search("MountainCar-v0", oracle, budget="smoke", fitter="bayes")


def test_bad_training_input_says_what(tmp_path):
    with pytest.raises(pirl.PirlError, match="no default oracle configuration for `CartPole-v1`"):
        pirl.train_oracle("CartPole-v1")
    with pytest.raises(pirl.PirlError, match="unknown algo `ppo`"):
        pirl.train_oracle("CartPole-v0", algo="ppo")
    with pytest.raises(pirl.PirlError, match="steps and checkpoint_every must be at least 1"):
        pirl.train_oracle("CartPole-v0", steps=0)
    with pytest.raises(pirl.PirlError, match="give dir"):
        pirl.train_oracle("CartPole-v0", resume=True)
    with pytest.raises(pirl.PirlError, match="needs the directory of a checkpointed run"):
        pirl.train_oracle("CartPole-v0", resume=True, dir=tmp_path)
    with pytest.raises(pirl.PirlError, match="the configuration"):
        pirl.train_oracle("CartPole-v0", config="algo = 3")
    with pytest.raises(pirl.PirlError):
        pirl.load_oracle(tmp_path / "nothing")


def test_an_oracle_pickles_with_its_network_and_environment(oracle):
    copy = pickle.loads(pickle.dumps(oracle))
    assert (copy.env, copy.algo, copy.steps, copy.env_options) == (oracle.env, oracle.algo, oracle.steps, {})
    observation = np.array([0.01, -0.2, 0.03, 0.1])
    assert np.array_equal(copy.q_values(observation), oracle.q_values(observation))
    acrobot = pirl.train_oracle("Acrobot-v1", steps=500)
    assert acrobot.env_options == {"max_steps": 200}


def test_ctrl_c_stops_training_after_a_checkpoint_and_resume_finishes_it(tmp_path):
    script = textwrap.dedent(
        f"""
        import signal
        import pirl

        # Python leaves SIGINT ignored if it started so (a background job of a shell).
        signal.signal(signal.SIGINT, signal.default_int_handler)
        print("training", flush=True)
        try:
            pirl.train_oracle("MountainCar-v0", steps=10**8, dir={str(tmp_path)!r}, checkpoint_every=1000)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
        oracle = pirl.train_oracle("MountainCar-v0", steps=1, dir={str(tmp_path)!r}, resume=True)
        print("resumed", oracle.evaluation["episodes"], flush=True)
        """
    )
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "training"
    # Into the training run, past its first checkpoint.
    deadline = time.monotonic() + 120
    while not (tmp_path / "train-state.json").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    child.send_signal(subprocess.signal.SIGINT)
    out, _ = child.communicate(timeout=300)
    assert child.returncode == 0, out
    lines = out.strip().splitlines()
    assert lines == ["interrupted", "resumed 100"], out


def test_a_directory_another_run_is_training_into_is_refused(tmp_path):
    fcntl = pytest.importorskip("fcntl")
    with open(tmp_path / ".pirl.lock", "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
        with pytest.raises(pirl.PirlError, match="another run is writing into"):
            pirl.train_oracle("CartPole-v0", steps=500, dir=tmp_path)
    assert pirl.train_oracle("CartPole-v0", steps=500, dir=tmp_path).env == "CartPole-v0"
