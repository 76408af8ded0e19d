"""From raw joystick axes to the human's action a_h, and back.

The protocol's ``joystick`` section maps axes to state components, per mode: in *translation*
mode the sticks move x, y, z; in *rotation* mode (only for tasks whose state includes
orientation) they rotate. A mode button toggles the mode; a stop button stops the robot.

Per axis value :math:`v \\in [-1, 1]` and deadband :math:`d`, the deadband is applied with
rescaling, so the output is continuous at the deadband's edge and reaches 1 at full deflection:

.. math::

    r(v) = \\operatorname{sign}(v)\\,\\frac{\\max(0, |v| - d)}{1 - d}

A component's value is ``sign × scale × r(v)``; the vector ``u`` of components is clipped to the
unit ball and scaled by ``max_speed``, so full deflection along one axis is exactly
``max_speed`` (ARCHITECTURE.md: the inference favours full-speed input) and ``a_h`` is always
inside the speed ball. :meth:`JoystickMapping.axes_for` inverts this for the simulated
participant, which drives the same interface a person does.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from labkit.autonomy import kernel
from labkit.devices.inputs import JoystickReading
from labkit.errors import DeviceError

__all__ = ["MODES", "AxisSpec", "JoystickMapping", "JoystickSpec", "ModeSwitch", "apply_deadband"]

#: The joystick's modes, in toggle order.
MODES = ("translation", "rotation")


class AxisSpec(Protocol):
    """One axis map as the protocol gives it (``labkit.protocol.model.AxisMap`` fits)."""

    @property
    def axis(self) -> int: ...
    @property
    def component(self) -> str: ...
    @property
    def sign(self) -> int: ...
    @property
    def scale(self) -> float: ...


class JoystickSpec(Protocol):
    """The protocol's joystick section (``labkit.protocol.model.JoystickConfig`` fits)."""

    @property
    def axis_deadband(self) -> float: ...
    @property
    def translation(self) -> Sequence[AxisSpec]: ...
    @property
    def rotation(self) -> Sequence[AxisSpec]: ...
    @property
    def mode_button(self) -> int | None: ...
    @property
    def stop_button(self) -> int: ...


def apply_deadband(values: np.ndarray, deadband: float) -> np.ndarray:
    """Apply an axis deadband with rescaling (see the module's docstring).

    Parameters
    ----------
    values : array_like
        Raw axis values; values beyond ±1 are treated as ±1.
    deadband : float
        In [0, 1).

    Returns
    -------
    numpy.ndarray
        Same shape, in [-1, 1]: 0 inside the deadband, ±1 at full deflection.

    Examples
    --------
    >>> apply_deadband(np.array([0.05, 0.1, 0.55, -1.0]), 0.1).round(3)
    array([ 0. ,  0. ,  0.5, -1. ])
    """
    v = np.clip(np.asarray(values, dtype=float), -1.0, 1.0)
    return np.sign(v) * np.maximum(np.abs(v) - deadband, 0.0) / (1.0 - deadband)


