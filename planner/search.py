"""Dijkstra over a task's on-the-fly graph (the paper's Alg. 2).

The search touches only ``task.initial_nodes()``, ``task.is_goal(node)``,
``task.successors(node) -> [(node, robot, cost)]`` (a switch: robot None, cost 0), so tests can pass in toy
tasks; ``guide(node)``, when given, is added to a node's cost in its priority.  The search answers to
a :class:`~hltl.grammar.budget.Budget` (time, cancel hook), read every ``CHECK_EVERY`` expansions; a
task or guide may raise :class:`~hltl.grammar.budget.Stopped` in the middle of its own work, to the
same effect.  Costs are kept
per robot, which the min-max objective needs; ties break towards the costlier (deeper) node, then on a counter.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable
from dataclasses import dataclass
from itertools import count

from hltl.grammar.budget import Budget, Stopped

__all__ = ["SearchOutcome", "dijkstra_search", "pareto_search", "objective_value", "status_of", "PHASE"]

CHECK_EVERY = 512  # expansions between clock, cancel and progress checks
PHASE = "search"
_UNLIMITED = Budget()
Progress = Callable[[int, int], None] | None  # called with (expanded, generated) now and then


def status_of(stop: Stopped) -> str:
    """The search status a stop gives: "cancelled", "node-budget" (a state limit) or "timeout"."""
    return {"cancelled": "cancelled", "states": "node-budget"}.get(stop.reason, "timeout")


@dataclass(frozen=True)
class SearchOutcome:
    """``status`` is "solved", "infeasible", "timeout", "node-budget" or "cancelled".

    ``lower_bound``: with an admissible guide (or none), no plan costs less than this:
    the optimum when solved, the least priority still open when stopped, ``below``
    when none was found under it (None: not known, or no plan at all).
    """

    status: str
    path: tuple | None
    costs: tuple[int, ...] | None
    expanded: int
    generated: int
    runtime_s: float
    lower_bound: float | None = None


def objective_value(costs, objective: str = "sum", omega: float = 0.9) -> float:
    """The sum of robot costs, or the paper's ``omega * max + (1 - omega) * sum``."""
    total = sum(costs)
    if objective == "sum":
        return total
    return omega * max(costs, default=0) + (1 - omega) * total


def dijkstra_search(task, num_robots: int, *, objective: str = "sum", omega: float = 0.9,
                    guide=None, budget: Budget = _UNLIMITED, max_expanded: int | None = None,
                    progress: Progress = None, below: float | None = None,
                    reopen: bool = False) -> SearchOutcome:
    """Cheapest path to a goal node (with ``guide``: a best-first search by cost + guide).

    Stops ("node-budget") before expanding more than ``max_expanded`` nodes; ``below``: only
    nodes whose priority is below it are searched (A*: plans cheaper than that).

    Min-max without a guide is searched exactly (:func:`pareto_search`): the mixed
    value of a path's end says too little about its future, the cost vector does.
    With ``reopen`` a closed node found again more cheaply is expanded again: A* with
    an admissible guide then stays optimal even where the guide is not consistent.
    """
    if objective != "sum" and guide is None:
        return pareto_search(task, num_robots, omega=omega, budget=budget, max_expanded=max_expanded,
                             progress=progress, below=below)
    started = time.perf_counter()
    tie = count()
    zero = (0,) * num_robots
    best: dict = {}       # node -> per-robot costs of the best known path
    parent: dict = {}
    closed: set = set()
    heap: list = []
    for node in task.initial_nodes():
        best[node] = zero
        parent[node] = None
        heapq.heappush(heap, (guide(node) if guide else 0, 0, next(tie), node))
    expanded = generated = 0
    priority = 0

    def outcome(status, node=None, bound=None):
        path = _path(parent, node) if node is not None else None
        return SearchOutcome(status, path, best.get(node) if node is not None else None,
                             expanded, generated, time.perf_counter() - started, bound)

    try:
        while heap:
            priority, _, _, node = heapq.heappop(heap)
            if node in closed:
                continue
            closed.add(node)
            if task.is_goal(node):
                return outcome("solved", node, priority)
            if max_expanded is not None and expanded >= max_expanded:
                return outcome("node-budget", bound=priority)
            if not (expanded + 1) % CHECK_EVERY:
                _check(budget, progress, expanded + 1, generated)
            expanded += 1
            generated += _expand(task, node, best, parent, closed, heap, tie, guide, below, reopen,
                                 objective, omega)
    except Stopped as stop:
        return outcome(status_of(stop), bound=priority)
    return outcome("infeasible", bound=below)


