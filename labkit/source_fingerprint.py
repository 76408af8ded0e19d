"""The sha256 of labkit's own code: work resumed from disk was computed by the same code.

``labkit simulate`` and ``labkit fit-model`` keep each simulated participant on disk and, run
again, take what is there instead of simulating it anew. ``labkit.__version__`` moves only at
a release, so a resumed run keyed on it alone would mix participants of two simulators after
an edit between releases (a changed participant model, say), and report the mixture as one
model's. :func:`source_sha256` fingerprints the code itself; a design's manifest and the fit's
cache keys include it, and a run whose code changed is refused or redone, never mixed.

It covers every ``.py`` file of the installed ``labkit`` package (its path inside the package
and its bytes, in path order); the bundled protocols are in the manifest by their own sha256.
Read once per process: about 2 MB, a few milliseconds.
"""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path

__all__ = ["source_sha256"]

_PACKAGE = Path(__file__).resolve().parent


@functools.cache
def source_sha256() -> str:
    """The sha256 (hex) of labkit's Python source: each file's package-relative path and
    bytes, in path order, each prefixed by its length so that no two trees hash alike.

    Examples
    --------
    >>> len(source_sha256()), source_sha256() == source_sha256()
    (64, True)
    """
    digest = hashlib.sha256()
    for path in sorted(_PACKAGE.rglob("*.py")):
        name = path.relative_to(_PACKAGE).as_posix().encode("utf-8")
        data = path.read_bytes()
        for part in (name, data):
            digest.update(len(part).to_bytes(8, "little"))
            digest.update(part)
    return digest.hexdigest()
