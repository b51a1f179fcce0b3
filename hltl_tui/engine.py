"""The app's one door to the automata engine and the planner from worker threads.

The engine's decision diagrams and caches are shared, process-wide tables that are
not safe for two threads at once.  Workers take ``ENGINE`` around every call into
``planner``; a worker that was replaced passes its cancel check so it lets go soon.
"""

from __future__ import annotations

import threading
from contextlib import contextmanager

__all__ = ["ENGINE", "Cancelled", "engine_turn"]

ENGINE = threading.Lock()


class Cancelled(Exception):
    """A worker was replaced or stopped while it waited for the engine."""


@contextmanager
def engine_turn(cancelled=lambda: False, on_wait=None):
    """Hold the engine for one piece of work; raise :class:`Cancelled` if stopped while waiting.

    A long plan holds the engine for its whole run; a worker waiting behind it
    checks every 50 ms whether it is still wanted, so stale work never piles up.
    ``on_wait`` is called once if the engine is busy, so the user hears why nothing moves.
    """
    if not ENGINE.acquire(blocking=False):
        if on_wait is not None:
            on_wait()
        while not ENGINE.acquire(timeout=0.05):
            if cancelled():
                raise Cancelled
    try:
        yield
    finally:
        ENGINE.release()
