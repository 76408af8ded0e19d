"""Protocols, counterbalancing, the session ledger and the real-time trial loop."""

__all__: list[str] = []
