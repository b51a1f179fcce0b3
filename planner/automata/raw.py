"""The working form of an automaton between construction steps."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Raw", "SINK", "Numbering"]

SINK = -1  # terminal value of the rejecting sink in transition diagrams


@dataclass
class Raw:
    """States 0..n-1; ``trans[q]`` is a diagram over state numbers (SINK for the sink).

    ``initial`` is 0, or SINK when the language is empty.
    """

    trans: list[int]
    accepting: list[bool]
    initial: int = 0

    @property
    def size(self) -> int:
        return len(self.trans)


class Numbering:
    """Numbers states by their keys (terms, pairs) in the order they are first met."""

    __slots__ = ("number", "keys", "charge")

    def __init__(self, first, work):
        self.number = {first: 0}
        self.keys = [first]
        self.charge = work.charge  # the construction's: a limit stops the numbering

    def __call__(self, key) -> int:
        found = self.number.get(key)
        if found is None:
            found = self.number[key] = len(self.keys)
            self.keys.append(key)
            self.charge(len(self.keys))
        return found
