"""A user's own keys: a YAML file mapping binding ids to keys, checked before the app starts.

    # ~/.config/hltl/keys.yaml
    editor.save: ctrl+w
    app.quit: ctrl+x

Ids are those of :mod:`hltl.tui.keymap`; ``hltl-tui --keys FILE`` names another file.
A mistake stops the app with the file, line and column, never a half-applied keymap.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["default_path", "load_keys", "known_ids", "valid_key"]

MODIFIERS = frozenset({"ctrl", "shift", "alt", "meta", "super", "hyper"})


def default_path() -> Path:
    """Where a user's keys live unless ``--keys`` says otherwise (XDG config folder)."""
    config = os.environ.get("XDG_CONFIG_HOME") or Path.home() / ".config"
    return Path(config) / "hltl" / "keys.yaml"


def _scopes():
    """Keys that are live together: the app's with each screen's."""
    from hltl.tui.keymap import APP, SCREEN_KEYS

    return {mode: APP + keys for mode, keys in SCREEN_KEYS.items()}


def known_ids() -> frozenset[str]:
    """Every binding id a keys file may name."""
    return frozenset(k.id for keys in _scopes().values() for k in keys)


def valid_key(key: str) -> bool:
    """Whether Textual knows ``key`` (``ctrl+w``, ``f5``, ``[``, ``left_square_bracket``...)."""
    from textual.keys import Keys, key_to_character

    *modifiers, name = key.split("+") if key != "+" else ["+"]
    if not name or any(m not in MODIFIERS for m in modifiers):
        return False
    named = {k.value.split("+")[-1] for k in Keys}
    return (len(name) == 1 and name.isprintable()) or name in named or key_to_character(name) is not None


def load_keys(path: str | Path) -> tuple[tuple[str, str], ...]:
    """The (binding id, keys) pairs of a keys file; raises ``HltlError`` with every mistake in it."""
    from hltl.grammar.errors import HltlError
    from hltl.grammar.textfile import read_text
    from hltl.grammar.yamlcheck import Problems, unknown_name, wrong_type
    from hltl.grammar.yamldoc import load_yaml

    doc = load_yaml(read_text(path), str(path), HltlError)
    if doc.data is None:
        return ()
    problems = Problems(doc, HltlError)
    if not problems.expect((), doc.data, dict, "a mapping of binding ids to keys, e.g. 'editor.save: ctrl+w'"):
        problems.raise_any()
    known = known_ids()
    for name, keys in doc.data.items():
        if name not in known:
            problems.add((name,), unknown_name("binding", name, known), key=True)
        elif not isinstance(keys, str) or not keys.strip() or not all(
                valid_key(k.strip()) for k in keys.split(",")):
            problems.add((name,), wrong_type("keys such as 'ctrl+w', 'f5' or 'f5,ctrl+g'", keys))
    problems.raise_any()
    chosen = {name: keys.replace(" ", "") for name, keys in doc.data.items()}
    _refuse_clashes(problems, chosen)
    problems.raise_any()
    return tuple(chosen.items())


def _refuse_clashes(problems, chosen: dict[str, str]) -> None:
    """Two bindings live at once on one key: the user's choice would silently hide one."""
    defaults = {k.id: k.keys for keys in _scopes().values() for k in keys}
    changed = {name for name, keys in chosen.items() if keys != defaults[name]}
    for scope, keys in _scopes().items():
        owner: dict[str, str] = {}
        for k in keys:
            for key in chosen.get(k.id, k.keys).split(","):
                other = owner.setdefault(key, k.id)
                if other != k.id and (k.id in changed or other in changed):
                    mine = k.id if k.id in changed else other
                    problems.add((mine,), f"'{key}' would do both '{other}' and '{k.id}' on the {scope} "
                                          "screen; choose another key")
