"""The realised order of one participant's study: pages and items, shuffled by the group rules.

``realise(study, seed)`` is a pure function of the study and the seed, so the
order can be recorded (as the seed and as the list itself) and rebuilt.

- ``shuffle``: the group's items in random order;
- ``no_adjacent_same_task``: in that random order no two neighbours share a task
  (items without a task, such as attention checks, never clash);
- ``counterbalance_forms``: each preference item shows one of its two forms
  first; half the group's preference items start with the standard form and half
  with the hierarchical one (which half is random).
"""

from __future__ import annotations

import random
from collections import Counter
from dataclasses import dataclass

from studies.model import FORMS, Study

__all__ = ["Step", "realise", "adjacent_clashes", "spaced_order"]


@dataclass(frozen=True)
class Step:
    """A page to show or an item to ask; ``first`` is the form a preference item shows first."""

    kind: str  # "page" | "item"
    id: str
    group: str | None = None
    first: str | None = None

    def as_dict(self) -> dict:
        return {"kind": self.kind, "id": self.id, "group": self.group, "first": self.first}

    @classmethod
    def from_dict(cls, data: dict) -> "Step":
        return cls(data["kind"], data["id"], data.get("group"), data.get("first"))


def realise(study: Study, seed: int) -> tuple[Step, ...]:
    """The steps one participant goes through, in order."""
    rng = random.Random(seed)
    steps: list[Step] = []
    groups = {g.id: g for g in study.groups}
    for ref in study.flow:
        group = groups.get(ref)
        if group is None:
            steps.append(Step("page", ref))
            continue
        order = list(group.items)
        if group.shuffle:
            tasks = {i: study.item(i).task for i in order}
            order = spaced_order(order, tasks, rng) if group.no_adjacent_same_task else rng.sample(order, len(order))
        firsts = _first_forms(study, order, rng, group.counterbalance_forms)
        steps.extend(Step("item", i, group.id, firsts.get(i)) for i in order)
    return tuple(steps)


def adjacent_clashes(study: Study, steps) -> int:
    """How many neighbouring item pairs in one group share a task (0 when the rule holds)."""
    items = [s for s in steps if s.kind == "item"]
    return sum(1 for a, b in zip(items, items[1:]) if a.group == b.group
               and study.item(a.id).task is not None and study.item(a.id).task == study.item(b.id).task)


def _first_forms(study: Study, order: list[str], rng: random.Random, balance: bool) -> dict[str, str]:
    preference = [i for i in order if study.item(i).kind == "preference"]
    if not balance:
        return {i: FORMS[0] for i in preference}
    firsts = [FORMS[k % 2] for k in range(len(preference))]
    rng.shuffle(firsts)
    return dict(zip(preference, firsts))


def spaced_order(order: list[str], tasks: dict[str, str | None], rng: random.Random) -> list[str]:
    """A random order in which no two neighbours share a task: depth-first search over a
    shuffled pool, pruned by counting (the schema checked that such an order exists)."""
    pool = rng.sample(order, len(order))
    result: list[str] = []

    def feasible(rest: list[str], last: str | None) -> bool:
        counts = Counter(tasks[i] for i in rest if tasks[i] is not None)
        n = len(rest)
        return all(c <= (n // 2 if t == last else (n + 1) // 2) for t, c in counts.items())

    def extend(remaining: list[str]) -> bool:
        if not remaining:
            return True
        last = tasks[result[-1]] if result else None
        for index, item in enumerate(remaining):
            rest = remaining[:index] + remaining[index + 1:]
            if (last is not None and tasks[item] == last) or not feasible(rest, tasks[item]):
                continue
            result.append(item)
            if extend(rest):
                return True
            result.pop()
        return False

    if not extend(pool):  # pragma: no cover - the schema rejects impossible groups
        raise ValueError("no order keeps items of one task apart")
    return result
