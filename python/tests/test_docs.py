"""The package's docstring examples hold, every public name has a docstring, and its types
check: the stubs against the native module, the Python half against the stubs."""

import doctest
import inspect
import os
import subprocess
import sys
from pathlib import Path

import pytest

import pirl
import pirl.sweep


@pytest.mark.parametrize("module", [pirl, pirl.sweep], ids=lambda m: m.__name__)
def test_the_docstring_examples_hold(module):
    failures, tried = doctest.testmod(module, raise_on_error=False, optionflags=doctest.ELLIPSIS)
    assert tried > 0 and failures == 0


def test_every_public_name_says_what_it_is():
    public = [getattr(pirl, name) for name in pirl.__all__ if name != "__version__"]
    public += [
        member
        for item in public
        if inspect.isclass(item)
        for name, member in vars(item).items()
        if not name.startswith("_") and (callable(member) or inspect.isdatadescriptor(member))
    ]
    undocumented = [item for item in public if not (inspect.getdoc(item) or "").strip()]
    assert undocumented == []


def test_the_stubs_match_the_native_module_and_the_package_type_checks():
    package = Path(pirl.__file__).parent
    for check in (["mypy.stubtest", "pirl._pirl"], ["mypy", "--cache-dir", os.devnull, str(package)]):
        run = subprocess.run([sys.executable, "-m", *check], capture_output=True, text=True, timeout=600)
        assert run.returncode == 0, run.stdout + run.stderr
