"""What a plan run uses when nobody says otherwise: one set of defaults for every face.

``hltl plan`` and the app's plan form both start from :func:`settings_for`: the
project's defaults, overridden by what a scenario file says (its team and its
``planner:`` keys), overridden in turn by what the user gave.  So a scenario
planned from the command line and from the app without changes is the same run.

>>> settings_for(None).robots, settings_for(None).seed
(6, 0)
>>> Settings(starts=((3, 2), (20, 6))).override(robots=3).starts is None
True
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from hltl.planner.planning import DEFAULT_WEIGHT, PlanOptions, parse_heuristics
from hltl.planner.heuristics import DEFAULT as HEURISTICS, REGISTRY

__all__ = ["Settings", "settings_for", "heuristics_text", "DEFAULT_ROBOTS", "DEFAULT_SEED",
           "DEFAULT_TIMEOUT", "PLANNER_KEYS"]

DEFAULT_ROBOTS = 6        # the paper's trials, and every bundled scenario
DEFAULT_SEED = 0
DEFAULT_TIMEOUT = 120.0   # a run never hangs: without a timeout it stops after this
PLANNER_KEYS = ("heuristics", "objective", "weight", "omega", "timeout")  # a scenario's `planner:`


@dataclass(frozen=True)
class Settings:
    """A team (sampled by count and seed, or at given cells) and the planner's options."""

    robots: int = DEFAULT_ROBOTS
    seed: int | None = DEFAULT_SEED
    starts: tuple[tuple[int, int], ...] | None = None  # given cells win over count and seed
    group: str | None = None
    heuristics: frozenset[str] = field(default_factory=lambda: frozenset(HEURISTICS))
    objective: str = "sum"
    weight: float = DEFAULT_WEIGHT
    omega: float = PlanOptions.omega
    timeout: float = DEFAULT_TIMEOUT

    def override(self, **given) -> "Settings":
        """These settings with every value in ``given`` that is not None.

        A new team size or seed without cells samples the team again: the
        scenario's cells were for its own team.
        """
        given = {name: value for name, value in given.items() if value is not None}
        if given.get("starts"):
            given["robots"] = len(given["starts"])
        elif "robots" in given or "seed" in given:
            given["starts"] = None
        return replace(self, **given)

    def team(self, world):
        """The robots on ``world``: at the given cells, or ``robots`` sampled with ``seed``."""
        from hltl.planner.problem import robots_at

        starts = self.starts or world.sample_starts(self.robots, self.seed)
        return robots_at(world, starts, self.group)

    def options(self) -> PlanOptions:
        return PlanOptions(heuristics=self.heuristics, objective=self.objective, weight=float(self.weight),
                           omega=float(self.omega), timeout=self.timeout)

    def describe_team(self) -> str:
        if self.starts:
            return f"{len(self.starts)} robots at given cells"
        return f"{self.robots} robots (seed {self.seed})"


def settings_for(scenario=None) -> Settings:
    """The defaults, with what ``scenario`` (a :class:`~hltl.planner.scenario.Scenario`, or None) says."""
    if scenario is None:
        return Settings()
    options = {key: scenario.planner[key] for key in PLANNER_KEYS if key in scenario.planner}
    if "heuristics" in options:
        options["heuristics"] = parse_heuristics(str(options["heuristics"]))
    robots = len(scenario.starts) if scenario.starts else scenario.count
    return Settings(robots=robots, seed=scenario.seed, starts=scenario.starts, group=scenario.group, **options)


def heuristics_text(heuristics: frozenset[str]) -> str:
    """How ``heuristics`` is written on the command line and in the form (``all``, ``none``, a list).

    >>> heuristics_text(frozenset(HEURISTICS)), heuristics_text(frozenset()), heuristics_text({"bound"})
    ('all', 'none', 'bound')
    """
    if heuristics == frozenset(HEURISTICS):
        return "all"
    if not heuristics:
        return "none"
    return ",".join(name for name in REGISTRY if name in heuristics)
