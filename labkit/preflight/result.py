"""The verdict of the checks before a session: :class:`PreflightResult`, which refuses or not.

One statement of each refusal: ``labkit session run`` prints the checks and hands the result
to :func:`~labkit.study.session.run_session`, which calls :meth:`PreflightResult.require`; a
script that runs a session gets the same refusal with the same message. ``labkit devices
check`` reports :attr:`PreflightResult.ready` and :meth:`PreflightResult.as_dict`.
"""

from __future__ import annotations

from dataclasses import dataclass

from labkit.preflight.devices import DeviceCheck
from labkit.preflight.timing import TimingCheck
from labkit.study.clearance import PreflightError

__all__ = ["DEVICES_NOT_READY", "PreflightResult"]

#: The refusal when a device the session needs is not ready.
DEVICES_NOT_READY = (
    "Not every device is ready; fix the ones marked, or run with --participant sim for a dry run."
)


@dataclass(frozen=True)
class PreflightResult:
    """What the checks before a session found.

    Attributes
    ----------
    devices : tuple of DeviceCheck
        Every device the protocol needs, in the order ``labkit devices check`` prints them.
    timing : TimingCheck or None
        This PC's timing check; ``None`` when it was not measured (a virtual-clock session, or
        a device was not ready, so measuring was pointless).
    timing_needed : bool
        The session runs on the wall clock, so it may start only after a timing check.
    accept_timing : bool
        Start although the timing check failed (``--accept-timing``; recorded).
    """

    devices: tuple[DeviceCheck, ...]
    timing: TimingCheck | None = None
    timing_needed: bool = False
    accept_timing: bool = False

    @property
    def devices_ready(self) -> bool:
        """Every device answered as ready."""
        return all(c.ready for c in self.devices)

    @property
    def ready(self) -> bool:
        """Every device is ready and the timing, where measured, kept the protocol's rule
        (what ``labkit devices check`` exits by; acceptance is a session's choice)."""
        return self.devices_ready and (self.timing is None or self.timing.ok)

    def require(self) -> TimingCheck | None:
        """The timing check to record, marked accepted where it was; raise
        :class:`~labkit.study.clearance.PreflightError` when a device is not ready,
        :class:`~labkit.preflight.timing.TimingError` when the timing failed and was not
        accepted."""
        if not self.devices_ready:
            # What is wrong, device by device, after the general advice: a person's session
            # refused a simulated headset says what the participant would miss.
            wrong = "; ".join(f"{c.device}: {c.detail}" for c in self.devices if not c.ready)
            raise PreflightError(f"{DEVICES_NOT_READY} Not ready: {wrong}")
        if self.timing is None:
            if self.timing_needed:
                raise PreflightError(
                    "a wall-clock session needs this PC's timing check; "
                    "run labkit.preflight.run_preflight with the session's "
                    "options"
                )
            return None
        return self.timing.require(self.accept_timing)

    def as_dict(self) -> dict[str, object]:
        """``{"ready": bool, "devices": [...], "timing": {...} or None}`` (the ``--json`` form)."""
        return {
            "ready": self.ready,
            "devices": [c.as_dict() for c in self.devices],
            "timing": None if self.timing is None else self.timing.as_dict(),
        }
