"""Robot backends: microseconds per command() and per state(), for each backend.

Each backend runs a 1 kHz-style loop (command, then state) under a virtual clock; the franka
row is the adapter's own code against the panda-py twin (pybullet kinematics), so it measures
the adapter's overhead plus the twin's, not the real robot's. For scale, the last row is one
scipy ``Rotation`` round trip, which the kinematic simulator avoids on its hot path.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from functools import partial

import numpy as np

from labkit.clock import VirtualClock
from labkit.devices.robot import make_robot
from labkit.devices.robot.franka_twin import PandaPyTwin

__all__ = ["main"]


def _per_call_us(call: Callable[[], object], n: int) -> float:
    start = time.perf_counter()
    for _ in range(n):
        call()
    return (time.perf_counter() - start) / n * 1e6


def main(quick: bool) -> None:
    from scipy.spatial.transform import Rotation

    sizes = {"sim": 2_000 if quick else 200_000, "pybullet": 200 if quick else 5_000}
    sizes["franka"] = sizes["pybullet"]
    twist = np.array([0.02, -0.01, 0.01, 0.0, 0.0, 0.05])
    print(f"{'backend':<10} {'calls':>8} {'command µs':>11} {'state µs':>9}")
    for kind, n in sizes.items():
        clock = VirtualClock()
        options: dict[str, object] = {"clock": clock}
        if kind == "franka":
            options["library"] = PandaPyTwin(clock)
        with make_robot(kind, **options) as robot:
            robot.reset()
            command_us = _per_call_us(partial(robot.command, twist, 0.001), n)
            state_us = _per_call_us(robot.state, n)
        print(f"{kind:<10} {n:>8} {command_us:>11.2f} {state_us:>9.2f}")
    rotvec = np.array([0.1, 0.2, 0.3])
    scipy_us = _per_call_us(
        lambda: Rotation.from_rotvec(rotvec).as_quat(), 2_000 if quick else 50_000
    )
    print(f"{'scipy':<10} {'':>8} {scipy_us:>11.2f} {'':>9}  (Rotation.from_rotvec().as_quat())")
