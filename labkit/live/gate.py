"""How many connections the live server's public port holds before they show a token.

A connection costs a file descriptor from the moment it is accepted, and one that never finishes
its request (``GET /ws?...`` and then silence) would hold it until the handshake times out. A
thousand of them exhaust a lab desktop's ``ulimit -n 1024``, and then nothing in the process can
open a file. So the proxy admits at most :attr:`ConnectionGate.max_pending` connections whose
request has not arrived yet; a new one closes the *oldest* of them, so a flood of silent
connections cannot lock out a real client, whose request follows its connection at once.

The caps follow the process's file-descriptor limit (:func:`fd_budget`), far below it.

Examples
--------
>>> gate = ConnectionGate(max_pending=2)
>>> class Conn:
...     def __init__(self): self.closed = False
...     def abort(self): self.closed = True
>>> a, b, c = Conn(), Conn(), Conn()
>>> for conn in (a, b, c): gate.admit(conn, conn.abort)
>>> a.closed, b.closed, c.closed, gate.pending, gate.evicted
(True, False, False, 2, 1)
>>> gate.arrived(b); gate.pending
1
"""

from __future__ import annotations

import collections
import resource
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from websockets.asyncio.server import ServerConnection

__all__ = ["ConnectionGate", "fd_budget", "gated_connection"]

#: Unauthenticated connections held at most (and at most an eighth of the fd limit).
MAX_PENDING = 64
#: Connected clients at most (each costs about three descriptors: its socket, the proxy's link
#: to the SDK server and the SDK's end of it), and at most a sixteenth of the fd limit.
MAX_CLIENTS = 32


def fd_budget(max_pending: int = MAX_PENDING, max_clients: int = MAX_CLIENTS) -> tuple[int, int]:
    """``(max_pending, max_clients)`` for this process: the given caps, lowered so that both
    together use well under half of the soft ``RLIMIT_NOFILE``.

    Examples
    --------
    >>> pending, clients = fd_budget()
    >>> 4 <= pending <= MAX_PENDING and 2 <= clients <= MAX_CLIENTS
    True
    """
    soft, _ = resource.getrlimit(resource.RLIMIT_NOFILE)
    if soft == resource.RLIM_INFINITY:
        return max_pending, max_clients
    return max(4, min(max_pending, soft // 8)), max(2, min(max_clients, soft // 16))


class ConnectionGate:
    """Connections whose request has not arrived, oldest first; at most ``max_pending``.

    Used on the proxy's event loop only (no lock).
    """

    def __init__(
        self, max_pending: int = MAX_PENDING, on_evict: Callable[[], None] | None = None
    ) -> None:
        self.max_pending = max_pending
        self._on_evict = on_evict
        self._pending: collections.OrderedDict[int, Callable[[], None]] = collections.OrderedDict()
        #: Connections closed to make room for a newer one.
        self.evicted = 0

    @property
    def pending(self) -> int:
        """Connections waiting for their request now."""
        return len(self._pending)

    def admit(self, connection: object, abort: Callable[[], None]) -> None:
        """A new connection; ``abort()`` closes it if it must make room later."""
        while len(self._pending) >= self.max_pending:
            _, oldest = self._pending.popitem(last=False)
            oldest()
            self.evicted += 1
            if self._on_evict is not None:
                self._on_evict()
        self._pending[id(connection)] = abort

    def arrived(self, connection: object) -> None:
        """``connection``'s request arrived (or it closed): it no longer waits."""
        self._pending.pop(id(connection), None)


def gated_connection(gate: ConnectionGate) -> type[ServerConnection]:
    """websockets' server connection, admitted through ``gate`` when accepted and leaving it
    when closed (``serve(create_connection=...)``)."""
    from websockets.asyncio.server import ServerConnection

    class GatedConnection(ServerConnection):
        def connection_made(self, transport: Any) -> None:
            super().connection_made(transport)
            gate.admit(self, transport.abort)

        def connection_lost(self, exc: Exception | None) -> None:
            gate.arrived(self)
            super().connection_lost(exc)

    return GatedConnection
