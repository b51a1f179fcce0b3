"""Package faces that import a name's module only when the name is first asked for.

A package re-exports its main names, so ``from hltl.planner import plan`` reads well; but
Python runs a package's ``__init__`` before any module inside it, so eager re-exports would
make ``import hltl.planner.automata`` load the search, the heuristics and the rest too.
:func:`export_lazily` gives a package the ``__getattr__`` and ``__dir__`` that import a
name's home module on first use (PEP 562), on the package module's class (as the data model's
"customizing module attribute access" shows) rather than as module functions, so that it can
also keep a submodule from taking an exported name (below).  It lives in the lowest package,
so every package can use it.
"""

from __future__ import annotations

import importlib
import sys
import types
from collections.abc import Iterable, Mapping

__all__ = ["export_lazily"]


def export_lazily(package: str, homes: Mapping[str, Iterable[str]]) -> None:
    """Make ``package``'s names lazy: ``homes`` maps a module of the package (``"check"``) to
    the names it gives (``("Analysis", "analyse")``); each is imported on first use, then kept.

    A submodule named like one of the names (``hltl.planner.plan`` beside the function
    ``plan``) does not take the name over when it is imported, as it could not under eager
    re-exports either: the name stays the function.
    """
    module = sys.modules[package]
    module.__dict__["_lazy_homes"] = {name: f"{package}.{home}" for home, names in homes.items()
                                      for name in names}
    module.__class__ = _Face


class _Face(types.ModuleType):
    """A package module whose re-exported names are imported when first asked for."""

    def __getattr__(self, name: str):
        home = self.__dict__["_lazy_homes"].get(name)
        if home is None:
            raise AttributeError(f"module {self.__name__!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(home), name)
        self.__dict__[name] = value
        return value

    def __dir__(self) -> list[str]:
        return sorted({*self.__dict__, *self.__dict__["_lazy_homes"]})

    def __setattr__(self, name: str, value) -> None:
        if isinstance(value, types.ModuleType) and name in self.__dict__["_lazy_homes"]:
            return  # the import system naming a submodule that shares an exported name
        super().__setattr__(name, value)
