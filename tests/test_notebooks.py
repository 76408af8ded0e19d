"""The notebooks execute top to bottom (nbclient) and reproduce what the README reports."""

from __future__ import annotations

import importlib.util
import json
import os
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

REPO = Path(__file__).resolve().parents[1]
USERS = REPO.parent / "shared" / "datasets" / "mullen2021" / "users"


def require_external(available: bool, reason: str) -> None:
    """The root conftest's rule, loaded by path: ``import conftest`` may resolve to a
    subfolder's conftest.py when several test folders are collected together."""
    spec = importlib.util.spec_from_file_location("_root_conftest", REPO / "tests" / "conftest.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.require_external(available, reason)


@pytest.mark.slow
def test_reproduce_mullen2021_notebook(tmp_path: Path, monkeypatch) -> None:
    require_external(USERS.is_dir(), f"the original study's data is not at {USERS}")
    monkeypatch.setenv("LABKIT_MULLEN2021_USERS", str(USERS))
    monkeypatch.setenv("LABKIT_NOTEBOOK_STUDY", str(tmp_path / "study"))
    monkeypatch.setenv("LABKIT_NOTEBOOK_OUT", str(tmp_path / "out"))
    monkeypatch.setenv("MPLBACKEND", "Agg")
    notebook = nbformat.read(REPO / "notebooks" / "reproduce_mullen2021.ipynb", as_version=4)
    NotebookClient(
        notebook,
        timeout=300,
        kernel_name="python3",
        resources={"metadata": {"path": str(REPO / "notebooks")}},
    ).execute()
    errors = [
        o
        for cell in notebook.cells
        for o in cell.get("outputs", [])
        if o.get("output_type") == "error"
    ]
    assert not errors
    images = [
        o
        for cell in notebook.cells
        for o in cell.get("outputs", [])
        if "image/png" in o.get("data", {})
    ]
    assert len(images) == 2  # Fig. 4 and Fig. 5
    summary = json.loads((tmp_path / "out" / "reproduction.json").read_text())
    assert len(summary["participants"]) == 10 and summary["trials"] == 200
    claims = {(c["claim"], c["aggregation"], c["correction"]): c for c in summary["claims"]}
    # the directions of every claimed effect reproduce
    assert all(c["direction_ok"] for c in summary["claims"])
    # the three "no difference" claims hold with participant means or trials, any correction;
    # with participant medians AR vs Haptic interaction time differs (p = .011 uncorrected)
    for (text, aggregation, _correction), c in claims.items():
        if c["relation"] == "no_difference" and aggregation != "participant_median":
            assert c["holds"], text
    median = claims[("no difference AR vs Haptic (p=.93)", "participant_median", "none")]
    assert 0.005 < median["p"] < 0.02
    # the plan's analysis (participant means, Holm) supports only 4 of the 13 claims; pairing
    # trials as if independent and not correcting supports 12 (README, "What reproduces")
    assert summary["holds"]["participant_mean/holm"] == 4
    assert summary["holds"]["trial/none"] == 12
    # the 10 directional claims at p < .01, by both definitions of interaction time: the one
    # table of analysis/README.md, which the analyst's guide quotes
    directional = {
        (row["aggregation"], row["correction"]): row for row in summary["directional_holds"]
    }
    authors, labkits = "authors' (0.1 s per sample)", "labkit's (measured sample durations)"
    assert directional[("trial", "holm")][authors] == 7
    assert directional[("trial", "holm")][labkits] == 6
    assert directional[("participant_mean", "holm")][authors] == 1
    readme = (REPO / "analysis" / "README.md").read_text(encoding="utf-8")
    rows = {
        "participant means, uncorrected": ("participant_mean", "none"),
        "participant means, Holm (the plan)": ("participant_mean", "holm"),
        "participant means, Bonferroni": ("participant_mean", "bonferroni"),
        "participant medians, uncorrected": ("participant_median", "none"),
        "participant medians, Holm": ("participant_median", "holm"),
        "trials as observations (n = 50 pairs), uncorrected": ("trial", "none"),
        "trials as observations, Holm": ("trial", "holm"),
        "trials as observations, Bonferroni": ("trial", "bonferroni"),
    }
    for label, key in rows.items():
        [line] = [x for x in readme.splitlines() if x.startswith(f"| {label} |")]
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert cells[1].startswith(f"{directional[key][authors]} of 10"), line
        assert cells[2].startswith(f"{directional[key][labkits]} of 10"), line
    anova = {row["measure"]: row for row in summary["anova"]}
    assert anova["interaction_time_s"]["p_unc"] < 0.01 < anova["interaction_time_s"]["p_gg"]
    assert os.path.exists(tmp_path / "out" / "analysis" / "report.html")
