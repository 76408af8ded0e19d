"""Lazy public names for a package's ``__init__``: a submodule loads when a name is first used.

Importing one submodule of a package (say, ``labkit.channels`` in a device's tests) then
does not import the rest (SQLAlchemy, pingouin, pybullet), yet ``from labkit.record import
open_study`` still works.

Examples
--------
>>> getattr_, dir_ = lazy_exports("labkit", {"VirtualClock": "labkit.clock"})
>>> getattr_("VirtualClock").__name__
'VirtualClock'
>>> getattr_("nothing")
Traceback (most recent call last):
...
AttributeError: module 'labkit' has no attribute 'nothing'
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any

__all__ = ["lazy_exports"]


def lazy_exports(
    package: str, sources: Mapping[str, str]
) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for ``package``, whose public names live in ``sources``.

    Parameters
    ----------
    package : str
        The package's ``__name__`` (for the error message).
    sources : mapping of str to str
        Public name → the module (absolute name) that defines it.
    """

    def module_getattr(name: str) -> Any:
        if name not in sources:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        return getattr(importlib.import_module(sources[name]), name)

    def module_dir() -> list[str]:
        return sorted(sources)

    return module_getattr, module_dir