@dataclass(frozen=True, eq=False)
class JoystickMapping:
    """The joystick → action map of one task.

    Parameters
    ----------
    state : tuple of str
        The task's state components.
    max_speed : float
        m/s (state units per second) at full deflection.
    axis_deadband : float
        Raw-axis deadband in [0, 1).
    translation, rotation : tuple of (axis, component, sign, scale)
        The protocol's axis maps of each mode (``labkit.protocol.model.AxisMap`` fits).
    mode_button : int or None
        Index of the button that toggles the mode (None: no rotation mode).
    stop_button : int
        Index of the stop button.

    Examples
    --------
    >>> from labkit.protocol.model import AxisMap
    >>> m = JoystickMapping(("x", "y", "z"), 0.1, 0.1,
    ...                     (AxisMap(1, "x", -1), AxisMap(0, "y", -1), AxisMap(4, "z", -1)),
    ...                     (), None, 1)
    >>> m.map(JoystickReading((0.0, -1.0, 0.0, 0.0, 0.0)), "translation")
    array([0.1, 0. , 0. ])
    >>> m.axes_for(np.array([0.0, 0.0, 0.05]), "translation")
    (0.0, 0.0, 0.0, 0.0, -0.55)
    """

    state: tuple[str, ...]
    max_speed: float
    axis_deadband: float
    translation: tuple[AxisSpec, ...]
    rotation: tuple[AxisSpec, ...]
    mode_button: int | None
    stop_button: int
    _tables: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]] = field(init=False, repr=False)
    n_axes: int = field(init=False)

    def __post_init__(self) -> None:
        if not 0.0 <= self.axis_deadband < 1.0:
            raise DeviceError(f"axis_deadband must be in [0, 1); got {self.axis_deadband}")
        if self.max_speed <= 0:
            raise DeviceError(f"max_speed must be > 0 m/s; got {self.max_speed}")
        tables = {}
        for mode, maps in zip(MODES, (self.translation, self.rotation), strict=True):
            used = [m for m in maps if m.component in self.state]
            tables[mode] = (
                np.array([m.axis for m in used], dtype=np.intp),
                np.array([self.state.index(m.component) for m in used], dtype=np.intp),
                np.array([m.sign * m.scale for m in used], dtype=float),
            )
        object.__setattr__(self, "_tables", tables)
        axes = [m.axis for m in (*self.translation, *self.rotation)]
        object.__setattr__(self, "n_axes", max(axes) + 1 if axes else 0)

    @classmethod
    def from_protocol(
        cls, config: JoystickSpec, state: Sequence[str], max_speed: float
    ) -> JoystickMapping:
        """Build from a protocol's ``JoystickConfig``, a task's state and ``max_speed``."""
        return cls(
            tuple(state),
            float(max_speed),
            config.axis_deadband,
            tuple(config.translation),
            tuple(config.rotation),
            config.mode_button,
            config.stop_button,
        )

    @property
    def dim(self) -> int:
        """D, the number of state components."""
        return len(self.state)

    @property
    def modes(self) -> tuple[str, ...]:
        """The modes this task can use: rotation only when it maps some state component."""
        usable = self.mode_button is not None and len(self._tables["rotation"][0]) > 0
        return MODES if usable else MODES[:1]

    def _table(self, mode: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        try:
            return self._tables[mode]
        except KeyError:
            raise DeviceError(f"joystick mode must be one of {MODES}; got {mode!r}") from None

    def map(self, reading: JoystickReading, mode: str = "translation") -> np.ndarray:
        """The action a_h (D,) for a reading in ``mode``: inside the speed ball, m/s.

        A disconnected reading maps to zero (the trial loop also stops the robot).
        """
        axis, comp, gain = self._table(mode)
        a = np.zeros(self.dim)
        if not reading.connected or len(axis) == 0:
            return a
        if len(reading.axes) < self.n_axes:
            raise DeviceError(
                f"the joystick reports {len(reading.axes)} axes but the protocol maps axis "
                f"{self.n_axes - 1}; use a gamepad with more axes or change joystick.translation"
            )
        raw = np.asarray(reading.axes, dtype=float)[axis]
        np.add.at(a, comp, gain * apply_deadband(raw, self.axis_deadband))
        norm = kernel.norm(a)
        return a * (self.max_speed / max(norm, 1.0))

    def axes_for(self, velocity: np.ndarray, mode: str = "translation") -> tuple[float, ...]:
        """Axis positions whose :meth:`map` in ``mode`` is ``velocity`` (as near as it can be).

        Components that ``mode`` does not map are dropped; the velocity is first clipped to the
        speed ball, and an axis whose scale cannot reach its component saturates at ±1.
        """
        axis, comp, gain = self._table(mode)
        u = np.asarray(velocity, dtype=float) / self.max_speed
        norm = kernel.norm(u)
        if norm > 1.0:
            u = u / norm
        axes = np.zeros(self.n_axes)
        # With several axes on one component, the first carries it (inverse of the sum).
        _, first = np.unique(comp, return_index=True)
        r = np.clip(u[comp[first]] / gain[first], -1.0, 1.0)
        db = self.axis_deadband
        axes[axis[first]] = np.where(r == 0.0, 0.0, np.sign(r) * (db + np.abs(r) * (1.0 - db)))
        return tuple(float(v) for v in axes)

    def buttons_for(
        self, *, mode_pressed: bool = False, stop_pressed: bool = False
    ) -> tuple[bool, ...]:
        """A button tuple with the mode and/or stop button pressed."""
        indices = [self.stop_button] + ([self.mode_button] if self.mode_button is not None else [])
        buttons = [False] * (max(indices) + 1)
        buttons[self.stop_button] = stop_pressed
        if self.mode_button is not None:
            buttons[self.mode_button] = mode_pressed
        return tuple(buttons)

    def stop_pressed(self, reading: JoystickReading) -> bool:
        """Whether the stop button is held."""
        return len(reading.buttons) > self.stop_button and reading.buttons[self.stop_button]

    def mode_pressed(self, reading: JoystickReading) -> bool:
        """Whether the mode button is held."""
        b = self.mode_button
        return b is not None and len(reading.buttons) > b and reading.buttons[b]


class ModeSwitch:
    """The joystick's current mode, toggled on each press (rising edge) of the mode button.

    Examples
    --------
    >>> from labkit.protocol.model import AxisMap
    >>> m = JoystickMapping(("x", "rx"), 0.1, 0.1, (AxisMap(0, "x", 1),),
    ...                     (AxisMap(0, "rx", 1),), 0, 1)
    >>> switch = ModeSwitch(m)
    >>> [switch.update(JoystickReading((0.0,), b)) for b in [(False,), (True,), (True,), (False,)]]
    ['translation', 'rotation', 'rotation', 'rotation']
    """

    def __init__(self, mapping: JoystickMapping) -> None:
        self._mapping = mapping
        self._modes = mapping.modes
        self._index = 0
        self._held = False

    @property
    def mode(self) -> str:
        """The current mode."""
        return self._modes[self._index]

    def reset(self) -> None:
        """Back to translation mode (at a trial's start)."""
        self._index = 0
        self._held = False

    def update(self, reading: JoystickReading) -> str:
        """Account for one reading; return the mode to map it in."""
        held = self._mapping.mode_pressed(reading)
        if held and not self._held:
            self._index = (self._index + 1) % len(self._modes)
        self._held = held
        return self.mode
