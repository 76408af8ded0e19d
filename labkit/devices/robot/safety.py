"""The safety stage every robot backend applies after every command.

One implementation, shared by all backends, so a simulated run and a run on the real Panda are
limited in exactly the same way:

1. **Validation.** A velocity must be 6 finite numbers (linear m/s, angular rad/s, base frame)
   and ``dt`` a positive number of seconds. A non-finite command stops the robot and raises
   :class:`~labkit.devices.robot.errors.UnsafeCommandError`.
2. **Speed limits.** The linear part is scaled down to ``max_linear_speed_mps`` and the angular
   part to ``max_angular_speed_radps``, each keeping its direction.
3. **Workspace.** Each linear component is clipped so that ``position + v·dt`` stays inside the
   box ``[workspace_min, workspace_max]``. An end effector already outside the box (for example
   after a reset there) may move back in but not further out.
4. **Watchdog.** When no command has arrived for ``watchdog_periods`` command periods (the
   period is the ``dt`` of the last command), the robot is stopped. Backends check it on every
   ``command()``/``state()`` call and in :meth:`check_watchdog`; the real robot also checks it
   on a thread of its own, so a dead control loop stops the arm.

Every intervention is recorded as a :class:`SafetyEvent`. A clip that persists over many ticks
(pushing against a wall at 1 kHz) is one event when it begins; its tick count goes into
:attr:`SafetyStage.counts`, so logs stay small but nothing is hidden.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import Any

import numpy as np

from labkit.devices.robot.errors import CommandError
from labkit.protocol.workspace import DEFAULT_WORKSPACE_MAX, DEFAULT_WORKSPACE_MIN

__all__ = [
    "DEFAULT_LIMITS",
    "SafetyEvent",
    "SafetyLimits",
    "SafetyStage",
    "as_twist",
]

Twist = tuple[float, float, float, float, float, float]
ZERO_TWIST: Twist = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)

#: Event kinds, in the order a command meets them.
EVENT_KINDS = ("invalid_command", "speed_clip", "workspace_clip", "watchdog_stop", "stop")


@dataclass(frozen=True, slots=True)
class SafetyLimits:
    """Workspace box, speed limits and watchdog of a robot.

    The defaults enclose the Mullen et al. (2021) shelf geometry (goals at x ≈ 0.45 m,
    y ∈ [−0.65, −0.485] m, z ∈ [0.19, 0.65] m in the Panda's base frame) with about 0.15 m to
    spare, inside the Panda's reach, and allow 2.5× the autonomy's 0.1 m/s speed.

    Attributes
    ----------
    workspace_min, workspace_max : tuple of 3 floats
        Corners of the allowed end-effector box, metres, base frame.
    max_linear_speed_mps : float
        Largest end-effector speed, m/s.
    max_angular_speed_radps : float
        Largest end-effector angular speed, rad/s.
    watchdog_periods : int
        Command periods without a command after which the robot is stopped.

    Examples
    --------
    >>> SafetyLimits(max_linear_speed_mps=0.1).max_linear_speed_mps
    0.1
    >>> SafetyLimits(workspace_min=(0, 0, 0), workspace_max=(1, -1, 1))
    Traceback (most recent call last):
    ...
    labkit.devices.robot.errors.CommandError: workspace_min must be below workspace_max ...
    """

    workspace_min: tuple[float, float, float] = DEFAULT_WORKSPACE_MIN
    workspace_max: tuple[float, float, float] = DEFAULT_WORKSPACE_MAX
    max_linear_speed_mps: float = 0.25
    max_angular_speed_radps: float = 1.0
    watchdog_periods: int = 10

    def __post_init__(self) -> None:
        lo = tuple(float(x) for x in self.workspace_min)
        hi = tuple(float(x) for x in self.workspace_max)
        if len(lo) != 3 or len(hi) != 3:
            raise CommandError(f"a workspace corner needs 3 numbers, found {lo} and {hi}")
        if not all(
            math.isfinite(a) and math.isfinite(b) and a < b for a, b in zip(lo, hi, strict=True)
        ):
            raise CommandError(
                "workspace_min must be below workspace_max on every axis, "
                f"found min {lo} and max {hi}"
            )
        for name in ("max_linear_speed_mps", "max_angular_speed_radps"):
            value = float(getattr(self, name))
            if not (math.isfinite(value) and value > 0):
                raise CommandError(f"{name} must be a positive number, found {value}")
            object.__setattr__(self, name, value)
        if int(self.watchdog_periods) != self.watchdog_periods or self.watchdog_periods < 1:
            raise CommandError(
                f"watchdog_periods must be a whole number ≥ 1, found {self.watchdog_periods}"
            )
        object.__setattr__(self, "workspace_min", lo)
        object.__setattr__(self, "workspace_max", hi)
        object.__setattr__(self, "watchdog_periods", int(self.watchdog_periods))

    @classmethod
    def from_mapping(cls, options: dict[str, Any]) -> SafetyLimits:
        """Limits from a protocol's mapping; unknown keys are an error that names them."""
        known = set(cls.__dataclass_fields__)
        unknown = sorted(set(options) - known)
        if unknown:
            raise CommandError(
                f"unknown safety limit(s) {unknown}; expected some of {sorted(known)}"
            )
        return cls(**options)


DEFAULT_LIMITS = SafetyLimits()


@dataclass(frozen=True, slots=True)
class SafetyEvent:
    """One intervention of the safety stage.

    Attributes
    ----------
    kind : str
        ``invalid_command``, ``speed_clip``, ``workspace_clip``, ``watchdog_stop`` or ``stop``.
    time_ns : int
        When it happened, on the robot's time base (see :attr:`RobotState.time_ns`).
    detail : str
        What was limited and by how much, for the fault log.
    """

    kind: str
    time_ns: int
    detail: str


_F64 = np.dtype(np.float64)


def _clip_axis(v: float, p: float, lo: float, hi: float, dt: float) -> float:
    """Clip one velocity component so ``p + v·dt`` stays in ``[lo, hi]``; from outside the
    interval, motion back toward it is allowed and motion away is not."""
    v_max = max((hi - p) / dt, 0.0)
    v_min = min((lo - p) / dt, 0.0)
    return v_max if v > v_max else (v_min if v < v_min else v)


def as_twist(velocity: Any) -> Twist:
    """Six floats from a velocity-like value; :class:`CommandError` for the wrong shape.

    Finiteness is checked by :meth:`SafetyStage.filter`, which also stops the robot.

    Examples
    --------
    >>> as_twist([0.1, 0, 0, 0, 0, 0])
    (0.1, 0.0, 0.0, 0.0, 0.0, 0.0)
    >>> as_twist([1, 2, 3])
    Traceback (most recent call last):
    ...
    labkit.devices.robot.errors.CommandError: a velocity must be 6 numbers ... found shape (3,)
    """
    if isinstance(velocity, np.ndarray) and velocity.shape == (6,) and velocity.dtype == _F64:
        return tuple(velocity.tolist())  # type: ignore[return-value]
    else:
        try:
            array = np.asarray(velocity, dtype=np.float64)
        except (TypeError, ValueError) as error:
            raise CommandError(
                f"a velocity must be 6 numbers, found {velocity!r} ({error})"
            ) from None
        if array.shape != (6,):
            raise CommandError(
                "a velocity must be 6 numbers (vx, vy, vz in m/s, wx, wy, wz in rad/s), "
                f"found shape {array.shape}"
            )
        values = array.tolist()
    vx, vy, vz, wx, wy, wz = (float(v) for v in values)
    return (vx, vy, vz, wx, wy, wz)


class SafetyStage:
    """Limits one robot's commands and keeps its watchdog and event log.

    Parameters
    ----------
    limits : SafetyLimits
        The workspace, speed limits and watchdog length.
    max_events : int
        Events kept until :meth:`pop_events` is called; older ones are dropped and counted in
        ``counts["dropped_events"]``.

    Examples
    --------
    >>> stage = SafetyStage(SafetyLimits(max_linear_speed_mps=0.1))
    >>> v = stage.filter((0.45, -0.5, 0.4), (1.0, 0, 0, 0, 0, 0), 0.001, 0)
    >>> [round(x, 6) for x in v[:3]]
    [0.1, 0.0, 0.0]
    >>> [e.kind for e in stage.pop_events()]
    ['speed_clip']
    """

    def __init__(self, limits: SafetyLimits = DEFAULT_LIMITS, max_events: int = 10_000) -> None:
        self.limits = limits
        self.counts: dict[str, int] = dict.fromkeys((*EVENT_KINDS, "dropped_events"), 0)
        self._events: deque[SafetyEvent] = deque()
        self._max_events = max_events
        self._active: set[str] = set()  # clip kinds in a running episode
        self._last_command_ns: int | None = None
        self._period_s = 0.0
        # The watchdog's timeout for the current period and limits, ns (kept by note_command:
        # the hot path checks it twice a tick).
        self._timeout_ns = 0
        self._timeout_of: tuple[float, SafetyLimits] = (0.0, limits)

    # --- events -------------------------------------------------------------------------------

    def record(self, kind: str, time_ns: int, detail: str) -> None:
        """Append an event (the oldest is dropped once ``max_events`` are waiting)."""
        if len(self._events) >= self._max_events:
            self._events.popleft()
            self.counts["dropped_events"] += 1
        self._events.append(SafetyEvent(kind, int(time_ns), detail))

    @property
    def pending(self) -> bool:
        """Whether events wait for :meth:`pop_events`."""
        return bool(self._events)

    def pop_events(self) -> list[SafetyEvent]:
        """The events recorded since the last call, oldest first."""
        events = list(self._events)
        self._events.clear()
        return events

    def _episode(self, kind: str, happened: bool) -> bool:
        """Count a tick of ``kind``; ``True`` when an episode begins (record an event then)."""
        if happened:
            self.counts[kind] += 1
            if kind not in self._active:
                self._active.add(kind)
                return True
        elif kind in self._active:
            self._active.discard(kind)
        return False

    # --- the filter ---------------------------------------------------------------------------

    def filter(
        self,
        position: tuple[float, float, float],
        twist: Twist,
        dt: float,
        time_ns: int,
    ) -> Twist:
        """The command that may be applied for ``dt`` seconds from ``position``.

        ``twist`` must be finite (see :meth:`check_finite`). Raises :class:`CommandError` for a
        ``dt`` that is not a positive number of seconds.
        """
        if not (dt > 0.0 and math.isfinite(dt)):
            raise CommandError(f"dt must be a positive number of seconds, found {dt!r}")
        vx, vy, vz, wx, wy, wz = twist
        limits = self.limits
        # Speed limits first (direction kept), then the box per axis: clipping a component
        # toward zero keeps the scaled command inside the speed ball.
        speed = math.sqrt(vx * vx + vy * vy + vz * vz)
        clipped = speed > limits.max_linear_speed_mps
        if clipped:
            scale = limits.max_linear_speed_mps / speed
            vx, vy, vz = vx * scale, vy * scale, vz * scale
        rate = math.sqrt(wx * wx + wy * wy + wz * wz)
        clipped_rate = rate > limits.max_angular_speed_radps
        if clipped_rate:
            scale = limits.max_angular_speed_radps / rate
            wx, wy, wz = wx * scale, wy * scale, wz * scale
        # An episode changes only on a clipped tick or the first one after it.
        if (clipped or clipped_rate or self._active) and self._episode(
            "speed_clip", clipped or clipped_rate
        ):
            self.record(
                "speed_clip",
                time_ns,
                f"speed {speed:.4g} m/s (limit {limits.max_linear_speed_mps:.4g}), "
                f"{rate:.4g} rad/s (limit {limits.max_angular_speed_radps:.4g})",
            )
        lo, hi = limits.workspace_min, limits.workspace_max
        walls = ""
        # Unrolled over x, y, z: this runs at 1 kHz and a loop costs a microsecond.
        x, y, z = position
        if x + vx * dt > hi[0] or x + vx * dt < lo[0]:
            clipped_v = _clip_axis(vx, x, lo[0], hi[0], dt)
            if clipped_v != vx:
                vx, walls = clipped_v, walls + "x"
        if y + vy * dt > hi[1] or y + vy * dt < lo[1]:
            clipped_v = _clip_axis(vy, y, lo[1], hi[1], dt)
            if clipped_v != vy:
                vy, walls = clipped_v, walls + "y"
        if z + vz * dt > hi[2] or z + vz * dt < lo[2]:
            clipped_v = _clip_axis(vz, z, lo[2], hi[2], dt)
            if clipped_v != vz:
                vz, walls = clipped_v, walls + "z"
        if (walls or self._active) and self._episode("workspace_clip", bool(walls)):
            self.record(
                "workspace_clip",
                time_ns,
                f"end effector at {[round(c, 4) for c in position]} m would leave the "
                f"workspace along {walls}; box {list(lo)}..{list(hi)} m",
            )
        return (vx, vy, vz, wx, wy, wz)

    def check_finite(self, twist: Twist, time_ns: int) -> bool:
        """``True`` when every component is finite; otherwise records ``invalid_command``."""
        # The sum is finite whenever every entry is (barring overflow, checked exactly).
        if math.isfinite(sum(twist)) or all(math.isfinite(v) for v in twist):
            return True
        self.counts["invalid_command"] += 1
        self.record("invalid_command", time_ns, f"non-finite velocity {list(twist)}")
        return False

    # --- the watchdog -------------------------------------------------------------------------

    def note_command(self, time_ns: int, period_s: float) -> None:
        """Feed the watchdog: a command for the next ``period_s`` seconds arrived now."""
        self._last_command_ns = time_ns
        self._period_s = period_s
        period, limits = self._timeout_of
        if period_s != period or self.limits is not limits:
            self._timeout_of = (period_s, self.limits)
            self._timeout_ns = round(self.limits.watchdog_periods * period_s * 1e9)

    @property
    def last_command_ns(self) -> int | None:
        """When the watchdog was last fed (robot time, ns), or ``None`` while disarmed."""
        return self._last_command_ns

    @property
    def steady(self) -> bool:
        """Commanded, no clip episode running and no event waiting: the next in-limits command
        changes nothing here but the watchdog's time (a fast path may then run ticks itself
        and feed the watchdog with :meth:`note_command`)."""
        return not self._active and not self._events and self._last_command_ns is not None

    @property
    def period_s(self) -> float:
        """The ``dt`` of the last command, seconds (0 before the first)."""
        return self._period_s

    def disarm(self) -> None:
        """The robot is at rest on purpose (reset, stop): nothing to guard until a command."""
        self._last_command_ns = None
        self._active.clear()

    @property
    def watchdog_timeout_ns(self) -> int | None:
        """Silence after which the watchdog fires, ns; ``None`` before the first command."""
        if self._last_command_ns is None:
            return None
        return self._timeout_ns

    def watchdog_expired(self, now_ns: int) -> bool:
        """``True`` when more than ``watchdog_periods`` periods passed since the last command."""
        last = self._last_command_ns
        return last is not None and now_ns - last > self._timeout_ns

    def watchdog_fired(self, now_ns: int) -> None:
        """Record a watchdog stop and disarm until the next command."""
        silent_ns = now_ns - (self._last_command_ns or now_ns)
        self.counts["watchdog_stop"] += 1
        self.record(
            "watchdog_stop",
            now_ns,
            f"no command for {silent_ns / 1e6:.3f} ms "
            f"(> {self.limits.watchdog_periods} periods of {self._period_s * 1e3:.3f} ms)",
        )
        self.disarm()
