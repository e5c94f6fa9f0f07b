"""What pirl offers, as data: its environments, their sensors, and its tracks."""

from __future__ import annotations

import json
from typing import Any

from pirl import _pirl


def envs() -> list[dict[str, Any]]:
    """Every environment pirl registers: its id, summary, step limit, observation size and
    action space."""
    return json.loads(_pirl.catalog_json("envs"))


def sensors(env_id: str) -> list[dict[str, Any]]:
    """The observation channels of environment ``env_id``: each one's name (as programs read
    it), range and meaning."""
    return json.loads(_pirl.catalog_json("sensors", env_id))


def tracks() -> list[dict[str, Any]]:
    """The tracks pirl ships: name, title, length and width (m), and role in the paper
    (``training`` or ``transfer``)."""
    return json.loads(_pirl.catalog_json("tracks"))
