"""The examples in every module's docstrings run and say what they show.

pytest's ``--doctest-modules`` imports a file by its path, which names ``grammar/parser.py``
``hltl.grammar.parser``, outside the installed ``hltl`` namespace; here each module is imported by
its installed name instead, so a doctest sees the same modules the users do.
"""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

PACKAGES = ("hltl.grammar", "hltl.planner", "hltl.studies", "hltl.tui")


def module_names() -> list[str]:
    names = []
    for package in PACKAGES:
        names.append(package)
        path = importlib.import_module(package).__path__
        names += [info.name for info in pkgutil.walk_packages(path, prefix=f"{package}.")]
    return sorted(name for name in names if not name.endswith("__main__"))


def has_examples(name: str) -> bool:
    module = importlib.import_module(name)
    return any(test.examples for test in doctest.DocTestFinder().find(module))


MODULES = module_names()


def test_the_walk_finds_the_modules_that_have_examples():
    assert {"hltl.grammar", "hltl.planner", "hltl.grammar.authoring.patterns"} <= set(MODULES)
    assert sum(has_examples(name) for name in MODULES) >= 30


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0
