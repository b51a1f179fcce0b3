"""Writing a user's file so that a crash leaves the old version or the new, never half of one."""

from __future__ import annotations

from pathlib import Path

__all__ = ["write_whole"]


def write_whole(path: Path, text: str) -> None:
    """Write beside ``path``, then rename over it; raises OSError with nothing left behind."""
    partial = path.with_name(f".{path.name}.saving")
    try:
        partial.write_text(text, encoding="utf-8")
        partial.replace(path)
    except OSError:
        partial.unlink(missing_ok=True)
        raise
