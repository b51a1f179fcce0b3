"""How a reading names things: a proposition by its kind in the world, and by the world's words.

Without a world a name is a condition ("a holds").  In a world a region is a place ("at desk
d5", "visit desk d5"), an action is done ("carrying the bin", "carry the bin"), using the
world's ``words`` when it has them ("doing carry" without); a spec is a task ("phi2_1 is
done", "do phi2_1").  Names stay plain text: no markup in a reading.

>>> Words().holds("a"), Words(specs=frozenset({"t"})).holds("t", positive=False)
('a holds', 't is not done')
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Words", "and_list"]


@dataclass(frozen=True)
class Words:
    """What the names of a formula are: specs (tasks) and a world's vocabulary (or nothing)."""

    vocabulary: object = None
    specs: frozenset[str] = frozenset()

    def kind(self, name: str) -> str | None:
        if name in self.specs:
            return "spec"
        return self.vocabulary.kind(name) if self.vocabulary is not None else None

    def _words(self, name: str) -> tuple[str, ...]:
        if self.vocabulary is None or name in self.specs or not hasattr(self.vocabulary, "words"):
            return ()
        return self.vocabulary.words(name)

    def place(self, name: str) -> str:
        """A region as a noun: ``desk d5`` (the world's word), else its name."""
        words = self._words(name)
        return words[0] if self.kind(name) == "region" and words else name

    def doing(self, name: str) -> str:
        """An action under way: ``carrying the bin``, else ``doing carry``."""
        words = self._words(name)
        return words[1] if len(words) == 2 else f"doing {name}"

    def holds(self, name: str, positive: bool = True) -> str:
        """The name as a condition with its verb: ``a holds``, ``at desk d5``, ``t is done``."""
        kind = self.kind(name)
        if kind == "region":
            return f"{'' if positive else 'not '}at {self.place(name)}"
        if kind == "action":
            return f"{'' if positive else 'not '}{self.doing(name)}"
        if kind == "spec":
            return f"{name} is {'' if positive else 'not '}done"
        return f"{name} {'holds' if positive else 'does not hold'}"

    def verb(self, way: str, name: str) -> tuple[str, str]:
        """(the verb, the name as it follows it) in a pattern's slot: ``("visit", "desk d5")``
        for ``{visit l}``; for ``{at l}`` the name as a condition: ``("", "carrying the bin")``, and
        ``("", "a holds")`` for a name the world does not know."""
        kind, words = self.kind(name), self._words(name)
        if way == "visit":
            if kind == "action" and len(words) == 2:
                return "", words[0]
            return {"region": "visit", "action": "do", "spec": "do"}.get(kind, "reach"), self.place(name)
        return "", self.holds(name)

    def visit(self, name: str) -> str:
        """The name as something to achieve: ``reach a``, ``visit desk d5``, ``carry the bin``, ``do t``."""
        verb, noun = self.verb("visit", name)
        return f"{verb} {noun}".strip()

    def fits(self, hole, name: str) -> bool:
        """Whether ``name`` may fill ``hole`` in a reading (a spec is no region, a place no action)."""
        kind = self.kind(name)
        if hole.kind in ("region", "action"):
            return kind in (None, hole.kind)
        return hole.kind != "spec" or kind == "spec"


def and_list(items: list[str], word: str = "and") -> str:
    """``a, b and c`` (or ``a, b or c``)."""
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + f" {word} " + items[-1]
