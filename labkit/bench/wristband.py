"""Wristband link: command -> ACK latency over a pty, and the loop thread's cost per play().

Three far ends, the same :class:`~labkit.devices.wristband_serial.SerialWristband`: labkit's
Python twin, the firmware's C core built for the host (``firmware/build/native/wristband_pty``)
and the AVR image under simavr at 115200 baud (``firmware/build/emu/wristband_emu``); the last
two are skipped with a note when ``make -C firmware native emu-build`` has not been run. One
command every 30 ms (each acknowledged before the next); latency is the driver's, from writing
the frame to reading its ``ACK`` (wall clock); ``play->write`` is the wait in the queue before
the I/O thread writes it (it looks every millisecond). ``play()`` is timed on the calling thread:
wall time and that thread's CPU time (``CLOCK_THREAD_CPUTIME_ID``) per call.
"""

from __future__ import annotations

import subprocess
import time
from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager, contextmanager
from pathlib import Path

import numpy as np

from labkit.devices.wristband_serial import SerialWristband
from labkit.devices.wristband_twin import PtyTwin

__all__ = ["main"]

_FIRMWARE = Path(__file__).resolve().parents[2] / "firmware" / "build"


@contextmanager
def _process(argv: list[str]) -> Iterator[str]:
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    try:
        assert proc.stdout is not None
        yield proc.stdout.readline().decode().strip()
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


@contextmanager
def _twin() -> Iterator[str]:

    with PtyTwin() as twin:
        yield twin.path


def _ends() -> list[tuple[str, Callable[[], AbstractContextManager[str]] | None]]:
    native = _FIRMWARE / "native" / "wristband_pty"
    emu, elf = _FIRMWARE / "emu" / "wristband_emu", _FIRMWARE / "avr" / "wristband.elf"
    return [
        ("python twin", _twin),
        ("native C core", (lambda: _process([str(native)])) if native.exists() else None),
        (
            "emulated AVR",
            (lambda: _process([str(emu), str(elf)])) if emu.exists() and elf.exists() else None,
        ),
    ]


def _pct(values: np.ndarray, scale: float, unit: str) -> str:
    v = values / scale
    return (
        f"p50 {np.percentile(v, 50):7.2f}  p99 {np.percentile(v, 99):7.2f}  "
        f"max {v.max():7.2f} {unit}"
    )


def main(quick: bool) -> None:

    n = 20 if quick else 300
    play_wall: list[int] = []
    play_cpu: list[int] = []
    print(f"command -> ACK over a pty, {n} commands (PLAY off), 115200 baud")
    for name, opener in _ends():
        if opener is None:
            print(f"{name:<14} not built: run make -C firmware native emu-build")
            continue
        with opener() as path, SerialWristband(path, ack_timeout_s=2.0) as band:
            latencies: list[int] = []
            queued: list[int] = []
            for _ in range(n):
                t0, c0 = time.perf_counter_ns(), time.thread_time_ns()
                cid = band.play_pattern("off", squeeze_ms=0, pattern_ms=0)
                play_wall.append(time.perf_counter_ns() - t0)
                play_cpu.append(time.thread_time_ns() - c0)
                deadline = time.monotonic() + 5
                acked = None
                while acked is None and time.monotonic() < deadline:
                    for e in band.poll():
                        if e.command_id == cid and e.kind == "ack":
                            acked = e.latency_ns
                    time.sleep(0.0005)
                if acked is not None:
                    latencies.append(acked)
                    queued.append(band.queue_delay_ns or 0)
                time.sleep(0.03)
            lost = n - len(latencies)
            if not latencies:
                print(f"{name:<14} no ACK within 5 s for any of {n} commands")
                continue
            print(
                f"{name:<14} {_pct(np.array(latencies, float), 1e6, 'ms')}"
                + (f"  ({lost} not acknowledged)" if lost else "")
            )
            print(f"{'  play->write':<14} {_pct(np.array(queued, float), 1e6, 'ms')}")
    print(f"play() on the loop thread, {len(play_wall)} calls:")
    print(f"  wall {_pct(np.array(play_wall, float), 1e3, 'µs')}")
    print(f"  CPU  {_pct(np.array(play_cpu, float), 1e3, 'µs')}")
