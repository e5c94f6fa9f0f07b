"""pirl's environments as Gymnasium environments."""

import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import pirl

IDS = [entry["id"] for entry in pirl.envs()]


def test_every_environment_is_registered_with_gymnasium():
    assert IDS == [
        "CartPole-v0",
        "CartPole-v1",
        "Acrobot-v1",
        "MountainCar-v0",
        "MountainCarContinuous-v0",
        "Pendulum-v1",
        "Racing-v0",
    ]
    for env_id in IDS:
        assert f"pirl/{env_id}" in gymnasium.registry


@pytest.mark.parametrize("env_id", IDS)
def test_gymnasiums_checker_passes(env_id):
    with warnings.catch_warnings():
        # Advice, not failures: pendulum's torque is not in [-1, 1], some racing readings are
        # unbounded, and an environment without a spec has no render modes to try.
        warnings.simplefilter("ignore")
        check_env(pirl.make(env_id), skip_render_check=True)
        check_env(gymnasium.make(f"pirl/{env_id}").unwrapped, skip_render_check=True)


def test_the_racing_options_reach_the_race_and_its_readings_reach_info():
    env = gymnasium.make("pirl/Racing-v0", track="aalborg", laps=1, brake=False)
    assert env.unwrapped.actions == ["steer", "accel"]
    assert env.action_space.shape == (2,)
    observation, info = env.reset(seed=0)
    assert observation.dtype == np.float64
    assert info["curLapTime"] < 0, "the race starts with TORCS's countdown"
    assert len(info["track"]) == 19 and info["laps"] == [] and info["crashed_at"] is None
    for _ in range(200):
        observation, reward, terminated, truncated, info = env.step([0.0, 1.0])
    assert info["speedX"] > 30 and info["distRaced"] > 5 and info["gear"] >= 1


def test_a_seed_repeats_its_episode_and_another_seed_does_not():
    def episode(seed):
        env = pirl.make("Acrobot-v1")
        observations = [env.reset(seed=seed)[0]]
        for t in range(50):
            observations.append(env.step(t % 3)[0])
        return np.array(observations)

    assert np.array_equal(episode(7), episode(7))
    assert not np.array_equal(episode(7), episode(8))


def test_episodes_are_truncated_at_the_step_limit():
    env = pirl.make("Pendulum-v1", max_steps=20)
    env.reset(seed=0)
    flags = [env.step([0.0])[3] for _ in range(20)]
    assert flags == [False] * 19 + [True]


def test_bad_input_is_a_clear_error():
    with pytest.raises(pirl.PirlError, match="unknown environment `Nope-v0`; known: CartPole-v0"):
        pirl.make("Nope-v0")
    with pytest.raises(pirl.PirlError, match="unknown option `tracks`; known: max_steps, track"):
        pirl.make("Racing-v0", tracks="aalborg")
    with pytest.raises(pirl.PirlError, match="option `laps` must be a positive whole number"):
        pirl.make("Racing-v0", laps="three")
    with pytest.raises(pirl.PirlError, match="track"):
        pirl.make("Racing-v0", track="no-such-track")
    env = pirl.make("CartPole-v1")
    with pytest.raises(pirl.StepError, match="before reset"):
        env.step(0)
    env.reset(seed=0)
    with pytest.raises(pirl.StepError, match="action 2 is not one of 0..2"):
        env.step(2)
    with pytest.raises(pirl.StepError, match="whole number"):
        env.step("left")
    race = pirl.make("Racing-v0")
    race.reset(seed=0)
    with pytest.raises(pirl.StepError, match="the action has 1 values; this environment takes 3"):
        race.step([0.0])
    assert issubclass(pirl.PirlError, ValueError)


def test_the_catalog_describes_sensors_and_tracks():
    names = [s["name"] for s in pirl.sensors("Racing-v0")]
    assert "trackPos" in names and "rpm" in names
    tracks = {t["name"]: t for t in pirl.tracks()}
    assert set(tracks) == {"g-track-1", "g-track-2", "aalborg", "alpine-2", "eroad", "ruudskogen"}
    assert tracks["aalborg"]["role"] == "training" and tracks["aalborg"]["length_m"] > 2000
