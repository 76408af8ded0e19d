"""Feedback channels (GUI, AR, haptic) composed per condition."""

__all__: list[str] = []
