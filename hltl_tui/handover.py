"""Handing the study screen to a participant, and back to the researcher only.

While a participant has the screen, nothing of the researcher's is in reach: other
screens, results, other participants' codes, quitting.  Getting the screen back takes
the passphrase the researcher set on the start panel before the first participant; it
is kept for the app's run as a salted hash, never as typed.
"""

from __future__ import annotations

import hashlib
import hmac
import secrets
from dataclasses import dataclass

__all__ = ["ResearcherLock", "MIN_PASSPHRASE"]

MIN_PASSPHRASE = 4  # characters: enough that a participant's stray keys do not find it


@dataclass(frozen=True)
class ResearcherLock:
    salt: bytes
    digest: bytes

    @classmethod
    def of(cls, passphrase: str) -> "ResearcherLock":
        """A lock that ``passphrase`` opens; ValueError if it is too short to be one.

        >>> lock = ResearcherLock.of("blue heron")
        >>> lock.opens("blue heron"), lock.opens("blue")
        (True, False)
        """
        if len(passphrase.strip()) < MIN_PASSPHRASE:
            raise ValueError(f"a passphrase has at least {MIN_PASSPHRASE} characters")
        salt = secrets.token_bytes(16)
        return cls(salt, _hash(salt, passphrase))

    def opens(self, attempt: str) -> bool:
        return hmac.compare_digest(self.digest, _hash(self.salt, attempt))


def _hash(salt: bytes, text: str) -> bytes:
    return hashlib.pbkdf2_hmac("sha256", text.encode("utf-8"), salt, 50_000)
