"""The plugin registry: channels, robots, instruments and measures by name, from entry points.

A plugin is an ordinary installed package that declares entry points in one of the groups of
:data:`GROUPS` (``labkit.channels``, ``labkit.robots``, ``labkit.instruments``,
``labkit.measures``), as PsychoPy's plugins and pytest's plugin discovery do. labkit's own
channels (gui, ar, haptic), robots (sim, pybullet, franka), questionnaire instruments
(nasa_tlx, sus, godspeed) and trial measures are declared the same way in labkit's
``pyproject.toml``: there is one path for all.

What each kind must be (the typed interfaces the house already has):

============ =========================================================================
kind         the object an entry point names
============ =========================================================================
channels     a subclass of :class:`labkit.feedback.channel.FeedbackChannel` whose ``id`` is
             the entry point's name (see :mod:`labkit.feedback.stack` and docs/plugins.md)
robots       a :class:`~labkit.devices.robot.base.RobotBase` subclass (which implements the
             :class:`labkit.devices.robot.base.Robot` protocol) whose ``kind`` is the name
instruments  an object implementing :class:`labkit.protocol.instrument.Instrument` whose
             ``id`` is the name (a questionnaire with its items, formats and scoring)
measures     a :class:`labkit.record.measures.Measure` (labkit's own, computed together) or
             an object implementing :class:`labkit.record.measures.TrialMeasure` (a
             plugin's: its description and ``compute(records)``) whose ``name`` is the name
============ =========================================================================

Entry points are *listed* cheaply (the installed distributions' metadata, read once and cached)
and *loaded* lazily, by name: importing this module imports no plugin, and looking up one
channel imports that channel's module only. A plugin that fails to import is reported with its
error (:func:`plugin_rows`) while the others still load.

Examples
--------
>>> {"gui", "ar", "haptic"} <= set(names("channels"))
True
>>> load("robots", "sim").__name__
'KinematicRobot'
>>> load("channels", "smell")
Traceback (most recent call last):
...
labkit.plugins.MissingPluginError: no labkit.channels plugin 'smell' is installed ...
"""

from __future__ import annotations

import functools
import importlib.metadata
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

from labkit.errors import LabkitError

__all__ = [
    "GROUPS",
    "KINDS",
    "MissingPluginError",
    "PluginError",
    "PluginInfo",
    "PluginKind",
    "PluginLoadError",
    "PluginRow",
    "describe",
    "install_hint",
    "load",
    "names",
    "plugin_rows",
    "provenance_entries",
    "refresh",
]

#: The kinds of plugin, each with the entry-point group that holds it.
PluginKind = Literal["channels", "robots", "instruments", "measures"]
KINDS: tuple[PluginKind, ...] = ("channels", "robots", "instruments", "measures")
GROUPS: Mapping[PluginKind, str] = {kind: f"labkit.{kind}" for kind in KINDS}

#: The distribution that provides labkit's built-in plugins.
_LABKIT = "labkit"


class PluginError(LabkitError):
    """A plugin that is missing, or that is installed but does not load."""


class MissingPluginError(PluginError, LookupError):
    """No installed package provides the named plugin."""


class PluginLoadError(PluginError, ImportError):
    """A plugin's entry point is installed but importing it, or checking it, failed."""


@dataclass(frozen=True, slots=True)
class PluginInfo:
    """One installed plugin: an entry point of a ``labkit.<kind>`` group.

    Attributes
    ----------
    name : str
        The entry point's name: the id a protocol or an option uses (``"audio"``).
    kind : str
        One of :data:`KINDS`.
    package : str
        The distribution that declares it (``"labkit"`` for the built-ins).
    version : str
        That distribution's version.
    target : str
        ``module:attribute``, what the entry point loads.
    """

    name: str
    kind: PluginKind
    package: str
    version: str
    target: str

    @property
    def module(self) -> str:
        """The module the entry point imports."""
        return self.target.partition(":")[0].strip()

    @property
    def builtin(self) -> bool:
        """Whether labkit itself provides it."""
        return self.package == _LABKIT

    @property
    def group(self) -> str:
        """The entry-point group, ``labkit.<kind>``."""
        return GROUPS[self.kind]


@functools.cache
def _scan() -> dict[str, dict[str, importlib.metadata.EntryPoint]]:
    # One pass over the installed distributions for every group: a pass reads every
    # distribution's entry points (about 0.2 s with this venv's few hundred packages).
    everything = importlib.metadata.entry_points()  # every group; selecting reads no more
    found: dict[str, dict[str, importlib.metadata.EntryPoint]] = {}
    for group in GROUPS.values():
        found[group] = {}
        for ep in everything.select(group=group):
            # Two distributions may declare one name (an old copy on sys.path): the first on
            # the path wins, as import does.
            found[group].setdefault(ep.name, ep)
    return found


def _entry_points(kind: PluginKind) -> dict[str, importlib.metadata.EntryPoint]:
    return _scan()[GROUPS[kind]]


def refresh() -> None:
    """Forget the cached entry points and loaded plugins (after installing a package)."""
    _scan.cache_clear()
    _load.cache_clear()


