"""The sweep recipe: cells run as Ray tasks give the programs the serial run gives."""

import pytest

import pirl
from pirl import sweep


def test_table6_is_six_cells_of_three_environments_and_two_fitters():
    cells = sweep.table6()
    assert len(cells) == 6 and {c.budget for c in cells} == {"paper"}
    assert [(c.env, c.fitter) for c in cells[:2]] == [("Acrobot-v1", "smt"), ("Acrobot-v1", "bayes")]
    assert {(c.budget, c.oracle_steps) for c in sweep.table6(quick=True)} == {("smoke", 3000)}
    assert len(sweep.grid(["CartPole-v0"], seeds=[0, 1, 2], budget="smoke")) == 6


def test_ray_tasks_find_the_same_programs_as_the_serial_run():
    ray = pytest.importorskip("ray")
    cells = [c for c in sweep.table6(quick=True) if c.env != "Acrobot-v1"]
    cells += sweep.grid(["CartPole-v0"], ["bayes"], seeds=[7], budget="smoke", oracle_steps=3000)
    serial = sweep.run(cells)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        parallel = sweep.run(cells, executor="ray")
    finally:
        ray.shutdown()
    assert parallel == serial
    for row in serial:
        assert pirl.Program.parse(row["program"]).env == row["env"]


def test_an_unknown_executor_says_so():
    with pytest.raises(ValueError, match="unknown executor `dask`"):
        sweep.run([], executor="dask")
