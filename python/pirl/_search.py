"""NDPS from Python: a program that imitates any oracle on any Gymnasium environment."""

from __future__ import annotations

import copy
from typing import Any, Callable, Optional, Sequence, Union

import gymnasium
import numpy as np
from gymnasium import spaces

from pirl import _pirl
from pirl._env import PirlEnv

Oracle = Union[Callable[[np.ndarray], Any], Any]


class _Adapter:
    """One Python environment as the search steps it: plain floats in and out."""

    def __init__(self, env: gymnasium.Env, continuous: bool) -> None:
        self.env = env
        self.continuous = continuous
        self.dtype = env.action_space.dtype if continuous else None

    def reset(self, seed: Optional[int]) -> list[float]:
        observation, _ = self.env.reset(seed=seed)
        return np.asarray(observation, dtype=np.float64).reshape(-1).tolist()

    def step(self, action: Any) -> tuple[list[float], float, bool, bool]:
        if self.continuous:
            action = np.asarray(action, dtype=self.dtype)
        observation, reward, terminated, truncated, _ = self.env.step(action)
        values = np.asarray(observation, dtype=np.float64).reshape(-1).tolist()
        return values, float(reward), bool(terminated), bool(truncated)


def _oracle(oracle: Oracle, discrete: bool, dtype: Any) -> Any:
    """The oracle as the search calls it: a float64 observation in (cast to the
    environment's dtype), a whole number or a list of floats out. An object with ``predict``
    (a Stable-Baselines3 model) is asked for its deterministic action; a ``NeuralOracle``
    goes to the search as it is."""
    if isinstance(oracle, _pirl.NeuralOracle):
        # pirl's own network: the search calls it in Rust, with its Q-values.
        return oracle
    act: Callable[[np.ndarray], Any]
    if hasattr(oracle, "predict"):
        model = oracle
        act = lambda observation: model.predict(observation, deterministic=True)[0]  # noqa: E731
    elif callable(oracle):
        act = oracle
    else:
        raise _pirl.PirlError("the oracle must be a callable from observation to action, or have `predict`")

    def normalised(observation: np.ndarray) -> Any:
        action = np.asarray(act(observation.astype(dtype, copy=False)))
        if discrete:
            return int(action.reshape(-1)[0])
        return action.astype(np.float64).reshape(-1).tolist()

    return normalised


def _time_limit(env: gymnasium.Env) -> Optional[int]:
    """Where a Gymnasium environment's episodes end: its ``TimeLimit`` wrapper's limit, else
    its spec's."""
    layer: Any = env
    while isinstance(layer, gymnasium.Wrapper):
        if isinstance(layer, gymnasium.wrappers.TimeLimit):
            return int(layer._max_episode_steps)
        layer = layer.env
    return env.spec.max_episode_steps if env.spec is not None else None


def _shape(
    env: gymnasium.Env,
    sensors: Optional[Sequence[str]],
    actions: Optional[Sequence[str]],
    max_steps: Optional[int],
    max_return: Optional[float],
) -> dict[str, Any]:
    observation, action = env.observation_space, env.action_space
    if not (isinstance(observation, spaces.Box) and len(observation.shape) == 1):
        raise _pirl.PirlError(f"a search reads a one-dimensional Box of observations, not {observation}")
    count = observation.shape[0]
    if sensors is None:
        raise _pirl.PirlError(f"name the {count} observation channels: search(..., sensors=[...])")
    if len(sensors) != count:
        raise _pirl.PirlError(f"{len(sensors)} sensor names for {count} observation channels")
    if isinstance(action, spaces.Discrete):
        if action.start != 0:
            raise _pirl.PirlError("a program's discrete actions count from 0")
        names = [f"a{i}" for i in range(int(action.n))] if actions is None else list(actions)
        low: list[float] = []
        high: list[float] = []
        continuous = False
    elif isinstance(action, spaces.Box) and len(action.shape) == 1:
        names = [f"a{i}" for i in range(action.shape[0])] if actions is None else list(actions)
        low, high = action.low.astype(float).tolist(), action.high.astype(float).tolist()
        continuous = True
    else:
        raise _pirl.PirlError(f"a search acts in a Discrete or one-dimensional Box space, not {action}")
    if max_steps is None:
        max_steps = _time_limit(env)
    if not max_steps:
        raise _pirl.PirlError("say where episodes end: search(..., max_steps=N)")
    return {
        "id": env.spec.id if env.spec is not None else type(env.unwrapped).__name__,
        "max_steps": int(max_steps),
        "max_return": max_return,
        "observation_names": list(sensors),
        "observation_low": observation.low.astype(float).tolist(),
        "observation_high": observation.high.astype(float).tolist(),
        "action_names": names,
        "action_low": low,
        "action_high": high,
        "continuous": continuous,
    }


