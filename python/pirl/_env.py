"""pirl's environments as Gymnasium environments."""

from __future__ import annotations

from typing import Any, Optional, SupportsFloat

import gymnasium
import numpy as np
from gymnasium import spaces

from pirl import _pirl


def _spaces(native: Any) -> tuple[spaces.Box, spaces.Space]:
    """The Gymnasium spaces of a native environment: observations in its dtype, and either
    ``Discrete`` actions or a float64 ``Box`` of outputs (pirl's environments act in float64:
    a race driven by float32 actions is another race)."""
    dtype = np.dtype(native.dtype)
    observation = spaces.Box(
        low=np.array(native.observation_low, dtype=dtype),
        high=np.array(native.observation_high, dtype=dtype),
        dtype=dtype,
    )
    if native.action_kind == "discrete":
        action: spaces.Space = spaces.Discrete(len(native.action_names))
    else:
        action = spaces.Box(
            low=np.array(native.action_low, dtype=np.float64),
            high=np.array(native.action_high, dtype=np.float64),
            dtype=np.float64,
        )
    return observation, action


class PirlEnv(gymnasium.Env):
    """One of pirl's environments (``CartPole-v1``, ``Acrobot-v1``, ``MountainCar-v0``,
    ``Pendulum-v1``, ``Racing-v0``, …), stepped in Rust.

    Options are keyword arguments: ``max_steps`` for every environment; ``track``, ``laps``,
    ``brake``, ``random_start`` and ``grip`` for ``Racing-v0``. Episodes are truncated at the
    environment's step limit (Gymnasium's, or ``max_steps``) by the environment itself.

    The dynamics are Gymnasium 1.4.0's to float64 (classic control) and TORCS's car on
    TORCS's tracks (racing). Initial states are drawn from pirl's own seeded generator, so
    ``reset(seed=s)`` starts where pirl's CLI and searches start with seed ``s``, not where
    Gymnasium's NumPy generator would.

    Attributes:
        sensors: the observation's channel names, as programs read them (``h_theta_dot``).
        actions: the action names: one per discrete action, or one per continuous output.
    """

    metadata = {"render_modes": []}

    def __init__(self, env_id: str, render_mode: Optional[str] = None, **options: Any) -> None:
        if render_mode is not None:
            raise _pirl.PirlError(f"pirl's environments do not render (render_mode={render_mode!r})")
        self._native = _pirl.NativeEnv(env_id, **options)
        self.env_id: str = self._native.id
        self.sensors: list[str] = self._native.observation_names
        self.actions: list[str] = self._native.action_names
        self.observation_space, self.action_space = _spaces(self._native)
        self._discrete = self._native.action_kind == "discrete"
        self._racing = self.env_id == "Racing-v0"

    @property
    def max_steps(self) -> int:
        """Steps after which an episode is truncated (a race's include TORCS's countdown)."""
        return self._native.max_steps

    def reset(
        self, *, seed: Optional[int] = None, options: Optional[dict[str, Any]] = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        if seed is not None and seed < 0:
            raise _pirl.PirlError(f"the seed must be a non-negative integer, not {seed}")
        observation = self._native.reset(seed)
        return observation, self._info()

    def step(self, action: Any) -> tuple[np.ndarray, SupportsFloat, bool, bool, dict[str, Any]]:
        if not self._discrete:
            action = np.asarray(action, dtype=np.float64).reshape(-1)
        observation, reward, terminated, truncated = self._native.step(action)
        return observation, reward, terminated, truncated, self._info()

    def _info(self) -> dict[str, Any]:
        """For a race, every SCR reading (SCR's names and units) and the race so far."""
        return (self._native.readings() or {}) if self._racing else {}


def make(env_id: str, **options: Any) -> PirlEnv:
    """Environment ``env_id`` with ``options`` (see :class:`PirlEnv`), without Gymnasium's
    checking wrappers: ``gymnasium.make("pirl/" + env_id, **options)`` gives the same
    environment wrapped."""
    return PirlEnv(env_id, **options)


def register_envs() -> None:
    """Registers every pirl environment with Gymnasium as ``pirl/<id>`` (``pirl/Racing-v0``),
    with a vector entry point stepped in Rust. ``import pirl`` does this."""
    for entry in _pirl.env_ids():
        env_id = f"pirl/{entry}"
        if env_id in gymnasium.registry:
            continue
        gymnasium.register(
            id=env_id,
            entry_point="pirl._env:PirlEnv",
            vector_entry_point="pirl._vector:PirlVectorEnv",
            kwargs={"env_id": entry},
        )
