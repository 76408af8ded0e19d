"""``labkit live``: the live server without a session (replay a recorded trial)."""

from __future__ import annotations

import logging
from pathlib import Path

import typer

from labkit.cli._common import handle_errors

__all__ = ["register", "setup_live_logging"]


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
    live = typer.Typer(help="The live server (Foxglove WebSocket protocol) without a session.",
                       no_args_is_help=True)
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
        """Serve TRIAL's channels at their recorded pace; print {"ws", "page", "token"}."""
        from labkit.live.replay import replay_trial
        from labkit.live.tls import TlsFiles

        setup_live_logging()
        tls = _tls(tls_cert, tls_key, TlsFiles)
        folder = trial.resolve().parent.parent / "live-tls"
        try:
            replay_trial(trial, host=host, port=port, loop=loop, tls=tls, tls_folder=folder,
                         on_ready=lambda server: typer.echo(server.ready_line(), nl=True))
        except KeyboardInterrupt:
            raise typer.Exit(130) from None


def _tls(cert: Path | None, key: Path | None, files: type) -> object | None:
    from labkit.live.proxy import LiveServerError

    if (cert is None) != (key is None):
        raise LiveServerError("give both --tls-cert and --tls-key (or neither)")
    return None if cert is None else files(cert, key)
