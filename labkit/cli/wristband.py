"""``labkit wristband ping PORT``: which firmware answers on a port, and how fast."""

from __future__ import annotations

import json

import typer

from labkit.cli._common import EXIT_ERROR, console, handle_errors

__all__ = ["register"]


def register(app: typer.Typer) -> None:
    wristband = typer.Typer(
        help="Talk to a wristband on a serial port, without a study.", no_args_is_help=True
    )
    app.add_typer(wristband, name="wristband")

    @wristband.command("ping")
    @handle_errors
    def ping(
        port: str = typer.Argument(
            ...,
            help="PORT or PORT@BAUD, e.g. /dev/rfcomm0 or /dev/ttyUSB0@115200 (a pty works too).",
        ),
        pattern: str | None = typer.Option(
            None, "--pattern", help="Also play this pattern (e.g. test) and wait for its DONE."
        ),
        as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
        timeout: float = typer.Option(2.0, "--timeout", help="Seconds to wait for HELLO."),
    ) -> None:
        """HELLO (firmware and protocol versions, motors), a PING, optionally a pattern."""
        from labkit.devices.wristband_serial import ping_wristband

        report = ping_wristband(port, pattern=pattern, connect_timeout_s=timeout)
        if as_json:
            typer.echo(json.dumps(report))
        else:
            console.print(
                f"{report['port']}: firmware {report['firmware']} ({report['target']}), "
                f"protocol {report['protocol']}, {report['motors']} motors, "
                f"PING {report['ping_ms']:.1f} ms"
                + (
                    ""
                    if report["table_matches"]
                    else f"; [yellow]pattern table {report['table_crc']} differs from labkit's[/]"
                )
            )
            if pattern is not None:
                console.print(
                    f"{pattern}: ACK after {report['ack_latency_ms']:.1f} ms, "
                    + ("DONE came" if report["done"] else f"[red]no DONE ({report['detail']})[/]")
                )
        if pattern is not None and not report["done"]:
            raise typer.Exit(EXIT_ERROR)
