"""The live view: a session's channels over the Foxglove WebSocket protocol, and the headset page.

* :mod:`labkit.live.server` — :class:`LiveServer` (``session run --live``), which puts together:
  the transport (:mod:`labkit.live.transport`: the SDK's server on loopback behind labkit's
  token-checking proxy, :mod:`labkit.live.proxy`, with TLS off loopback, :mod:`labkit.live.tls`),
  publishing off the loop thread (:mod:`labkit.live.publisher`), the taps on the trial's
  recorder (:mod:`labkit.live.tap`), the headset's render echoes (:mod:`labkit.live.echo`) and
  its calibration (:mod:`labkit.live.calibration`).
* :mod:`labkit.live.replay` — serve a recorded trial at its recorded pace (``labkit live
  replay``).
* :mod:`labkit.live.layout` — the Foxglove/Lichtblick layout per task, its goals by name
  (``labkit live layout``).
* :mod:`labkit.live.calibration` — the robot base frame in the headset's space (Kabsch fit),
  judged, stored with the session and restored.
* :mod:`labkit.live.tap` — :class:`LiveTap`, a trial recorder that also offers every message to
  the live server, and the trial link that records what clients send.
* ``labkit/live/web/`` — the built headset page from ``hololens/`` (served by the server).

This package sits above :mod:`labkit.record` (it reads MCAP for replay and records what clients
send) and below :mod:`labkit.study`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from labkit._lazy import lazy_exports

if TYPE_CHECKING:
    from labkit.live.calibration import CalibrationError, RigidFit, check_fit, fit_rigid
    from labkit.live.proxy import LiveServerError
    from labkit.live.qr import terminal_qr
    from labkit.live.replay import replay_trial
    from labkit.live.server import LiveServer, LiveStatus
    from labkit.live.tap import LiveTap
    from labkit.live.tls import TlsFiles
    from labkit.live.transport import parse_address

_SOURCES = {
    name: f"labkit.live.{module}"
    for name, module in {
        "CalibrationError": "calibration",
        "RigidFit": "calibration",
        "check_fit": "calibration",
        "fit_rigid": "calibration",
        "LiveServerError": "proxy",
        "replay_trial": "replay",
        "LiveServer": "server",
        "LiveStatus": "server",
        "parse_address": "transport",
        "LiveTap": "tap",
        "TlsFiles": "tls",
        "terminal_qr": "qr",
    }.items()
}
__getattr__, __dir__ = lazy_exports(__name__, _SOURCES)

__all__ = [
    "CalibrationError",
    "LiveServer",
    "LiveServerError",
    "LiveStatus",
    "LiveTap",
    "RigidFit",
    "TlsFiles",
    "check_fit",
    "fit_rigid",
    "parse_address",
    "replay_trial",
    "terminal_qr",
]
