"""Run the numpydoc examples of every granmix module as tests."""

import doctest
import importlib
import pkgutil

import pytest

import granmix

MODULES = sorted(
    m.name for m in pkgutil.walk_packages(granmix.__path__, prefix="granmix.")
    if ".dsmc" not in m.name  # the DSMC subpackage carries its own tests
)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0, f"{result.failed} doctest failure(s) in {name}"
