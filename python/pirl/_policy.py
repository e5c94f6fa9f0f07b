"""Programs as policies on Gymnasium observations, and their returns over seeded episodes."""

from __future__ import annotations

from typing import Any, Optional, Sequence, Union

import gymnasium
import numpy as np
from gymnasium import spaces

from pirl import _pirl
from pirl._env import PirlEnv
from pirl._pirl import Program


def _program(program: Union[Program, str]) -> Program:
    return program if isinstance(program, Program) else Program.parse(program)


class ProgramPolicy:
    """A program acting on an environment's observations, keeping the history window it reads.

    Call it with each observation of an episode in turn; the first after :meth:`reset` (or
    after construction) fills the whole window, as pirl's rollouts start. For one of pirl's
    environments the sensor and action names are the environment's; for any other Gymnasium
    environment give them: ``sensors`` names the observation's channels in order (the names
    the program reads, ``h_<name>``), and ``actions`` names a ``Box`` action space's outputs
    (default ``a0``, ``a1``, …; a program of one unnamed output drives a one-output space).
    Continuous actions are clipped to the action space's bounds and cast to its dtype.
    """

    def __init__(
        self,
        program: Union[Program, str],
        env: gymnasium.Env,
        *,
        sensors: Optional[Sequence[str]] = None,
        actions: Optional[Sequence[str]] = None,
    ) -> None:
        self.program = _program(program)
        inner = env.unwrapped
        space = env.action_space
        if isinstance(inner, PirlEnv):
            sensors = inner.sensors if sensors is None else sensors
            actions = inner.actions if actions is None else actions
        if sensors is None:
            raise _pirl.BindError(
                "name the observation's channels: ProgramPolicy(program, env, sensors=[...])"
            )
        if isinstance(space, spaces.Discrete):
            if space.start != 0:
                raise _pirl.BindError("a program's discrete actions count from 0")
            names = [f"a{i}" for i in range(int(space.n))] if actions is None else list(actions)
            continuous = False
        elif isinstance(space, spaces.Box) and len(space.shape) == 1:
            names = [f"a{i}" for i in range(space.shape[0])] if actions is None else list(actions)
            continuous = True
        else:
            raise _pirl.BindError(f"a program acts in a Discrete or one-dimensional Box space, not {space}")
        self._space = space
        self._native = _pirl.NativePolicy(self.program, list(sensors), names, continuous)

    @property
    def window(self) -> int:
        """How many observations the program sees."""
        return self._native.window

    def reset(self) -> None:
        """Forgets the history: the next observation starts an episode."""
        self._native.reset()

    def __call__(self, observation: Any) -> Any:
        """The action for ``observation``, the next of the episode."""
        action = self._native.act(np.asarray(observation, dtype=np.float64).reshape(-1))
        if isinstance(self._space, spaces.Box):
            return np.clip(action, self._space.low, self._space.high).astype(self._space.dtype)
        return action


def evaluate(
    program: Union[Program, str],
    env: Union[str, gymnasium.Env, None] = None,
    episodes: int = 100,
    seed: int = 0,
    **options: Any,
) -> dict[str, Any]:
    """``program``'s returns over ``episodes`` episodes, episode ``i`` seeded from ``seed``
    and ``i`` as ``pirl eval`` seeds it: a dict of ``returns``, ``lengths``, ``mean``,
    ``std``, ``min`` and ``max``.

    ``env`` is a pirl environment's id (default: the program header's ``env``), played in
    Rust across threads with ``options``; or any Gymnasium environment, played here one
    episode after another (give ``sensors`` and ``actions`` in ``options`` as
    :class:`ProgramPolicy` takes them). Both give the same returns for a pirl environment.
    """
    program = _program(program)
    if env is None or isinstance(env, str):
        return _pirl.evaluate(program, env, episodes, seed, **options)
    if not 1 <= episodes <= 1_000_000:
        raise _pirl.PirlError("`episodes` must be a whole number from 1 to 1000000")
    policy = ProgramPolicy(program, env, **options)
    returns, lengths = [], []
    for i in range(episodes):
        observation, _ = env.reset(seed=_pirl.episode_seed(seed, i))
        policy.reset()
        total, length, done = 0.0, 0, False
        while not done:
            observation, reward, terminated, truncated, _ = env.step(policy(observation))
            total += float(reward)
            length += 1
            done = terminated or truncated
        returns.append(total)
        lengths.append(length)
    values = np.array(returns)
    return {
        "returns": returns,
        "lengths": lengths,
        "mean": float(values.mean()),
        "std": float(values.std()),
        "min": float(values.min()),
        "max": float(values.max()),
    }
