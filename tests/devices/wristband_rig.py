"""Test rig for the wristband: the firmware's builds, the emulated AVR on a pty, its motor trace.

Not a test module: ``test_wristband_*.py`` import it. The emulator is the real AVR image under
simavr (``firmware/emu/wristband_emu.c``); its trace gives every PWM compare value and H-bridge
pin change in simulated CPU cycles, which :func:`read_trace` turns into on-intervals in
simulated milliseconds.
"""

from __future__ import annotations

import contextlib
import fcntl
import importlib.util
import os
import select
import shutil
import signal
import subprocess
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from labkit.devices.wristband_twin import PtyTwin

REPO = Path(__file__).resolve().parents[2]
FIRMWARE = REPO / "firmware"
EMULATOR = FIRMWARE / "build" / "emu" / "wristband_emu"
AVR_ELF = FIRMWARE / "build" / "avr" / "wristband.elf"
NATIVE_PTY = FIRMWARE / "build" / "native" / "wristband_pty"
OUTPUTS = ("m0", "m1", "m2", "m3", "m4", "m5", "tighten", "loosen")

_built: dict[str, bool] = {}


def require_external(available: bool, reason: str) -> None:
    """The root conftest's rule (skip here, fail under ``CI=true``), loaded by path."""
    spec = importlib.util.spec_from_file_location("_root_conftest", REPO / "tests" / "conftest.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.require_external(available, reason)


def require_firmware_builds() -> None:
    """Build the AVR image, the emulator and the native pty device (once per run) or skip/fail."""
    if "ok" not in _built:
        tools = ["make", "cc", "avr-gcc"]
        missing = [t for t in tools if shutil.which(t) is None]
        if not Path("/usr/include/simavr/sim_avr.h").exists():
            missing.append("libsimavr-dev")
        if missing:
            _built["ok"] = False
            _built["why"] = f"firmware toolchain missing: {', '.join(missing)} (see .ci/run)"  # type: ignore[assignment]
        else:
            # One build at a time into firmware/build: pytest-xdist's workers each get here,
            # and the second finds the first's build up to date.
            (FIRMWARE / "build").mkdir(exist_ok=True)
            with open(FIRMWARE / "build" / ".tests-make.lock", "w") as lock:
                fcntl.flock(lock, fcntl.LOCK_EX)
                run = subprocess.run(
                    ["make", "-s", "-C", str(FIRMWARE), "avr", "native", "emu-build"],
                    capture_output=True,
                    text=True,
                    check=False,
                )
            _built["ok"] = run.returncode == 0
            _built["why"] = f"make -C firmware failed:\n{run.stdout}{run.stderr}"  # type: ignore[assignment]
    require_external(_built["ok"], str(_built.get("why", "")))


@dataclass
class Trace:
    """The emulator's trace: output on-intervals and line ends, in simulated milliseconds."""

    on: dict[str, list[tuple[float, float]]] = field(default_factory=dict)
    values: dict[str, list[tuple[float, int]]] = field(default_factory=dict)
    rx_eol: list[float] = field(default_factory=list)
    tx_eol: list[float] = field(default_factory=list)
    resets: list[float] = field(default_factory=list)
    end_ms: float = 0.0

    def after(self, t_ms: float) -> Trace:
        """The intervals that start at or after ``t_ms``."""
        return Trace(
            {k: [iv for iv in v if iv[0] >= t_ms] for k, v in self.on.items()},
            self.values,
            [t for t in self.rx_eol if t >= t_ms],
            [t for t in self.tx_eol if t >= t_ms],
            self.resets,
            self.end_ms,
        )

    def first_edge(self) -> float:
        return min((iv[0] for v in self.on.values() for iv in v), default=float("nan"))

    def all_off_at(self, t_ms: float) -> bool:
        return not any(a <= t_ms < b for v in self.on.values() for a, b in v)


def read_trace(path: Path) -> Trace:
    """Parse ``<cycle> <name> <value>`` lines; an output is on while its value is non-zero."""
    f_cpu = 16_000_000
    trace = Trace(on={o: [] for o in OUTPUTS}, values={o: [] for o in OUTPUTS})
    since: dict[str, float] = {}
    for line in path.read_text().splitlines():
        if line.startswith("# f_cpu"):
            f_cpu = int(line.split()[2])
            continue
        cycle, name, value = line.split()
        t = int(cycle) * 1000 / f_cpu
        trace.end_ms = max(trace.end_ms, t)
        if name == "rx_eol":
            trace.rx_eol.append(t)
        elif name == "tx_eol":
            trace.tx_eol.append(t)
        elif name == "reset":
            trace.resets.append(t)
        elif name in trace.on:
            trace.values[name].append((t, int(value)))
            if int(value) and name not in since:
                since[name] = t
            elif not int(value) and name in since:
                trace.on[name].append((since.pop(name), t))
    for name, t0 in since.items():
        trace.on[name].append((t0, float("inf")))
    return trace


class Emulator:
    """The AVR image under simavr, its UART on a pty linked at ``link``, traced to ``trace``."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.link = folder / "wristband"
        self.trace_path = folder / "trace.txt"
        self.proc: subprocess.Popen[bytes] | None = None
        self.pty = ""

    def start(self) -> Emulator:
        # Half speed: on this shared machine a stall of the host process must not look like
        # a silent host to the firmware (its timing is checked in simulated time anyway).
        self.proc = subprocess.Popen(
            [
                str(EMULATOR),
                "-s",
                os.environ.get("LABKIT_EMU_SPEED", "0.5"),
                "-t",
                str(self.trace_path),
                "-l",
                str(self.link),
                str(AVR_ELF),
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
        )
        assert self.proc.stdout is not None
        self.pty = self.proc.stdout.readline().decode().strip()
        assert self.pty.startswith("/dev/pts/"), f"emulator printed {self.pty!r} first"
        return self

    def reset(self) -> None:
        """A device reset mid-session (SIGUSR1: the harness resets the simulated CPU)."""
        assert self.proc is not None
        self.proc.send_signal(signal.SIGUSR1)

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.proc = None

    def trace(self) -> Trace:
        time.sleep(0.05)  # the harness flushes its trace every simulated millisecond
        return read_trace(self.trace_path)


def emulator_fixture(tmp_path: Path) -> Iterator[Emulator]:
    require_firmware_builds()
    emu = Emulator(tmp_path).start()
    try:
        yield emu
    finally:
        emu.stop()


def wait_events(band: object, done: Callable[[list], bool], timeout_s: float = 120.0) -> list:
    """Poll ``band`` every 2 ms until ``done(events so far)``; return every event seen.

    The timeout is generous: on a loaded machine simavr runs slower than real time (its
    timing is checked in simulated time, never against this wall-clock bound)."""
    events: list = []
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        events.extend(band.poll())  # type: ignore[attr-defined]
        if done(events):
            return events
        time.sleep(0.002)
    raise AssertionError(f"timed out after {timeout_s} s; events so far: {events}")


def ended(cid: int) -> Callable[[list], bool]:
    """``done`` predicate: command ``cid`` finished, was pre-empted or failed."""
    return lambda events: any(
        e.command_id == cid and e.kind in ("finished", "preempted", "failed", "timeout")
        for e in events
    )


def kinds(events: list, cid: int) -> list[str]:
    return [e.kind for e in events if e.command_id == cid]


def env_without_ci() -> dict[str, str]:
    return {k: v for k, v in os.environ.items() if k != "CI"}


class FloodingTwin(PtyTwin):
    """labkit's wire twin on a pty that, once it has answered HELLO, also floods the host with
    malformed lines (a bad checksum, then a line that is no frame at all, in turn), between its
    own replies (whole lines, never interleaved): ``rate_per_s`` lines a second (a real device
    at 115200 baud manages about 1,600), or as fast as the pty takes them (``None``).

    ``sent`` counts the malformed lines written; ``flooding`` is set once the flood began.
    """

    BAD_LINES = (b"1 0 ACK*0000\n", b"\x00garbage\n")

    def __init__(self, *, rate_per_s: float | None = None, **options: object) -> None:
        super().__init__(**options)  # type: ignore[arg-type]
        self.rate_per_s = rate_per_s
        self.sent = 0
        self.flooding = threading.Event()
        self._began_ms = 0

    def _serve(self) -> None:
        twin = self.twin
        assert twin is not None
        os.set_blocking(self._master, False)
        pending = bytearray(b"".join(twin.tick(self._now_ms())))
        while not self._stop.is_set():
            if self.flooding.is_set() and len(pending) < 2048:
                due = 32
                if self.rate_per_s is not None:
                    elapsed_s = (self._now_ms() - self._began_ms) / 1000
                    due = min(due, int(elapsed_s * self.rate_per_s) - self.sent)
                for _ in range(due):
                    pending += self.BAD_LINES[self.sent % 2]
                    self.sent += 1
            if pending:
                with contextlib.suppress(BlockingIOError):
                    del pending[: os.write(self._master, pending)]
            ready, _, _ = select.select([self._master], [], [], 0.0005)
            now = self._now_ms()
            data = b""
            if ready:
                with contextlib.suppress(BlockingIOError):
                    data = os.read(self._master, 4096)
            replies = twin.feed(data, now) + twin.tick(now)
            if not self.flooding.is_set() and any(b" HELLO " in r for r in replies):
                self._began_ms = now
                self.flooding.set()
            pending += b"".join(replies)
