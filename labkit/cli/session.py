"""``labkit session run|status``: run a participant's counterbalanced session; the ledger."""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from labkit.cli._choices import ClockChoice, JoystickChoice, ParticipantChoice, robot_option
from labkit.cli._common import EXIT_INTERRUPTED, EXIT_STOPPED, console, handle_errors

if TYPE_CHECKING:
    from labkit.preflight.devices import DeviceCheck
    from labkit.preflight.timing import TimingCheck
    from labkit.study.status import StudyStatus

__all__ = ["register"]

_DIR = typer.Argument(..., help="The study folder (made by `labkit study init`).")


def register(app: typer.Typer) -> None:
    session = typer.Typer(
        help="Run participants' sessions and read the session ledger.", no_args_is_help=True
    )
    app.add_typer(session, name="session")

    @session.command("run")
    @handle_errors
    def run(
        study: Path = _DIR,
        participant_id: str = typer.Argument(..., help="The participant's pseudonymous id."),
        robot: str = robot_option(),
        participant: ParticipantChoice = typer.Option(
            ParticipantChoice.HUMAN,
            "--participant",
            help="human, or sim for the simulated participant.",
        ),
        clock: ClockChoice | None = typer.Option(
            None,
            "--clock",
            help="wall (real time) or virtual (as fast as possible; the "
            "default with --participant sim).",
        ),
        yes: bool = typer.Option(False, "--yes", "-y", help="Skip the confirmations."),
        familiarisation: bool = typer.Option(
            True,
            "--familiarisation/--no-familiarisation",
            help="Run each condition's familiarisation first.",
        ),
        seed: int | None = typer.Option(None, "--seed", help="The session's seed (recorded)."),
        joystick: JoystickChoice = typer.Option(
            JoystickChoice.PYGAME,
            "--joystick",
            help="pygame (a gamepad) or keyboard (the fallback).",
        ),
        window: bool = typer.Option(
            True, "--window/--no-window", help="Open the distractor window (a person)."
        ),
        fullscreen: bool = typer.Option(False, "--fullscreen", help="Distractor full screen."),
        realtime: bool = typer.Option(
            True,
            "--realtime/--no-realtime",
            help="Run wall-clock trials under SCHED_FIFO where permitted (recorded).",
        ),
        accept_timing: bool = typer.Option(
            False,
            "--accept-timing",
            help="Start although this PC misses the protocol's deadline rule (recorded).",
        ),
        live: str | None = typer.Option(
            None,
            "--live",
            metavar="[HOST:]PORT",
            help="Serve the session live (headset page, Foxglove); 0 picks a free port; "
            "wall clock only; off loopback with TLS.",
        ),
        tls_cert: Path | None = typer.Option(
            None, "--tls-cert", help="The lab's PEM certificate for --live (default: the study's)."
        ),
        tls_key: Path | None = typer.Option(None, "--tls-key", help="Its PEM private key."),
        sim_params: Path | None = typer.Option(
            None,
            "--sim-params",
            exists=True,
            dir_okay=False,
            help="With --participant sim: the simulated participant's parameters "
            "(`labkit fit-model`'s file; its sha256 is recorded in the provenance). Default: "
            "the study protocol's committed fit (mullen2021-original's), else its own spreads.",
        ),
        wristband: str = typer.Option(
            "sim",
            "--wristband",
            help="sim (the twin), or the wristband's serial port "
            "PORT[@BAUD], e.g. /dev/rfcomm0 (needs --clock wall).",
        ),
        allow_simulated: list[str] | None = typer.Option(
            None,
            "--allow-simulated",
            metavar="ar,haptic",
            help="Let a person's session use the simulated headset (ar) and/or wristband "
            "(haptic), which the participant cannot perceive (recorded as a deviation); "
            "ar,haptic or the option once each.",
        ),
    ) -> None:
        """Run (or resume) a session: devices, timing, each condition's trials, questionnaires.

        Before the first trial of a wall-clock session the PC's control loop is measured for
        a few seconds against the protocol's deadline rule (timing.deadline); a PC that misses
        it is refused unless --accept-timing.

        Exit status: 0 the session ran (complete, or ended by the experimenter after an
        aborted trial; the same command resumes it); 2 refused or failed with a one-line error
        (an option, a device not ready, this PC's timing, the disk); 3 stopped by another
        command (`labkit participant withdraw` or `exclude`): the robot was stopped and the
        running trial kept as aborted; 130 interrupted by Ctrl-C (the same command resumes).
        """
        from labkit.cli._session_ui import ConsoleUI
        from labkit.preflight.run import run_preflight
        from labkit.record.session_lock import SessionLockedError, session_holder
        from labkit.record.study_folder import open_study
        from labkit.study.enrolment import study_protocol
        from labkit.study.session import (
            SessionInterruptedError,
            SessionOptions,
            SessionStoppedError,
            run_session,
        )
        from labkit.study.simulated_devices import parse_allow_simulated

        if participant != "sim" and sim_params is not None:
            from labkit.errors import StudyError

            raise StudyError("--sim-params is for a simulated participant; add --participant sim")
        simulated, params_sha = None, None
        with open_study(study) as ledger:
            # A clear error for an unknown, withdrawn or unconsented id, before any device.
            ledger.runnable_participant(participant_id)
            # And for a session already running: refused before the devices and the timing
            # check (seconds), not after them. run_session's lock stays the guarantee.
            holder = session_holder(ledger.folder, participant_id)
            if holder is not None:
                raise SessionLockedError(participant_id, holder)
            if participant == "sim":
                from labkit.sim import sim_params_factory
                from labkit.sim.params_file import default_sim_params

                sim_params, drawn_from = default_sim_params(sim_params, study_protocol(ledger))
                simulated, params_sha = sim_params_factory(sim_params)  # a bad file's error first
                console.print(drawn_from, markup=False, highlight=False, soft_wrap=True)
        options = SessionOptions(
            robot=robot,
            participant=participant.value,
            clock=clock.value if clock else None,
            yes=yes,
            familiarisation=familiarisation,
            seed=seed,
            joystick=joystick.value,
            window=window,
            fullscreen=fullscreen,
            realtime=realtime,
            simulated=simulated,
            accept_timing=accept_timing,
            sim_params_sha256=params_sha,
            wristband=wristband,
            allow_simulated=parse_allow_simulated(allow_simulated),
        )
        server = None
        if live is not None:
            from labkit.cli.live import start_live
            from labkit.preflight import refuse_live_off_the_wall_clock

            refuse_live_off_the_wall_clock(options.clock_kind)  # before a server starts
            server = start_live(live, study, tls_cert, tls_key)
            options = replace(options, live=server)
        try:
            with open_study(study) as ledger:
                # The devices, then this PC's timing (wall clock); run_session refuses by them.
                checked = run_preflight(study_protocol(ledger), options, ui=_PreflightConsole())

                def note(text: str, trial_id: int | None) -> None:
                    ledger.add_note(f"[{participant_id}] {text}", trial_id=trial_id)

                ui = ConsoleUI(console, note, yes=yes, listen_keys=options.clock_kind == "wall")
            try:
                outcome = run_session(study, participant_id, options, ui, preflight=checked)
            except SessionStoppedError as stopped:  # a withdrawal: not an error
                console.print(f"\n[yellow]{stopped}[/]", soft_wrap=True)
                raise typer.Exit(EXIT_STOPPED) from None
            except SessionInterruptedError as interrupted:
                console.print(f"\n[yellow]{interrupted}[/]")
                raise typer.Exit(EXIT_INTERRUPTED) from None
            except KeyboardInterrupt:  # before the session took its lock: nothing was opened
                console.print(
                    "\n[yellow]Interrupted (Ctrl-C) before the session started: no "
                    "trial was running and nothing was recorded.[/]"
                )
                raise typer.Exit(EXIT_INTERRUPTED) from None
            if outcome.ended_early:
                console.print(
                    "[yellow]The session was ended after an aborted trial; its "
                    "remaining trials stay planned. Run the same command to "
                    "resume.[/]"
                )
        finally:
            if server is not None:
                server.stop()

    @session.command("status")
    @handle_errors
    def status(
        study: Path = _DIR,
        participant_id: str | None = typer.Argument(None, help="Only this participant."),
        as_json: bool = typer.Option(False, "--json", help="Print the ledger as JSON."),
    ) -> None:
        """Show the session ledger: each participant's order and trials, and the balance."""
        from labkit.record.study_folder import open_study
        from labkit.study.status import study_status

        with open_study(study, read_only=True) as ledger:
            data = study_status(ledger, participant_id)
        if as_json:
            typer.echo(json.dumps(data, indent=2))
            return
        _print_status(data)


