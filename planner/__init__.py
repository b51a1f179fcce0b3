"""From specs to plans: worlds, team models, search, plan extraction and verification.

>>> from hltl.planner import bundled_world, make_problem, plan, robots_at
>>> from hltl.grammar import load_spec
>>> world = bundled_world("office")
>>> spec = load_spec("root = F a\\na = F (d5 & default)")
>>> result = plan(make_problem(world, spec, robots_at(world, [(25, 6)])))
>>> result.status, result.verified, result.plan.total_cost
('solved', True, 3)

The search never imports a face; results are dataclasses (``PlanResult``,
``Plan``) and user errors are ``HltlError`` subclasses (``WorldError``,
``ScenarioError``, ``PlanningError``).
"""

from hltl.planner.errors import PlanningError, ScenarioError, WorldError
from hltl.planner.plan import Plan, PlanResult, RobotStep, result_json
from hltl.planner.planning import PlanOptions, parse_heuristics, plan
from hltl.planner.problem import Problem, Robot, make_problem, robots_at
from hltl.planner.scenario import Scenario, bundled_scenarios, load_scenario
from hltl.planner.heuristics import DEFAULT as HEURISTICS
from hltl.planner.verify import verify_plan
from hltl.planner.world import World
from hltl.planner.world_format import bundled_world, load_world, parse_world

__all__ = [
    "PlanningError", "ScenarioError", "WorldError", "Plan", "PlanResult", "RobotStep",
    "result_json", "PlanOptions", "parse_heuristics", "plan", "Problem", "Robot", "make_problem",
    "robots_at", "Scenario", "bundled_scenarios", "load_scenario", "HEURISTICS", "verify_plan",
    "World", "bundled_world", "load_world", "parse_world",
]
