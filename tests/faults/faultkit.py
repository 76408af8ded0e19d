"""What the fault tests share: the CLI as a subprocess and the one-line error check.

Every fault is reproduced through the route a person takes where the issue found it: the
``labkit`` command in its own process (so tracebacks, exit statuses and signals are real). A
test that gives one command many inputs runs one or two of them so and the rest through the
same command tree in its own process (:func:`labkit_in_process`), and a test's starting study
is a copy of one made by the commands once per process (:func:`new_quick_study`): a labkit
process takes about 3 s to start, most of these tests' time before.
"""

from __future__ import annotations

import atexit
import functools
import json
import os
import shutil
import subprocess
import sys
import tempfile
import traceback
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
    timeout: float = 300,
    cwd: Path | None = None,
    input: str | None = None,
) -> subprocess.CompletedProcess:
    """Run ``labkit args...`` in a subprocess and return the finished process (text output).

    ``timeout`` is a hang guard, not a speed target: three clean-clone suites at once (load up
    to 24 on 2 cores) once took over 120 s for a ``session run`` that was refused."""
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


def labkit_in_process(*args: str | os.PathLike[str]) -> subprocess.CompletedProcess:
    """Run ``labkit args...`` in this process (click's ``CliRunner``), as a finished process.

    The same command tree and error handling as the ``labkit`` subprocess without its ~3 s of
    interpreter start and imports, for a test that checks many inputs of one command: keep at
    least one real subprocess case beside it. An exception that escaped the command is put in
    ``stderr`` as the traceback a subprocess would have printed.
    """
    from typer.testing import CliRunner

    from labkit.cli import app

    result = CliRunner().invoke(app, [str(a) for a in args])
    stderr = result.stderr
    if result.exc_info is not None and not isinstance(result.exception, SystemExit):
        stderr += "".join(traceback.format_exception(*result.exc_info))
    return subprocess.CompletedProcess(list(args), result.exit_code, result.stdout, stderr)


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


#: Starts ``labkit`` commands that wait at a start line, as processes of their own: it imports
#: the command line and the modules the commands need once, then, round after round, forks one
#: child per command of the round; each child says it is ready and runs only once the starter
#: draws the round's line (when every child of the round is ready), so commands started
#: together really race in their own work, not in Python's start-up. A child runs the command as
#: the interpreter would (``SystemExit``'s status, a traceback and status 1 for anything else),
#: its output in files; the starter records each child's wait status, and starts the next round
#: when every child of this one has ended.
_AT_THE_LINE = """
import json, os, sys, time, traceback
from pathlib import Path
import labkit.cli, labkit.record.study_folder, labkit.study.enrolment, labkit.record.database
home, rounds, timeout = Path(sys.argv[1]), json.loads(sys.argv[2]), float(sys.argv[3])
for r, commands in enumerate(rounds):
    folder = home / f"round-{r}"
    folder.mkdir(parents=True, exist_ok=True)
    go = folder / "go"
    for stale in ("go", "statuses.json", *(f"ready-{i}" for i in range(len(commands)))):
        (folder / stale).unlink(missing_ok=True)
    children = []
    for i, args in enumerate(commands):
        pid = os.fork()
        if pid:
            children.append(pid)
            continue
        for fd, name in ((1, "out"), (2, "err")):
            os.dup2(os.open(folder / f"{i}.{name}", os.O_WRONLY | os.O_CREAT | os.O_TRUNC), fd)
        (folder / f"ready-{i}").touch()
        deadline = time.monotonic() + timeout
        while not go.exists() and time.monotonic() < deadline:
            time.sleep(0.001)
        sys.argv = ["labkit", *args]
        try:
            labkit.cli.main()
            code = 0
        except SystemExit as stop:
            code = stop.code if isinstance(stop.code, int) else int(stop.code is not None)
            if stop.code is not None and not isinstance(stop.code, int):
                print(stop.code, file=sys.stderr)
        except BaseException:
            traceback.print_exc()
            code = 1
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    ready = [folder / f"ready-{i}" for i in range(len(commands))]
    deadline = time.monotonic() + timeout
    while not all(f.exists() for f in ready) and time.monotonic() < deadline:
        time.sleep(0.001)
    go.touch()
    statuses = [os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]) for pid in children]
    (folder / "statuses.json").write_text(json.dumps(statuses))
"""


def labkit_at_once(
    commands: list[list[str | os.PathLike[str]]], folder: Path, timeout: float = 120
) -> list[subprocess.CompletedProcess]:
    """Run several ``labkit`` commands in their own processes, started at the same instant
    (each waits at a start line until all are ready); their finished processes, in order."""
    return labkit_at_once_rounds([commands], folder, timeout)[0]


def labkit_at_once_rounds(
    rounds: list[list[list[str | os.PathLike[str]]]], folder: Path, timeout: float = 120
) -> list[list[subprocess.CompletedProcess]]:
    """:func:`labkit_at_once` for each round of commands, one round after another, from one
    starter (one labkit start-up for all the rounds); each round's finished processes."""
    folder.mkdir(parents=True, exist_ok=True)
    argv = [[[str(a) for a in args] for args in commands] for commands in rounds]
    starter = subprocess.run(
        [sys.executable, "-c", _AT_THE_LINE, str(folder), json.dumps(argv), str(timeout)],
        capture_output=True,
        text=True,
        env=ENV,
        timeout=timeout * (len(rounds) + 1),
        check=False,
    )
    assert starter.returncode == 0, starter.stdout + starter.stderr
    finished = []
    for r, commands in enumerate(rounds):
        round_folder = folder / f"round-{r}"
        statuses = json.loads((round_folder / "statuses.json").read_text())
        finished.append(
            [
                subprocess.CompletedProcess(
                    args,
                    status,
                    (round_folder / f"{i}.out").read_text("utf-8"),
                    (round_folder / f"{i}.err").read_text("utf-8"),
                )
                for i, (args, status) in enumerate(zip(commands, statuses, strict=True))
            ]
        )
    return finished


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


def new_quick_study(tmp_path: Path, name: str = "S", enrolled: tuple[str, ...] = ()) -> Path:
    """A new study of the bundled quick demo protocol, made by ``labkit study init`` (and
    ``labkit participant add CODE --consent`` for each of ``enrolled``), at ``tmp_path/name``.

    The commands run once per test process for each ``(name, enrolled)``; every later call
    copies that pristine folder (``shutil.copytree``), which is what the commands would write
    again: a study folder holds no absolute path (``study.json``'s ``db_url`` is null, the
    ledger names files relative to the folder), so a copy is that study, elsewhere. A test of
    ``study init`` or ``participant add`` themselves runs the command, not this.
    """
    folder = tmp_path / name
    shutil.copytree(_pristine_study(name, tuple(enrolled)), folder, symlinks=True)
    return folder


@functools.cache
def _pristine_study(name: str, enrolled: tuple[str, ...]) -> Path:
    home = Path(tempfile.mkdtemp(prefix="labkit-faults-study-"))
    atexit.register(shutil.rmtree, home, ignore_errors=True)
    folder = home / name
    proc = labkit("study", "init", folder, "--protocol", bundled_protocol("demo-quick"))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for code in enrolled:
        added = labkit("participant", "add", folder, code, "--consent")
        assert added.returncode == 0, added.stdout + added.stderr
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
