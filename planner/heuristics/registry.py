"""The heuristics by name: what ``--heuristics`` accepts and what the search is given.

The table of heuristics is the package's docstring (:mod:`hltl.planner.heuristics`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from hltl.planner.heuristics.automaton import AutomatonProgress
from hltl.planner.heuristics.base import Estimate, Heuristic, Pruning
from hltl.planner.heuristics.bound import LowerBound
from hltl.planner.heuristics.distance import DistanceToGo
from hltl.planner.heuristics.order import TemporalOrder
from hltl.planner.heuristics.switch import EssentialSwitches
from hltl.planner.task import Node, PlanningTask

__all__ = ["REGISTRY", "DEFAULT", "parse_heuristics", "build", "usage", "admissible", "pruning", "exact"]

REGISTRY: dict[str, type[Heuristic]] = {cls.name: cls for cls in (
    TemporalOrder, EssentialSwitches, AutomatonProgress, DistanceToGo, LowerBound)}
DEFAULT = ("order", "switch", "automaton", "distance")  # what "all" means


def usage() -> str:
    """The option's spelling, for help texts: ``all|none|order,switch,...|bound``."""
    optimal = [n for n, cls in REGISTRY.items() if getattr(cls, "admissible", False)]
    return f"all|none|{','.join(DEFAULT)}|{'|'.join(optimal)}"


def parse_heuristics(text: str) -> frozenset[str]:
    """``all``, ``none`` or a comma list of names from :data:`REGISTRY`.

    An admissible estimate (``bound``, not in ``all``) keeps the search
    optimal, so it does not mix with the estimates that give optimality up.

    >>> sorted(parse_heuristics("bound, switch"))
    ['bound', 'switch']
    """
    text = text.strip().lower()
    if text == "all":
        return frozenset(DEFAULT)
    if text in ("none", ""):
        return frozenset()
    names = frozenset(part.strip() for part in text.split(","))
    unknown = names - set(REGISTRY)
    if unknown:
        raise ValueError(f"unknown heuristic(s) {', '.join(sorted(unknown))}; "
                         f"use all, none or a list of {', '.join(REGISTRY)}")
    estimates = {n for n in names if REGISTRY[n].kind == "estimate"}
    exact = {n for n in estimates if REGISTRY[n].admissible}
    if exact and estimates - exact:
        raise ValueError(f"'{', '.join(sorted(exact))}' keeps the search optimal: combine it with "
                         f"{' or '.join(n for n, c in REGISTRY.items() if c.kind == 'pruning')} only, "
                         f"not with {' or '.join(sorted(estimates - exact))}")
    return names


def admissible(names) -> bool:
    """Whether every estimate among ``names`` is admissible (so the guided search stays exact)."""
    return all(REGISTRY[n].kind != "estimate" or REGISTRY[n].admissible for n in names)


def pruning(names) -> frozenset[str]:
    """The pruning heuristics among ``names``."""
    return frozenset(n for n in names if REGISTRY[n].kind == "pruning")


def exact(names) -> bool:
    """Whether the search with ``names`` is exact for the team models: nothing pruned and
    every estimate admissible (its costs are optima, its lower bounds hold)."""
    return admissible(names) and not pruning(names)


def build(names, task: PlanningTask, weights: Mapping[str, float]
          ) -> tuple[tuple[Pruning, ...], Callable[[Node], float] | None]:
    """The pruning heuristics among ``names`` (in registry order) and the guide of the
    estimates, ``node -> sum of weights[name] * estimate(node)`` (None without estimates)."""
    chosen = [REGISTRY[n] for n in REGISTRY if n in names]
    prunes = tuple(cls(task) for cls in chosen if cls.kind == "pruning")
    terms = [(weights.get(cls.name, 1.0), cls(task).__call__) for cls in chosen if cls.kind == "estimate"]
    return prunes, _weighted_sum(terms)


def _weighted_sum(terms):
    if not terms:
        return None
    if len(terms) == 1:
        (w, f), = terms
        return f if w == 1 else (lambda node: w * f(node))
    if len(terms) == 2:
        (w1, f1), (w2, f2) = terms
        return lambda node: w1 * f1(node) + w2 * f2(node)
    return lambda node: sum(w * f(node) for w, f in terms)