def search(
    env: Union[str, gymnasium.Env, Callable[[], gymnasium.Env]],
    oracle: Oracle,
    *,
    sketch: str = "classic",
    fitter: str = "smt",
    budget: str = "quick",
    seed: int = 0,
    sensors: Optional[Sequence[str]] = None,
    actions: Optional[Sequence[str]] = None,
    max_steps: Optional[int] = None,
    max_return: Optional[float] = None,
    overrides: Optional[dict[str, int]] = None,
    on_iteration: Optional[Callable[[dict[str, Any]], Optional[bool]]] = None,
    **options: Any,
) -> "_pirl.SearchResult":
    """Runs NDPS: finds a program of ``sketch`` that imitates ``oracle`` on ``env`` and
    scores well there.

    Args:
        env: a pirl environment's id (stepped in Rust, with ``options``; for a
            ``NeuralOracle`` of that environment, the options it was trained with), a Gymnasium
            environment (copied for each worker thread: made again from its spec, or
            deep-copied), or a function that makes one.
        oracle: a callable from an observation to an action, a model with ``predict``
            (Stable-Baselines3's), asked for its deterministic action, or a
            ``NeuralOracle`` (``train_oracle``, ``load_oracle``), imitated in Rust.
        sketch: ``classic`` (the paper's classic-control sketch), ``control`` (constants and
            PID terms, for continuous actions), ``pid``, ``unrestricted``, or a sketch file's
            text.
        fitter: ``smt`` (MaxSMT with Z3, NDPS-SMT) or ``bayes`` (Bayesian optimisation).
        budget: ``paper`` (Table 6's search), ``quick`` (a tenth of its episodes and
            templates, for environments stepped in Python) or ``smoke`` (a pipeline check);
            ``overrides`` changes single fields (``max_iterations``, ``reward_episodes``, …;
            ``tuning``: that many evaluations of the objective tune the program found, its
            structure kept, or for continuous actions also climbing from the sketch's programs
            without an ``if``; 0 or absent not at all, as the paper's search).
        seed: the search's seed: the same seed gives the same program, whatever the threads.
        sensors: a Gymnasium environment's observation channel names, as programs read them.
        actions: a Box action space's output names (default ``a0``, ``a1``, …).
        max_steps: where episodes end, if neither a ``TimeLimit`` wrapper nor the
            environment's spec says.
        max_return: the highest return an episode can have, which stops the search.
        on_iteration: sees every step of the search as a dict; returning ``False`` stops it.

    Returns:
        The ``SearchResult``: ``program`` (simplified), ``rounded`` (its constants rounded,
        as good), ``reward``, ``stop`` (``budget``, ``patience``, ``ceiling`` or
        ``interrupted``) and ``log``. Ctrl-C stops the search within seconds and returns the
        best program so far, with ``stop == "interrupted"``.
    """
    if isinstance(env, str):
        if isinstance(oracle, _pirl.NeuralOracle) and env == oracle.env:
            # Where the oracle was trained (Acrobot's 200 steps, a racing oracle's track).
            options = {**oracle.env_options, **options}
        probe = PirlEnv(env, **options)
        act = _oracle(oracle, isinstance(probe.action_space, spaces.Discrete), probe.observation_space.dtype)
        return _pirl.search(env, act, None, options, sketch, fitter, budget, seed, overrides, on_iteration)
    if options:
        raise _pirl.PirlError(f"options {sorted(options)} are for pirl's own environments, given by id")
    if isinstance(env, gymnasium.Env):
        original, spec = env, env.spec
        make: Callable[[], gymnasium.Env]
        if spec is not None:
            make = lambda: gymnasium.make(spec)  # noqa: E731
        else:
            make = lambda: copy.deepcopy(original)  # noqa: E731
    elif callable(env):
        make = env
    else:
        raise _pirl.PirlError("env must be a pirl id, a Gymnasium environment or a function that makes one")
    sample = make()
    inner = sample.unwrapped
    if isinstance(inner, PirlEnv):
        sensors = inner.sensors if sensors is None else sensors
        actions = inner.actions if actions is None else actions
    shape = _shape(sample, sensors, actions, max_steps, max_return)
    act = _oracle(oracle, not shape["continuous"], sample.observation_space.dtype)
    continuous = shape["continuous"]
    adapters = lambda: _Adapter(make(), continuous)  # noqa: E731
    return _pirl.search(adapters, act, shape, None, sketch, fitter, budget, seed, overrides, on_iteration)
