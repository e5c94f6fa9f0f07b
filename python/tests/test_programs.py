"""Programs from Python: text, JSON, policies on Gymnasium observations, evaluation."""

import json
import pickle
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import gymnasium
import numpy as np
import pytest

import pirl


def test_a_program_prints_in_both_notations_and_parses_back(example):
    program = pirl.Program.parse(example("aalborg.pirl"))
    assert program.env == "Racing-v0" and program.window == 5
    assert program.outputs == ["steer", "accel"]
    appendix = program.show(style="appendix")
    assert "hd(tl(h_TrackPos))" in appendix
    assert pirl.Program.parse(appendix) == program
    assert pirl.Program.parse(program.show()) == program
    assert pickle.loads(pickle.dumps(program)) == program
    assert json.loads(program.to_json())["outputs"][0]["name"] == "steer"


def test_a_malformed_program_says_where():
    with pytest.raises(pirl.ParseError, match="^1:"):
        pirl.Program.parse("if peek(h_x, -1) > then 1 else 0")
    with pytest.raises(pirl.PirlError, match="unknown style"):
        pirl.Program.parse("1").show(style="latex")


def test_a_policy_keeps_its_window_and_starts_each_episode_full():
    env = pirl.make("CartPole-v1")
    # The pole's angle two steps ago, compared with now: the first observation of an episode
    # fills the window, so at first both are the same reading.
    policy = pirl.ProgramPolicy("if peek(h_theta, -1) - peek(h_theta, -2) > 0 then 1 else 0", env)
    assert policy.window == 5
    assert policy(np.array([0, 0, 0.1, 0])) == 0
    assert policy(np.array([0, 0, 0.2, 0])) == 1
    assert policy(np.array([0, 0, 0.1, 0])) == 0
    policy.reset()
    assert policy(np.array([0, 0, 0.3, 0])) == 0


def test_a_policy_that_reads_a_missing_sensor_names_the_sensors():
    with pytest.raises(pirl.BindError, match="the sensors are x, x_dot, theta, theta_dot"):
        pirl.ProgramPolicy("if peek(h_speed, -1) > 0 then 1 else 0", pirl.make("CartPole-v1"))
    with pytest.raises(pirl.BindError, match="name the observation"):
        pirl.ProgramPolicy("1", gymnasium.make("CartPole-v1"))


@pytest.mark.parametrize("name, env_id", [("cartpole.pirl", "CartPole-v1"), ("mountaincar.pirl", "MountainCar-v0")])
def test_evaluation_in_rust_and_in_python_agree(example, name, env_id):
    program = pirl.Program.parse(example(name))
    in_rust = pirl.evaluate(program, env_id, episodes=8, seed=3)
    in_python = pirl.evaluate(program, pirl.make(env_id), episodes=8, seed=3)
    assert in_rust["returns"] == in_python["returns"]
    assert in_rust["lengths"] == in_python["lengths"]
    assert in_rust["mean"] == pytest.approx(np.mean(in_rust["returns"]))


def test_the_papers_aalborg_program_laps_aalborg_from_python_as_in_rust(example):
    env = pirl.make("Racing-v0", track="aalborg", laps=1, brake=False)
    policy = pirl.ProgramPolicy(example("aalborg.pirl"), env)
    observation, info = env.reset(seed=0)
    total, steps, done = 0.0, 0, False
    while not done:
        observation, reward, terminated, truncated, info = env.step(policy(observation))
        total, steps, done = total + reward, steps + 1, terminated or truncated
    # Real TORCS laps it in 2:37.28 on average over three laps.
    assert len(info["laps"]) == 1 and 150 < info["laps"][0] < 165 and info["crashed_at"] is None
    in_rust = pirl.evaluate(example("aalborg.pirl"), "Racing-v0", episodes=1, track="aalborg", laps=1, brake=False)
    assert in_rust["returns"] == [total] and in_rust["lengths"] == [steps]


def test_a_program_drives_a_gymnasium_environment_pirl_does_not_ship(example):
    # Gymnasium's own CartPole, its channels named as pirl names them.
    env = gymnasium.make("CartPole-v1")
    result = pirl.evaluate(
        example("cartpole.pirl"), env, episodes=5, seed=0, sensors=["x", "x_dot", "theta", "theta_dot"]
    )
    ours = pirl.evaluate(example("cartpole.pirl"), "CartPole-v1", episodes=100)
    assert len(result["returns"]) == 5 and min(result["returns"]) > 0
    assert result["mean"] == pytest.approx(ours["mean"], rel=0.5)


def test_ctrl_c_stops_a_long_evaluation_within_seconds():
    script = textwrap.dedent(
        """
        import signal
        import pirl

        # Python leaves SIGINT ignored if it started so (a background job of a shell).
        signal.signal(signal.SIGINT, signal.default_int_handler)
        program = pirl.Program.parse(open("examples/policies/aalborg.pirl").read())
        print("evaluating", flush=True)
        try:
            pirl.evaluate(program, episodes=100_000, track="aalborg")
        except KeyboardInterrupt:
            print("interrupted", flush=True)
        print(pirl.evaluate("if peek(h_theta, -1) > 0 then 1 else 0", "CartPole-v1", episodes=3)["mean"] > 0)
        """
    )
    root = Path(__file__).resolve().parents[2]
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, cwd=root)
    assert child.stdout.readline().strip() == "evaluating"
    time.sleep(0.5)
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=120)
    assert child.returncode == 0 and out.split() == ["interrupted", "True"], out
