"""The distractor's achieved frame rate, per trial: recorded, and a trial below the protocol's
``distractor.min_fps`` marked degraded in the ledger and warned of by ``labkit audit`` (issue 25,
item 3). On the virtual clock the game's time is the simulated time, deterministically."""

from __future__ import annotations

from pathlib import Path

import orjson
import pytest
import yaml
from mcap.reader import make_reader

from labkit.channels import DISTRACTOR_SCORE, TRIAL_EVENTS
from labkit.protocol.model import bundled_protocol
from labkit.record.audit import audit_study
from labkit.record.models import TrialState
from labkit.record.study_folder import open_study
from labkit.record.tables import read_study
from labkit.sim import SimulatedParticipant
from labkit.study.session import SessionOptions, run_session

SIM = SessionOptions(
    participant="sim", simulated=SimulatedParticipant.from_protocol, yes=True, familiarisation=False
)


def _protocol(tmp_path: Path, min_fps: float | None) -> Path:
    data = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    if min_fps is not None:
        data["distractor"]["min_fps"] = min_fps
        data["analysis"]["degraded_trials"] = "exclude"  # the plan leaves them out
    path = tmp_path / f"demo-quick-min-{min_fps}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), "utf-8")
    return path


def _final_score_and_span(path: Path) -> tuple[dict[str, float], int]:
    with open(path, "rb") as f:
        messages = [
            (c.topic, m.log_time, orjson.loads(m.data))
            for _, c, m in make_reader(f).iter_messages()
        ]
    final = [p for t, _, p in messages if t == DISTRACTOR_SCORE and p.get("final")]
    events = {p["event"]: ns for t, ns, p in messages if t == TRIAL_EVENTS}
    return final[-1], events["end"] - events["start"]


@pytest.mark.slow
@pytest.mark.parametrize(("min_fps", "degraded"), [(None, False), (61.0, True)])
def test_the_achieved_frame_rate_is_recorded_and_a_slow_trial_is_degraded(
    enrolled_study, tmp_path: Path, min_fps: float | None, degraded: bool
) -> None:
    # The in-loop game draws exactly 60 frames a second of simulated time: below a minimum of
    # 61 every trial is flagged, above the default 30 none is.
    study = enrolled_study("P01", protocol=_protocol(tmp_path, min_fps))
    outcome = run_session(study, "P01", SIM)
    assert outcome.finished
    with open_study(study) as ledger:
        trials = [t for t in ledger.trials("P01") if t.state is TrialState.COMPLETE]
        assert trials
        faults = [f for f in ledger.faults() if f.device == "distractor"]
        for trial in trials:
            fps = ledger.metrics(trial.id)["distractor_frame_rate_hz"]
            assert fps == pytest.approx(60.0, rel=0.02)
            assert trial.degraded is degraded
            final, span_ns = _final_score_and_span(study / trial.mcap_path)
            assert final["frame_rate_hz"] == pytest.approx(fps)
            # Game time is the simulated time the trial ran (to within a frame).
            assert abs(final["elapsed_ns"] - span_ns) <= 1e9 / 60 + 1e6
        if degraded:
            assert {f.trial_id for f in faults} == {t.id for t in trials}
            assert all(f.code == "low_frame_rate" and f.severity == "warning" for f in faults)
            assert "below the protocol's minimum of 61" in (faults[0].detail or "")
        else:
            assert faults == []
    # The analysis plan's rule: kept by default, left out (and counted as such) on "exclude".
    selection = read_study(study).trial_selection()
    run = selection[(selection["state"] == "complete") & ~selection["practice"]]
    assert set(run["left_out"]) == ({"degraded"} if degraded else {""})
    report = audit_study(study)
    slow = [p for t in report.trials for p in t.problems if p.code == "distractor_slow"]
    assert len(slow) == (len(trials) if degraded else 0)
    assert all(p.severity == "warning" for p in slow)
    assert report.ok  # a warning, not an error: the trial is kept, and marked
