"""Shared fixtures: the external parts some tests need, and where artifacts go.

A test that needs an external part (a PostgreSQL server, node with the npm packages of
``tests/js``, an X server) asks for it through :func:`require_external`. On a developer's
machine a missing part skips the test with the reason; under ``CI=true`` it fails the test
instead, because CI installs every part and a skip there would hide a broken install.
"""

from __future__ import annotations

import fcntl
import itertools
import json
import os
import secrets
import shutil
import subprocess
import sys
import tempfile
import time
import uuid
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import NamedTuple

import pytest
from hypothesis import settings

from labkit.bench import live as bench_live

REPO = Path(__file__).resolve().parents[1]

# No property test has a deadline: hypothesis's default (200 ms an example) is a timed assertion,
# which a loaded machine, or an example that first loads numba's compiled kernel, fails.
settings.register_profile("labkit", deadline=None)
settings.load_profile("labkit")
IN_CI = os.environ.get("CI", "").lower() == "true"

# The doctests are labkit's and analysis's (``--doctest-modules``); no conftest.py holds any.
# Collected as a doctest module, a test folder's conftest.py is imported a second time under the
# bare name ``conftest``, which fails as soon as two folders that have one are collected
# together (``pytest tests/record tests/live``). They still load as conftest files.
collect_ignore_glob = ["*/conftest.py"]


#: Seconds each slow test took in a timed run (``tests/slow_durations.json``), only to order them.
SLOW_DURATIONS = Path(__file__).with_name("slow_durations.json")


def _slow_seconds() -> dict[str, float]:
    try:
        return {k: float(v) for k, v in json.loads(SLOW_DURATIONS.read_text("utf-8")).items()}
    except (OSError, ValueError):
        return {}


#: Fixture scopes that outlive one test but not the module: pytest tears such a fixture down as
#: soon as the next test is another module's, and builds it again for a later one.
_MODULE_SCOPES = frozenset({"module", "class"})


def _module(item: pytest.Item) -> str:
    return item.nodeid.split("::", 1)[0]


def _is_slow(item: pytest.Item) -> bool:
    return item.get_closest_marker("slow") is not None


def _module_fixtures(item: pytest.Item) -> set[str]:
    """The module- or class-scoped fixtures ``item`` uses (none for a doctest)."""
    info = getattr(item, "_fixtureinfo", None)
    if info is None:
        return set()
    return {
        name
        for name, defs in info.name2fixturedefs.items()
        if defs and defs[-1].scope in _MODULE_SCOPES
    }


def _slow_blocks(
    items: list[pytest.Item], seconds: dict[str, float]
) -> tuple[list[pytest.Item], list[tuple[float, list[pytest.Item]]]]:
    """Split ``items`` into the fast tests (collection order) and one block per module with
    slow tests: its slow tests and the fast ones that share a module-scoped fixture with
    them, in collection order, so the fixture is built once. Each block comes with its
    seconds (its slow tests' recorded ones; a test not recorded yet counts as the longest
    recorded), the longest block first."""
    longest = max(seconds.values(), default=60.0)
    slow_modules: dict[str, set[str]] = {}
    for item in items:
        if _is_slow(item):
            slow_modules.setdefault(_module(item), set()).update(_module_fixtures(item))
    fast: list[pytest.Item] = []
    blocks: dict[str, list[pytest.Item]] = {}
    for item in items:
        shared = slow_modules.get(_module(item))
        if shared is not None and (_is_slow(item) or _module_fixtures(item) & shared):
            blocks.setdefault(_module(item), []).append(item)
        else:
            fast.append(item)
    timed = [
        (sum(seconds.get(i.nodeid, longest) for i in block if _is_slow(i)), block)
        for block in blocks.values()
    ]
    timed.sort(key=lambda sb: -sb[0])  # stable: ties keep collection order
    return fast, timed


