"""The app's one door to the automata engine and the planner from worker threads.

The engine's decision diagrams and caches are shared, process-wide tables that are
not safe for two threads at once.  Workers take ``ENGINE`` around every call into
``planner``; a worker that was replaced passes its cancel check so it lets go soon.
"""

from __future__ import annotations

import threading

__all__ = ["ENGINE"]

ENGINE = threading.Lock()
