"""A small synthetic study written through labkit's real ledger and recorder (test helper).

Six participants of the ``demo-quick`` protocol (conditions gui, ar_haptic; tasks sorting,
placing), one practice trial each, ~1 kHz ticks with jitter, 60 Hz distractor frames,
questionnaire answers item by item (P01 adds a free-text comment) and demographics (with a
free-text occupation); P06 is excluded with a reason; P02's first counted trial is aborted by
the stop button and rerun. The values are drawn from a seeded generator, with a known effect:
less interaction in ar_haptic. ``simulated=True`` records the sessions as run by simulated
participants.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from labkit.channels import (
    BELIEF,
    CONTROL_TICK,
    CRITICALITY,
    DISTRACTOR_FRAME,
    JOYSTICK,
    PROMPT,
)
from labkit.clock import VIRTUAL_EPOCH_NS
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.planned_trial import PlannedTrial
from labkit.record.recorder import TrialRecorder
from labkit.record.study_folder import create_study

__all__ = ["build_study"]


def _record(
    path: Path,
    meta: dict,
    rng: np.random.Generator,
    active_fraction: float,
    n_goals: int,
    true_goal: int,
    dim: int,
    prompt: bool,
):
    n = 400
    log_ns = VIRTUAL_EPOCH_NS + np.cumsum(rng.integers(900_000, 1_300_000, n))
    active = rng.random(n) < active_fraction
    belief = np.full(n_goals, 1 / n_goals)
    with TrialRecorder(path, metadata=meta) as rec:
        for k in range(n):
            a_h = np.zeros(dim)
            if active[k]:
                a_h[0] = 0.1
                belief[true_goal] += 0.01
                belief /= belief.sum()
            t = int(log_ns[k])
            rec.write_many(
                t,
                [
                    (
                        CONTROL_TICK,
                        {
                            "tick": k,
                            "scheduled_ns": int(log_ns[0]) + k * 1_000_000,
                            "actual_ns": t,
                            "lateness_ns": 0,
                        },
                    ),
                    (JOYSTICK, {"tick": k, "axes": [0.0, 0.0], "buttons": [0], "a_h": a_h}),
                    (BELIEF, {"tick": k, "belief": belief.copy(), "updated": bool(active[k])}),
                    (
                        CRITICALITY,
                        {
                            "tick": k,
                            "C": 0.002 if k % 50 < 10 else 0.0,
                            "sigma": 0.001,
                            "critical": k % 50 < 10,
                        },
                    ),
                ],
            )
            if prompt and k == 120:
                rec.write(
                    PROMPT,
                    t,
                    {
                        "tick": k,
                        "prompt_id": "up_down",
                        "info_gain_bits": [0.5, 0.2],
                        "delivered": True,
                    },
                )
        on = 0
        frames = int((log_ns[-1] - log_ns[0]) / 16_666_667)
        for f in range(frames):
            on_target = bool(rng.random() < (0.8 if prompt else 0.5))
            on += on_target
            rec.write(
                DISTRACTOR_FRAME,
                int(log_ns[0]) + f * 16_666_667,
                {
                    "frame": f,
                    "target_px": [100, 100],
                    "cursor_px": [100, 100],
                    "on_target": on_target,
                    "running": True,
                },
            )
    # the game's score, as the trial loop records it in the ledger (equal frames)
    return rec.summary, on / max(frames, 1)


def build_study(
    folder: Path, seed: int = 11, *, simulated: bool = False, protocol_path: Path | None = None
) -> Path:
    """Create the synthetic study in ``folder`` (new or empty) and return it; ``protocol_path``
    is a variant of ``demo-quick`` (the same conditions, tasks and questionnaire)."""
    rng = np.random.default_rng(seed)
    protocol_path = protocol_path or bundled_protocol("demo-quick")
    protocol = load_protocol(protocol_path)
    ledger = create_study(folder, protocol_path)
    items = protocol.questionnaire.items
    extra_items = protocol.questionnaire.asked_items()[len(items) :]
    with ledger:
        ledger.record_provenance(seeds={"synthetic": seed})
        for p in range(1, 7):
            code = f"P{p:02d}"
            order = list(protocol.condition_ids)[:: 1 if p % 2 else -1]
            ledger.add_participant(
                code,
                consent=True,
                condition_order=order,
                demographics={
                    "age": 20 + p,
                    "gender": "f" if p % 2 else "m",
                    "occupation": f"job {p}",
                },
            )
            session = ledger.start_session(
                code,
                seed=p,
                clock_kind="virtual",
                robot_backend="kinematic",
                participant_kind="sim" if simulated else "human",
            )
            plan = [PlannedTrial(0, order[0], "sorting", practice=True)]
            plan += [PlannedTrial(b, c, t) for b, c in enumerate(order) for t in protocol.task_ids]
            trait = rng.normal(0, 1)
            for trial in ledger.plan_trials(session.id, plan):
                if code == "P02" and trial.position == 1:
                    # the participant presses the stop button in the first counted trial; rerun
                    ledger.trial_running(
                        trial.id,
                        folder / "recordings" / f"{code}_{trial.id}.mcap",
                        nominal_rate_hz=1000,
                    )
                    trial = ledger.trial_aborted(
                        trial.id, "stop button pressed", end_reason="stop_button"
                    )
                task = protocol.task(trial.task)
                path = folder / "recordings" / f"{code}_{trial.id}.mcap"
                ledger.trial_running(trial.id, path, nominal_rate_hz=1000)
                meta = dict(
                    study=folder.name,
                    participant=code,
                    session=session.id,
                    condition=trial.condition,
                    task=trial.task,
                    trial=trial.id,
                    protocol_sha256=protocol.sha256,
                    seed=p,
                )
                fraction = 0.25 if trial.condition == "ar_haptic" else 0.5
                summary, score = _record(
                    path,
                    meta,
                    rng,
                    fraction + 0.02 * trait,
                    len(task.goals),
                    task.true_goal_index,
                    task.dim,
                    trial.condition == "ar_haptic",
                )
                ledger.trial_complete(
                    trial.id, summary, {"distractor_score": score}, end_reason="goal_reached"
                )
            for block, condition in enumerate(order):
                base = 5.5 if condition == "ar_haptic" else 4.0
                answers = {}
                for item in items:
                    score = int(np.clip(round(base + trait + rng.normal(0, 0.6)), 1, 7))
                    answers[item.id] = 8 - score if item.reverse else score
                # a protocol's standard instruments: each item on its own format, the same
                # effect (agreement in [0, 1]; a reverse item is answered the other way)
                for item in extra_items:
                    assert item.response is not None
                    values = item.response.values
                    agree = np.clip((base + trait - 1) / 6 + rng.normal(0, 0.1), 0, 1)
                    index = round(float(1 - agree if item.reverse else agree) * (len(values) - 1))
                    answers[item.id] = values[index]
                ledger.add_answers(
                    session.id,
                    "post_condition",
                    answers,
                    block_position=block,
                    comment="felt dizzy, Jane" if code == "P01" else None,
                    ranges={
                        i.id: (i.response.low, i.response.high) for i in extra_items if i.response
                    },
                )
            ledger.end_session(session.id)
        ledger.set_participant_status("P06", "excluded", "did not follow instructions")
        ledger.add_note("synthetic study for tests", kind="note")
        ledger.add_note("P03 (Jane Roe) mentioned a migraine", kind="note")
    return folder