def names(kind: PluginKind) -> tuple[str, ...]:
    """The names of the installed plugins of ``kind``, sorted (nothing is imported)."""
    return tuple(sorted(_entry_points(kind)))


def _info(kind: PluginKind, ep: importlib.metadata.EntryPoint) -> PluginInfo:
    dist = ep.dist
    package = dist.name if dist is not None else "?"
    version = dist.version if dist is not None else "?"
    return PluginInfo(ep.name, kind, package, version, ep.value)


def describe(kind: PluginKind, name: str) -> PluginInfo:
    """The :class:`PluginInfo` of one installed plugin (nothing is imported).

    Raises
    ------
    MissingPluginError
        When no installed package declares it.
    """
    ep = _entry_points(kind).get(name)
    if ep is None:
        raise _missing(kind, name)
    return _info(kind, ep)


def install_hint(kind: PluginKind, name: str, package: str | None = None) -> str:
    """What to install for a missing plugin: the package when known, else the entry point.

    >>> install_hint("channels", "audio")
    'install a package providing entry point labkit.channels:audio'
    >>> install_hint("channels", "audio", "labkit-plugin-audio")
    'install it with `pip install labkit-plugin-audio`'
    """
    hint = (
        f"install it with `pip install {package}`"
        if package
        else f"install a package providing entry point {GROUPS[kind]}:{name}"
    )
    return hint + _stale_install(kind)


def _stale_install(kind: PluginKind) -> str:
    """A note when not even labkit's own plugins of ``kind`` are registered: labkit was
    installed before they were entry points (an old editable install), not a missing plugin."""
    if any(ep.dist is not None and ep.dist.name == _LABKIT for ep in _entry_points(kind).values()):
        return ""
    return (
        f" (none of labkit's own {GROUPS[kind]} entry points is registered either: this labkit "
        "was installed before they existed; run `pip install -e .` in labkit's folder, or "
        "reinstall labkit)"
    )


def _missing(kind: PluginKind, name: str, package: str | None = None) -> MissingPluginError:
    known = ", ".join(names(kind)) or "none"
    return MissingPluginError(
        f"no {GROUPS[kind]} plugin {name!r} is installed (installed: {known}); "
        f"{install_hint(kind, name, package)}"
    )


@functools.cache
def _load(kind: PluginKind, name: str) -> object:
    ep = _entry_points(kind).get(name)
    if ep is None:
        raise _missing(kind, name)
    try:
        return ep.load()
    except Exception as error:  # any failure of a third party's import is that plugin's fault
        info = _info(kind, ep)
        raise PluginLoadError(
            f"the {GROUPS[kind]} plugin {name!r} ({info.package} {info.version}, {ep.value}) "
            f"failed to load: {type(error).__name__}: {error}; reinstall or fix that package"
        ) from error


def load(kind: PluginKind, name: str, package: str | None = None) -> object:
    """Import and return the object the plugin ``name`` of ``kind`` names (cached).

    Parameters
    ----------
    kind : str
        One of :data:`KINDS`.
    name : str
        The plugin's name (the entry point's name).
    package : str, optional
        The package that would provide it, for the message when it is missing.

    Raises
    ------
    MissingPluginError
        No installed package declares it; the message says what to install.
    PluginLoadError
        Its module failed to import (the message names the package and the error).
    """
    try:
        return _load(kind, name)
    except MissingPluginError:
        raise _missing(kind, name, package) from None


@dataclass(frozen=True, slots=True)
class PluginRow:
    """:func:`plugin_rows`: one installed plugin and whether it loads (``error`` is empty)."""

    info: PluginInfo
    error: str = ""

    def as_dict(self) -> dict[str, str | bool]:
        """The ``labkit plugins list --json`` record."""
        return {
            "name": self.info.name,
            "kind": self.info.kind,
            "package": self.info.package,
            "version": self.info.version,
            "module": self.info.module,
            "target": self.info.target,
            "loads": not self.error,
            "error": self.error,
        }


def plugin_rows(kinds: tuple[PluginKind, ...] = KINDS) -> list[PluginRow]:
    """Every installed plugin of ``kinds``, each loaded once to say whether it imports.

    A plugin that fails to import gets its error in :attr:`PluginRow.error`; the others still
    load. Rows are in the order of ``kinds``, then by name.
    """
    rows = []
    for kind in kinds:
        for name, ep in sorted(_entry_points(kind).items()):
            try:
                _load(kind, name)
            except PluginError as error:
                rows.append(PluginRow(_info(kind, ep), str(error)))
            else:
                rows.append(PluginRow(_info(kind, ep)))
    return rows


def provenance_entries() -> dict[str, str]:
    """The installed plugins for a study's provenance: ``"group:name"`` → ``"package version"``.

    Nothing is imported. The keys hold a colon, which no package name does, so they sit beside
    the package versions in the provenance's ``packages`` without clashing.
    """
    return {
        f"{info.group}:{info.name}": f"{info.package} {info.version}"
        for kind in KINDS
        for info in (_info(kind, ep) for ep in _entry_points(kind).values())
    }
