"""Writing a user's file so that a crash leaves the old version or the new, never half of one."""

from __future__ import annotations

import os
import stat
from pathlib import Path

__all__ = ["write_whole"]


def write_whole(path: Path, text: str) -> None:
    """Write beside ``path``, flush to disk, then rename over it; raises OSError, leaving nothing behind.

    A symbolic link is followed (the file it points to is replaced, the link stays) and the old
    file's permissions are kept, so saving never makes a private file readable by others.
    """
    target = Path(os.path.realpath(path))
    partial = target.with_name(f".{target.name}.saving")
    try:
        with open(partial, "w", encoding="utf-8") as out:
            out.write(text)
            out.flush()
            os.fsync(out.fileno())
        if target.exists():
            os.chmod(partial, stat.S_IMODE(target.stat().st_mode))
        partial.replace(target)
        _sync_folder(target.parent)
    except OSError:
        partial.unlink(missing_ok=True)
        raise


def _sync_folder(folder: Path) -> None:
    """Make the rename itself durable (where the platform allows opening a folder)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
