"""``labkit live``: the live server without a session (replay a recorded trial)."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from labkit.cli._common import handle_errors

if TYPE_CHECKING:
    from labkit.live.server import LiveServer
    from labkit.live.tls import TlsFiles

__all__ = ["register", "setup_live_logging", "start_live"]


def setup_live_logging() -> None:
    """Print the live server's warnings (refused tokens, blocked clients) as one line each."""
    logger = logging.getLogger("labkit.live")
    if not logger.handlers:
        handler = logging.StreamHandler()
        handler.setFormatter(logging.Formatter("%(levelname)s %(message)s"))
        logger.addHandler(handler)
        logger.setLevel(logging.INFO)
        logger.propagate = False
    logging.getLogger("labkit.live.websockets").setLevel(logging.WARNING)


def register(app: typer.Typer) -> None:
    live = typer.Typer(
        help="The live server (Foxglove WebSocket protocol) without a session.",
        no_args_is_help=True,
    )
    app.add_typer(live, name="live")

    @live.command("replay")
    @handle_errors
    def replay(
        trial: Path = typer.Argument(..., help="A trial's MCAP file (recordings/...mcap)."),
        host: str = typer.Option("127.0.0.1", "--host", help="Interface to listen on."),
        port: int = typer.Option(0, "--port", help="Port; 0 picks a free one."),
        loop: bool = typer.Option(False, "--loop", help="Start over when the trial ends."),
        tls_cert: Path | None = typer.Option(None, "--tls-cert", help="PEM certificate."),
        tls_key: Path | None = typer.Option(None, "--tls-key", help="PEM private key."),
    ) -> None:
        """Serve TRIAL's channels at their recorded pace; print {"ws", "page", "token"}.

        Off loopback without --tls-cert/--tls-key it serves the certificate of the study that
        holds TRIAL (<study>/live/tls/, the one its sessions use), made once if absent.
        """
        from labkit.live.replay import replay_trial
        from labkit.live.tls import TlsFiles
        from labkit.record.paths import live_files, study_containing

        setup_live_logging()
        tls = _tls(tls_cert, tls_key, TlsFiles)
        study = study_containing(trial)
        folder = None if study is None else live_files(study).tls
        try:
            replay_trial(
                trial,
                host=host,
                port=port,
                loop=loop,
                tls=tls,
                tls_folder=folder,
                on_ready=lambda server: typer.echo(server.ready_line(), nl=True),
            )
        except KeyboardInterrupt:
            raise typer.Exit(130) from None

    @live.command("layout")
    @handle_errors
    def layout(
        protocol: str = typer.Argument(
            ..., help="A protocol file, or a bundled protocol's id (e.g. mullen2021)."
        ),
        out: Path = typer.Option(..., "--out", help="Folder to write the layouts into."),
        task: str | None = typer.Option(None, "--task", help="Only this task (default: all)."),
    ) -> None:
        """Write a Foxglove/Lichtblick layout per task: the belief plot names the task's goals.

        One file per task, labkit-<task>.foxglove-layout.json (Layouts -> Import from file in
        Foxglove or Lichtblick); each path written is printed on a line of its own.
        """
        from labkit.cli._common import protocol_file
        from labkit.live.layout import write_layouts
        from labkit.protocol.model import load_protocol
        from labkit.record.paths import output_folder

        loaded = load_protocol(protocol_file(protocol))
        if task is not None:
            loaded.task(task)  # an unknown task fails before anything is written
        for path in write_layouts(loaded, output_folder(out), task):
            typer.echo(str(path))


def _tls(cert: Path | None, key: Path | None, files: type[TlsFiles]) -> TlsFiles | None:
    from labkit.live.proxy import LiveServerError

    if (cert is None) != (key is None):
        raise LiveServerError("give both --tls-cert and --tls-key (or neither)")
    return None if cert is None or key is None else files(cert, key)


def start_live(
    address: str, study: Path | None, tls_cert: Path | None, tls_key: Path | None
) -> LiveServer:
    """Start the study's live server at ``address`` and print its page URL and QR code."""
    from labkit.cli._common import console
    from labkit.live.qr import terminal_qr
    from labkit.live.server import LiveServer
    from labkit.live.tls import TlsFiles
    from labkit.live.transport import parse_address

    setup_live_logging()
    host, port = parse_address(address)
    tls = _tls(tls_cert, tls_key, TlsFiles)
    server = LiveServer.for_study(study, host, port, tls=tls)
    server.start()
    console.print(f"Live: headset page [bold]{server.page_url}[/]", soft_wrap=True, highlight=False)
    console.print(
        f"      Foxglove/Lichtblick: open a WebSocket connection to {server.ws_url}",
        soft_wrap=True,
        highlight=False,
    )
    console.print(terminal_qr(server.page_url), highlight=False, markup=False)
    return server
