"""The package's docstring examples hold, and every public name has a docstring."""

import doctest
import inspect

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
