"""The experimenter's terminal during ``labkit session run``: rich panels, prompts, progress.

Presentation only: :class:`ConsoleUI` implements :class:`labkit.study.session.SessionUI`; the
session's logic lives in :mod:`labkit.study.session`.
"""

from __future__ import annotations

import contextlib
import os
import select
import sys
import termios
import threading
from collections.abc import Iterator
from typing import Any

from rich.console import Console
from rich.panel import Panel
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.rule import Rule
from rich.table import Table

from labkit.record.numbering import plan_progress

__all__ = ["ConsoleUI"]

#: The widest a condition's rule is drawn, in columns (a terminal's usual width and more).
RULE_WIDTH = 100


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

    Starting a trial takes the word ``start`` (Enter alone ends a running trial, so it never
    starts one), and whatever was typed before a prompt appeared is discarded
    (``termios.tcflush``): a key pressed during a trial cannot answer the next question.
    """

    def __init__(
        self, console: Console, ledger_note: Any, *, yes: bool = False, listen_keys: bool = True
    ) -> None:
        self.console = console
        self.note = ledger_note
        self.yes = yes
        self.listen_keys = listen_keys and sys.stdin.isatty()
        self._number: Any = None

    def _ask(self, prompt: str) -> str:
        """One line from the experimenter, typed after the prompt appeared."""
        _flush_typeahead()
        return self.console.input(prompt).strip()

    # -- session ------------------------------------------------------------------------
    def session_started(
        self, code: str, order: list[str], resumed: bool, trials: list[Any]
    ) -> None:
        title = "Resuming session" if resumed else "New session"
        body = (
            f"Participant [bold]{code}[/]\nCondition order: [bold]{' → '.join(order)}[/]\n"
            f"{plan_progress(trials)}"
        )
        self.console.print(Panel(body, title=title, expand=False))

    def trial_recovered(self, trial: Any, detail: str) -> None:
        self.console.print(
            f"[yellow]Trial {trial.id} ({trial.condition}/{trial.task}) was "
            f"interrupted; marked aborted, it runs again. {detail}[/]"
        )

    def block_started(self, position: int, condition: str, name: str) -> None:
        # A rule as wide as a terminal, not as a pipe's console (which is 1,000 columns).
        rule = Rule(f"Condition {position + 1}: {name} ({condition})")
        self.console.print(rule, width=min(self.console.width, RULE_WIDTH))

    def announce_trial(self, trial: Any, number: Any, robot_note: str, *, goal: str) -> None:
        self._number = number
        attempt = f", attempt {trial.attempt}" if trial.attempt > 1 else ""
        what = (
            f"practice ({trial.task}; not counted)"
            if number.practice
            else f"{number} ({trial.task})"
        )
        self.console.print(
            f"Next: [bold]{what}[/] in condition {trial.condition}{attempt}. {robot_note}"
        )
        # The paper's experimenter tells the participant which goal to teach: say it now.
        self.console.print(
            f"  [bold cyan]Goal to teach[/]: {goal}. Tell the participant before you start.",
            soft_wrap=True,
        )

    def confirm_trial(self, trial: Any, *, practice: bool) -> bool:
        if self.yes:
            return True
        skip = ", [bold]skip[/] to skip the practice" if practice else ""
        while True:
            answer = self._ask(
                f"Type [bold]start[/] and press Enter to begin{skip}, or "
                f"[bold]n TEXT[/] to add a note: "
            )
            if answer.lower() == "start":
                return True
            if practice and answer.lower() == "skip":
                return False
            if answer.lower().startswith("n "):
                self.note(answer[2:].strip(), None)
                self.console.print("Noted.")
                continue
            if answer == "":
                self.console.print(
                    "[yellow]Enter alone does not start a trial (it ends a "
                    "running one); type start.[/]"
                )
                continue
            self.console.print(
                f"[red]Expected start{', skip' if practice else ''} or 'n TEXT'; got {answer!r}[/]"
            )

    def after_abort(self, trial: Any, number: Any) -> Any:
        from labkit.study.session import AbortChoice

        if self.yes:
            return AbortChoice("retry")
        self.console.print(
            f"[red]{str(number).capitalize()} was aborted "
            f"({trial.end_reason}).[/] The robot is stopped."
        )
        while True:
            answer = self._ask(
                "Type [bold]retry[/] to run it again now, [bold]skip REASON[/] "
                "to go on without it (recorded as a deviation), or [bold]end[/] "
                "to end the session here (the same command resumes it): "
            )
            word, _, rest = answer.partition(" ")
            if word.lower() == "retry" and not rest:
                return AbortChoice("retry")
            if word.lower() == "end" and not rest:
                return AbortChoice("end")
            if word.lower() == "skip":
                if rest.strip():
                    return AbortChoice("skip", rest.strip())
                self.console.print("[red]Say why it is skipped: skip REASON[/]")
                continue
            self.console.print(f"[red]Expected retry, 'skip REASON' or end; got {answer!r}[/]")

    @contextlib.contextmanager
    def watch_trial(self, trial: Any, loop: Any) -> Iterator[None]:
        limit = loop.task.time_limit_s if hasattr(loop, "task") else None
        done = threading.Event()
        progress = Progress(
            TextColumn("[bold]{task.description}"),
            BarColumn(),
            TextColumn("{task.fields[status]}"),
            TimeElapsedColumn(),
            console=self.console,
            transient=False,
        )
        label = str(self._number) if self._number is not None else f"trial {trial.id}"
        job = progress.add_task(f"{label} {trial.task}", total=limit or None, status="starting")
        hint = " — press Enter to end it" if self.listen_keys else ""
        self.console.print(f"[green]{label.capitalize()} running[/]{hint}")
        _flush_typeahead()  # a key pressed before the trial started must not end it

        def show() -> None:
            live = loop.live
            belief = max(live.belief) if live.belief else float("nan")
            progress.update(
                job,
                completed=live.t_s,
                status=f"t={live.t_s:6.1f} s  max b={belief:.2f}  prompts={live.prompts}",
            )

        def update() -> None:
            while not done.wait(0.2):
                show()

        def keys() -> None:
            while not done.is_set():
                ready, _, _ = select.select([sys.stdin], [], [], 0.1)
                if ready:
                    line = os.read(sys.stdin.fileno(), 1024)
                    if line:
                        loop.stop.set("ended by the experimenter (Enter)")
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
                show()  # the bar's last line shows how the trial ended, not its last 0.2 s

    def trial_finished(self, trial: Any, result: Any) -> None:
        m = result.metrics
        colour = "red" if result.aborted else "green"
        verb = "aborted" if result.aborted else "done"
        label = str(self._number) if self._number is not None else f"trial {trial.id}"
        self.console.print(
            f"[{colour}]{label.capitalize()} {verb}[/]: {result.end_reason} after "
            f"{result.duration_s:.1f} s; b(true goal)={_fmt(m.get('final_belief_true_goal'))}, "
            f"interaction {_fmt(m.get('interaction_time_s'))} s, prompts {m.get('prompt_count', 0)}"
            + (f" — {result.detail}" if result.detail else "")
        )
        faults = getattr(result, "device_faults", ())
        if faults:
            codes = ", ".join(sorted({f"{device} {code}" for device, code, _, _ in faults}))
            self.console.print(
                f"[yellow]  degraded: {len(faults)} device fault(s) during the "
                f"trial ({codes}); recorded in the ledger[/]"
            )

    # -- questionnaire ------------------------------------------------------------------
    def ask_answer(
        self,
        item: Any,
        points: int,
        condition_name: str,
        *,
        position: tuple[int, int],
        can_decline: bool = False,
        previous: str | None = None,
    ) -> int | str | None:
        from labkit.study.session import BACK

        k, n = position
        self.console.print(f"\n[bold]{condition_name}[/], item {k} of {n} — {item.text}")
        if previous is not None:
            self.console.print(f"  (correcting: the answer given was {previous}; type the new one)")
        back = ", [bold]b[/] to correct the previous answer" if k > 1 else ""
        decline = ", [bold]x[/] prefer not to answer" if can_decline else ""
        # An instrument's item has its own format (a TLX rating 0-100 in steps of 5); the
        # protocol's own items are 1..points, strongly disagree to strongly agree.
        response = item.response
        if response is None:
            scale, low, high, step = (
                f"1 (strongly disagree) … {points} (strongly agree)",
                1,
                points,
                1,
            )
        else:
            scale = response.describe(between=" … ")
            low, high, step = response.low, response.high, response.step
        while True:
            raw = self._ask(f"  {scale}{decline}{back}: ")
            if raw.isdigit() and low <= int(raw) <= high and (int(raw) - low) % step == 0:
                return int(raw)
            if raw.lower() == "b" and k > 1:
                return BACK
            if raw.lower() == "x" and can_decline:
                return None
            extra = (" or x" if can_decline else "") + (" or b" if k > 1 else "")
            steps = f" in steps of {step}" if step != 1 else ""
            self.console.print(
                f"  [red]expected a whole number from {low} to {high}{steps}{extra}; got {raw!r}[/]"
            )

    def ask_comment(self, condition_name: str) -> str | None:
        text = self._ask(
            f"Any comment on {condition_name}? (Enter to skip; the answers are saved then): "
        )
        return text or None

    def questionnaire_progress(
        self, condition_name: str, position: tuple[int, int] | None, said: str
    ) -> None:
        where = "comment" if position is None else f"item {position[0]} of {position[1]}"
        self.console.print(f"  [dim]participant's screen:[/] {condition_name}, {where}: {said}")

    def session_finished(self, outcome: Any) -> None:
        title = (
            f"Session of {outcome.participant} ended by the experimenter; run the same "
            "command to resume"
            if outcome.ended_early
            else f"Session of {outcome.participant} complete"
        )
        table = Table(title=title, show_header=False)
        table.add_row("trials run now", str(outcome.trials_run))
        table.add_row("trials aborted (rerun)", str(outcome.trials_aborted))
        table.add_row("questionnaires", str(outcome.questionnaires))
        if outcome.recovered:
            table.add_row("recovered", "\n".join(outcome.recovered))
        if outcome.skipped:
            table.add_row("skipped (deviations)", "\n".join(outcome.skipped))
        self.console.print(table)


def _flush_typeahead() -> None:
    """Discard what was typed at the terminal and not yet read (keys pressed too early)."""
    if sys.stdin.isatty():
        with contextlib.suppress(termios.error, OSError):
            termios.tcflush(sys.stdin.fileno(), termios.TCIFLUSH)


def _fmt(value: Any) -> str:
    return "—" if value is None else f"{value:.2f}" if isinstance(value, float) else str(value)
