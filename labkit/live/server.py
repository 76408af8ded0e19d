"""The live server: a session's channels over the Foxglove WebSocket protocol, behind a token.

One :class:`LiveServer` per session (or per replay). It puts together four parts, each in its
own module:

* the transport (:mod:`labkit.live.transport`): ``foxglove-sdk``'s server on loopback behind
  labkit's token-checking :class:`~labkit.live.proxy.AuthProxy` on the public port, the
  channels advertised with the same JSON Schemas that are recorded in MCAP, the headset page
  (``hololens/``, built into ``labkit/live/web/``);
* publishing (:mod:`labkit.live.publisher`): what the control loop hands to :meth:`LiveServer.
  offer` goes out from the publisher's own thread, each topic at its pace;
* the taps on the trial's recorder (:mod:`labkit.live.tap`): every recorded message goes live,
  and what a client sends is recorded in the running trial;
* calibration (:mod:`labkit.live.calibration`).

What a client may send:

* ``/ar/rendered`` — the headset's echo of each frame it drew (:mod:`labkit.live.echo`); labkit
  stamps the receipt on the session clock, records it and keeps the round trip;
* ``/ar/calibration`` — placed points; labkit fits the robot base frame in the headset's space,
  refuses a large residual, records its verdict, stores an accepted calibration with the
  session and publishes it on ``/tf`` (headset → robot_base).

Examples
--------
>>> with LiveServer(port=0) as live:
...     live.ws_url.startswith("ws://127.0.0.1:") and f"token={live.token}" in live.page_url
True
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from labkit.channels import AR_CALIBRATION, AR_RENDERED, DEVICE_STATUS, TF
from labkit.live.calibration import (
    MAX_RMS_RESIDUAL_M,
    CalibrationVerdict,
    HeadsetCalibration,
)
from labkit.live.client_input import ClientInputError
from labkit.live.echo import RenderEchoes, parse_echo
from labkit.live.faults import ClientFaults, device_status
from labkit.live.publisher import Payload, Publisher, default_pacing
from labkit.live.tap import LiveTap, TrialLink, TrialWriter, Write
from labkit.live.tls import TlsFiles
from labkit.live.transport import Transport
from labkit.record.paths import live_files

__all__ = ["LiveServer", "LiveStatus"]

_log = logging.getLogger("labkit.live")


@dataclass(frozen=True)
class LiveStatus:
    """The live server as ``devices check`` and the session's status line show it."""

    page_url: str
    ws_url: str
    clients: int
    headset_connected: bool
    calibrated: bool
    calibration_rms_m: float | None
    frames_rendered: int
    last_round_trip_ms: float | None
    refused: int
    dropped: int
    #: Client messages refused for a field of the wrong type or out of range.
    refused_messages: int = 0


