"""Verification of programs: properties proved or refuted, and their outputs' tightest bounds."""

from __future__ import annotations

from typing import Optional, Sequence, Union

from pirl import _pirl
from pirl._policy import _program


def verify(
    program: Union[_pirl.Program, str],
    property: Optional[str] = None,
    *,
    env: Optional[str] = None,
    sensors: Optional[Sequence[str]] = None,
    bounds: bool = False,
    smoothness: bool = False,
    timeout: float = 10.0,
) -> "_pirl.Verification":
    """Proves or refutes ``property``'s goals for ``program``, by symbolic execution into Z3,
    as ``pirl verify`` does.

    Args:
        program: a :class:`Program` or a program's text.
        property: a property file's text: ``assume …`` lines (premises on the readings, e.g.
            ``assume forall i: -1 <= h_TrackPos[i] <= 1``) and ``prove …`` goals over the
            outputs now (``steer``) and at the next step (``steer'``).
        env: the pirl environment whose channels the histories hold (default: the program
            header's ``env``); only the sensors read are kept, unless one is read by position.
        sensors: the channel names instead, for a program of another environment.
        bounds: also compute each output's tightest range under the assumptions.
        smoothness: also compute the tightest range of each output's change between steps.
        timeout: seconds each solver question may take.

    Returns:
        A ``Verification``: ``proved`` (every goal), ``goals`` (per goal its ``result``,
        with a counterexample's ``readings`` and ``outputs``), ``bounds``, ``smoothness``,
        ``contradictory`` (the assumptions cannot all hold), ``sensors`` and ``window``.
    """
    sensor_list = None if sensors is None else list(sensors)
    return _pirl.verify(_program(program), property, env, sensor_list, bounds, smoothness, timeout)
