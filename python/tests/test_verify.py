"""Verification from Python, as `pirl verify` does it."""

import pytest

import pirl

PROPERTIES = __import__("pathlib").Path(__file__).resolve().parents[2] / "examples" / "properties"


def test_the_papers_bounds_hold_for_its_aalborg_program(example):
    result = pirl.verify(example("aalborg.pirl"), (PROPERTIES / "bounds.prop").read_text(), bounds=True)
    assert result.proved and not result.contradictory
    assert [goal["result"] for goal in result.goals] == ["proved", "proved"]
    assert result.window == 5 and sorted(s.lower() for s in result.sensors) == ["rpm", "trackpos"]
    steer = next(r for r in result.bounds if r["quantity"] == "steer")
    assert (steer["low"], steer["high"]) == (-101.08, 101.08)
    assert steer["low_kind"] == steer["high_kind"] == "attained"


def test_a_refuted_goal_comes_with_a_history_that_violates_it():
    result = pirl.verify(
        "peek(h_x, -1) * 2",
        "assume forall i: -1 <= h_x[i] <= 1\nprove out <= 1.5",
        smoothness=True,
    )
    assert not result.proved
    (goal,) = result.goals
    assert goal["result"] == "counterexample" and goal["replay_violates"]
    assert goal["outputs"][0] > 1.5 and len(goal["readings"]) == 1
    (change,) = result.smoothness
    assert (change["low"], change["high"]) == (-4.0, 4.0)


def test_sensors_come_from_the_environment_or_the_list_given():
    program = pirl.Program.parse("if peek(h2, -1) > 0 then 1 else 0")
    with pytest.raises(pirl.PirlError, match="`h2` names a sensor by position"):
        pirl.verify(program, bounds=True)
    assert pirl.verify(program, bounds=True, env="CartPole-v1").sensors == ["x", "x_dot", "theta", "theta_dot"]
    assert pirl.verify(program, bounds=True, sensors=["a", "b", "c"]).bounds[0]["high"] == 1


def test_bad_input_says_what_and_where():
    with pytest.raises(pirl.PirlError, match="^the property:2:"):
        pirl.verify("peek(h_x, -1)", "assume h_x[0] >= 0\nprove out <=")
    with pytest.raises(pirl.PirlError, match="nothing to do"):
        pirl.verify("peek(h_x, -1)")
    with pytest.raises(pirl.PirlError, match="unknown environment"):
        pirl.verify("peek(h_x, -1)", bounds=True, env="Nope-v0")
