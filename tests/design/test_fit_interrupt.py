"""``labkit fit-model`` stopped by Ctrl-C, as a terminal sends it (SIGINT to the whole process
group): one line, exit status 130, no traceback, no worker left running, and the same command
again resumes from the simulated participants kept on disk.

Observed before: ``fit-model --budget 2`` went silent; Ctrl-C printed a worker's
``KeyboardInterrupt`` traceback and left the worker processes running.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

DEADLINE_S = 600.0


def _group(pgid: int) -> list[int]:
    """The live processes of process group ``pgid`` (psutil when installed, else /proc)."""
    try:
        import psutil
    except ImportError:
        found = []
        for entry in Path("/proc").iterdir():
            if entry.name.isdigit():
                try:
                    stat = (entry / "stat").read_text()
                except OSError:
                    continue
                fields = stat.rsplit(")", 1)[1].split()
                if fields[0] != "Z" and int(fields[2]) == pgid:
                    found.append(int(entry.name))
        return found
    out = []
    for proc in psutil.process_iter(["pid", "status"]):
        try:
            if proc.info["status"] != psutil.STATUS_ZOMBIE and os.getpgid(proc.pid) == pgid:
                out.append(proc.pid)
        except (ProcessLookupError, psutil.Error):
            continue
    return out


def _wait_for(condition, what: str) -> None:
    deadline = time.monotonic() + DEADLINE_S
    while not condition():
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.2)


def _lines(path: Path) -> list[dict]:
    if not path.is_file():
        return []
    return [
        json.loads(line)
        for line in path.read_text().splitlines(keepends=True)
        if line.endswith("\n")
    ]


#: Runs ``labkit`` with SIGINT at its default, as a terminal's foreground command has it: a
#: pytest started as a background job (CI's) inherits SIGINT ignored, and so would the command,
#: which then never sees the Ctrl-C this test sends (exec keeps an ignored signal ignored).
_WITH_SIGINT = (
    "import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); "
    "os.execv(sys.executable, [sys.executable, '-m', 'labkit', *sys.argv[1:]])"
)


def _start(study: Path, out: Path, log: Path) -> subprocess.Popen:
    args = [
        sys.executable,
        "-c",
        _WITH_SIGINT,
        "fit-model",
        str(study),
        "--budget",
        "2",
        "--participants",
        "2",
        "--workers",
        "2",
        "--out",
        str(out),
    ]
    handle = open(log, "w")  # noqa: SIM115 - closed by the caller through proc.stdout
    return subprocess.Popen(
        args, stdout=handle, stderr=subprocess.PIPE, text=True, start_new_session=True
    )


def _interrupt(proc: subprocess.Popen, signum: int = signal.SIGINT) -> str:
    """Ctrl-C as a terminal sends it (SIGINT to the whole process group), or ``signum`` so;
    stderr."""
    pgid = os.getpgid(proc.pid)
    os.killpg(pgid, signum)
    _, err = proc.communicate(timeout=DEADLINE_S)
    _wait_for(lambda: not _group(pgid), "the fit's processes to end")
    return err


@pytest.mark.slow
def test_ctrl_c_stops_every_worker_with_one_line_and_the_rerun_resumes(
    quick_demo, tmp_path: Path
) -> None:
    out = tmp_path / "params.yaml"
    kept = tmp_path / "params.fit" / "participants.jsonl"
    first = _start(quick_demo.folder, out, tmp_path / "first.log")
    _wait_for(lambda: len(_lines(kept)) >= 1, "a first simulated participant on disk")
    err = _interrupt(first)
    assert first.returncode == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("interrupted: the workers are stopped; "), err
    plan = (tmp_path / "first.log").read_text()
    assert "--budget 2: up to " in plan and " simulated participants" in plan, plan
    saved = len(_lines(kept))
    assert f"{saved} simulated participants are kept in" in lines[0], lines[0]

    second = _start(quick_demo.folder, out, tmp_path / "second.log")
    # The rerun takes the kept ones as done and goes on with new ones.
    _wait_for(lambda: len(_lines(kept)) > saved, "the rerun to simulate a new participant")
    err = _interrupt(second)
    assert second.returncode == 130, err
    assert "Traceback" not in err, err
    log = (tmp_path / "second.log").read_text()
    assert f"{saved} kept from an earlier run are not simulated again" in log, log
    keys = [record["key"] for record in _lines(kept)]
    assert len(keys) == len(set(keys)), "the rerun simulated a kept participant again"


@pytest.mark.slow
def test_sigterm_stops_a_background_fit_as_ctrl_c_does(quick_demo, tmp_path: Path) -> None:
    # A fit started in a script's background (nohup ... &) ignores SIGINT; kill, systemd and
    # batch systems stop it with SIGTERM. Before, SIGTERM killed it mid-run, with a
    # resource_tracker warning of leaked semaphores and no word of what was kept.
    out = tmp_path / "params.yaml"
    kept = tmp_path / "params.fit" / "participants.jsonl"
    proc = _start(quick_demo.folder, out, tmp_path / "fit.log")
    _wait_for(lambda: len(_lines(kept)) >= 1, "a first simulated participant on disk")
    err = _interrupt(proc, signal.SIGTERM)
    assert proc.returncode == 143, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("interrupted: the workers are stopped; "), err
    assert f"{len(_lines(kept))} simulated participants are kept in" in lines[0], lines[0]
