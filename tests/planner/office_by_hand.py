"""Optimal costs of office scenarios 1 and 2 worked out by hand, with grid distances only.

Nothing here uses the planner: the cost of each leaf is derived from its formula
(below), with breadth-first distances on the office grid; a robot does its leaves
one after another (every leaf of these scenarios is done start to finish by one
robot: their decomposition sets are only their initial and accepting states), and
the optimum is the cheapest way to share the leaves among the robots.

Scenario 1 (a step costs 1 for moving plus 1 for any action but ``default``):

* ``phi2_1 = F (d5 & default & X ((carrybin U dispose) & F default)) & G (carrybin -> !public)``:
  walk to d5 (``default``), carry the bin to g outside the public area (2 a step),
  ``dispose`` at g (1), ``emptybin`` at g (1: no ``default`` from mode bd), ``default``
  (0); ends at g.  Cost ``d(s, d5) + 2 d_np(d5, g) + 2``.
* ``phi2_2 = F (g & X (g & emptybin) & F (d5 & X (d5 & default)))``: walk to g,
  ``emptybin`` there (1), walk to d5, ``default`` there (0); ends at d5.
  Cost ``d(s, g) + 1 + d(g, d5)``.

Scenario 2, ``phi2_k = F (p & carry U (dk & X !carry)) & G (carry -> !public)``: walk to
the printer, the step into it with ``carry`` (1 more), carry to dk outside the public
area (2 a step) but for the step into dk (``default``, 1), then ``default`` (0); ends at
dk.  Cost ``d(s, p) + 2 d_np(p, dk)``.
"""

from __future__ import annotations

from collections import deque
from itertools import permutations, product

__all__ = ["distance", "scenario1_optimum", "scenario2_optimum"]


def distance(world, a, b, avoid: str | None = None) -> int:
    """Fewest 4-neighbour moves from cell ``a`` to ``b`` on free cells; with ``avoid``, never
    through a cell of that region on the way (``b`` itself may be anything)."""
    rows = world.rows
    height = len(rows)
    banned = set() if avoid is None else set(dict(world.regions)[avoid])

    def free(cell):
        x, y = cell
        return 1 <= x <= len(rows[0]) and 1 <= y <= height and rows[height - y][x - 1] != "#"

    seen, queue = {a: 0}, deque([a])
    while queue:
        cell = queue.popleft()
        if cell == b:
            return seen[cell]
        x, y = cell
        for near in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if free(near) and near not in seen and (near == b or near not in banned):
                seen[near] = seen[cell] + 1
                queue.append(near)
    raise ValueError(f"no way from {a} to {b}")


def _cell(world, region: str):
    (cell,) = dict(world.regions)[region]
    return cell


def _best_sharing(leaves: dict, starts) -> int:
    """Every way to share the leaves among robots, each robot doing its leaves in its best order.

    ``leaves[name] = (cost from a cell, cell where it ends)``."""
    names = sorted(leaves)
    best = None
    for owners in product(range(len(starts)), repeat=len(names)):
        total = 0
        for r, start in enumerate(starts):
            mine = [n for n, owner in zip(names, owners) if owner == r]
            total += min(_chain(leaves, order, start) for order in permutations(mine)) if mine else 0
        best = total if best is None else min(best, total)
    return best


def _chain(leaves, order, start) -> int:
    cost, here = 0, start
    for name in order:
        price, end = leaves[name]
        cost += price(here)
        here = end
    return cost


def scenario1_optimum(world, starts) -> int:
    d5, g = _cell(world, "d5"), _cell(world, "g")
    leaves = {
        "phi2_1": (lambda s: distance(world, s, d5) + 2 * distance(world, d5, g, avoid="public") + 2, g),
        "phi2_2": (lambda s: distance(world, s, g) + 1 + distance(world, g, d5), d5),
    }
    return _best_sharing(leaves, starts)


def scenario2_optimum(world, starts) -> int:
    p = _cell(world, "p")

    def leaf(desk):
        target = _cell(world, desk)
        return (lambda s: distance(world, s, p) + 2 * distance(world, p, target, avoid="public"), target)

    return _best_sharing({"phi2_1": leaf("d10"), "phi2_2": leaf("d7"), "phi2_3": leaf("d5")}, starts)
