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
``ScenarioError``, ``PlanningError``).  Importing this package imports none of its modules:
each name above is imported when first used, so ``import hltl.planner.automata`` loads the
engine alone.  The experiments (``hltl bench``) are :mod:`hltl.planner.bench`.
"""

from hltl.grammar.lazy import export_lazily

__all__ = [
    "PlanningError", "ScenarioError", "WorldError", "Plan", "PlanResult", "RobotStep",
    "result_json", "PlanOptions", "parse_heuristics", "plan", "Problem", "Robot", "make_problem",
    "robots_at", "Scenario", "bundled_scenarios", "load_scenario", "HEURISTICS", "verify_plan",
    "World", "bundled_world", "load_world", "parse_world",
]
export_lazily(__name__, {
    "errors": ("PlanningError", "ScenarioError", "WorldError"),
    "plan": ("Plan", "PlanResult", "RobotStep", "result_json"),
    "planning": ("PlanOptions", "parse_heuristics", "plan"),
    "problem": ("Problem", "Robot", "make_problem", "robots_at"),
    "scenario": ("Scenario", "bundled_scenarios", "load_scenario"),
    "settings": ("HEURISTICS",),
    "verify": ("verify_plan",),
    "world": ("World",),
    "world_format": ("bundled_world", "load_world", "parse_world"),
})
