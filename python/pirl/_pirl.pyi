"""Type stubs of ``pirl._pirl``, the package's native module (see ``crates/pirl-py``)."""

from typing import Any, Callable, Optional, Sequence, Union, final

import numpy as np
import numpy.typing as npt

__version__: str
__all__ = [
    "BindError",
    "NativeEnv",
    "NativePolicy",
    "NativeVecEnv",
    "NeuralOracle",
    "ParseError",
    "PirlError",
    "Program",
    "SearchResult",
    "StepError",
    "Verification",
    "__version__",
    "catalog_json",
    "env_ids",
    "episode_seed",
    "evaluate",
    "load_oracle",
    "search",
    "train_oracle",
    "verify",
]

class PirlError(ValueError):
    """Bad input to pirl: the message says what and where."""

class ParseError(PirlError):
    """A program's text does not parse: the message gives the line and column."""

class BindError(PirlError):
    """A program cannot act in an environment."""

class StepError(PirlError):
    """An environment refused a step."""

@final
class NativeEnv:
    """One of pirl's environments, stepped in Rust."""

    def __new__(cls, id: str, **options: Any) -> NativeEnv: ...
    @property
    def id(self) -> str: ...
    @property
    def max_steps(self) -> int: ...
    @property
    def dtype(self) -> str: ...
    @property
    def observation_names(self) -> list[str]: ...
    @property
    def observation_low(self) -> list[float]: ...
    @property
    def observation_high(self) -> list[float]: ...
    @property
    def action_kind(self) -> str: ...
    @property
    def action_names(self) -> list[str]: ...
    @property
    def action_low(self) -> list[float]: ...
    @property
    def action_high(self) -> list[float]: ...
    def reset(self, seed: Optional[int] = None) -> np.ndarray: ...
    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool]: ...
    def readings(self) -> Optional[dict[str, Any]]: ...

@final
class NativeVecEnv:
    """Many of pirl's environments, stepped together in Rust."""

    def __new__(cls, id: str, num_envs: int, **options: Any) -> NativeVecEnv: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def parallel(self) -> bool: ...
    def reset(self, seed: Optional[int] = None) -> np.ndarray: ...
    def step(
        self, actions: npt.ArrayLike
    ) -> tuple[np.ndarray, npt.NDArray[np.float64], npt.NDArray[np.bool_], npt.NDArray[np.bool_]]: ...

@final
class Program:
    """A program of pirl's policy language."""

    @staticmethod
    def parse(text: str) -> Program: ...
    def show(self, style: str = "paper") -> str: ...
    def to_json(self) -> str: ...
    @property
    def env(self) -> Optional[str]: ...
    @property
    def window(self) -> Optional[int]: ...
    @property
    def outputs(self) -> list[Optional[str]]: ...

@final
class NativePolicy:
    """A program bound to named sensors and actions, with its history."""

    def __new__(
        cls, program: Program, observation_names: Sequence[str], action_names: Sequence[str], continuous: bool
    ) -> NativePolicy: ...
    @property
    def window(self) -> int: ...
    @property
    def discrete(self) -> bool: ...
    def reset(self) -> None: ...
    def act(self, observation: npt.ArrayLike) -> Any: ...

def evaluate(
    program: Program, id: Optional[str] = None, episodes: int = 100, seed: int = 0, **options: Any
) -> dict[str, Any]: ...
def episode_seed(seed: int, i: int) -> int: ...
def env_ids() -> list[str]: ...
def catalog_json(what: str, id: Optional[str] = None) -> str: ...

@final
class SearchResult:
    """What a search found: the program, the rounded program, its score, why it stopped, and
    every step."""

    @property
    def program(self) -> Program: ...
    @property
    def rounded(self) -> Program: ...
    @property
    def reward(self) -> float: ...
    @property
    def stop(self) -> str: ...
    @property
    def log(self) -> list[dict[str, Any]]: ...

def search(
    env: Any,
    oracle: Any,
    shape: Optional[dict[str, Any]] = None,
    options: Optional[dict[str, Any]] = None,
    sketch_name: str = "classic",
    fitter: str = "smt",
    budget: str = "quick",
    seed: int = 0,
    overrides: Optional[dict[str, int]] = None,
    on_iteration: Optional[Callable[[dict[str, Any]], Optional[bool]]] = None,
) -> SearchResult: ...

@final
class NeuralOracle:
    """A trained network, called on an observation for its greedy action."""

    def __call__(self, observation: npt.ArrayLike) -> Union[int, npt.NDArray[np.float64]]: ...
    def q_values(self, observation: npt.ArrayLike) -> Optional[npt.NDArray[np.float32]]: ...
    @property
    def env(self) -> str: ...
    @property
    def env_options(self) -> dict[str, Any]: ...
    @property
    def algo(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def steps(self) -> int: ...
    @property
    def evaluation(self) -> Optional[dict[str, float]]: ...
    @property
    def curve(self) -> list[dict[str, float]]: ...
    def save(self, dir: str) -> None: ...

def train_oracle(
    env: str,
    dir: str,
    algo: Optional[str] = None,
    config: Optional[str] = None,
    steps: Optional[int] = None,
    seed: int = 0,
    track: Optional[str] = None,
    resume: bool = False,
    checkpoint_every: int = 10_000,
) -> NeuralOracle: ...
def load_oracle(dir: str) -> NeuralOracle: ...

@final
class Verification:
    """What verification found."""

    @property
    def proved(self) -> bool: ...
    @property
    def contradictory(self) -> bool: ...
    @property
    def sensors(self) -> list[str]: ...
    @property
    def window(self) -> int: ...
    @property
    def goals(self) -> list[dict[str, Any]]: ...
    @property
    def bounds(self) -> list[dict[str, Any]]: ...
    @property
    def smoothness(self) -> list[dict[str, Any]]: ...

def verify(
    program: Program,
    property: Optional[str] = None,
    env: Optional[str] = None,
    sensors: Optional[Sequence[str]] = None,
    bounds: bool = False,
    smoothness: bool = False,
    timeout: float = 10.0,
) -> Verification: ...
