"""A user's own keys: a YAML file mapping binding ids to keys, checked before the app starts.

    # ~/.config/hltl/keys.yaml
    editor.save: ctrl+w
    app.quit: ctrl+x

Ids are those of :mod:`hltl_tui.keymap`; ``hltl-tui --keys FILE`` names another file.
A mistake stops the app with the file, line and column, never a half-applied keymap.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

__all__ = ["default_path", "load_keys", "known_ids"]

KEY_TEXT = re.compile(r"^[a-z0-9_+\-]+(,[a-z0-9_+\-]+)*$")


def default_path() -> Path:
    config = os.environ.get("XDG_CONFIG_HOME") or Path.home() / ".config"
    return Path(config) / "hltl" / "keys.yaml"


def known_ids() -> frozenset[str]:
    from hltl_tui import keymap

    return frozenset(k.id for keys in (keymap.APP, keymap.EDITOR, keymap.PLAN, keymap.STUDY) for k in keys)


def load_keys(path: str | Path) -> tuple[tuple[str, str], ...]:
    """The (binding id, keys) pairs of a keys file; raises ``HltlError`` at the first mistake."""
    from grammar.check import did_you_mean
    from grammar.errors import HltlError
    from planner.yamldoc import load_yaml

    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        from grammar.errors import Diagnostic

        raise HltlError(Diagnostic(f"cannot read the keys file: {error}", str(path))) from None
    doc = load_yaml(text, str(path), HltlError)
    if doc.data is None:
        return ()
    if not isinstance(doc.data, dict):
        raise doc.error(HltlError, (), "a keys file maps binding ids to keys, e.g. 'editor.save: ctrl+w'")
    known = known_ids()
    for name, keys in doc.data.items():
        if name not in known:
            raise doc.error(HltlError, (name,), f"no binding '{name}'{did_you_mean(str(name), known)}")
        if not isinstance(keys, str) or not KEY_TEXT.match(keys.strip().lower()):
            raise doc.error(HltlError, (name,), f"'{name}' needs keys such as 'ctrl+w' or 'f5,ctrl+g', "
                                                f"not {keys!r}")
    return tuple((name, keys.strip().lower()) for name, keys in doc.data.items())
