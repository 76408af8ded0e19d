"""Start-up: each common command's CPU in a fresh process, its imports' share, what it loaded.

Every ``labkit`` command is a new Python process, and the test suite starts hundreds of them
(issue 23). For each command below this prints, in CPU seconds (user + system, the process and
any it waited for; the least of ``--quick``'s one or the full run's three tries):

* ``cpu`` — the whole command, run as ``python -m labkit`` runs it, in a fresh interpreter;
* ``imports`` — a fresh process that only imports every module the command had loaded, in
  the order it loaded them: what the command pays before and besides its work;
* ``work`` — the difference;
* the heavy libraries the command loaded (each costs a tenth of a second or more to import;
  a command loads one only when it uses it).

Then numba's share of a trial's first compiled call: a simulated session with numba's cache
folder as it is (machine code cached by an earlier process) and with an empty one
(``NUMBA_CACHE_DIR``), where every kernel function is compiled again.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

__all__ = ["HEAVY", "Fresh", "Run", "heavy_in", "main", "run_command", "run_fresh"]

#: Libraries that cost 0.1 s of CPU or more to import (``python -X importtime``). scipy is
#: named by its heavy subpackages: numba imports the top-level package (and, once it compiles,
#: ``scipy.linalg``) itself.
HEAVY = (
    "numba",
    "scipy.spatial",
    "scipy.stats",
    "pandas",
    "matplotlib",
    "sqlalchemy",
    "alembic",
    "pingouin",
    "statsmodels",
    "pygame",
    "playwright",
)

# Runs the command line in this interpreter, then writes its exit status and the modules it
# loaded, in load order.
_RUNNER = """
import json, sys
out, argv = sys.argv[1], sys.argv[2:]
code = 1
try:
    from labkit.cli import app
    app(argv, prog_name="labkit")
except SystemExit as stop:
    code = stop.code if isinstance(stop.code, int) else (0 if stop.code is None else 1)
finally:
    with open(out, "w") as f:
        json.dump({"exit": code, "modules": list(sys.modules)}, f)
"""

# Imports the given modules, in order (one that fails, e.g. a plugin's, is left out).
_IMPORTER = """
import importlib, json, sys
for name in json.load(open(sys.argv[1])):
    try:
        importlib.import_module(name)
    except Exception:
        pass
"""


@dataclass(frozen=True)
class Run:
    """One command's measurement, CPU seconds."""

    name: str
    cpu_s: float
    imports_s: float
    heavy: tuple[str, ...]

    @property
    def work_s(self) -> float:
        """CPU seconds besides the imports."""
        return self.cpu_s - self.imports_s


def heavy_in(modules: list[str]) -> tuple[str, ...]:
    """The libraries of :data:`HEAVY` among ``modules`` (module names)."""
    return tuple(h for h in HEAVY if h in modules)


def _cpu_s(argv: list[str], env: dict[str, str]) -> float:
    """CPU seconds of ``argv`` run to its end (output discarded), its waited-for children too."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


@dataclass(frozen=True)
class Fresh:
    """A command run in a fresh interpreter (:func:`run_fresh`)."""

    cpu_s: float
    exit_code: int
    modules: list[str]  # in the order the command loaded them


def run_fresh(args: list[str], env: dict[str, str] | None = None) -> Fresh:
    """Run ``labkit ARGS...`` in a fresh interpreter, as ``python -m labkit`` would."""
    env = dict(os.environ if env is None else env, PYTHONUNBUFFERED="1")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run.json"
        cpu_s = _cpu_s([sys.executable, "-c", _RUNNER, str(out), *args], env)
        ran = json.loads(out.read_text())
        return Fresh(cpu_s, ran["exit"], ran["modules"])


def run_command(name: str, tries: list[list[str]], env: dict[str, str] | None = None) -> Run:
    """Measure ``labkit ARGS...`` once per ``ARGS`` of ``tries``; the least CPU of each part."""
    env = dict(os.environ if env is None else env)
    totals, imports = [], []
    loaded: list[str] = []
    with tempfile.TemporaryDirectory() as tmp:
        modules = Path(tmp) / "modules.json"
        for args in tries:
            ran = run_fresh(args, env)
            totals.append(ran.cpu_s)
            loaded = ran.modules
            modules.write_text(json.dumps(loaded))
            imports.append(_cpu_s([sys.executable, "-c", _IMPORTER, str(modules)], env))
    return Run(name, min(totals), min(imports), heavy_in(loaded))


def _print(run: Run) -> None:
    heavy = ", ".join(run.heavy) or "-"
    print(f"  {run.name:<20} {run.cpu_s:6.2f} {run.imports_s:8.2f} {run.work_s:6.2f}   {heavy}")


def main(quick: bool) -> None:
    """Print each command's start-up (``quick``: the first three commands once, a smoke test)."""
    tries = range(1 if quick else 3)
    with tempfile.TemporaryDirectory(prefix="labkit-bench-startup-") as tmp:
        home = Path(tmp)
        study = str(home / "study0")  # the first try's study, which the later commands use
        sim = ["--participant", "sim", "-y"]
        commands: list[tuple[str, list[list[str]]]] = [
            ("--help", [["--help"] for _ in tries]),
            (
                "study init",
                [
                    ["study", "init", str(home / f"study{i}"), "--protocol", "demo-quick"]
                    for i in tries
                ],
            ),
            (
                "participant add",
                [["participant", "add", study, f"P0{i}", "--consent"] for i in tries],
            ),
        ]
        if not quick:
            commands += [
                ("session run (sim)", [["session", "run", study, f"P0{i}", *sim] for i in tries]),
                ("session status", [["session", "status", study] for _ in tries]),
                ("audit", [["audit", study] for _ in tries]),
                ("export", [["export", study] for _ in tries]),
                ("analyze", [["analyze", study, "--out", str(home / f"rep{i}")] for i in tries]),
            ]
        print("start-up benchmark" + (" (quick)" if quick else ""))
        print(f"  {'command':<20} {'cpu s':>6} {'imports':>8} {'work':>6}   heavy libraries")
        for name, argvs in commands:
            _print(run_command(name, argvs))
        if quick:
            return
        print("numba's cache, in a simulated session (a fresh process each):")
        for code in ("P90", "P91"):
            run_fresh(["participant", "add", study, code, "--consent"])
        warm = run_command("cache as it is", [["session", "run", study, "P90", *sim]])
        cold_env = dict(os.environ, NUMBA_CACHE_DIR=str(home / "empty-numba-cache"))
        cold = run_command("empty cache", [["session", "run", study, "P91", *sim]], cold_env)
        _print(warm)
        _print(cold)
        print(f"  compiling the kernel instead of loading it: {cold.work_s - warm.work_s:+.2f} s")