class LiveServer:
    """Serve a session's channels live (see the module's docstring).

    Parameters
    ----------
    host : str
        Interface to listen on; loopback by default. Anything else requires TLS.
    port : int
        Public port; 0 picks a free one (:attr:`port` after :meth:`start`).
    token : str, optional
        The session's token; a fresh random one by default.
    tls : TlsFiles, optional
        The lab's certificate and key.
    tls_folder : path, optional
        Where labkit keeps (and if needed makes) the study's own certificate, used off loopback
        when ``tls`` is not given.
    monitor_rate_hz : float
        Rate of the per-tick channels on the live view.
    client_backlog : int
        Data frames queued per client before its oldest is dropped.
    calibration_file : path, optional
        Where an accepted calibration is stored with the session (and restored from).
    max_rms_residual_m : float
        Calibrations with a larger RMS residual are refused.
    topics : iterable of str, optional
        Recorded topics to advertise; default every topic of
        :func:`~labkit.live.publisher.default_pacing`. A replay passes ``()`` and advertises the
        file's channels with :meth:`advertise`.
    name : str
        The server's name as a Foxglove client shows it.
    """

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = 0,
        *,
        token: str | None = None,
        tls: TlsFiles | None = None,
        tls_folder: Path | None = None,
        monitor_rate_hz: float = 30.0,
        client_backlog: int = 8,
        calibration_file: Path | None = None,
        max_rms_residual_m: float = MAX_RMS_RESIDUAL_M,
        topics: Iterable[str] | None = None,
        name: str = "labkit",
    ) -> None:
        pacing = default_pacing(monitor_rate_hz)
        self._pacing = pacing if topics is None else {t: pacing[t] for t in topics}
        self._transport = Transport(
            host,
            port,
            on_message=self._from_client,
            on_subscribe=self._subscribed,
            token=token,
            tls=tls,
            tls_folder=tls_folder,
            client_backlog=client_backlog,
            name=name,
        )
        self._publisher = Publisher(self._transport.log, self._pacing)
        self._trial = TrialLink(self.offer)
        self._calibration = HeadsetCalibration(calibration_file, max_rms_residual_m)
        self._echoes = RenderEchoes()
        self._faults = ClientFaults()
        self.host = host
        self.token = self._transport.token

    @classmethod
    def for_study(
        cls,
        study: Path | None,
        host: str = "127.0.0.1",
        port: int = 0,
        *,
        tls: TlsFiles | None = None,
        token: str | None = None,
        monitor_rate_hz: float = 30.0,
        client_backlog: int = 8,
        max_rms_residual_m: float = MAX_RMS_RESIDUAL_M,
        topics: Iterable[str] | None = None,
        name: str = "labkit",
    ) -> LiveServer:
        """A server for a study folder: the study's headset files
        (:func:`~labkit.record.paths.live_files`), its certificate in ``<study>/live/tls/``
        (made when needed off loopback) and the headset's calibration stored in
        ``<study>/live/calibration.json``."""
        files = None if study is None else live_files(study)
        if files is not None:
            files.folder.mkdir(exist_ok=True)
        return cls(
            host,
            port,
            tls=tls,
            token=token,
            monitor_rate_hz=monitor_rate_hz,
            client_backlog=client_backlog,
            max_rms_residual_m=max_rms_residual_m,
            topics=topics,
            name=name,
            tls_folder=None if files is None else files.tls,
            calibration_file=None if files is None else files.calibration,
        )

    # -- lifecycle --------------------------------------------------------------------------

    @property
    def port(self) -> int:
        """The public port (the actual one once started)."""
        return self._transport.port

    @property
    def running(self) -> bool:
        return self._transport.running

    @property
    def max_rms_residual_m(self) -> float:
        """Calibrations with a larger RMS residual are refused, metres."""
        return self._calibration.max_rms_residual_m

    @max_rms_residual_m.setter
    def max_rms_residual_m(self, value: float) -> None:
        self._calibration.max_rms_residual_m = value

    @property
    def scheme(self) -> str:
        """``http`` or, with TLS, ``https``."""
        return self._transport.scheme

    def start(self) -> LiveServer:
        """Start the transport and the publisher; a clear error if it cannot."""
        if self._transport.running:
            return self
        self._transport.start(self._pacing)
        self._calibration.restore()
        self._publisher.start()
        return self

    def stop(self) -> None:
        """Stop publishing, close every client, free the ports."""
        if not self._transport.running:
            return
        self._publisher.stop()
        self._transport.stop()

    def __enter__(self) -> LiveServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    # -- URLs -------------------------------------------------------------------------------

    @property
    def page_url(self) -> str:
        """The headset page's URL, token included."""
        return self._transport.page_url

    @property
    def ws_url(self) -> str:
        """The WebSocket URL (subprotocol ``foxglove.sdk.v1``), token included."""
        return self._transport.ws_url

    def ready_line(self) -> str:
        """The one JSON line ``labkit live replay`` prints: ``{"ws", "page", "token"}``."""
        return self._transport.ready_line()

    # -- publishing -------------------------------------------------------------------------

    def advertise(
        self,
        topic: str,
        schema_name: str,
        schema_encoding: str,
        schema: bytes,
        message_encoding: str = "json",
    ) -> None:
        """Advertise a channel (a replay advertises its file's channels this way)."""
        self._transport.advertise(topic, schema_name, schema_encoding, schema, message_encoding)

    def offer(self, topic: str, log_time_ns: int, payload: Payload) -> None:
        """Hand a message over for publishing (cheap; any thread; never blocks)."""
        self._publisher.offer(topic, log_time_ns, payload)

    def offer_many(self, log_time_ns: int, messages: Iterable[tuple[str, Payload]]) -> None:
        """Hand over one control tick's ``(topic, payload)`` pairs."""
        self._publisher.offer_many(log_time_ns, messages)

    def log(self, topic: str, log_time_ns: int, data: bytes) -> None:
        """Publish encoded bytes now, on the caller's thread (replay and server events)."""
        self._transport.log(topic, log_time_ns, data)

    def clear_session(self) -> None:
        """Tell every client to reset (a replay starting over)."""
        self._transport.clear_session()

    def subscribers(self, topic: str) -> int:
        """Clients subscribed to ``topic`` now."""
        return self._transport.subscribers(topic)

    @property
    def published(self) -> Mapping[str, int]:
        """Messages published so far, per topic (``labkit bench live`` reports them)."""
        return dict(self._publisher.published)

    # -- trials -----------------------------------------------------------------------------

    def begin_trial(self, write: Write, clock_ns: Callable[[], int]) -> None:
        """Record client echoes with this trial's ``write`` and stamp them on ``clock_ns``.

        The calibration in use is recorded at once, so every trial file holds the transform
        its scene was shown with.
        """
        self._trial.begin(write, clock_ns)
        calibration = self._calibration.current
        if calibration is not None:
            t = clock_ns()
            write(AR_CALIBRATION, t, calibration)
            write(TF, t, self._calibration.transform(t))
        self.republish_calibration()

    def tap(self, recorder: TrialWriter) -> LiveTap:
        """``recorder`` wrapped so that every message written to it is also offered here."""
        return LiveTap(recorder, self, self._trial.queued)

    def end_trial(self) -> None:
        """Stop recording echoes (the trial's recorder is about to close)."""
        self._trial.end()

    def wait_for_headset(self, timeout_s: float, *, calibrated: bool = True) -> LiveStatus:
        """Wait up to ``timeout_s`` for a headset page to connect (and, by default, to be
        calibrated); return the status either way."""
        deadline = time.monotonic() + timeout_s
        while True:
            status = self.status()
            if status.headset_connected and (status.calibrated or not calibrated):
                return status
            if time.monotonic() >= deadline:
                return status
            time.sleep(0.1)

    # -- what clients send ------------------------------------------------------------------

    def _from_client(self, topic: str, client: str, data: bytes) -> None:
        if topic == AR_RENDERED:
            self.on_rendered(client, data)
        elif topic == AR_CALIBRATION:
            self.on_calibration(client, data)

    def _subscribed(self, topic: str) -> None:
        if topic in (AR_CALIBRATION, TF):
            self.republish_calibration()

    def on_rendered(self, client: str, data: bytes) -> None:
        """A headset's echo of a rendered frame: stamp, record, keep the round trip; an echo
        with a field of the wrong type or out of range is refused (:meth:`refuse`)."""
        try:
            echo = parse_echo(client, data, received_ns=self._trial.now_ns())
        except ClientInputError as error:
            self.refuse(client, AR_RENDERED, str(error))
            return
        self._echoes.add(echo)
        self._trial.record(AR_RENDERED, echo["received_ns"], echo)

    def on_calibration(self, client: str | None, data: bytes) -> CalibrationVerdict:
        """Fit, check, record and (if accepted) store and publish a calibration request."""
        t = self._trial.now_ns()
        verdict = self._calibration.judge(client, data)
        self._trial.record(AR_CALIBRATION, t, verdict)
        if verdict["accepted"]:
            self._trial.record(TF, t, self._calibration.transform(t))
        return verdict

    def refuse(self, client: str, topic: str, detail: str) -> None:
        """Count a refused client message; report it (a warning line, and a ``/device/status``
        fault in the running trial's file, written by its tap at the loop's log time) for the
        first of each client and topic, then at most once a second with the count since."""
        line = self._faults.note(client, topic, detail)
        if line is None:
            return
        _log.warning("live: %s", line)
        self._trial.queue(DEVICE_STATUS, device_status(line))

    def republish_calibration(self) -> None:
        """Publish the calibration in use again (a client that joined late gets it)."""
        calibration = self._calibration.current
        if calibration is None or not self._transport.running:
            return
        t = self._trial.now_ns()
        self.offer(AR_CALIBRATION, t, calibration)
        self.offer(TF, t, self._calibration.transform(t))

    # -- status -----------------------------------------------------------------------------

    @property
    def calibration(self) -> CalibrationVerdict | None:
        """The calibration verdict in use (the ``/ar/calibration`` message), or None."""
        return self._calibration.current

    @property
    def round_trips_ns(self) -> Sequence[int]:
        """Round trips publish → render → echo, nanoseconds (most recent last)."""
        return self._echoes.round_trips_ns

    @property
    def rendered(self) -> Mapping[str, int]:
        """Echoes received, per client."""
        return self._echoes.per_client

    def status(self) -> LiveStatus:
        """Clients, headset, calibration, echoes, refusals and drops, now."""
        stats = self._transport.stats
        cal = self._calibration.current
        return LiveStatus(
            page_url=self.page_url,
            ws_url=self.ws_url,
            clients=stats.clients,
            headset_connected=stats.headsets > 0,
            calibrated=cal is not None,
            calibration_rms_m=cal["rms_residual_m"] if cal else None,
            frames_rendered=self._echoes.frames,
            last_round_trip_ms=self._echoes.last_round_trip_ms,
            refused=stats.refused,
            dropped=stats.dropped + self._publisher.dropped,
            refused_messages=self._faults.total,
        )
