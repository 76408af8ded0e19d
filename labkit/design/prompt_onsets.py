"""When the original robot prompted: its logged prompt onsets, replayed through labkit's autonomy.

The original study's loop logged, every 0.1 s, whether each haptic prompt had fired by then
(the trailing trigger flags of a row, ``users/README.md``). A prompt's *onset* is the first row
whose flag is set. This module replays each logged trial's rows through
:class:`labkit.autonomy.SharedAutonomy`, built from the protocol's task as a trial builds it
(the task's and the prompts' thresholds, the criticality, the prompt's response model, each
prompt once), with the row's logged state, goals and belief, and reports where labkit would
have prompted beside where the original did::

    python -m labkit.design.prompt_onsets /work/shared/datasets/mullen2021/users

It also reports the state at each logged onset: the trial time, the distance to the true goal,
the belief in it, the logged cost and labkit's criticality at that row.

On the GUI trials it replays the GUI's alert the same way (the prompt it names at each row,
:meth:`SharedAutonomy.alert_prompt`, on a critical row) and, for each bout of input that
began under a named alert, whether its first row pushed along the named prompt's axis (the
largest component of the row's a_h is the one its responses move):
:func:`alert_follow_share`, the need-driven participant's
:data:`~labkit.sim.need_driven.GUI_ALERT_FOLLOW`.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from labkit.autonomy import SharedAutonomy, kernel
from labkit.design.calibrate_original import USED
from labkit.protocol import Protocol, load_protocol
from labkit.protocol.rotation import rotvec_from_rpy
from labkit.protocol.tasks import Task
from labkit.record.importers.mullen2021 import (
    CONDITIONS,
    PROMPT_FLAGS,
    TASKS,
    default_protocol_path,
    load_pickle,
)

__all__ = [
    "Onset",
    "ReplayedTrial",
    "alert_follow_share",
    "main",
    "replay_trial",
    "replayed_trials",
]

#: The true goal's index per source folder (the authors' analysis script).
_TRUE_GOAL = {"task1": 5, "task2": 2, "task3": 3}


@dataclass(frozen=True)
class Onset:
    """One prompt's first row: when, and the state there."""

    prompt: str
    row: int
    t_s: float  # since the trial's first row
    distance_m: float  # from the end effector to the true goal's target (position)
    belief_true: float
    logged_cost: float  # the original code's C at that row
    criticality: float  # labkit's C at that row (the protocol's criticality)


@dataclass(frozen=True)
class ReplayedTrial:
    """A logged trial's prompt onsets, as logged and as labkit's autonomy gives them."""

    user: str
    condition: str
    task: str
    logged: dict[str, Onset]
    replayed: dict[str, Onset]
    #: Each bout begun under the GUI's alert naming a prompt: (the prompt, pushed along it).
    alert_bouts: tuple[tuple[str, bool], ...] = ()


def _autonomy(protocol: Protocol, condition: str, task: Task) -> SharedAutonomy:
    """The trial's inference as :class:`labkit.study.trial_controller.TrialController` builds it."""
    params = protocol.autonomy_for(condition).for_task(task)
    return SharedAutonomy(
        task.goals_at(0.0, task.start_state),
        prompts=task.prompt_array,
        prior=task.prior,
        prompt_sigma=task.prompt_sigmas(params.sigma),
        rotation=task.rotation_mask,
        **params.shared_autonomy_kwargs(),
    )


def replay_trial(
    rows: Sequence[Sequence[object]],
    protocol: Protocol,
    task: Task,
    condition: str,
    source: str,
    *,
    user: str = "",
) -> ReplayedTrial:
    """Replay one logged trial's rows (``source``: ``task1``-``task3``) through labkit.

    Each row sets the autonomy's belief and goals to the logged ones and runs one tick with no
    input at the logged state (so the belief is the logged one and only the prompt rule is
    labkit's). The logged pose's roll, pitch and yaw become the task state's rotation vector,
    as :meth:`Task.state_from_pose` makes it.
    """
    sa = _autonomy(protocol, condition, task)
    flag_ids = PROMPT_FLAGS[source]
    true = _TRUE_GOAL[source]
    t0 = float(rows[0][0])  # type: ignore[arg-type]
    logged: dict[str, Onset] = {}
    replayed: dict[str, Onset] = {}
    zero = np.zeros(task.dim)
    named: int | None = None  # the prompt the GUI's alert named at the row before
    pushed = False  # the row before had input
    alert_bouts: list[tuple[str, bool]] = []
    for i, row in enumerate(rows):
        pose = np.asarray(row[2], dtype=float)
        goals = np.array([np.asarray(g, dtype=float) for g in row[3]])  # type: ignore[attr-defined]
        belief = np.asarray(row[7], dtype=float)
        if task.dim == 3:
            s, targets = pose[:3], goals[:, :3]
        else:
            s = task.state_from_pose(pose[:3], rotvec_from_rpy(pose[3:6]))
            targets = task.goals_at(0.0, s)
        sa.restore(kernel.log_of(belief), belief, targets)
        t = float(row[0]) - t0  # type: ignore[arg-type]
        tick = sa.step(t, s, zero)
        a_h = np.asarray(row[4], dtype=float)
        used = float(np.linalg.norm(a_h)) > USED
        if used and not pushed and named is not None:
            axis = int(np.argmax(np.abs(task.prompt_array[named][0])))
            alert_bouts.append((task.prompt_ids[named], int(np.argmax(np.abs(a_h))) == axis))
        pushed = used
        normalised = abs(float(belief.sum()) - 1.0) <= 1e-6
        named = sa.alert_prompt(s, tick.criticality) if tick.critical and normalised else None

        state = (
            i,
            t,
            float(np.linalg.norm(goals[true, :3] - pose[:3])),
            float(belief[true]),
            float(row[8]),  # type: ignore[arg-type]
            tick.criticality,
        )
        for k, flag in enumerate(row[9:]):  # type: ignore[index]
            if flag and flag_ids[k] not in logged:
                logged[flag_ids[k]] = Onset(flag_ids[k], *state)
        if tick.prompt is not None:
            prompt = task.prompt_ids[tick.prompt]
            replayed[prompt] = Onset(prompt, *state)
    return ReplayedTrial(user, condition, task.id, logged, replayed, tuple(alert_bouts))


