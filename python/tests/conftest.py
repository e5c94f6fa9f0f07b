"""Shared fixtures: the repository's example programs; and Ray's workers at the tests' own
priority, which the Ray instances of the tests and of the examples they run inherit."""

import os
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "policies"

# Ray lowers its workers' priority (niceness 15) to keep its own services responsive; on a
# machine busy with other work, that starves the tests' searches for minutes.
os.environ.setdefault("RAY_worker_niceness", "0")


@pytest.fixture
def example():
    """The text of one of the paper's programs in ``examples/policies``."""
    return lambda name: (EXAMPLES / name).read_text()
