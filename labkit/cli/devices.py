"""``labkit devices check``: is every device the protocol needs ready?"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from labkit.cli._choices import JoystickChoice, ParticipantChoice, robot_option
from labkit.cli._common import EXIT_ERROR, console, handle_errors, protocol_file

__all__ = ["register"]

if TYPE_CHECKING:
    from labkit.protocol.model import Protocol


def register(app: typer.Typer) -> None:
    devices = typer.Typer(help="Check the study's devices.", no_args_is_help=True)
    app.add_typer(devices, name="devices")

    @devices.command("check")
    @handle_errors
    def check(
        study: Path | None = typer.Argument(
            None, help="A study folder (its protocol); default the bundled mullen2021."
        ),
        protocol_name: str | None = typer.Option(
            None, "--protocol", help="Check for this protocol (a file or a bundled name)."
        ),
        robot: str = robot_option(),
        participant: ParticipantChoice = typer.Option(
            ParticipantChoice.HUMAN, "--participant", help="human, or sim (headless)."
        ),
        joystick: JoystickChoice = typer.Option(
            JoystickChoice.PYGAME,
            "--joystick",
            help="pygame (a gamepad) or keyboard (the fallback).",
        ),
        window: bool = typer.Option(
            True, "--window/--no-window", help="Open the distractor window (a person)."
        ),
        timing: bool = typer.Option(
            True,
            "--timing/--no-timing",
            help="With a person: measure the PC's loop against the protocol's deadline rule.",
        ),
        as_json: bool = typer.Option(
            False, "--json", help='Print {"ready": bool, "devices": [...], "timing": ...}.'
        ),
        live: str | None = typer.Option(
            None,
            "--live",
            metavar="[HOST:]PORT",
            help="Serve the headset page (URL and QR code printed) and report the headset.",
        ),
        wait: float = typer.Option(
            0.0,
            "--wait",
            help="With --live: seconds to wait for the headset to connect and calibrate.",
        ),
        tls_cert: Path | None = typer.Option(None, "--tls-cert", help="PEM certificate."),
        tls_key: Path | None = typer.Option(None, "--tls-key", help="PEM private key."),
        wristband: str = typer.Option(
            "sim", "--wristband", help="sim, or the wristband's serial port PORT[@BAUD]."
        ),
        play_test: bool = typer.Option(
            False, "--play-test", help="Also play the wristband's test pattern (each motor)."
        ),
        allow_simulated: list[str] | None = typer.Option(
            None,
            "--allow-simulated",
            metavar="ar,haptic",
            help="As session run's: a person's simulated headset/wristband counts as ready "
            "(ar,haptic or the option once each).",
        ),
    ) -> None:
        """Report each device the protocol needs as ready or not (and whether it is a twin).

        With a person (the default) it also checks for a real display and measures this PC's
        control loop for a few seconds against the protocol's deadline rule.
        """
        from labkit.cli.session import _print_checks
        from labkit.preflight.devices import check_devices
        from labkit.preflight.result import PreflightResult
        from labkit.study.simulated_devices import parse_allow_simulated

        allowed = parse_allow_simulated(allow_simulated)

        protocol = _protocol(study, protocol_name)
        server = None
        if live is not None:
            from labkit.cli.live import start_live

            server = start_live(live, study, tls_cert, tls_key)
        try:
            if server is not None and wait > 0:
                server.wait_for_headset(wait)
            checks = check_devices(
                protocol,
                robot=robot,
                participant=participant.value,
                joystick=joystick.value,
                window=window,
                live=server,
                wristband=wristband,
                play_test=play_test,
                allow_simulated=allowed if participant is ParticipantChoice.HUMAN else frozenset(),
            )
        finally:
            if server is not None:
                server.stop()
        measured = None
        if timing and participant is ParticipantChoice.HUMAN:
            from labkit.preflight.timing import check_timing

            if not as_json:
                console.print(
                    f"Measuring this PC's control loop for {protocol.timing.check_s:g} s ..."
                )
            measured = check_timing(protocol)
        result = PreflightResult(tuple(checks), measured)
        person = participant is ParticipantChoice.HUMAN
        if as_json:
            data = result.as_dict()
            if person:
                from dataclasses import asdict

                from labkit.devices.keyboard import key_bindings

                data["keys"] = [asdict(b) for b in key_bindings(protocol.joystick)]
            typer.echo(json.dumps(data, indent=2))
        else:
            _print_checks(checks)
            if person:
                _print_keys(protocol)
            if measured is not None:
                colour = "green" if measured.ok else "red"
                console.print(f"[{colour}]{measured.summary()}[/]", soft_wrap=True)
                if not measured.ok:
                    console.print(
                        "`session run` refuses to start on this PC unless given --accept-timing.",
                        soft_wrap=True,
                    )
            elif participant is ParticipantChoice.SIM:
                console.print(
                    "Simulated participant: runs headless on the virtual clock "
                    "(no display, no timing check needed)."
                )
        if not result.ready:
            raise typer.Exit(EXIT_ERROR)

    @devices.command("keys")
    @handle_errors
    def keys(
        study: Path | None = typer.Argument(
            None, help="A study folder (its protocol); default the bundled mullen2021."
        ),
        protocol_name: str | None = typer.Option(
            None, "--protocol", help="For this protocol (a file or a bundled name)."
        ),
        markdown: bool = typer.Option(
            False, "--markdown", help="Print a Markdown table (the README's is this one)."
        ),
    ) -> None:
        """Show every joystick control, its key on the keyboard fallback, and what it does."""
        from labkit.devices.keyboard import key_bindings, markdown_table

        protocol = _protocol(study, protocol_name)
        if markdown:
            typer.echo(markdown_table(key_bindings(protocol.joystick)), nl=False)
        else:
            _print_keys(protocol)


def _print_keys(protocol: Protocol) -> None:
    """Every control of the joystick and its key on the keyboard fallback, with what it does."""
    from rich.table import Table

    from labkit.devices.keyboard import key_bindings

    table = Table(title="Controls (gamepad, and its key on the keyboard fallback)")
    for column in ("control", "key", "what it does in this protocol"):
        table.add_column(column)
    for b in key_bindings(protocol.joystick):
        table.add_row(b.name, b.key, b.action)
    console.print(table)


def _protocol(study: Path | None, protocol_name: str | None) -> Protocol:
    """The study's protocol, else the named one (default the bundled mullen2021)."""
    from labkit.protocol.model import load_protocol

    if study is not None:
        from labkit.record.study_folder import open_study
        from labkit.study.enrolment import study_protocol

        with open_study(study) as ledger:
            return study_protocol(ledger)
    return load_protocol(protocol_file(protocol_name or "mullen2021"))
