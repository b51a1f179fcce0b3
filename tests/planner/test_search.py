"""Dijkstra on toy tasks whose nodes are integers (the search knows no robots)."""

from __future__ import annotations

from hltl.grammar.budget import Budget
from hltl.planner.search import dijkstra_search, objective_value


class Graph:
    """Nodes are ints; ``edges[n] = [(m, robot, cost)]``; goal nodes given."""

    def __init__(self, edges, goals, starts=(0,)):
        self.edges, self.goals, self.starts = edges, set(goals), list(starts)

    def initial_nodes(self):
        return self.starts

    def is_goal(self, node):
        return node in self.goals

    def successors(self, node):
        return self.edges.get(node, [])


def test_cheapest_path_with_zero_cost_switches():
    task = Graph({0: [(1, 0, 5), (2, None, 0)], 2: [(3, 1, 1)], 3: [(1, 1, 1)]}, goals=[1])
    out = dijkstra_search(task, 2)
    assert out.status == "solved" and out.path == (0, 2, 3, 1) and out.costs == (0, 2)


def test_infeasible_when_the_graph_is_exhausted():
    out = dijkstra_search(Graph({0: [(1, 0, 1)], 1: [(0, 0, 1)]}, goals=[7]), 1)
    assert out.status == "infeasible" and out.path is None and out.expanded == 2


def test_minmax_prefers_balanced_costs():
    # two ways to the goal: one robot pays 4, or two robots pay 3 each
    task = Graph({0: [(1, 0, 4), (2, 0, 3)], 2: [(1, 1, 3)]}, goals=[1])
    assert dijkstra_search(task, 2).costs == (4, 0)
    balanced = dijkstra_search(task, 2, objective="minmax", omega=0.9)
    assert balanced.costs == (3, 3)
    assert objective_value((3, 3), "minmax", 0.9) < objective_value((4, 0), "minmax", 0.9)


def test_minmax_keeps_every_undominated_cost_vector():
    # node 1 is reached with costs (2, 0) (mixed 2.0) or (1, 2) (mixed 2.1); robot 0 then pays 2
    # more: (4, 0) is worth 4.0 but (3, 2) only 3.2 -- keeping the cheaper label at node 1 loses
    task = Graph({0: [(1, 0, 2), (2, 0, 1)], 2: [(1, 1, 2)], 1: [(3, 0, 2)]}, goals=[3])
    out = dijkstra_search(task, 2, objective="minmax", omega=0.9)
    assert out.status == "solved" and out.costs == (3, 2) and out.path == (0, 2, 1, 3)
    assert dijkstra_search(task, 2).costs == (4, 0)  # the sum: 4 against 5


def test_guide_changes_order_not_feasibility():
    task = Graph({0: [(1, 0, 1), (2, 0, 1)], 1: [(3, 0, 1)], 2: [(3, 0, 5)]}, goals=[3])
    out = dijkstra_search(task, 1, guide=lambda node: -10 if node in (2, 3) else 0)
    assert out.status == "solved" and out.path == (0, 2, 3)


def test_budgets():
    chain = Graph({i: [(i + 1, 0, 1)] for i in range(10_000)}, goals=[10_000])
    assert dijkstra_search(chain, 1, max_expanded=50).status == "node-budget"
    assert dijkstra_search(chain, 1, budget=Budget(seconds=0.0)).status == "timeout"
    assert dijkstra_search(chain, 1, budget=Budget(cancel=lambda: True)).status == "cancelled"
    assert dijkstra_search(chain, 1).costs == (10_000,)
