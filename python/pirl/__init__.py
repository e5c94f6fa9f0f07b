"""pirl: Programmatically Interpretable Reinforcement Learning.

Policies that are small programs you can read and verify, and pirl's environments
(Gymnasium's classic control, exact to its dynamics, and car racing on TORCS's tracks) as
Gymnasium environments stepped in Rust; NDPS (``search``), which finds a program imitating
an oracle (yours, or one ``train_oracle`` trains) on pirl's environments or yours; and
``verify``, which proves a program's properties.

>>> import pirl, gymnasium
>>> env = gymnasium.make("pirl/CartPole-v1")          # or pirl.make("CartPole-v1")
>>> program = pirl.Program.parse("if peek(h_theta_dot, -1) > 0 then 1 else 0")
>>> pirl.evaluate(program, "CartPole-v1", episodes=10)["mean"] > 100
True
"""

from pirl._pirl import (
    BindError,
    NeuralOracle,
    ParseError,
    PirlError,
    Program,
    SearchResult,
    StepError,
    Verification,
    __version__,
)
from pirl._catalog import envs, sensors, tracks
from pirl._env import PirlEnv, make, register_envs
from pirl._oracle import load_oracle, train_oracle
from pirl._policy import ProgramPolicy, evaluate
from pirl._search import search
from pirl._vector import PirlVectorEnv, make_vec
from pirl._verify import verify

__all__ = [
    "BindError",
    "NeuralOracle",
    "ParseError",
    "PirlEnv",
    "PirlError",
    "PirlVectorEnv",
    "Program",
    "ProgramPolicy",
    "SearchResult",
    "StepError",
    "Verification",
    "__version__",
    "envs",
    "evaluate",
    "load_oracle",
    "make",
    "make_vec",
    "register_envs",
    "search",
    "sensors",
    "tracks",
    "train_oracle",
    "verify",
]

register_envs()
