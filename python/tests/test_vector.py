"""Vector environments stepped in Rust against the same environments stepped one by one."""

import gymnasium
import numpy as np
import pytest

import pirl


def one_by_one(env_id, num_envs, seed, actions, **options):
    """What `num_envs` single environments give for the same actions, restarted as
    Gymnasium's NEXT_STEP autoreset restarts them."""
    envs = [pirl.make(env_id, **options) for _ in range(num_envs)]
    observations = [env.reset(seed=seed + i)[0] for i, env in enumerate(envs)]
    ended = [False] * num_envs
    steps = [np.array(observations)]
    for row in actions:
        results = []
        for i, env in enumerate(envs):
            if ended[i]:
                ended[i] = False
                results.append((env.reset()[0], 0.0, False, False))
                continue
            observation, reward, terminated, truncated, _ = env.step(row[i])
            ended[i] = terminated or truncated
            results.append((observation, reward, terminated, truncated))
        steps.append(tuple(np.array(column) for column in zip(*results)))
    return steps


def vectorised(env_id, num_envs, seed, actions, **options):
    envs = pirl.make_vec(env_id, num_envs, **options)
    steps = [envs.reset(seed=seed)[0]]
    for row in actions:
        steps.append(envs.step(row)[:4])
    return steps


@pytest.mark.parametrize(
    "env_id, options, num_envs, length",
    [
        ("CartPole-v1", {}, 5, 120),
        ("MountainCar-v0", {"max_steps": 30}, 3, 70),
        ("Pendulum-v1", {"max_steps": 25}, 2, 60),
        # A race's steps are spread over threads.
        ("Racing-v0", {"max_steps": 40, "random_start": True}, 4, 100),
    ],
)
def test_a_vector_steps_as_its_environments_would_one_by_one(env_id, options, num_envs, length):
    envs = pirl.make_vec(env_id, num_envs, **options)
    assert envs._native.parallel == (env_id == "Racing-v0")
    space = envs.action_space
    space.seed(1)
    actions = [space.sample() for _ in range(length)]
    expected = one_by_one(env_id, num_envs, 11, actions, **options)
    got = vectorised(env_id, num_envs, 11, actions, **options)
    assert np.array_equal(expected[0], got[0])
    resets = 0
    for want, have in zip(expected[1:], got[1:]):
        for a, b in zip(want, have):
            assert np.array_equal(a, b)
        resets += int(np.sum(want[2] | want[3]))
    assert resets > 0, "the episodes should end and restart within the test"


def test_gymnasium_makes_pirls_vector_environment():
    envs = gymnasium.make_vec("pirl/CartPole-v1", num_envs=8, vectorization_mode="vector_entry_point")
    observations, _ = envs.reset(seed=0)
    assert observations.shape == (8, 4) and observations.dtype == np.float32
    observations, rewards, terminated, truncated, _ = envs.step(np.ones(8, dtype=np.int64))
    assert rewards.tolist() == [1.0] * 8 and not terminated.any() and not truncated.any()


def test_bad_actions_name_the_environment():
    envs = pirl.make_vec("CartPole-v1", 3)
    with pytest.raises(pirl.StepError, match="call reset"):
        envs.step([0, 0, 0])
    envs.reset(seed=0)
    with pytest.raises(pirl.StepError, match="2 actions for 3 environments"):
        envs.step([0, 0])
    with pytest.raises(pirl.StepError, match="environment 1: action 5"):
        envs.step([0, 5, 0])
    with pytest.raises(pirl.PirlError, match="num_envs"):
        pirl.make_vec("CartPole-v1", 0)