def _expand(task, node, best, parent, closed, heap, tie, guide, below, reopen, objective, omega) -> int:
    """Push every successor of ``node`` reached more cheaply than before; returns how many."""
    minmax = objective != "sum"
    costs = best[node]
    generated = 0
    for succ, robot, cost in task.successors(node):
        if succ in closed and not reopen:
            continue
        generated += 1
        if cost:  # a robot's step (switches cost nothing and have no robot)
            new = costs[:robot] + (costs[robot] + cost,) + costs[robot + 1:]
        else:
            new = costs
        value = objective_value(new, objective, omega) if minmax else sum(new)
        old = best.get(succ)
        if old is not None and (objective_value(old, objective, omega) if minmax else sum(old)) <= value:
            continue
        best[succ] = new
        parent[succ] = node
        if reopen:
            closed.discard(succ)
        depth = -value  # among equal priorities, prefer the node that has done more
        if guide:
            value += guide(succ)
        if below is not None and value >= below:
            continue
        heapq.heappush(heap, (value, depth, next(tie), succ))
    return generated


def pareto_search(task, num_robots: int, *, omega: float = 0.9, guide=None, budget: Budget = _UNLIMITED,
                  max_expanded: int | None = None, progress: Progress = None,
                  below: float | None = None) -> SearchOutcome:
    """Optimal min-max search: labels ``(node, per-robot costs)``, kept unless dominated.

    The mixed value ``omega * max + (1 - omega) * sum`` never decreases along a
    path, so labels come off the heap in value order and the first goal is
    optimal.  A label is dropped when another at the same node costs no more for
    every robot: whatever follows it, follows the other at most as dearly.
    ``guide`` must then be an admissible, consistent estimate of the value still
    to come (A*), such as ``hltl.planner.heuristics.bound.LowerBound`` scaled by ``1 - omega``.
    The limits are :func:`dijkstra_search`'s.
    """
    started = time.perf_counter()
    tie = count()
    zero = (0,) * num_robots
    labels: dict = {}   # node -> cost vectors of labels not dominated so far
    parent: dict = {}   # (node, costs) -> previous label
    done: set = set()
    heap: list = []
    for node in task.initial_nodes():
        labels[node] = [zero]
        parent[(node, zero)] = None
        heapq.heappush(heap, (0.0, 0, next(tie), node, zero))
    expanded = generated = 0
    priority = 0.0

    def outcome(status, label=None, bound=None):
        if label is None:
            return SearchOutcome(status, None, None, expanded, generated, time.perf_counter() - started, bound)
        trail, at = [], label
        while at is not None:
            trail.append(at[0])
            at = parent[at]
        return SearchOutcome(status, tuple(reversed(trail)), label[1], expanded, generated,
                             time.perf_counter() - started, bound)

    try:
        while heap:
            priority, _, _, node, costs = heapq.heappop(heap)
            if (node, costs) in done or costs not in labels[node]:
                continue  # expanded already, or dominated since it was pushed
            done.add((node, costs))
            if task.is_goal(node):
                return outcome("solved", (node, costs), priority)
            if max_expanded is not None and expanded >= max_expanded:
                return outcome("node-budget", bound=priority)
            if not (expanded + 1) % CHECK_EVERY:
                _check(budget, progress, expanded + 1, generated)
            expanded += 1
            generated += _extend(task, node, costs, labels, parent, heap, tie, guide, below, omega)
    except Stopped as stop:
        return outcome(status_of(stop), bound=priority)
    return outcome("infeasible", bound=below)


def _extend(task, node, costs, labels, parent, heap, tie, guide, below, omega) -> int:
    """Push the labels that ``node`` with ``costs`` leads to and no other label dominates."""
    generated = 0
    for succ, robot, cost in task.successors(node):
        generated += 1
        new = costs[:robot] + (costs[robot] + cost,) + costs[robot + 1:] if cost else costs
        known = labels.setdefault(succ, [])
        if any(all(a <= b for a, b in zip(old, new)) for old in known):
            continue
        mixed = objective_value(new, "minmax", omega)
        priority = mixed + guide(succ) if guide else mixed
        if below is not None and priority >= below:
            continue
        known[:] = [old for old in known if not all(b <= a for a, b in zip(old, new))] + [new]
        parent[(succ, new)] = (node, costs)
        heapq.heappush(heap, (priority, -sum(new), next(tie), succ, new))
    return generated


def _check(budget: Budget, progress: Progress, expanded: int, generated: int) -> None:
    """Every CHECK_EVERY expansions: report progress, then read the budget (raises Stopped)."""
    if progress is not None:
        progress(expanded, generated)
    budget.check(PHASE, expanded)


def _path(parent: dict, node) -> tuple:
    path = []
    while node is not None:
        path.append(node)
        node = parent[node]
    return tuple(reversed(path))
