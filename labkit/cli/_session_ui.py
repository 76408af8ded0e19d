"""The experimenter's terminal during ``labkit session run``: rich panels, prompts, progress.

Presentation only: :class:`ConsoleUI` implements :class:`labkit.study.session.SessionUI`; the
session's logic lives in :mod:`labkit.study.session`.
"""

from __future__ import annotations

import contextlib
import os
import select
import sys
import threading
from collections.abc import Iterator
from typing import Any

from rich.console import Console
from rich.panel import Panel
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

__all__ = ["ConsoleUI"]


class ConsoleUI:
    """A :class:`~labkit.study.session.SessionUI` on a rich console.

    Parameters
    ----------
    console : Console
        Where to draw.
    ledger_note : callable
        ``ledger_note(text, trial_id)`` stores an experimenter note typed at a prompt.
    yes : bool
        Confirm every trial without asking (dry runs).
    listen_keys : bool
        Let the experimenter end a running trial with Enter (wall-clock sessions at a terminal).
    """

    def __init__(self, console: Console, ledger_note: Any, *, yes: bool = False,
                 listen_keys: bool = True) -> None:
        self.console = console
        self.note = ledger_note
        self.yes = yes
        self.listen_keys = listen_keys and sys.stdin.isatty()

    # -- session ------------------------------------------------------------------------
    def session_started(self, code: str, order: list[str], resumed: bool,
                        trials: list[Any]) -> None:
        done = sum(t.state.value == "complete" for t in trials)
        title = "Resuming session" if resumed else "New session"
        body = (f"Participant [bold]{code}[/]\nCondition order: [bold]{' → '.join(order)}[/]\n"
                f"Trials complete: {done} of {sum(t.state.value != 'aborted' for t in trials)}")
        self.console.print(Panel(body, title=title, expand=False))

    def trial_recovered(self, trial: Any, detail: str) -> None:
        self.console.print(f"[yellow]Trial {trial.id} ({trial.condition}/{trial.task}) was "
                           f"interrupted; marked aborted, it runs again. {detail}[/]")

    def block_started(self, position: int, condition: str, name: str) -> None:
        self.console.rule(f"Condition {position + 1}: {name} ({condition})")

    def confirm_trial(self, trial: Any, *, practice: bool) -> bool:
        what = "familiarisation" if practice else f"task {trial.task}"
        attempt = f", attempt {trial.attempt}" if trial.attempt > 1 else ""
        self.console.print(f"Next: [bold]{what}[/] in condition {trial.condition}{attempt}.")
        if self.yes:
            return True
        skip = ", [bold]s[/] to skip it" if practice else ""
        while True:
            answer = self.console.input(
                f"Reset the robot to the start pose, then press [bold]Enter[/] to start{skip}, "
                f"or type [bold]n TEXT[/] to add a note: ").strip()
            if answer == "":
                return True
            if practice and answer.lower() == "s":
                return False
            if answer.lower().startswith("n "):
                self.note(answer[2:].strip(), None)
                self.console.print("Noted.")
                continue
            self.console.print(f"[red]Expected Enter{', s' if practice else ''} or "
                               f"'n TEXT'; got {answer!r}[/]")

    @contextlib.contextmanager
    def watch_trial(self, trial: Any, loop: Any) -> Iterator[None]:
        limit = loop.task.time_limit_s if hasattr(loop, "task") else None
        done = threading.Event()
        progress = Progress(TextColumn("[bold]{task.description}"), BarColumn(),
                            TextColumn("{task.fields[status]}"), TimeElapsedColumn(),
                            console=self.console, transient=False)
        job = progress.add_task(f"trial {trial.id} {trial.task}", total=limit or None,
                                status="starting")
        hint = " — press Enter to end it" if self.listen_keys else ""
        self.console.print(f"[green]Trial {trial.id} running[/]{hint}")

        def update() -> None:
            while not done.wait(0.2):
                live = loop.live
                belief = max(live.belief) if live.belief else float("nan")
                progress.update(job, completed=live.t_s,
                                status=f"t={live.t_s:6.1f} s  max b={belief:.2f}  "
                                       f"prompts={live.prompts}")

        def keys() -> None:
            while not done.is_set():
                ready, _, _ = select.select([sys.stdin], [], [], 0.1)
                if ready:
                    line = os.read(sys.stdin.fileno(), 1024)
                    if line:
                        loop.stop.set("ended by the experimenter")
                        return

        threads = [threading.Thread(target=update, daemon=True)]
        if self.listen_keys:
            threads.append(threading.Thread(target=keys, daemon=True))
        with progress:
            for thread in threads:
                thread.start()
            try:
                yield
            finally:
                done.set()
                for thread in threads:
                    thread.join(timeout=1)

    def trial_finished(self, trial: Any, result: Any) -> None:
        m = result.metrics
        colour = "red" if result.aborted else "green"
        verb = "aborted" if result.aborted else "done"
        self.console.print(
            f"[{colour}]Trial {trial.id} {verb}[/]: {result.end_reason} after "
            f"{result.duration_s:.1f} s; b(true goal)={_fmt(m.get('final_belief_true_goal'))}, "
            f"interaction {_fmt(m.get('interaction_time_s'))} s, prompts {m.get('prompt_count', 0)}"
            + (f" — {result.detail}" if result.detail else ""))
        faults = getattr(result, "device_faults", ())
        if faults:
            codes = ", ".join(sorted({f"{device} {code}" for device, code, _, _ in faults}))
            self.console.print(f"[yellow]  degraded: {len(faults)} device fault(s) during the "
                               f"trial ({codes}); recorded in the ledger[/]")

    # -- questionnaire ------------------------------------------------------------------
    def ask_answer(self, item: Any, points: int, condition_name: str) -> int:
        self.console.print(f"\n[bold]{condition_name}[/] — {item.text}")
        while True:
            raw = self.console.input(f"  1 (strongly disagree) … {points} (strongly agree): ")
            raw = raw.strip()
            if raw.isdigit() and 1 <= int(raw) <= points:
                return int(raw)
            self.console.print(f"  [red]expected a whole number from 1 to {points}; "
                               f"got {raw!r}[/]")

    def ask_comment(self, condition_name: str) -> str | None:
        text = self.console.input(f"Any comment on {condition_name}? (Enter to skip): ").strip()
        return text or None

    def session_finished(self, outcome: Any) -> None:
        table = Table(title=f"Session of {outcome.participant} complete", show_header=False)
        table.add_row("trials run now", str(outcome.trials_run))
        table.add_row("trials aborted (rerun)", str(outcome.trials_aborted))
        table.add_row("questionnaires", str(outcome.questionnaires))
        if outcome.recovered:
            table.add_row("recovered", "\n".join(outcome.recovered))
        self.console.print(table)


def _fmt(value: Any) -> str:
    return "—" if value is None else f"{value:.2f}" if isinstance(value, float) else str(value)
