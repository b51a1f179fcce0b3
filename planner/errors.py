"""Errors a user's world, scenario or spec can cause in the planner.

All derive from ``hltl.grammar.errors.HltlError`` so faces print them the same way as
spec errors: file, line, column, message.
"""

from __future__ import annotations

from hltl.grammar.errors import HltlError

__all__ = ["WorldError", "ScenarioError", "PlanningError"]


class WorldError(HltlError):
    """A world file that is not valid YAML or breaks the world format."""


class ScenarioError(HltlError):
    """A scenario file that is not valid YAML, or names files that cannot be used."""


class PlanningError(HltlError):
    """A planning problem refused before searching (e.g. a proposition the world lacks)."""
