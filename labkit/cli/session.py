"""``labkit session run|status``: run a participant's counterbalanced session; the ledger."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import typer

from labkit.cli._common import EXIT_ERROR, console, handle_errors

__all__ = ["register"]

_DIR = typer.Argument(..., help="The study folder (made by `labkit study init`).")


def register(app: typer.Typer) -> None:
    session = typer.Typer(help="Run participants' sessions and read the session ledger.",
                          no_args_is_help=True)
    app.add_typer(session, name="session")

    @session.command("run")
    @handle_errors
    def run(
        study: Path = _DIR,
        participant_id: str = typer.Argument(..., help="The participant's pseudonymous id."),
        robot: str = typer.Option("sim", "--robot", help="Robot backend: sim, pybullet, franka."),
        participant: str = typer.Option(
            "human", "--participant", help="human, or sim for the simulated participant."),
        clock: str | None = typer.Option(
            None, "--clock", help="wall (real time) or virtual (as fast as possible; the "
                                  "default with --participant sim)."),
        yes: bool = typer.Option(False, "--yes", "-y", help="Skip the confirmations."),
        familiarisation: bool = typer.Option(
            True, "--familiarisation/--no-familiarisation",
            help="Run each condition's familiarisation first."),
        seed: int | None = typer.Option(None, "--seed", help="The session's seed (recorded)."),
        joystick: str = typer.Option(
            "pygame", "--joystick", help="pygame (a gamepad) or keyboard (the fallback)."),
        window: bool = typer.Option(
            True, "--window/--no-window", help="Open the distractor window (a person)."),
        fullscreen: bool = typer.Option(False, "--fullscreen", help="Distractor full screen."),
        realtime: bool = typer.Option(
            True, "--realtime/--no-realtime",
            help="Run wall-clock trials under SCHED_FIFO where permitted (recorded)."),
        live: str | None = typer.Option(
            None, "--live", metavar="[HOST:]PORT",
            help="Serve the session live (headset page, Foxglove); 0 picks a free port; "
                 "wall clock only; off loopback with TLS."),
        tls_cert: Path | None = typer.Option(None, "--tls-cert", help="The lab's PEM "
                                             "certificate for --live (default: the study's)."),
        tls_key: Path | None = typer.Option(None, "--tls-key", help="Its PEM private key."),
        wristband: str = typer.Option(
            "sim", "--wristband", help="sim (the twin), or the wristband's serial port "
                                       "PORT[@BAUD], e.g. /dev/rfcomm0 (needs --clock wall)."),
    ) -> None:
        """Run (or resume) a session: devices, each condition's trials, questionnaires."""
        from labkit.cli._session_ui import ConsoleUI
        from labkit.record.db import open_study
        from labkit.study.enrolment import study_protocol
        from labkit.study.session import SessionOptions, run_session
        from labkit.study.session_devices import check_devices

        simulated = None
        if participant == "sim":
            from labkit.sim import SimulatedParticipant

            simulated = SimulatedParticipant.from_protocol
        options = SessionOptions(robot=robot, participant=participant, clock=clock, yes=yes,
                                 familiarisation=familiarisation, seed=seed, joystick=joystick,
                                 window=window, fullscreen=fullscreen, realtime=realtime,
                                 simulated=simulated, wristband=wristband)
        server = None
        if live is not None:
            from labkit.cli.live import start_live
            from labkit.errors import StudyError

            if options.clock_kind != "wall":
                raise StudyError("--live needs a wall-clock session (a virtual clock runs "
                                 "faster than anyone could watch); add --clock wall")
            server = start_live(live, study, tls_cert, tls_key)
            options = dataclasses.replace(options, live=server)
        try:
            with open_study(study) as ledger:
                ledger.participant(participant_id)  # a clear error for an unknown id, first
                protocol = study_protocol(ledger)
                checks = check_devices(protocol, robot=robot, participant=participant,
                                       joystick=joystick, window=window,
                                       live=server, wristband=wristband)
                _print_checks(checks)
                if not all(c.ready for c in checks):
                    console.print("[red]Not every device is ready; fix the ones marked, or run "
                                  "with --participant sim for a dry run.[/]")
                    raise typer.Exit(EXIT_ERROR)

                def note(text: str, trial_id: int | None) -> None:
                    ledger.add_note(f"[{participant_id}] {text}", trial_id=trial_id)

                ui = ConsoleUI(console, note, yes=yes,
                               listen_keys=options.clock_kind == "wall")
            try:
                run_session(study, participant_id, options, ui)
            except KeyboardInterrupt:
                console.print("\n[yellow]Interrupted. The running trial is marked aborted and its "
                              "file kept; run the same command to resume.[/]")
                raise typer.Exit(130) from None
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
        from labkit.record.db import open_study
        from labkit.study.status import study_status

        with open_study(study) as ledger:
            data = study_status(ledger, participant_id)
        if as_json:
            typer.echo(json.dumps(data, indent=2))
            return
        _print_status(data)


def _print_checks(checks: list) -> None:
    from rich.table import Table

    table = Table(title="Devices")
    for column in ("device", "ready", "kind", "detail"):
        table.add_column(column)
    for c in checks:
        table.add_row(c.device, "[green]ready[/]" if c.ready else "[red]NOT READY[/]",
                      "simulated twin" if c.simulated else "real", c.detail)
    console.print(table)


def _print_status(data: dict) -> None:
    from rich.table import Table

    colour = "green" if data["balanced"] else "yellow"
    console.print(f"[{colour}]Counterbalancing: {data['balance_note']}[/]")
    for p in data["participants"]:
        done = sum(t["state"] == "complete" for t in p["trials"])
        planned = sum(t["state"] != "aborted" for t in p["trials"])
        reason = f" ({p['status_reason']})" if p["status_reason"] else ""
        table = Table(title=f"{p['id']} — {p['status']}{reason} — order "
                            f"{' → '.join(p['order'])} — {done}/{planned} trials complete")
        for column in ("trial", "condition", "task", "practice", "attempt", "state", "ended by",
                       "duration (s)"):
            table.add_column(column)
        for t in p["trials"]:
            state = t["state"] + (f": {t['abort_reason']}" if t["abort_reason"] else "")
            table.add_row(str(t["trial"]), t["condition"], t["task"],
                          "yes" if t["practice"] else "", str(t["attempt"]), state,
                          t["end_reason"] or "",
                          "" if t["duration_s"] is None else f"{t['duration_s']:.1f}")
        console.print(table)
