"""Many of pirl's environments stepped together in Rust, as a Gymnasium vector environment."""

from __future__ import annotations

from typing import Any, Optional

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from pirl import _pirl
from pirl._env import _spaces


class PirlVectorEnv(VectorEnv):
    """``num_envs`` copies of one pirl environment, stepped together in Rust (across threads
    where a step is worth it, as a race's is), with the Python interpreter's lock released.

    Episodes restart as Gymnasium's vector environments restart them by default
    (``AutoresetMode.NEXT_STEP``): the step after an episode ends resets that environment and
    returns its first observation, with a reward of 0. ``reset(seed=s)`` seeds environment
    ``i`` with ``s + i``, so it starts as ``pirl.make(env_id).reset(seed=s + i)`` does.
    Observations, rewards and flags come back as fresh NumPy arrays each step, filled in
    Rust; ``info`` is empty.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, env_id: str, num_envs: int = 1, **options: Any) -> None:
        options.pop("render_mode", None)
        self._native = _pirl.NativeVecEnv(env_id, num_envs, **options)
        self.num_envs = num_envs
        probe = _pirl.NativeEnv(env_id, **options)
        self.single_observation_space, self.single_action_space = _spaces(probe)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self._discrete = probe.action_kind == "discrete"
        self.env_id: str = probe.id
        self.sensors: list[str] = probe.observation_names
        self.actions: list[str] = probe.action_names

    def reset(
        self, *, seed: Optional[int] = None, options: Optional[dict[str, Any]] = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        if seed is not None and not isinstance(seed, (int, np.integer)):
            raise _pirl.PirlError("seed the environments with one integer: environment i gets seed + i")
        if seed is not None and seed < 0:
            raise _pirl.PirlError(f"the seed must be a non-negative integer, not {seed}")
        return self._native.reset(None if seed is None else int(seed)), {}

    def step(
        self, actions: Any
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        dtype = np.int64 if self._discrete else np.float64
        observations, rewards, terminated, truncated = self._native.step(np.asarray(actions, dtype=dtype))
        return observations, rewards, terminated, truncated, {}


def make_vec(env_id: str, num_envs: int, **options: Any) -> PirlVectorEnv:
    """``num_envs`` environments ``env_id`` with ``options`` (as :func:`pirl.make` takes
    them), stepped together in Rust."""
    return PirlVectorEnv(env_id, num_envs, **options)
