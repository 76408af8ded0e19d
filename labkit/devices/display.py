"""Is there a real display for the participant's window? (X11 or Wayland; Xvfb counts.)

A session with a person shows the distractor game (and, in the GUI condition, the belief panel)
in a window. SDL's ``dummy`` and ``offscreen`` video drivers open windows that nobody can see,
so a session run under them would record trials of a person looking at nothing. This module
finds the display the window would go to, without opening a window:

* ``SDL_VIDEODRIVER`` set to a driver that draws nowhere (``dummy``, ``offscreen``): not a
  display, whatever else is set;
* ``WAYLAND_DISPLAY``: its socket in ``XDG_RUNTIME_DIR`` (or the absolute path it names) must
  accept a connection;
* ``DISPLAY``: a local X server (``:N``) must accept a connection on ``/tmp/.X11-unix/XN`` (an
  Xvfb server does); a remote one (``host:N``) on TCP port 6000 + N.

Examples
--------
>>> find_display({"SDL_VIDEODRIVER": "dummy", "DISPLAY": ":0"}).ready
False
>>> print(find_display({}).detail)  # doctest: +ELLIPSIS
no display: neither DISPLAY nor WAYLAND_DISPLAY is set...
"""

from __future__ import annotations

import os
import re
import socket
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

__all__ = ["HEADLESS_DRIVERS", "DisplayCheck", "find_display"]

#: SDL video drivers that open windows no one can see.
HEADLESS_DRIVERS = frozenset({"dummy", "offscreen"})
_HOW = (
    "a session with a person needs the distractor window on a real display (an X or "
    "Wayland desktop, or Xvfb for a test); only simulated participants run without one "
    "(--participant sim)"
)


@dataclass(frozen=True)
class DisplayCheck:
    """Whether a window would be visible, and on what (or what is missing)."""

    ready: bool
    kind: str
    detail: str


def _answers(address: str | tuple[str, int], family: int) -> bool:
    with socket.socket(family, socket.SOCK_STREAM) as probe:
        probe.settimeout(2.0)
        try:
            probe.connect(address)
        except OSError:
            return False
    return True


def _x11(display: str) -> DisplayCheck:
    match = re.fullmatch(r"(?P<host>[^:]*):(?P<number>\d+)(\.\d+)?", display)
    if match is None:
        return DisplayCheck(
            False,
            "x11",
            f"DISPLAY={display!r} is not an X display name (expected :N or host:N); {_HOW}",
        )
    host, number = match["host"], int(match["number"])
    if host in ("", "unix"):
        path = f"/tmp/.X11-unix/X{number}"
        if _answers(path, socket.AF_UNIX):
            return DisplayCheck(True, "x11", f"X display {display} ({path} answers)")
        return DisplayCheck(
            False, "x11", f"DISPLAY={display} but no X server answers on {path}; {_HOW}"
        )
    if _answers((host or "localhost", 6000 + number), socket.AF_INET):
        return DisplayCheck(True, "x11", f"X display {display} (TCP port {6000 + number})")
    return DisplayCheck(
        False, "x11", f"DISPLAY={display} but no X server answers on {host}:{6000 + number}; {_HOW}"
    )


def _wayland(name: str, env: Mapping[str, str]) -> DisplayCheck:
    path = Path(name) if name.startswith("/") else Path(env.get("XDG_RUNTIME_DIR", "")) / name
    if _answers(str(path), socket.AF_UNIX):
        return DisplayCheck(True, "wayland", f"Wayland display {name} ({path} answers)")
    return DisplayCheck(
        False, "wayland", f"WAYLAND_DISPLAY={name} but {path} does not answer; {_HOW}"
    )


def find_display(env: Mapping[str, str] | None = None) -> DisplayCheck:
    """Where the participant's window would appear (see the module docstring)."""
    env = os.environ if env is None else env
    driver = env.get("SDL_VIDEODRIVER", "").strip().lower()
    if driver in HEADLESS_DRIVERS:
        return DisplayCheck(
            False,
            driver,
            f"SDL_VIDEODRIVER={driver} draws into a window no one "
            f"can see; unset it. {_HOW[0].upper()}{_HOW[1:]}",
        )
    wayland = env.get("WAYLAND_DISPLAY", "")
    x_display = env.get("DISPLAY", "")
    if wayland and driver in ("", "wayland"):
        found = _wayland(wayland, env)
        if found.ready or not x_display:
            return found
    if x_display:
        return _x11(x_display)
    return DisplayCheck(
        False, "none", f"no display: neither DISPLAY nor WAYLAND_DISPLAY is set; {_HOW}"
    )