def _initial_shares(n_items: int, workers: int) -> list[int]:
    """How many tests pytest-xdist's ``worksteal`` scheduler first hands each worker: the
    pending tests in contiguous runs, ``pending // workers_left`` each."""
    shares = []
    for left in range(workers, 0, -1):
        shares.append((n_items - sum(shares)) // left)
    return shares


def suite_order(
    items: list[pytest.Item], seconds: dict[str, float], workers: int
) -> list[pytest.Item]:
    """The order to run ``items`` in on ``workers`` processes (see
    :func:`pytest_collection_modifyitems`).

    With one worker: the fast tests, then the slow blocks of :func:`_slow_blocks`, the
    longest first. With several, the order is the concatenation of one queue per worker, each
    exactly as long as the run xdist first hands that worker (:func:`_initial_shares`): the
    blocks are dealt longest first, each to the queue with the fewest slow seconds so far that
    has room for it (longest-processing-time-first scheduling); a block no queue has room
    for is dealt test by test. The fast tests then fill each
    queue's remaining room, in collection order, ahead of its blocks.
    """
    fast, blocks = _slow_blocks(items, seconds)
    if workers <= 1:
        return fast + [item for _, block in blocks for item in block]
    shares = _initial_shares(len(items), workers)
    queued: list[list[pytest.Item]] = [[] for _ in shares]
    load = [0.0] * workers

    def deal(part: list[pytest.Item], part_seconds: float) -> bool:
        roomy = [w for w in range(workers) if shares[w] - len(queued[w]) >= len(part)]
        if not roomy:
            return False
        w = min(roomy, key=lambda w: load[w])
        queued[w].extend(part)
        load[w] += part_seconds
        return True

    for block_seconds, block in blocks:
        if not deal(block, block_seconds):
            for item in block:
                deal([item], block_seconds / len(block))
    order: list[pytest.Item] = []
    rest = iter(fast)
    for w in range(workers):
        order.extend(itertools.islice(rest, shares[w] - len(queued[w])))
        order.extend(queued[w])
    return order


#: Test processes per core for ``-n auto``. Many tests spend their time waiting on the wall
#: clock, not computing: a person's session at wall pace in a pty, the wristband's emulator at
#: half speed, Chromium rendering, a subprocess starting, a server's deadline. With one worker
#: per core those waits leave the cores idle (on the 2-core CI machine the suite used about
#: two thirds of its CPU time); two per core fill them. Every test holds under load (issue 23),
#: which is what a second worker per core is.
WORKERS_PER_CORE = 2


def pytest_xdist_auto_num_workers(config: pytest.Config) -> int:
    """``-n auto``: :data:`WORKERS_PER_CORE` workers per usable core."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cores = os.cpu_count() or 1
    return WORKERS_PER_CORE * cores


@pytest.hookimpl(trylast=True)  # after ``-m``/``-k`` deselected: the counts must be final
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Order the suite: on each worker the fast tests first (in collection order), then the
    tests marked slow, a module's together (they and its fast tests that share a
    module-scoped fixture with them, so it is built once, not once per visit), the longest
    module first by ``tests/slow_durations.json``.

    So the suite reports a cheap failure within minutes, and under pytest-xdist each worker's
    first share of the tests holds its part of the slow seconds (:func:`suite_order`): both
    start their long tests early and run out of tests together, and a worker that runs out
    first steals the *last* tests of another's queue (``--dist worksteal``), the short ones,
    so no long test is left to finish alone at the end. Every worker computes the same order
    (xdist requires it): it depends only on the collection, the file and the worker count.
    Refresh the file with ``LABKIT_RECORD_DURATIONS=tests/slow_durations.json python -m pytest
    -n auto -m slow``.
    """
    workerinput = getattr(config, "workerinput", None)
    workers = int(workerinput["workercount"]) if workerinput else 1
    items[:] = suite_order(items, _slow_seconds(), workers)


class _DurationRecorder:
    """Adds up setup, call and teardown seconds of each slow test and writes them (rounded) to
    the file ``LABKIT_RECORD_DURATIONS`` names, merged into what it held."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.seconds: dict[str, float] = {}

    def pytest_runtest_logreport(self, report: pytest.TestReport) -> None:
        # (Under xdist the controller sees the workers' reports; their keywords name markers.)
        if "slow" in report.keywords:
            self.seconds[report.nodeid] = self.seconds.get(report.nodeid, 0.0) + report.duration

    def pytest_sessionfinish(self, session: pytest.Session) -> None:
        if hasattr(session.config, "workerinput"):
            return  # an xdist worker: the controller writes the file
        try:
            merged = json.loads(self.path.read_text("utf-8"))
        except (OSError, ValueError):
            merged = {}
        merged.update({k: round(v, 1) for k, v in self.seconds.items()})
        ordered = dict(sorted(merged.items(), key=lambda kv: (-kv[1], kv[0])))
        self.path.write_text(json.dumps(ordered, indent=1) + "\n", "utf-8")


def pytest_configure(config: pytest.Config) -> None:
    if hasattr(config.option, "testrunuid") and not hasattr(config, "workerinput"):
        # The xdist controller names the run (its workers get the name as
        # PYTEST_XDIST_TESTRUNUID), so that it knows which shared quick demo to delete.
        config.option.testrunuid = config.option.testrunuid or uuid.uuid4().hex
    target = os.environ.get("LABKIT_RECORD_DURATIONS", "")
    if target:
        config.pluginmanager.register(_DurationRecorder(Path(target)), "labkit-durations")


#: Debian's Chromium and the flags it runs with here: the benchmark's (labkit bench live).
CHROMIUM = Path(bench_live.CHROMIUM)
CHROMIUM_ARGS = bench_live.CHROMIUM_ARGS


def require_external(available: bool, reason: str) -> None:
    """Skip (outside CI) or fail (under ``CI=true``) when an external part is missing."""
    if available:
        return
    if IN_CI:
        pytest.fail(f"CI=true but an external part is missing: {reason}", pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="session")
def external_part() -> Callable[[bool, str], None]:
    """:func:`require_external`, for a test module that cannot import this conftest by name."""
    return require_external


@pytest.fixture(scope="session")
def browser() -> Iterator[object]:
    """Playwright (sync API) for Debian's Chromium, one per test process: the sync API cannot
    be started twice in one thread, so every test that opens a page shares this one."""
    require_external(CHROMIUM.exists(), f"{CHROMIUM} missing: apt-get install chromium")
    # Import hypothesis now: under CPython 3.11.7, modules whose asserts pytest rewrites after
    # playwright's greenlets ran fail to parse ("AST constructor recursion depth mismatch"),
    # and hypothesis's pytest plugin imports it lazily at the end of the run.
    import hypothesis  # noqa: F401

    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        require_external(False, "the playwright package is missing: pip install -e '.[test]'")
        raise
    with sync_playwright() as playwright:
        yield playwright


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
        ["node", str(script), *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
        check=False,
    )


class DemoRun(NamedTuple):
    """A finished ``labkit demo --quick --participants 4 --seed 3`` run in a fresh folder."""

    folder: Path
    proc: subprocess.CompletedProcess


QUICK_DEMO_ARGS = ("demo", "--quick", "--participants", "4", "--seed", "3")


def _run_quick_demo(home: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "labkit", *QUICK_DEMO_ARGS, "--out", str(home / "demo")],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
        env={"COLUMNS": "160", "PATH": "/usr/bin:/bin", "HOME": str(home)},
    )


def _shared_home(run_uid: str) -> Path:
    """The folder of the quick demo that every pytest-xdist worker of one run shares."""
    return Path(tempfile.gettempdir()) / f"labkit-quick-demo-{run_uid}"


@pytest.fixture(scope="session")
def quick_demo() -> Iterator[DemoRun]:
    """The seeded quick demo, run once per test run as a new user runs it (a subprocess).

    Several tests read its study folder (the demo test, the golden digests, the fitted model,
    the report in Chromium, an AR trial replayed to the headset page), so the ~15 s run is
    paid once: under pytest-xdist the first
    worker that needs it runs it while the others wait on a file lock, and they all read the
    same folder (the controller deletes it at the end, see :func:`pytest_unconfigure`). The
    folder is a private temporary directory, not pytest's ``tmp_path_factory``: pytest keeps
    only the three newest base directories, so on a machine where other pytest sessions run in
    parallel a long session's early directories can vanish under it.
    """
    run_uid = os.environ.get("PYTEST_XDIST_TESTRUNUID", "")
    if not run_uid:  # one process: a folder of its own, removed at the end
        home = Path(tempfile.mkdtemp(prefix="labkit-quick-demo-"))
        try:
            yield DemoRun(home / "demo", _run_quick_demo(home))
        finally:
            shutil.rmtree(home, ignore_errors=True)
        return
    home = _shared_home(run_uid)
    home.mkdir(exist_ok=True)
    result = home / "result.json"
    with open(home.with_suffix(".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
        if not result.exists():
            proc = _run_quick_demo(home)
            result.write_text(json.dumps([proc.returncode, proc.stdout, proc.stderr]))
    code, out, err = json.loads(result.read_text())
    yield DemoRun(home / "demo", subprocess.CompletedProcess(["labkit"], code, out, err))


def pytest_unconfigure(config: pytest.Config) -> None:
    """The xdist controller deletes the run's shared quick demo (:func:`quick_demo`) and the
    folders :func:`built_once` made."""
    run_uid = getattr(config.option, "testrunuid", None)
    if run_uid and not hasattr(config, "workerinput"):
        home = _shared_home(run_uid)
        shutil.rmtree(home, ignore_errors=True)
        home.with_suffix(".lock").unlink(missing_ok=True)
        shutil.rmtree(_built_once_home(run_uid), ignore_errors=True)


def _built_once_home(run_uid: str) -> Path:
    """Where :func:`built_once` keeps the folders of one run, for all its xdist workers."""
    return Path(tempfile.gettempdir()) / f"labkit-built-once-{run_uid}"


#: What ``build`` made: the marker a folder of :func:`built_once` gets when it is whole.
_BUILT = ".built-once"


@pytest.fixture(scope="session")
def built_once(tmp_path_factory: pytest.TempPathFactory) -> Callable[..., Path]:
    """``built_once(name, build)``: a new empty folder that ``build(folder)`` filled, once per
    test run.

    A module-scoped fixture is built again by every pytest-xdist worker that runs one of the
    module's tests, and ``--dist worksteal`` splits a module's tests between workers when one
    steals the end of another's queue: a study built by running sessions was built up to four
    times in one run. A fixture built from this is made by the first worker that asks (the
    others wait on a file lock) in a folder all the run's workers share, and the controller
    deletes it at the end (:func:`pytest_unconfigure`); in one process it is made once in a
    folder of its own. ``build`` must make the same folder whichever worker runs it. Tests
    must not write into the folder: copy it (``shutil.copytree``) for a test that does.
    """
    run_uid = os.environ.get("PYTEST_XDIST_TESTRUNUID", "")
    home = _built_once_home(run_uid) if run_uid else tmp_path_factory.mktemp("built-once")
    home.mkdir(exist_ok=True)

    def get(name: str, build: Callable[[Path], object]) -> Path:
        folder = home / name
        with open(home / f"{name}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
            if not (home / f"{name}{_BUILT}").exists():
                shutil.rmtree(folder, ignore_errors=True)  # a build that failed before
                folder.mkdir()
                build(folder)
                (home / f"{name}{_BUILT}").touch()
        return folder

    return get


class XDisplay(NamedTuple):
    """A private X server (Xvfb) for tests of what a person sees and types."""

    display: str
    xauthority: Path

    def env(self, base: dict[str, str] | None = None) -> dict[str, str]:
        """``base`` (default: this process's environment) pointed at this display, with SDL
        on its X11 driver (never the dummy one)."""
        env = dict(os.environ if base is None else base)
        env.pop("SDL_VIDEODRIVER", None)
        env.update(
            DISPLAY=self.display,
            XAUTHORITY=str(self.xauthority),
            SDL_VIDEODRIVER="x11",
            SDL_AUDIODRIVER="dummy",
            PYGAME_HIDE_SUPPORT_PROMPT="1",
        )
        return env

    def xdotool(self, *args: str) -> None:
        """Run ``xdotool args`` on this display: real key and pointer events (XTEST)."""
        subprocess.run(
            ["xdotool", *args], env=self.env(), check=True, timeout=10, capture_output=True
        )

    def wait_for_window(self, name: str, timeout_s: float = 120.0) -> str:
        """The id of the first window whose title contains ``name``, once it is mapped (a
        generous deadline: a loaded machine starts a window slowly)."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            # (`search --name` misses SDL's windows, whose name is UTF-8 only: match it here.)
            found = subprocess.run(
                ["xdotool", "search", "--onlyvisible", "--class", "."],
                env=self.env(),
                capture_output=True,
                text=True,
                timeout=10,
            )
            for window in found.stdout.split():
                title = subprocess.run(
                    ["xdotool", "getwindowname", window],
                    env=self.env(),
                    capture_output=True,
                    text=True,
                    timeout=10,
                ).stdout
                if name in title:
                    return window
            time.sleep(0.1)
        raise AssertionError(f"no window named {name!r} appeared on {self.display}")

    def press(self, window: str, *keys: str) -> None:
        """Focus ``window`` and type ``keys`` (X key names: ``Escape``, ``Up``...) into it."""
        self.xdotool("windowfocus", "--sync", window)
        self.xdotool("key", "--delay", "50", *keys)


@pytest.fixture(scope="session")
def x_display() -> Iterator[XDisplay]:
    """An Xvfb server on a free display number, with an MIT cookie (as ``xvfb-run`` makes).

    Missing Xvfb, xauth or xdotool skips (outside CI) or fails (under ``CI=true``).
    """
    for tool in ("Xvfb", "xauth", "xdotool"):
        require_external(
            shutil.which(tool) is not None,
            f"{tool} is not installed (apt-get install xvfb xauth xdotool)",
        )
    home = Path(tempfile.mkdtemp(prefix="labkit-xvfb-"))
    cookie = secrets.token_hex(16)
    server_auth = home / "server.xauth"
    subprocess.run(
        ["xauth", "-f", str(server_auth), "add", ":0", "MIT-MAGIC-COOKIE-1", cookie],
        check=True,
        capture_output=True,
    )
    read_fd, write_fd = os.pipe()
    # -displayfd: the server picks a free display number and writes it to the pipe.
    server = subprocess.Popen(
        [
            "Xvfb",
            "-displayfd",
            str(write_fd),
            "-screen",
            "0",
            "1280x800x24",
            "-nolisten",
            "tcp",
            "-auth",
            str(server_auth),
        ],
        pass_fds=(write_fd,),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.close(write_fd)
    try:
        with os.fdopen(read_fd) as pipe:
            number = pipe.readline().strip()
        require_external(number.isdigit(), "Xvfb did not start")
        client_auth = home / "client.xauth"
        subprocess.run(
            ["xauth", "-f", str(client_auth), "add", f":{number}", "MIT-MAGIC-COOKIE-1", cookie],
            check=True,
            capture_output=True,
        )
        yield XDisplay(f":{number}", client_auth)
    finally:
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()
        shutil.rmtree(home, ignore_errors=True)


@pytest.fixture
def enrolled_study(tmp_path: Path):
    """``enrolled_study(*codes, protocol="demo-quick")``: ``study init`` then ``participant
    add CODE --consent`` for each code, through the command line; returns the folder.
    ``protocol`` is a bundled protocol's name or a protocol file's path."""
    from typer.testing import CliRunner

    from labkit.cli import app
    from labkit.protocol.model import bundled_protocol

    def make(*codes: str, protocol: str | Path = "demo-quick") -> Path:
        study = tmp_path / "study"
        runner = CliRunner()
        source = protocol if isinstance(protocol, Path) else bundled_protocol(protocol)
        made = runner.invoke(app, ["study", "init", str(study), "--protocol", str(source)])
        assert made.exit_code == 0, made.output
        for code in codes or ("P01",):
            added = runner.invoke(app, ["participant", "add", str(study), code, "--consent"])
            assert added.exit_code == 0, added.output
        return study

    return make
