"""Dijkstra over a task's on-the-fly graph (the paper's Alg. 2).

The search touches only ``task.initial_nodes()``, ``task.is_goal(node)``,
``task.successors(node) -> [(node, robot, cost)]``, so tests can pass in toy
tasks; ``guide(node)``, when given, is added to a node's cost in its priority.  Costs are kept
per robot, which the min-max objective needs; ties break towards the costlier (deeper) node, then on a counter.
"""

from __future__ import annotations

import heapq
import time
from dataclasses import dataclass
from itertools import count

__all__ = ["SearchLimits", "SearchOutcome", "dijkstra_search", "objective_value"]

CHECK_EVERY = 512  # expansions between clock, cancel and progress checks


@dataclass(frozen=True)
class SearchLimits:
    timeout: float | None = None      # seconds of wall time
    max_expanded: int | None = None   # node budget
    cancel: object = None             # callable -> bool: stop when it returns True
    progress: object = None           # callable(expanded, generated)
    below: float | None = None        # only nodes whose priority is below this (A*: cheaper plans)


@dataclass(frozen=True)
class SearchOutcome:
    """``status`` is "solved", "infeasible", "timeout", "node-budget" or "cancelled"."""

    status: str
    path: tuple | None
    costs: tuple[int, ...] | None
    expanded: int
    generated: int
    runtime_s: float


def objective_value(costs, objective: str = "sum", omega: float = 0.9) -> float:
    """The sum of robot costs, or the paper's ``omega * max + (1 - omega) * sum``."""
    total = sum(costs)
    if objective == "sum":
        return total
    return omega * max(costs, default=0) + (1 - omega) * total


def dijkstra_search(task, num_robots: int, *, objective: str = "sum", omega: float = 0.9,
                    guide=None, limits: SearchLimits = SearchLimits()) -> SearchOutcome:
    """Cheapest path to a goal node (with ``guide``: a best-first search by cost + guide)."""
    started = time.perf_counter()
    deadline = None if limits.timeout is None else started + limits.timeout
    tie = count()
    zero = (0,) * num_robots
    best: dict = {}       # node -> per-robot costs of the best known path
    parent: dict = {}
    closed: set = set()
    heap: list = []
    minmax = objective != "sum"
    for node in task.initial_nodes():
        best[node] = zero
        parent[node] = None
        heapq.heappush(heap, (guide(node) if guide else 0, 0, next(tie), node))
    expanded = generated = 0

    def outcome(status, node=None):
        path = _path(parent, node) if node is not None else None
        return SearchOutcome(status, path, best.get(node) if node is not None else None,
                             expanded, generated, time.perf_counter() - started)

    while heap:
        _, _, _, node = heapq.heappop(heap)
        if node in closed:
            continue
        closed.add(node)
        if task.is_goal(node):
            return outcome("solved", node)
        if limits.max_expanded is not None and expanded >= limits.max_expanded:
            return outcome("node-budget")
        expanded += 1
        if expanded % CHECK_EVERY == 0:
            stop = _check(limits, deadline, expanded, generated)
            if stop:
                return outcome(stop)
        costs = best[node]
        for succ, robot, cost in task.successors(node):
            if succ in closed:
                continue
            generated += 1
            if robot >= 0 and cost:
                new = costs[:robot] + (costs[robot] + cost,) + costs[robot + 1:]
            else:
                new = costs
            value = objective_value(new, objective, omega) if minmax else sum(new)
            old = best.get(succ)
            if old is not None and (objective_value(old, objective, omega) if minmax else sum(old)) <= value:
                continue
            best[succ] = new
            parent[succ] = node
            depth = -value  # among equal priorities, prefer the node that has done more
            if guide:
                value += guide(succ)
            if limits.below is not None and value >= limits.below:
                continue
            heapq.heappush(heap, (value, depth, next(tie), succ))
    return outcome("infeasible")


def _check(limits: SearchLimits, deadline, expanded: int, generated: int) -> str | None:
    if limits.progress is not None:
        limits.progress(expanded, generated)
    if limits.cancel is not None and limits.cancel():
        return "cancelled"
    if deadline is not None and time.perf_counter() > deadline:
        return "timeout"
    return None


def _path(parent: dict, node) -> tuple:
    path = []
    while node is not None:
        path.append(node)
        node = parent[node]
    return tuple(reversed(path))
