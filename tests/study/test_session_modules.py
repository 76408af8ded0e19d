"""The session is cut into one module per job (issue 24, item 4), and a design run, which has no
ledger and nobody to ask, never loads the interactive runner."""

from __future__ import annotations

import subprocess
import sys

RUNNER_PARTS = (
    "labkit.study.session",
    "labkit.study.attempts",
    "labkit.study.trial_attempt",
    "labkit.study.stop_requests",
    "labkit.study.resume",
    "labkit.preflight",
)


def test_a_design_run_does_not_import_the_interactive_runner():
    loaded = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys, labkit.design.task, labkit.study.simulated_session;"
            f"print([m for m in {RUNNER_PARTS!r} if m in sys.modules])",
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    assert loaded.stdout.strip() == "[]", loaded.stdout


def test_the_session_module_still_offers_its_public_names():
    from labkit.study import session

    for name in session.__all__:
        assert hasattr(session, name), name
