"""Shared fixtures: the external parts some tests need, and where artifacts go.

A test that needs an external part (a PostgreSQL server, node with the npm packages of
``tests/js``) asks for it through :func:`require_external`. On a developer's machine a missing
part skips the test with the reason; under ``CI=true`` it fails the test instead, because CI
installs every part and a skip there would hide a broken install.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import NamedTuple

import pytest

REPO = Path(__file__).resolve().parents[1]
IN_CI = os.environ.get("CI", "").lower() == "true"


def require_external(available: bool, reason: str) -> None:
    """Skip (outside CI) or fail (under ``CI=true``) when an external part is missing."""
    if available:
        return
    if IN_CI:
        pytest.fail(f"CI=true but an external part is missing: {reason}", pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="session")
def postgres_url() -> str:
    """SQLAlchemy URL of a scratch PostgreSQL database, from ``LABKIT_TEST_PG_URL``."""
    url = os.environ.get("LABKIT_TEST_PG_URL", "")
    require_external(bool(url), "no PostgreSQL server: set LABKIT_TEST_PG_URL (see .ci/run)")
    return url


@pytest.fixture(scope="session")
def node_modules() -> Path:
    """``tests/js/node_modules`` with the npm packages the independent-reader tests use."""
    node = shutil.which("node")
    require_external(node is not None, "node is not installed")
    modules = REPO / "tests" / "js" / "node_modules"
    require_external(modules.is_dir(), "npm packages missing: run `npm ci --prefix tests/js`")
    return modules


@pytest.fixture(scope="session")
def artifacts_dir() -> Path:
    """A folder for files a human may want to look at after the run (screenshots, reports)."""
    path = Path(os.environ.get("LABKIT_ARTIFACTS", REPO / "artifacts"))
    path.mkdir(parents=True, exist_ok=True)
    return path


def run_node(script: Path, *args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    """Run ``node script args...`` with ``tests/js/node_modules`` on the module path."""
    env = dict(os.environ, NODE_PATH=str(REPO / "tests" / "js" / "node_modules"))
    return subprocess.run(
        ["node", str(script), *args], capture_output=True, text=True, timeout=timeout, env=env,
        check=False,
    )


class DemoRun(NamedTuple):
    """A finished ``labkit demo --quick --participants 4 --seed 3`` run in a fresh folder."""

    folder: Path
    proc: subprocess.CompletedProcess


@pytest.fixture(scope="session")
def quick_demo() -> Iterator[DemoRun]:
    """The seeded quick demo, run once per test session as a new user runs it (a subprocess).

    Several tests read its study folder (the demo test, the golden digests), so the ~15 s run is
    paid once. The folder is a private temporary directory, not pytest's ``tmp_path_factory``:
    pytest keeps only the three newest base directories, so on a machine where other pytest
    sessions run in parallel a long session's early directories can vanish under it.
    """
    home = Path(tempfile.mkdtemp(prefix="labkit-quick-demo-"))
    out = home / "demo"
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "labkit", "demo", "--quick", "--participants", "4", "--out",
             str(out), "--seed", "3"],
            capture_output=True, text=True, timeout=600, check=False,
            env={"COLUMNS": "160", "PATH": "/usr/bin:/bin", "HOME": str(home)},
        )
        yield DemoRun(out, proc)
    finally:
        shutil.rmtree(home, ignore_errors=True)
