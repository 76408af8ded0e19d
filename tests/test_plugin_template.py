"""The template plugin, installed as a user installs it: a simulated study whose conditions use it.

``examples/labkit-plugin-audio`` is installed by ``.ci/run`` (``pip install -e
examples/labkit-plugin-audio``) before the suite runs; outside CI a machine without it skips
this module with the command to run. The study goes through labkit's own commands, in this
process: enrolment, two simulated sessions on the virtual clock, then ``audit``, ``export`` and
``analyze``, and each audio trial's file holds the plugin's ``/audio/cue`` topic; the plugin's
measure ``cues_per_minute`` is exported and analysed beside labkit's.
"""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest
from mcap.reader import make_reader
from typer.testing import CliRunner

from labkit.cli import app

REPO = Path(__file__).resolve().parents[1]
PROTOCOL = REPO / "examples" / "labkit-plugin-audio" / "protocols" / "audio-demo.yaml"

pytestmark = pytest.mark.slow


@pytest.fixture(autouse=True)
def _plugin_installed(external_part) -> None:
    external_part(
        importlib.util.find_spec("labkit_plugin_audio") is not None,
        "the template plugin is not installed: pip install -e examples/labkit-plugin-audio",
    )


def _labkit(*args: object) -> str:
    result = CliRunner().invoke(app, [str(a) for a in args])
    assert result.exit_code == 0, (args, result.output, result.exception)
    return result.output


def test_the_plugin_is_listed_beside_the_builtins() -> None:
    listed = json.loads(_labkit("plugins", "list", "--json"))
    channels = {p["name"]: p for p in listed if p["kind"] == "channels"}
    assert {"gui", "ar", "haptic", "audio"} <= set(channels)
    assert channels["audio"]["package"] == "labkit-plugin-audio"
    assert channels["audio"]["error"] in (None, "")


def test_a_simulated_study_of_the_plugin_is_recorded_audited_and_analysed(tmp_path: Path) -> None:
    study = tmp_path / "audio-study"
    _labkit("study", "init", study, "--protocol", PROTOCOL)
    for code in ("P01", "P02"):
        _labkit("participant", "add", study, code, "--consent")
        _labkit(
            "session", "run", study, code, "--participant", "sim", "--clock", "virtual", "--yes"
        )
    assert "OK" in _labkit("audit", study)
    _labkit("export", study)
    analyzed = CliRunner().invoke(app, ["analyze", str(study), "--json"])
    assert analyzed.exit_code == 0, analyzed.output
    analysis = json.loads(analyzed.stdout)  # the progress goes to stderr
    # the plugin's measure (labkit.measures: cues_per_minute) is computed, exported, analysed
    assert "cues_per_minute" in {row["measure"] for row in analysis["anova"]}
    rates = {
        row["condition"]: row["mean"]
        for row in analysis["descriptives"]
        if row["measure"] == "cues_per_minute"
    }
    assert rates["audio"] > 0, rates  # the audio condition's earcons were played
    [trials_csv] = (study / "exports").rglob("trials.csv")
    assert "cues_per_minute" in trials_csv.read_text("utf-8").splitlines()[0].split(",")
    audio_trials = [p for p in (study / "recordings").rglob("*.mcap") if "audio" in p.name]
    assert audio_trials, sorted(p.name for p in (study / "recordings").rglob("*.mcap"))
    for path in audio_trials:
        with path.open("rb") as f:
            topics = {c.topic for c in make_reader(f).get_summary().channels.values()}
        assert "/audio/cue" in topics, path.name
