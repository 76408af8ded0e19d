"""``labkit devices check``: is every device the protocol needs ready?"""

from __future__ import annotations

from pathlib import Path

import typer

from labkit.cli._common import EXIT_ERROR, handle_errors

__all__ = ["register"]


def register(app: typer.Typer) -> None:
    devices = typer.Typer(help="Check the study's devices.", no_args_is_help=True)
    app.add_typer(devices, name="devices")

    @devices.command("check")
    @handle_errors
    def check(
        study: Path | None = typer.Argument(
            None, help="A study folder (its protocol); default the bundled mullen2021."),
        protocol_file: Path | None = typer.Option(
            None, "--protocol", help="Check for this protocol file instead."),
        robot: str = typer.Option("sim", "--robot", help="Robot backend: sim, pybullet, franka."),
        participant: str = typer.Option("human", "--participant", help="human or sim."),
        joystick: str = typer.Option("pygame", "--joystick", help="pygame or keyboard."),
        window: bool = typer.Option(True, "--window/--no-window", help="Distractor window."),
        live: str | None = typer.Option(
            None, "--live", metavar="[HOST:]PORT",
            help="Serve the headset page (URL and QR code printed) and report the headset."),
        wait: float = typer.Option(
            0.0, "--wait", help="With --live: seconds to wait for the headset to connect and "
                                "calibrate."),
        tls_cert: Path | None = typer.Option(None, "--tls-cert", help="PEM certificate."),
        tls_key: Path | None = typer.Option(None, "--tls-key", help="PEM private key."),
        wristband: str = typer.Option(
            "sim", "--wristband", help="sim, or the wristband's serial port PORT[@BAUD]."),
        play_test: bool = typer.Option(
            False, "--play-test", help="Also play the wristband's test pattern (each motor)."),
    ) -> None:
        """Report each device the protocol needs as ready or not (and whether it is a twin)."""
        from labkit.cli.session import _print_checks
        from labkit.record.db import open_study
        from labkit.spec.protocol import bundled_protocol, load_protocol
        from labkit.study.enrolment import study_protocol
        from labkit.study.session_devices import check_devices

        if study is not None:
            with open_study(study) as ledger:
                protocol = study_protocol(ledger)
        else:
            protocol = load_protocol(protocol_file or bundled_protocol("mullen2021"))
        server = None
        if live is not None:
            from labkit.cli.live import start_live

            server = start_live(live, study, tls_cert, tls_key)
        try:
            if server is not None and wait > 0:
                server.wait_for_headset(wait)
            checks = check_devices(protocol, robot=robot, participant=participant,
                                   joystick=joystick, window=window, live=server,
                                   wristband=wristband, play_test=play_test)
        finally:
            if server is not None:
                server.stop()
        _print_checks(checks)
        if not all(c.ready for c in checks):
            raise typer.Exit(EXIT_ERROR)