def alert_follow_share(trials: Sequence[ReplayedTrial]) -> tuple[int, int]:
    """Of the bouts begun under the GUI's alert naming a prompt (the GUI trials of
    ``trials``), how many pushed along it: ``(along, bouts)``."""
    bouts = [b for r in trials if r.condition == "gui" for b in r.alert_bouts]
    return sum(along for _, along in bouts), len(bouts)


def replayed_trials(
    users: Path,
    protocol: Protocol,
    *,
    participants: Sequence[str] | None = None,
    tasks: Sequence[str] | None = None,
    conditions: Sequence[str] | None = None,
) -> Iterator[ReplayedTrial]:
    """Every logged trial of the numbered participants (``userN``), replayed."""
    folders = sorted(
        (p for p in users.iterdir() if p.is_dir() and p.name[4:].isdigit()),
        key=lambda p: int(p.name[4:]),
    )
    by_id = {t.id: t for t in protocol.tasks}
    for folder in folders:
        if participants is not None and folder.name not in participants:
            continue
        for method, condition in CONDITIONS.items():
            if conditions is not None and condition not in conditions:
                continue
            for (source, prior), task_id in TASKS.items():
                if tasks is not None and task_id not in tasks:
                    continue
                name = f"data_method_{method}" + (f"_prior_{prior}" if prior else "") + ".pkl"
                rows = load_pickle(folder / source / name)
                if not isinstance(rows, list) or not rows:
                    raise ValueError(f"{folder / source / name}: expected a list of rows")
                yield replay_trial(
                    rows, protocol, by_id[task_id], condition, source, user=folder.name
                )


def _summary(trials: Sequence[ReplayedTrial]) -> list[str]:
    """Per task and prompt: the logged onsets' state, and labkit's onsets against them."""
    lines = []
    keys = sorted({(r.task, p) for r in trials for p in (*r.logged, *r.replayed)})
    for task, prompt in keys:
        of_task = [r for r in trials if r.task == task]
        had = [r for r in of_task if prompt in r.logged]
        both = [r for r in had if prompt in r.replayed]
        extra = sum(prompt in r.replayed and prompt not in r.logged for r in of_task)
        lines.append(f"{task} {prompt}: logged in {len(had)} trials")
        if had:
            on = [r.logged[prompt] for r in had]

            def span(values: list[float], fmt: str) -> str:
                return (
                    f"{format(min(values), fmt)}-{format(max(values), fmt)} "
                    f"(median {format(statistics.median(values), fmt)})"
                )

            lines.append(
                f"  at {span([o.t_s for o in on], '.1f')} s, "
                f"{span([o.distance_m for o in on], '.3f')} m from the goal, "
                f"belief {span([o.belief_true for o in on], '.3f')}, "
                f"logged C {span([o.logged_cost for o in on], '.4f')}, "
                f"labkit's C {span([o.criticality for o in on], '.4f')}"
            )
        diffs = [r.replayed[prompt].t_s - r.logged[prompt].t_s for r in both]
        lines.append(
            f"  labkit: {len(both)} of {len(had)} reproduced"
            + (f", labkit - logged {min(diffs):+.1f} to {max(diffs):+.1f} s" if diffs else "")
            + f"; {len(had) - len(both)} missed; {extra} where the log has none"
        )
    return lines


def main(argv: Sequence[str] | None = None) -> int:
    """Print the logged prompt onsets and labkit's replay of them, per task and prompt."""
    parser = argparse.ArgumentParser(prog="python -m labkit.design.prompt_onsets")
    parser.add_argument("users", type=Path, help="the original study's users/ folder")
    parser.add_argument("--protocol", type=Path, default=None)
    args = parser.parse_args(argv)
    if not args.users.is_dir():
        print(f"error: {args.users} is not a folder (expected the study's users/)", file=sys.stderr)
        return 2
    protocol = load_protocol(args.protocol or default_protocol_path())
    trials = list(replayed_trials(args.users, protocol, conditions=("haptic", "ar_haptic")))
    print(f"{len(trials)} trials with the wristband (the only ones whose prompts were logged)")
    for line in _summary(trials):
        print(line)
    along, bouts = alert_follow_share(
        list(replayed_trials(args.users, protocol, conditions=("gui",)))
    )
    print(
        f"GUI trials: {bouts} bouts began under the alert naming a prompt, {along} along it "
        f"({along / max(bouts, 1):.2f})"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
