"""The life cycle the feedback devices share: connect, close, ``connected`` and ``with``."""

from __future__ import annotations

import abc
from types import TracebackType
from typing import TypeVar

__all__ = ["Link"]

L = TypeVar("L", bound="Link")


class Link(abc.ABC):
    """A device link: no I/O in ``__init__``; :meth:`connect` opens it, :meth:`close` ends it."""

    #: Device name in ``/device/status`` messages.
    name = "device"

    @abc.abstractmethod
    def connect(self) -> None:
        """Open the link; raises a :class:`~labkit.errors.DeviceError` when it cannot."""

    @abc.abstractmethod
    def close(self) -> None:
        """Release the link (leaving the device safe); safe to call twice."""

    @property
    @abc.abstractmethod
    def connected(self) -> bool:
        """``True`` between :meth:`connect` and :meth:`close` while the link is up."""

    def __enter__(self: L) -> L:
        self.connect()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()
