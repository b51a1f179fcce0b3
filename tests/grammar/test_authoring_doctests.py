"""The examples in the authoring modules' docstrings run and say what they show."""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ("grammar.vocabulary", "grammar.source", "grammar.authoring.completion", "grammar.authoring.english",
           "grammar.authoring.fixes", "grammar.authoring.patterns", "planner.vocabulary")


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name))
    assert result.attempted > 0 and result.failed == 0
