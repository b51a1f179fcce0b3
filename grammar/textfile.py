"""Reading and writing a user's file: a path becomes its text, or an error that says where and why;
a file is written whole or not at all.

Every file a person hands the tool (specs, worlds, scenarios, studies, answers,
traces, keys) is read here, so each gets the same treatment: a missing file, a
folder, a permission problem or bytes that are not UTF-8 become an
:class:`~hltl.grammar.errors.HltlError` naming the file, and for bad bytes the line,
column and byte offset of the first one.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from hltl.grammar.errors import Diagnostic, HltlError

__all__ = ["read_text", "decode", "write_whole"]


def read_text(path: str | Path, kind: type[HltlError] = HltlError) -> str:
    """The UTF-8 text of ``path``; every way reading can fail raises ``kind``.

    >>> read_text("/no/such/file.hltl")
    Traceback (most recent call last):
    hltl.grammar.errors.HltlError: /no/such/file.hltl: error: no such file
    """
    name = str(path)
    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        raise kind(Diagnostic("no such file", name)) from None
    except IsADirectoryError:
        raise kind(Diagnostic("is a folder, not a file", name)) from None
    except PermissionError:
        raise kind(Diagnostic("cannot be read: permission denied", name)) from None
    except OSError as error:
        raise kind(Diagnostic(f"cannot be read: {error.strerror or error}", name)) from None
    return decode(data, name, kind)


def decode(data: bytes, filename: str, kind: type[HltlError] = HltlError) -> str:
    """``data`` as UTF-8 text (a leading byte-order mark dropped); else ``kind`` at the first bad byte."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise kind(_not_utf8(data, filename, error.start)) from None
    return text[1:] if text.startswith("\ufeff") else text


def _not_utf8(data: bytes, filename: str, offset: int) -> Diagnostic:
    line_start = data.rfind(b"\n", 0, offset) + 1
    line = data.count(b"\n", 0, offset) + 1
    line_end = data.find(b"\n", offset)
    raw = data[line_start: len(data) if line_end < 0 else line_end]
    prefix = data[line_start:offset].decode("utf-8", errors="replace")
    return Diagnostic(f"not a UTF-8 text file: byte 0x{data[offset]:02x} (at byte {offset}) is not UTF-8; "
                      "save the file as UTF-8", filename, line, len(prefix) + 1,
                      raw.decode("utf-8", errors="replace"))


def write_whole(path: str | Path, data: str | bytes) -> None:
    """Write beside ``path``, flush to disk, then rename over it; raises OSError (naming ``path``),
    leaving nothing behind, so a crash leaves the old version or the new, never half of one.

    A symbolic link is followed (the file it points to is replaced, the link stays) and the old
    file's permissions are kept, so saving never makes a private file readable by others.
    """
    target = Path(os.path.realpath(path))
    partial = target.with_name(f".{target.name}.saving")
    try:
        with open(partial, "wb") as out:
            out.write(data.encode("utf-8") if isinstance(data, str) else data)
            out.flush()
            os.fsync(out.fileno())
        if target.exists():
            os.chmod(partial, stat.S_IMODE(target.stat().st_mode))
        partial.replace(target)
        _sync_folder(target.parent)
    except OSError as error:
        partial.unlink(missing_ok=True)
        error.filename = str(path)  # the user's name, not the partial file's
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
