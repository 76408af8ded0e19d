"""Simulated sessions SIGKILLed at exact points, each in a process of its own, one start-up.

Run as ``python forked_sessions.py SPECS.json RESULTS.json``. The script imports labkit once,
then runs each spec of ``SPECS.json`` (a list, in order) in a child forked from it: the child
resumes (or starts) the spec's participant's simulated session, exactly as ``labkit session
run STUDY CODE --participant sim --yes --no-familiarisation`` does, and sends itself SIGKILL
when it reaches the spec's point, so the kill is a real signal at a known step instead of a
timer's guess (which, on a loaded machine, missed a step that takes milliseconds and let the
session run on). The parent waits for each child before the next, and writes one result per
spec to ``RESULTS.json``: the child's exit status (``-9`` when the kill point was reached),
the seconds it ran, what the ledger and the recordings folder held after it.

A spec is ``{"study": FOLDER, "code": CODE, "kill": POINT}``, with ``"familiarisation": true``
for a session that runs each condition's familiarisation first (``labkit session run`` without
``--no-familiarisation``); the points:

* ``null``: no kill; the session runs to its end (exit status 0).
* ``{"at": "after", "s": S}``: the parent SIGKILLs the child S seconds after forking it (a
  random point of the session, as a timer from outside gives one, without the start-up).
* ``{"at": "recovery message", "n": N}``: the resume's recovery of a trial's file has written
  N messages of the recovered copy (still under its temporary name).
* ``{"at": "recovery written"}``: the recovered copy is whole, not yet renamed to its name.
* ``{"at": "recovery named"}``: the recovered copy has its name; the ledger is not told yet.
* ``{"at": "before questionnaire", "block": B, "task": T}``: the trial of task ``T`` in block
  ``B`` is complete in the ledger, the block's questionnaire not yet asked.
"""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import sys
import time
from pathlib import Path
from typing import Any

import labkit.record.recover as recover
import labkit.study.resume as resume
from labkit.record.mcap_scan import scan_mcap
from labkit.sim import SimulatedParticipant
from labkit.study.session import QuietUI, SessionOptions, run_session

KILL_AT = frozenset(
    {"after", "recovery message", "recovery written", "recovery named", "before questionnaire"}
)


def _die() -> None:
    os.kill(os.getpid(), signal.SIGKILL)


class _KillAtMessage(recover.McapWriter):
    """The recovery's writer, which dies when it has written ``limit`` messages."""

    limit = 0

    def add_message(self, channel_id: int, log_time_ns: int, data: bytes) -> None:
        if _KillAtMessage.limit <= 0:
            _die()
        _KillAtMessage.limit -= 1
        super().add_message(channel_id, log_time_ns, data)


class _KillBeforeQuestionnaire(QuietUI):
    def __init__(self, block: int, task: str) -> None:
        self.block, self.task = block, task

    def trial_finished(self, trial: Any, result: Any) -> None:
        if trial.block_id == self.block and trial.task == self.task:
            _die()


def _arm(kill: dict[str, Any] | None) -> QuietUI:
    """Put the kill point in place (in the child only); the session's UI."""
    if kill is None or kill["at"] == "after":  # no kill, or the parent's
        return QuietUI()
    if kill["at"] == "recovery message":
        _KillAtMessage.limit = int(kill["n"])
        recover.McapWriter = _KillAtMessage  # type: ignore[misc]
    elif kill["at"] == "recovery written":
        rename = os.replace

        def die_before_the_rename(src: Any, dst: Any) -> None:
            # temporary_beside's last step: the copy is written, fsynced and closed.
            if recover.recovered_from(Path(dst).name) is not None:
                _die()
            rename(src, dst)

        os.replace = die_before_the_rename
    elif kill["at"] == "recovery named":
        named = resume.recover_trial_file

        def recover_then_die(path: Any) -> Any:
            report = named(path)
            _die()
            return report

        resume.recover_trial_file = recover_then_die
    else:
        return _KillBeforeQuestionnaire(int(kill["block"]), str(kill["task"]))
    return QuietUI()


def _after(study: Path) -> dict[str, Any]:
    """The trials' states (read-only SQLite) and every file of the recordings folder."""
    db = sqlite3.connect(f"file:{study / 'study.db'}?mode=ro", uri=True, timeout=10)
    try:
        states = [s for (s,) in db.execute("SELECT state FROM trial ORDER BY id")]
    finally:
        db.close()
    files = []
    for path in sorted((study / "recordings").iterdir()):
        size = path.stat().st_size
        whole = path.suffix == ".mcap" and size > 0 and scan_mcap(path).complete
        files.append({"name": path.name, "bytes": size, "complete": whole})
    return {"states": states, "files": files}


def main(specs_path: str, results_path: str) -> None:
    specs = json.loads(Path(specs_path).read_text("utf-8"))
    for spec in specs:
        if spec["kill"] is not None and spec["kill"]["at"] not in KILL_AT:
            raise SystemExit(
                f"unknown kill point {spec['kill']!r}; expected one of {sorted(KILL_AT)}"
            )
    results = []
    for spec in specs:
        study = Path(spec["study"])
        sys.stdout.flush()
        sys.stderr.flush()
        started = time.monotonic()
        pid = os.fork()
        if pid == 0:
            try:
                ui = _arm(spec["kill"])
                options = SessionOptions(
                    participant="sim",
                    simulated=SimulatedParticipant.from_protocol,
                    yes=True,
                    familiarisation=bool(spec.get("familiarisation", False)),
                )
                run_session(study, spec["code"], options, ui)
                code = 0
            except SystemExit as stop:
                print(stop.code, file=sys.stderr)
                code = 2
            except BaseException as error:
                print(f"{type(error).__name__}: {error}", file=sys.stderr)
                code = 1
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(code)
        if spec["kill"] is not None and spec["kill"]["at"] == "after":
            time.sleep(float(spec["kill"]["s"]))
            os.kill(pid, signal.SIGKILL)  # an exited child is not reaped yet: no other pid
        status = os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])
        seconds = round(time.monotonic() - started, 3)
        results.append({"spec": spec, "status": status, "seconds": seconds, **_after(study)})
    Path(results_path).write_text(json.dumps(results, indent=1), "utf-8")


if __name__ == "__main__":
    main(*sys.argv[1:3])
