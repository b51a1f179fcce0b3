"""Signed form tokens: what a page was (whose, which step, when sent), carried by its form.

A page's form posts its token back; the server trusts only what it signed itself, so a
forged item id, a form from another site (no token: CSRF) or an edited send time is
refused, and no server process needs to remember what it sent.  Every process of one
server signs with the same secret (``HLTL_SERVE_SECRET``).
"""

from __future__ import annotations

import base64
import hashlib
import hmac
import json
import time

__all__ = ["Signer", "wall_ms"]

MAX_TOKEN = 600  # characters: longer is not one of ours


def wall_ms() -> int:
    """Milliseconds of the wall clock: every worker of a server reads the same one."""
    return time.time_ns() // 1_000_000


class Signer:
    def __init__(self, secret: bytes):
        self.secret = secret

    def sign(self, **fields) -> str:
        body = base64.urlsafe_b64encode(json.dumps(fields, separators=(",", ":")).encode()).decode()
        return f"{body}.{self._mac(body)}"

    def read(self, token: str | None) -> dict | None:
        """The fields of a token this server signed, else None (missing, forged or mangled)."""
        if not token or len(token) > MAX_TOKEN or token.count(".") != 1:
            return None
        body, mac = token.split(".")
        if not hmac.compare_digest(mac, self._mac(body)):
            return None
        try:
            fields = json.loads(base64.urlsafe_b64decode(body.encode()))
        except ValueError:
            return None
        return fields if isinstance(fields, dict) else None

    def _mac(self, body: str) -> str:
        return hmac.new(self.secret, body.encode(), hashlib.sha256).hexdigest()[:32]
