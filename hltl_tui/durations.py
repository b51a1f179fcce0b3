"""How the faces write a duration, in one place: the same words everywhere, and one switch
(``MASKED``) that snapshot tests turn on so a run's timings never make a picture differ.

>>> seconds(0.3183), milliseconds(0.0124)
('0.32 s', '12 ms')
"""

from __future__ import annotations

__all__ = ["seconds", "milliseconds", "MASKED"]

MASKED = False  # snapshot tests: every duration reads as the same placeholder


def seconds(value: float, places: int = 2) -> str:
    """``value`` seconds as ``0.32 s`` (``places`` decimals)."""
    if MASKED:
        return "#." + "#" * places + " s" if places else "# s"
    return f"{value:.{places}f} s"


def milliseconds(value: float, places: int = 0) -> str:
    """``value`` seconds as milliseconds, ``12 ms`` (``places`` decimals: ``0.4 ms``)."""
    if MASKED:
        return "##." + "#" * places + " ms" if places else "## ms"
    return f"{value * 1000:.{places}f} ms"
