"""The foundation: the console script, the error root, clocks and seeding."""

from __future__ import annotations

import subprocess
import sys

import pytest
from typer.testing import CliRunner

import labkit
from labkit.cli import app
from labkit.clock import VirtualClock, WallClock
from labkit.errors import LabkitError, ProtocolError
from labkit.seeding import component_rng

runner = CliRunner()


def test_version_option_prints_the_package_version():
    result = runner.invoke(app, ["--version"])
    assert result.exit_code == 0
    assert result.output.strip() == f"labkit {labkit.__version__}"


def test_console_script_help_lists_commands():
    proc = subprocess.run(
        [sys.executable, "-m", "labkit", "--help"], capture_output=True, text=True, check=False
    )
    assert proc.returncode == 0, proc.stderr
    assert "Usage" in proc.stdout
    assert "bench" in proc.stdout


def test_every_command_has_help_text():
    """Every registered command and group answers --help with a description (no empty help)."""
    import typer.main

    root = typer.main.get_command(app)

    def walk(cmd, path: list[str]):
        yield path, cmd
        # typer vendors its own click; a group is whatever has sub-commands.
        if hasattr(cmd, "commands"):
            for name, sub in cmd.commands.items():
                yield from walk(sub, [*path, name])

    for path, cmd in walk(root, []):
        assert (cmd.help or "").strip(), f"`labkit {' '.join(path)}` has no help text"
        result = runner.invoke(app, [*path, "--help"])
        assert result.exit_code == 0, (path, result.output)


def test_area_errors_share_the_root():
    assert issubclass(ProtocolError, LabkitError)
    with pytest.raises(LabkitError):
        raise ProtocolError("x")


def test_unknown_benchmark_is_a_clean_error():
    result = runner.invoke(app, ["bench", "no-such-benchmark"])
    assert result.exit_code == 2
    assert "no benchmark named" in result.output


def test_virtual_clock_is_reproducible_and_monotonic():
    a, b = VirtualClock(), VirtualClock()
    for clock in (a, b):
        clock.advance(1_000_000)
        clock.sleep_until(clock.now_ns() + 500)
    assert a.now_ns() == b.now_ns() == a.anchor_utc_ns + 1_000_500
    with pytest.raises(ValueError, match="forward"):
        a.advance(-1)


def test_wall_clock_is_anchored_to_utc():
    import time

    clock = WallClock()
    # Between two readings of the system clock, however long a loaded machine takes between
    # them (the 50 ms allow for the system clock being slewed against the monotonic one).
    before = time.time_ns()
    now = clock.now_ns()
    after = time.time_ns()
    assert before - 50_000_000 <= now <= after + 50_000_000
    start = clock.now_ns()
    clock.sleep_until(start + 2_000_000)
    assert clock.now_ns() - start >= 2_000_000


def test_component_rng_streams_are_independent_of_each_other():
    x = component_rng(1, "a").integers(0, 1 << 30, size=4)
    y = component_rng(1, "a").integers(0, 1 << 30, size=4)
    z = component_rng(2, "a").integers(0, 1 << 30, size=4)
    assert (x == y).all() and not (x == z).all()
    with pytest.raises(ValueError):
        component_rng(-1, "a")
