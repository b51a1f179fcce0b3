"""Helpers the subcommands share: reading files, printing diagnostics, JSON output."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from grammar.errors import Diagnostic, HltlError

EXIT_OK, EXIT_INPUT, EXIT_USAGE = 0, 1, 2


def read_text(path: str) -> str:
    """The file's text; a missing or unreadable file becomes an HltlError."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise HltlError(Diagnostic("no such file", path)) from None
    except IsADirectoryError:
        raise HltlError(Diagnostic("is a directory, not a file", path)) from None
    except UnicodeDecodeError as error:
        raise HltlError(Diagnostic(f"not UTF-8 text ({error.reason} at byte {error.start})", path)) from None
    except OSError as error:
        raise HltlError(Diagnostic(error.strerror or str(error), path)) from None


def print_error(error: HltlError) -> None:
    """One-screen message on stderr: each diagnostic with its line and caret."""
    from rich.console import Console
    from rich.markup import escape

    console = Console(stderr=True, highlight=False)
    for diagnostic in error.diagnostics[:20]:
        head, _, rest = diagnostic.render().partition("\n")
        console.print(f"[bold red]{escape(head)}[/]")
        if rest:
            console.print(escape(rest))
    if len(error.diagnostics) > 20:
        console.print(f"... and {len(error.diagnostics) - 20} more")


def print_json(data) -> None:
    json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
    sys.stdout.write("\n")
