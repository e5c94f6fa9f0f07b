"""pirl's neural oracles from Python: trained, saved, loaded, and called on observations."""

from __future__ import annotations

import copyreg
import os
import tempfile
from pathlib import Path
from typing import Optional, Union

from pirl import _pirl

PathLike = Union[str, "os.PathLike[str]"]


def train_oracle(
    env: str,
    *,
    algo: Optional[str] = None,
    config: Optional[str] = None,
    steps: Optional[int] = None,
    seed: int = 0,
    track: Optional[str] = None,
    dir: Optional[PathLike] = None,
    resume: bool = False,
    checkpoint_every: int = 10_000,
) -> "_pirl.NeuralOracle":
    """Trains a neural oracle on pirl environment ``env``, as ``pirl train-oracle`` does: a
    dueling double DQN for discrete actions, DDPG or TD3 for continuous ones.

    Args:
        env: the environment's id.
        algo: ``dqn``, ``ddpg`` or ``td3`` (default: the configuration's).
        config: a configuration file's TOML text (default: the one pirl ships for ``env``).
        steps: the environment-step budget, instead of the configuration's.
        seed: the run's seed: the same seed trains the same network.
        track: for ``Racing-v0``, the track to train on.
        dir: where checkpoints and the oracle go (default: a temporary directory, removed
            afterwards; call ``save`` to keep the oracle).
        resume: continue the run checkpointed in ``dir`` exactly where it stopped.
        checkpoint_every: environment steps between checkpoints.

    Returns:
        The ``NeuralOracle``: called on an observation it gives the greedy action; it has
        its ``evaluation`` (100 greedy episodes) and learning ``curve``; ``pirl.search``
        imitates it in Rust, weighing a DQN's mismatches by its Q-values as the paper does.

    Ctrl-C stops training at the end of the current episode, after a checkpoint, and raises
    ``KeyboardInterrupt``; with ``dir`` given, ``resume=True`` continues from there.
    """
    if dir is None:
        if resume:
            raise _pirl.PirlError("resume=True continues the run checkpointed in dir: give dir")
        with tempfile.TemporaryDirectory(prefix="pirl-oracle-") as scratch:
            return _pirl.train_oracle(env, scratch, algo, config, steps, seed, track, False, checkpoint_every)
    return _pirl.train_oracle(env, os.fspath(dir), algo, config, steps, seed, track, resume, checkpoint_every)


def load_oracle(dir: PathLike) -> "_pirl.NeuralOracle":
    """The oracle trained into ``dir`` (by ``train_oracle`` or ``pirl train-oracle``) or saved
    there."""
    return _pirl.load_oracle(os.fspath(dir))


def _saved_files(oracle: "_pirl.NeuralOracle") -> dict[str, bytes]:
    with tempfile.TemporaryDirectory(prefix="pirl-oracle-") as scratch:
        oracle.save(scratch)
        return {path.name: path.read_bytes() for path in Path(scratch).iterdir()}


def _from_saved_files(files: dict[str, bytes]) -> "_pirl.NeuralOracle":
    with tempfile.TemporaryDirectory(prefix="pirl-oracle-") as scratch:
        for name, data in files.items():
            (Path(scratch) / name).write_bytes(data)
        return _pirl.load_oracle(scratch)


def _reduce(oracle: "_pirl.NeuralOracle") -> tuple:
    return _from_saved_files, (_saved_files(oracle),)


# An oracle pickles as its saved files (the network, and what it was trained on), so that it
# can go to other processes: multiprocessing's, or Ray's tasks, whose pickler reads the same
# table. Its evaluation and learning curve stay behind.
copyreg.pickle(_pirl.NeuralOracle, _reduce)
