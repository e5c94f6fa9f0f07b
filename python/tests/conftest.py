"""Shared fixtures: the repository's example programs."""

from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "policies"


@pytest.fixture
def example():
    """The text of one of the paper's programs in ``examples/policies``."""
    return lambda name: (EXAMPLES / name).read_text()
