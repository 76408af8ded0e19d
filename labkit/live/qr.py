"""The headset page's URL as a QR code in the terminal, for the headset's camera to scan.

Examples
--------
>>> text = terminal_qr("https://192.0.2.7:8765/?token=abc")
>>> lines = text.splitlines()
>>> len(lines) > 10 and len({len(line) for line in lines}) == 1
True
"""

from __future__ import annotations

import io

__all__ = ["terminal_qr"]


def terminal_qr(url: str) -> str:
    """``url`` as a QR code drawn with block characters (two modules per line), quiet zone
    included; error correction level M, so a phone or headset camera reads it off a screen."""
    import segno

    out = io.StringIO()
    segno.make(url, error="m", micro=False).terminal(out=out, compact=True, border=2)
    return out.getvalue()
