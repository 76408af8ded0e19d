"""One definition of a prompt: what reached the participant, on every side.

The original study's data define a prompt as one the wristband played (a trigger flag is set
only where haptics were on); labkit's inference *decides* prompts in every condition and
records each decision with ``delivered`` false where the condition has no haptic channel. A
simulated participant's record (``labkit simulate``, ``fit-model``), the ledger (the trial
loop's metrics) and the analysis of the recorded files (:func:`trial_metrics`, the export and
the import) all count prompts with :func:`labkit.record.measures.prompts_delivered`: none in
GUI or AR, where nothing is delivered, however many were decided.
"""

from __future__ import annotations

import re
from pathlib import Path

import orjson
import pandas as pd
from mcap.reader import make_reader

from labkit.channels import PROMPT
from labkit.design.task import ParticipantTask, run_participant_task
from labkit.protocol.model import bundled_protocol, parse_protocol
from labkit.record.measures import trial_metrics
from labkit.record.tables import read_trial_samples
from labkit.sim import SimulatedParticipant

# The quick demo with 4 s trials (a prompt is decided on a trial's first tick, which is
# critical): the whole simulated session in a few seconds.
TEXT, _N = re.subn(
    r"time_limit_s: [0-9.]+", "time_limit_s: 4", bundled_protocol("demo-quick").read_text()
)
PROTOCOL = parse_protocol(TEXT, "<demo-quick, 4 s trials>")


def _decisions(path: Path) -> list[dict]:
    with path.open("rb") as f:
        return [
            orjson.loads(m.data)
            for _, c, m in make_reader(f).iter_messages(topics=[PROMPT])
            if orjson.loads(m.data)["event"] == "decided"
        ]


def test_a_simulated_record_counts_the_prompts_delivered_as_the_analysis_does(
    tmp_path: Path,
) -> None:
    assert _N >= 2
    task = ParticipantTask(
        TEXT,
        SimulatedParticipant.from_protocol,
        seed=3,
        replicate=0,
        index=0,
        record_dir=str(tmp_path),
    )
    record = run_participant_task(task)
    decided_without_haptics = 0
    for trial in record["trials"]:
        (path,) = tmp_path.glob(f"*_p{trial['position']:02d}_{trial['condition']}_*.mcap")
        decisions = _decisions(path)
        delivered = sum(d["delivered"] for d in decisions)
        has_haptic = PROTOCOL.condition(trial["condition"]).has("haptic")
        assert all(d["delivered"] is has_haptic for d in decisions)
        if not has_haptic:
            decided_without_haptics += len(decisions)
            assert trial["prompt_count"] == 0
        assert trial["prompt_count"] == delivered
        # ... and the analysis of the recorded file says the same.
        samples = read_trial_samples(path, trial=1, robot_state=False)
        frame = pd.DataFrame(
            {
                "trial": [1],
                "participant": ["P01"],
                "condition": [trial["condition"]],
                "task": [trial["task"]],
                "practice": [False],
                "true_goal_index": [PROTOCOL.task(trial["task"]).true_goal_index],
                "end_s": [samples.end_s[1]],
            }
        )
        analysed = trial_metrics(
            frame,
            samples.ticks,
            prompts=samples.prompts,
            input_deadband=PROTOCOL.autonomy.input_deadband,
        ).set_index("measure")["value"]
        assert analysed["prompt_count"] == trial["prompt_count"]
    # The test means something: prompts were decided where none was delivered.
    assert decided_without_haptics > 0
