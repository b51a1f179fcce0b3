"""The working form of an automaton between construction steps."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Raw", "SINK"]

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