class _PreflightConsole:
    """The checks before a session as they run (a ``labkit.preflight.PreflightUI``)."""

    def devices_checked(self, checks: Sequence[DeviceCheck]) -> None:
        _print_checks(checks)

    def measuring_timing(self, seconds: float) -> None:
        console.print(
            f"Measuring this PC's control loop for {seconds:g} s (the protocol's deadline rule) ..."
        )

    def timing_measured(self, check: TimingCheck, accept: bool) -> None:
        colour = "green" if check.ok else ("yellow" if accept else "red")
        console.print(f"[{colour}]{check.summary()}[/]", soft_wrap=True)


def _print_checks(checks: Sequence[DeviceCheck]) -> None:
    from rich.table import Table

    table = Table(title="Devices")
    for column in ("device", "ready", "kind", "detail"):
        table.add_column(column)
    for c in checks:
        table.add_row(
            c.device,
            "[green]ready[/]" if c.ready else "[red]NOT READY[/]",
            "simulated twin" if c.simulated else "real",
            c.detail,
        )
    console.print(table)


def _print_status(data: StudyStatus) -> None:
    from rich.table import Table

    colour = "green" if data["balanced"] else "yellow"
    console.print(f"[{colour}]Counterbalancing: {data['balance_note']}[/]")
    for p in data["participants"]:
        # Counted as the session's banner counts them: the participant's own numbered trials
        # (every attempt keeps its number), practice apart, in the same words.
        from labkit.record.numbering import PlanProgress

        progress = PlanProgress(**p["progress"])
        reason = f" ({p['status_reason']})" if p["status_reason"] else ""
        group = f" — group {p['group']}" if p["group"] is not None else ""
        console.print(
            f"[bold]{p['id']}[/] — {p['status']}{reason}{group} — order "
            f"{' → '.join(p['order'])} — {progress}",
            soft_wrap=True,
        )
        console.print(f"Notes: {p['notes']}, deviations: {p['deviations']}", soft_wrap=True)
        conditions = Table()
        for column in ("condition", "complete", "questionnaire"):
            conditions.add_column(column)
        for c in p["conditions"]:
            conditions.add_row(
                c["condition"],
                f"{c['trials_done']} of {c['trials_total']}",
                f"answered ({c['answers']} items)" if c["questionnaire_answered"] else "not yet",
            )
        console.print(conditions)
        table = Table()
        for column in (
            "trial",
            "condition",
            "task",
            "attempt",
            "state",
            "ended by",
            "duration (s)",
            "ledger id",
        ):
            table.add_column(column)
        total = progress.total
        for t in p["trials"]:
            state = t["state"] + (f": {t['abort_reason']}" if t["abort_reason"] else "")
            label = "practice" if t["number"] is None else f"{t['number']} of {total}"
            table.add_row(
                label,
                t["condition"],
                t["task"],
                str(t["attempt"]),
                state,
                t["end_reason"] or "",
                "" if t["duration_s"] is None else f"{t['duration_s']:.1f}",
                str(t["trial"]),
            )
        console.print(table)
