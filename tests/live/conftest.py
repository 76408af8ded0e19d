"""Fixtures of the live-server tests: Foxglove-protocol clients, Chromium, the page build."""

from __future__ import annotations

import contextlib
import importlib.util
import os
import shutil
import subprocess
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from live_support import DEADLINE_MS, DEADLINE_S, HOLOLENS, REPO, FoxgloveClient, record_phases

# The root conftest's rule (skip here, fail under CI=true), loaded by path: this folder's own
# conftest.py shadows the module name ``conftest``.
_spec = importlib.util.spec_from_file_location("_root_conftest", REPO / "tests" / "conftest.py")
assert _spec is not None and _spec.loader is not None
_root = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_root)
require_external = _root.require_external

CHROMIUM = _root.CHROMIUM
CHROMIUM_ARGS = _root.CHROMIUM_ARGS


@pytest.fixture
def foxglove_client() -> Iterator[Any]:
    """A factory of :class:`FoxgloveClient` closed after the test."""
    made: list[FoxgloveClient] = []

    def make(url: str, **options: Any) -> FoxgloveClient:
        client = FoxgloveClient(url, **options)
        made.append(client)
        return client

    yield make
    for client in made:
        with contextlib.suppress(Exception):
            client.close()


@pytest.fixture(scope="session")
def hololens_modules() -> Path:
    """``hololens/node_modules`` (three, ws-protocol, esbuild, iwer), installed by ``npm ci``."""
    require_external(shutil.which("node") is not None, "node is not installed")
    modules = HOLOLENS / "node_modules"
    require_external(
        (modules / "esbuild").is_dir() and (modules / "iwer").is_dir(),
        "npm packages missing: run `npm ci --prefix hololens`",
    )
    return modules


@pytest.fixture(scope="session")
def iwer_script(hololens_modules: Path, tmp_path_factory: pytest.TempPathFactory) -> str:
    """iwer (Meta's WebXR emulator) bundled for injection before a page's scripts."""
    out = tmp_path_factory.mktemp("iwer") / "iwer.js"
    result = subprocess.run(
        [
            str(hololens_modules / ".bin" / "esbuild"),
            str(HOLOLENS / "test" / "iwer-entry.js"),
            "--bundle",
            "--format=iife",
            "--log-level=warning",
            f"--outfile={out}",
        ],
        capture_output=True,
        text=True,
        check=False,
        timeout=3 * DEADLINE_S,
        cwd=HOLOLENS,
    )
    assert result.returncode == 0, result.stderr
    return out.read_text()


@pytest.fixture
def new_page(browser: Any) -> Iterator[Any]:
    """``new_page(init_script=None)``: a page in a fresh Chromium profile, closed afterwards.

    Every wait of the page (launch, navigation, ``wait_for_function``) has the live tests'
    generous deadline: they wait for events, and a loaded machine only makes them later.
    """
    contexts = []

    def make(init_script: str | None = None, width: int = 800, height: int = 628) -> Any:
        profile = tempfile.mkdtemp(prefix="labkit-chromium-")
        context = browser.chromium.launch_persistent_context(
            profile,
            executable_path=str(CHROMIUM),
            args=CHROMIUM_ARGS,
            headless=True,
            viewport={"width": width, "height": height},
            env={**os.environ, "TZ": "UTC"},
            timeout=DEADLINE_MS,
        )
        context.set_default_timeout(DEADLINE_MS)
        context.set_default_navigation_timeout(DEADLINE_MS)
        contexts.append((context, profile))
        if init_script:
            context.add_init_script(init_script)
        return context.pages[0] if context.pages else context.new_page()

    yield make
    for context, profile in contexts:
        context.close()
        shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture(scope="session")
def phases_trial(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[int, int]]:
    """The two-phase trial's file and its {log_time: phase}."""
    path = tmp_path_factory.mktemp("trial") / "phases.mcap"
    return path, record_phases(path)
