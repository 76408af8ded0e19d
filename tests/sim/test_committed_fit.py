"""A bundled protocol's committed fit is where its simulated participants come from by default
(labkit.sim.params_file.committed_fit), and only for exactly the protocol it was fitted on."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from labkit import bundled
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.sim.params_file import committed_fit, default_sim_params

ORIGINAL = load_protocol(bundled_protocol("mullen2021-original"))


def test_the_original_protocol_draws_from_its_committed_fit() -> None:
    fit = bundled.fitted_params_file("mullen2021-original")
    assert fit is not None and committed_fit(ORIGINAL) == fit
    path, line = default_sim_params(None, ORIGINAL)
    assert path == fit
    assert "committed fit" in line and "docs/design/mullen2021-fit/params.yaml" in line


def test_an_edited_copy_and_a_protocol_without_a_fit_keep_their_own_spreads(
    tmp_path: Path,
) -> None:
    # The copy has the same id, but not the text the fit was judged on.
    copy = tmp_path / "mullen2021-original.yaml"
    copy.write_bytes(bundled_protocol("mullen2021-original").read_bytes() + b"# edited\n")
    edited = load_protocol(copy)
    assert edited.id == ORIGINAL.id and edited.sha256 != ORIGINAL.sha256
    assert committed_fit(edited) is None
    for protocol in (edited, load_protocol(bundled_protocol("mullen2021"))):
        path, line = default_sim_params(None, protocol)
        assert path is None and "own simulated_participant spreads" in line


def test_a_file_given_on_the_command_line_wins(tmp_path: Path) -> None:
    given = tmp_path / "mine.yaml"
    path, line = default_sim_params(given, ORIGINAL)
    assert path == given and str(given) in line


def _first_lines(folder: Path, *args: str) -> list[str]:
    """The first two lines ``labkit ARGS --workers 1``, run in ``folder``, prints (it must
    succeed)."""
    proc = subprocess.run(
        [sys.executable, "-m", "labkit", *args, "--workers", "1"],
        capture_output=True,
        text=True,
        cwd=folder,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    return proc.stdout.splitlines()[:2]


def test_simulate_of_the_original_protocol_leads_with_the_committed_fit_s_validation(
    tmp_path: Path,
) -> None:
    first, second = _first_lines(
        tmp_path, "simulate", "mullen2021-original", "-n", "2", "-r", "1", "--out", "run"
    )
    assert first.startswith("Model validation: ") and "no --params file" not in first, first
    assert "committed fit" in second, second


def test_the_demo_runs_the_original_protocol_from_its_fit_and_says_how_the_fit_did(
    tmp_path: Path,
) -> None:
    first, second = _first_lines(tmp_path, "demo", "-n", "1", "--out", "demo")
    assert "mullen2021-original's committed fit" in first, first
    assert second.startswith("Model validation: "), second
    from labkit.record.study_folder import open_study
    from labkit.study.enrolment import study_protocol

    with open_study(tmp_path / "demo") as ledger:
        assert study_protocol(ledger).sha256 == ORIGINAL.sha256
