"""What a session needs from the checks before it: a clearance it can require.

The checks before a person's session — are the devices ready, does this PC keep the protocol's
timing — open devices and run the trial loop, so they live a layer above the session, in
:mod:`labkit.preflight`. :func:`~labkit.study.session.run_session` takes their result (a
:class:`~labkit.preflight.PreflightResult`) through the small contract here and asks it to
refuse, so a script is refused what ``labkit session run`` is refused, with the same message.
"""

from __future__ import annotations

from typing import Protocol

from labkit.errors import StudyError
from labkit.study.session_context import SessionContext
from labkit.study.session_options import SessionOptions
from labkit.study.simulated_devices import ALLOW_SIMULATED_MARK, simulated_perception

__all__ = [
    "Clearance",
    "PreflightError",
    "TimingNote",
    "record_simulated",
    "record_timing",
    "require_clearance",
    "timing_start_data",
]


class PreflightError(StudyError):
    """The checks before a session refused it (a device not ready, this PC's timing), or a
    session that needs them was started without them."""


class TimingNote(Protocol):
    """The timing check as the session records it (``labkit.preflight.TimingCheck``)."""

    @property
    def accepted(self) -> bool:
        """The experimenter started although the check failed (``--accept-timing``)."""
        ...

    def summary(self) -> str:
        """One sentence for the ledger's note."""
        ...

    def as_dict(self) -> dict[str, object]:
        """For each trial's start event."""
        ...


class Clearance(Protocol):
    """The result of the checks before a session (``labkit.preflight.PreflightResult``)."""

    def require(self) -> TimingNote | None:
        """Raise :class:`PreflightError` unless the session may start; the timing check to
        record (``None`` when the session needs none)."""
        ...


def require_clearance(options: SessionOptions, clearance: Clearance | None) -> TimingNote | None:
    """The timing check a session records, after ``clearance`` let it start.

    A wall-clock session (a person, or real devices in real time) must have been checked
    first; a virtual-clock one need not be, and when it was, its checks must have passed.
    """
    if clearance is not None:
        return clearance.require()
    if options.clock_kind == "wall":
        raise PreflightError(
            "a wall-clock session needs the checks before a person's session "
            "first (labkit.preflight.run_preflight: the devices and this PC's "
            "timing); `labkit session run` runs them"
        )
    return None


def record_timing(ctx: SessionContext, session_id: int, timing: TimingNote | None) -> None:
    """Note the timing check in the ledger: a deviation when a failing one was accepted."""
    if timing is None:
        return
    accepted = " Started anyway: --accept-timing." if timing.accepted else ""
    ctx.ledger.add_note(
        f"[{ctx.code}] {timing.summary()}{accepted}",
        kind="deviation" if timing.accepted else "note",
        session_id=session_id,
    )


def record_simulated(ctx: SessionContext, session_id: int) -> None:
    """A deviation in the ledger for each simulated twin a person's session was allowed
    (``--allow-simulated``), saying what the participant misses."""
    options = ctx.options
    for twin in simulated_perception(
        ctx.protocol,
        participant=options.participant,
        live=options.live is not None,
        wristband=options.wristband,
        allow=options.allow_simulated,
    ):
        if twin.allowed:
            ctx.ledger.add_note(
                f"[{ctx.code}] {ALLOW_SIMULATED_MARK} {twin.channel}: the {twin.device} is its "
                f"simulated twin; {twin.missed}",
                kind="deviation",
                session_id=session_id,
            )


def timing_start_data(timing: TimingNote | None) -> dict[str, object]:
    """What every trial's start event records of the timing check."""
    return {} if timing is None else {"timing_check": timing.as_dict()}
