"""Many searches at once: cells of environment × fitter × seed, each training its oracle and
searching, run one after another or as Ray tasks (on this machine or a Ray cluster), with the
same programs either way.

A cell is self-contained: its oracle is trained inside it from the cell's seed (training is
deterministic, so two cells of one environment and seed train the same network), and nothing
is shared between cells but their description, so any machine with pirl installed can run
any cell. Table 6 of the paper is six such cells:

>>> from pirl import sweep
>>> cells = sweep.table6(quick=True)
>>> [(c.env, c.fitter) for c in cells][:2]
[('Acrobot-v1', 'smt'), ('Acrobot-v1', 'bayes')]
>>> rows = sweep.run(cells, executor="ray")      # doctest: +SKIP

``pirl reproduce table6`` finds the same programs (``table6.json``'s ``unrounded``).
"""

from __future__ import annotations

import dataclasses
from typing import Any, Optional, Sequence

from pirl._oracle import train_oracle
from pirl._search import search

#: Table 6's environments, in the order of its columns.
TABLE6_ENVS = ("Acrobot-v1", "CartPole-v0", "MountainCar-v0")
#: Table 6's search rows: NDPS-SMT, then NDPS-BOPT.
TABLE6_FITTERS = ("smt", "bayes")


@dataclasses.dataclass(frozen=True)
class Cell:
    """One search of a sweep: its environment, fitter, seed and budget, and its oracle's
    training budget."""

    #: A pirl environment with a shipped oracle configuration (``pirl.train_oracle``).
    env: str
    #: ``smt`` or ``bayes``.
    fitter: str = "smt"
    #: The seed of the oracle's training and of the search.
    seed: int = 0
    #: The search's budget: ``paper``, ``quick`` or ``smoke``.
    budget: str = "paper"
    #: Environment steps to train the oracle for (default: its configuration's).
    oracle_steps: Optional[int] = None


def table6(seed: int = 0, quick: bool = False) -> list[Cell]:
    """Table 6's six searches, as ``pirl reproduce table6`` runs them (``--quick``: oracles of
    3,000 steps and smoke searches, a pipeline check whose numbers mean nothing)."""
    budget, steps = ("smoke", 3_000) if quick else ("paper", None)
    return [Cell(env, fitter, seed, budget, steps) for env in TABLE6_ENVS for fitter in TABLE6_FITTERS]


def grid(
    envs: Sequence[str], fitters: Sequence[str] = TABLE6_FITTERS, seeds: Sequence[int] = (0,), **fields: Any
) -> list[Cell]:
    """Every combination of ``envs``, ``fitters`` and ``seeds``, with ``fields`` (``budget``,
    ``oracle_steps``) the same for all."""
    return [Cell(env, fitter, seed, **fields) for env in envs for fitter in fitters for seed in seeds]


def run_cell(cell: Cell) -> dict[str, Any]:
    """Trains the cell's oracle and runs its search: a dict of the cell's fields, the
    ``program`` and ``rounded`` program as text, their ``reward`` on the search's episodes,
    why it ``stop``-ped, its ``iterations`` and the ``oracle_return`` (100 greedy episodes)."""
    oracle = train_oracle(cell.env, steps=cell.oracle_steps, seed=cell.seed)
    found = search(cell.env, oracle, fitter=cell.fitter, budget=cell.budget, seed=cell.seed)
    return {
        **dataclasses.asdict(cell),
        "program": found.program.show(),
        "rounded": found.rounded.show(),
        "reward": found.reward,
        "stop": found.stop,
        "iterations": len(found.log),
        "oracle_return": (oracle.evaluation or {}).get("mean"),
    }


def run(
    cells: Sequence[Cell],
    *,
    executor: str = "serial",
    ray_address: Optional[str] = None,
    cpus_per_cell: float = 1,
) -> list[dict[str, Any]]:
    """Runs every cell and returns their rows (``run_cell``'s), in the cells' order.

    ``executor="serial"`` runs them here, one after another; ``executor="ray"`` runs each as
    a Ray task holding ``cpus_per_cell`` CPUs, on the Ray instance already started, else on
    the cluster at ``ray_address`` (``"auto"``: the one this machine belongs to), else on a
    local instance started for the sweep and stopped after it. Each search spreads over the
    threads of the machine it lands on; its program does not depend on how many there are.
    """
    if executor == "serial":
        return [run_cell(cell) for cell in cells]
    if executor != "ray":
        raise ValueError(f"unknown executor `{executor}`; known: serial, ray")
    import ray

    started_here = not ray.is_initialized()
    if started_here:
        ray.init(address=ray_address, include_dashboard=False, log_to_driver=False)
    try:
        task = ray.remote(num_cpus=cpus_per_cell)(run_cell)
        return ray.get([task.remote(cell) for cell in cells])
    finally:
        if started_here:
            ray.shutdown()
