"""The joystick mapping: deadband continuity, the speed ball, the inverse, modes and buttons."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from labkit.devices.inputs import JoystickReading
from labkit.devices.joystick_mapping import JoystickMapping, ModeSwitch, apply_deadband
from labkit.errors import DeviceError
from labkit.protocol.model import bundled_protocol, load_protocol

PROTOCOL = load_protocol(bundled_protocol("mullen2021"))
PLACING = PROTOCOL.task("placing")
SORTING = PROTOCOL.task("sorting")
MAX_SPEED = PROTOCOL.autonomy.max_speed


def mapping(task=PLACING) -> JoystickMapping:
    return JoystickMapping.from_protocol(PROTOCOL.joystick, task.state, MAX_SPEED)


axis_value = st.floats(-1.0, 1.0, allow_nan=False)
deadband = st.floats(0.0, 0.9, allow_nan=False)


@given(deadband, st.floats(1e-9, 1e-3))
def test_deadband_is_continuous_at_its_edge(db: float, eps: float) -> None:
    inside, outside = apply_deadband(np.array([db, db + eps]), db)
    assert inside == 0.0
    assert 0.0 <= outside <= eps / (1.0 - db) + 1e-12  # tends to 0 as eps -> 0


@given(deadband, axis_value)
def test_deadband_is_odd_monotone_and_reaches_one(db: float, v: float) -> None:
    out = apply_deadband(np.array([v, -v, 1.0, -1.0]), db)
    assert out[0] == -out[1] and out[2] == 1.0 and out[3] == -1.0
    assert abs(out[0]) <= abs(v) + 1e-12 or abs(v) >= 1.0


@given(st.lists(axis_value, min_size=6, max_size=6), st.sampled_from(["translation", "rotation"]))
def test_map_stays_inside_the_speed_ball(axes: list[float], mode: str) -> None:
    a = mapping().map(JoystickReading(tuple(axes)), mode)
    assert a.shape == (6,)
    assert np.linalg.norm(a) <= MAX_SPEED * (1 + 1e-12)


def test_full_deflection_is_max_speed_along_the_mapped_component() -> None:
    m = mapping(SORTING)
    a = m.map(JoystickReading((0.0, -1.0, 0.0, 0.0, 0.0, 0.0)))  # left stick forward
    np.testing.assert_allclose(a, [MAX_SPEED, 0.0, 0.0])
    a = m.map(JoystickReading((0.0, 0.0, 0.0, 1.0, -1.0, -1.0)))  # right stick back: down
    np.testing.assert_allclose(a, [0.0, 0.0, -MAX_SPEED])


def test_rotation_mode_drives_the_orientation_components_only() -> None:
    a = mapping().map(JoystickReading((0.0, -1.0, 0.0, 0.0, 0.0, 0.0)), "rotation")
    np.testing.assert_allclose(a, [0, 0, 0, MAX_SPEED, 0, 0])


@given(st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3))
def test_axes_for_inverts_map_inside_the_ball(direction: list[float]) -> None:
    m = mapping(SORTING)
    v = np.array(direction) * MAX_SPEED
    if np.linalg.norm(v) > MAX_SPEED:
        v = v / np.linalg.norm(v) * MAX_SPEED
    axes = m.axes_for(v)
    assert all(-1.0 <= x <= 1.0 for x in axes)
    np.testing.assert_allclose(m.map(JoystickReading(axes)), v, atol=1e-12)


def test_axes_for_drops_components_of_the_other_mode() -> None:
    m = mapping()
    v = np.array([0.05, 0.0, 0.0, 0.0, 0.05, 0.0])
    np.testing.assert_allclose(
        m.map(JoystickReading(m.axes_for(v, "translation"))), [0.05, 0, 0, 0, 0, 0], atol=1e-12
    )
    np.testing.assert_allclose(
        m.map(JoystickReading(m.axes_for(v, "rotation")), "rotation"),
        [0, 0, 0, 0, 0.05, 0],
        atol=1e-12,
    )


def test_mode_switch_toggles_on_press_edges_and_only_where_orientation_exists() -> None:
    m = mapping()
    switch = ModeSwitch(m)
    presses = [m.buttons_for(mode_pressed=p) for p in (False, True, True, False, True, False)]
    modes = [switch.update(JoystickReading((0.0,) * 6, b)) for b in presses]
    assert modes == [
        "translation",
        "rotation",
        "rotation",
        "rotation",
        "translation",
        "translation",
    ]
    position_only = ModeSwitch(mapping(SORTING))
    for b in presses:
        assert position_only.update(JoystickReading((0.0,) * 6, b)) == "translation"


def test_stop_button_and_disconnect() -> None:
    m = mapping()
    assert m.stop_pressed(JoystickReading((0.0,) * 6, m.buttons_for(stop_pressed=True)))
    assert not m.stop_pressed(JoystickReading((0.0,) * 6, ()))
    lost = JoystickReading((1.0,) * 6, (), connected=False)
    assert not m.map(lost).any()


def test_too_few_axes_is_a_device_error() -> None:
    with pytest.raises(DeviceError, match="reports 2 axes"):
        mapping().map(JoystickReading((0.0, 1.0)))


def test_bad_mode_is_a_device_error() -> None:
    with pytest.raises(DeviceError, match="mode must be one of"):
        mapping().map(JoystickReading((0.0,) * 6), "sideways")


@pytest.mark.parametrize("name", ["mullen2021", "demo-quick", "mullen2021-original"])
def test_a_resting_gamepad_commands_nothing_with_the_shipped_protocols(name: str) -> None:
    """Sticks centred and triggers at rest (-1 in SDL's gamepad layout) give a_h = 0."""
    protocol = load_protocol(bundled_protocol(name))
    resting = JoystickReading((0.0, 0.0, 0.0, 0.0, -1.0, -1.0), (False,) * 11)
    for task in protocol.tasks:
        m = JoystickMapping.from_protocol(
            protocol.joystick, task.state, protocol.autonomy.max_speed
        )
        for mode in ("translation", "rotation") if task.has_orientation else ("translation",):
            np.testing.assert_array_equal(m.map(resting, mode), np.zeros(len(task.state)))
