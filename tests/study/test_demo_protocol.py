"""``labkit demo --protocol FILE|NAME``: one's own protocol dry-run end to end, in a subprocess.

The refusals run one in a subprocess (no traceback reaches a person) and the rest through the
same command tree in this process (:func:`_labkit_here`), which spares each a labkit start-up.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
import traceback
from pathlib import Path

import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.record.models import TrialState
from labkit.record.study_folder import open_study

REPO = Path(__file__).resolve().parents[2]


def _labkit(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "labkit", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=3600,
    )


def _labkit_here(*args: str) -> subprocess.CompletedProcess[str]:
    """``labkit args...`` in this process, as a finished process: an exception that escaped
    the command is put in ``stderr`` as the traceback a subprocess would have printed."""
    result = CliRunner().invoke(app, list(args))
    stderr = result.stderr
    if result.exc_info is not None and not isinstance(result.exception, SystemExit):
        stderr += "".join(traceback.format_exception(*result.exc_info))
    return subprocess.CompletedProcess(list(args), result.exit_code, result.stdout, stderr)


#: The worked example, ``protocols/gui-haptic.yaml``.
WORKED_EXAMPLE = REPO / "protocols" / "gui-haptic.yaml"


def _one_task_example(folder: Path) -> Path:
    """The worked example with its Sorting task only, every other byte as shipped: the
    end-to-end run checks the 2x2 design's counterbalancing, conditions, audit, report,
    status and export columns, none of which depends on how many tasks each condition has,
    and the second task (Placing) doubled every cost of it (the sessions, the analysis's
    and the export's reading of every sample). The whole file validates in
    tests/protocol/test_protocol_validation.py and its design is checked in
    tests/protocol/test_design.py."""
    text = WORKED_EXAMPLE.read_text(encoding="utf-8")
    start = text.index("  - id: placing\n")
    end = text.index("\n# A gamepad", start)
    assert text[:start].count("  - id: sorting\n") == 1  # the task that stays
    path = folder / "gui-haptic-sorting.yaml"
    path.write_text(text[:start] + text[end + 1 :], encoding="utf-8")
    return path


@pytest.mark.slow
# A hang guard above the suite's 600 s: a whole 2x2 study, analysed, reported and exported, took
# 562-575 s of wall in two loaded clean clones (load up to 19 on 2 cores) before it was halved.
@pytest.mark.timeout(1200)
def test_demo_runs_the_worked_example_end_to_end(tmp_path: Path) -> None:
    protocol = _one_task_example(tmp_path)
    out = tmp_path / "study"
    proc = _labkit(
        "demo", "--protocol", str(protocol), "--participants", "4", "--out", str(out), cwd=tmp_path
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    # 4 participants x 4 crossed conditions x 1 task; the demo audits the folder it made
    # (labkit.record.audit.audit_study) and prints "no errors" only when it has none.
    assert "Ran 4 simulated participants: 16 trials" in proc.stdout
    assert "Audit: 16 trials, 16 files, no errors." in proc.stdout
    assert (out / "reports" / "analysis" / "report.html").is_file()
    with open_study(out) as ledger:
        stored = ledger.protocol().sha256
        orders = [tuple(p.condition_order) for p in ledger.participants()]
        trials = ledger.trials()
    assert stored == hashlib.sha256(protocol.read_bytes()).hexdigest()
    # one whole 4-row Williams square over the crossed conditions
    assert len(set(orders)) == 4
    assert all(len({o[k] for o in orders}) == 4 for k in range(4))
    assert len(trials) == 16 and all(t.state is TrialState.COMPLETE for t in trials)
    assert {t.condition for t in trials} == {
        "gui_haptic-low",
        "gui_haptic-high",
        "ar_haptic-low",
        "ar_haptic-high",
    }
    status = _labkit_here("session", "status", str(out), "--json")
    assert json.loads(status.stdout)["balanced"] is True
    exported = _labkit_here("export", str(out), "--format", "csv", "--out", str(tmp_path / "x"))
    assert exported.returncode == 0, exported.stderr
    header = (tmp_path / "x" / "trials.csv").read_text().splitlines()[0].split(",")
    assert header[header.index("condition") + 1 : header.index("condition") + 3] == [
        "feedback",
        "assistance",
    ]


def test_demo_names_a_missing_protocol_file(tmp_path: Path) -> None:
    proc = _labkit("demo", "--protocol", "nowhere.yaml", "--out", str(tmp_path / "s"), cwd=tmp_path)
    assert proc.returncode != 0
    assert "nowhere.yaml" in proc.stderr and "cannot read the protocol file" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "s").exists()


def test_demo_names_an_unknown_bundled_protocol(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)  # where a demo that was not refused would make its folder
    proc = _labkit_here("demo", "--protocol", "no-such-study")
    assert proc.returncode != 0
    assert "no bundled protocol 'no-such-study'" in proc.stderr and "gui-haptic" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_demo_refuses_a_protocol_that_does_not_validate(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    text = WORKED_EXAMPLE.read_text()
    bad.write_text(text.replace("{alpha: 0.6}", "{alpha: 0.6, gamma: 1}"))
    proc = _labkit_here("demo", "--protocol", str(bad), "--out", str(tmp_path / "s"))
    assert proc.returncode != 0
    assert "design.within[1].levels[1].autonomy.gamma" in proc.stderr
    assert "unknown key 'gamma'" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "s").exists()  # nothing made of a protocol with problems


def test_demo_takes_quick_or_protocol_not_both(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    proc = _labkit_here("demo", "--quick", "--protocol", "demo-quick")
    assert proc.returncode != 0 and "give --quick or --protocol" in proc.stderr
