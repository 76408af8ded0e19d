"""What the fault tests share: the CLI as a subprocess and the one-line error check.

Every fault is reproduced through the route a person takes where the issue found it: the
``labkit`` command in its own process (so tracebacks, exit statuses and signals are real).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from labkit.protocol.model import bundled_protocol

ENV = dict(
    os.environ,
    SDL_VIDEODRIVER="dummy",
    SDL_AUDIODRIVER="dummy",
    MPLBACKEND="Agg",
    PYTHONUNBUFFERED="1",
)


def labkit(
    *args: str | os.PathLike[str],
    timeout: float = 120,
    cwd: Path | None = None,
    input: str | None = None,
) -> subprocess.CompletedProcess:
    """Run ``labkit args...`` in a subprocess and return the finished process (text output)."""
    return subprocess.run(
        [sys.executable, "-m", "labkit", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=ENV,
        cwd=cwd,
        input=input,
        check=False,
    )


def labkit_popen(*args: str | os.PathLike[str], **kwargs) -> subprocess.Popen:
    """Start ``labkit args...`` in a subprocess (stdout and stderr to pipes)."""
    return subprocess.Popen(
        [sys.executable, "-m", "labkit", *map(str, args)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=ENV,
        **kwargs,
    )


def assert_one_line_error(proc: subprocess.CompletedProcess, *needles: str) -> str:
    """The command failed with exit status 2 and one clear line, no traceback; return it."""
    out = proc.stdout + proc.stderr
    assert "Traceback" not in out, out
    assert proc.returncode == 2, (proc.returncode, out)
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    errors = [line for line in lines if line.startswith("error:")]
    assert len(errors) == 1, out
    for needle in needles:
        assert needle in errors[0], (needle, errors[0])
    return errors[0]


def new_quick_study(tmp_path: Path, name: str = "S") -> Path:
    """A new study of the bundled quick demo protocol, made by ``labkit study init``."""
    folder = tmp_path / name
    proc = labkit("study", "init", folder, "--protocol", bundled_protocol("demo-quick"))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return folder


def require_root(reason: str) -> None:
    """Skip (outside CI) or fail (under ``CI=true``) when not root, as tests/conftest.py's
    ``require_external`` does for other external parts (imported here it would clash with the
    folders' other conftest modules)."""
    import pytest

    if os.geteuid() == 0:
        return
    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(f"CI=true runs as root, but this run is not: {reason}", pytrace=False)
    pytest.skip(reason)
