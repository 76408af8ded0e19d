"""The haptic channel: on each prompt, a squeeze and then the prompt's pattern on the wristband.

When the inference chooses a prompt, the channel sends a
:class:`~labkit.devices.views.HapticCue` to the wristband driver without waiting (patterns are
non-blocking) and then follows the driver's reports on later ticks, recording each prompt's whole
life on ``/autonomy/prompt`` under the ``seq`` of its decision: ``acknowledged`` (with the
command → ACK latency), then ``finished`` or ``preempted``, or ``failed`` (refused, never
acknowledged, cut by a fail-safe, a reset or a lost link), each with ``latency_ns`` from
sending. Device faults and link events go to ``/device/status``, and a serial wristband's raw
frames to ``/wristband/frames``. A fault never stops the trial: :attr:`HapticChannel.faults`
lists them, and the session records them in the ledger and marks the trial degraded. The
decision itself is recorded by the trial's :class:`~labkit.feedback.prompts.PromptLog` (with
``delivered: true`` because this channel is in the stack).

While a cue plays (from its acknowledgement until the pattern ends) :attr:`HapticChannel.
active_cue` holds it: that is what the participant feels, wherever they look.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from labkit.channels import DEVICE_STATUS, PROMPT, WRISTBAND_FRAMES
from labkit.devices.views import HapticCue
from labkit.errors import DeviceError
from labkit.feedback.channel import (
    FeedbackChannel,
    FeedbackContext,
    FeedbackError,
)
from labkit.feedback.prompts import pattern_sent

if TYPE_CHECKING:
    from labkit.autonomy import Tick

__all__ = ["HapticChannel"]

# Even without a command in flight, ask the driver for faults this often (session time).
_FAULT_POLL_NS = 100_000_000


class HapticChannel(FeedbackChannel):
    """Sends each prompt to the wristband and records its acknowledgement and latency."""

    id = "haptic"
    delivers_prompts = True
    alerts = True

    def __init__(self) -> None:
        self._ctx: FeedbackContext | None = None
        self._seq = 0
        self._pending: dict[int, tuple[int, int, Any, HapticCue, int]] = {}
        self._take_frames: Any = None
        self._active_id = -1
        self._last_index = 0
        self._next_poll_ns = 0
        #: The cue the participant feels now, or None.
        self.active_cue: HapticCue | None = None
        #: The latest cue the device started playing (kept after it ended), or None.
        self.last_cue: HapticCue | None = None
        #: Cues sent this trial, how many the device acknowledged and how many it finished.
        self.sent = 0
        self.acknowledged = 0
        self.finished = 0
        #: Wristband faults this trial: (session time ns, code, detail). They never stop the
        #: trial; the session records them in the ledger and marks the trial degraded.
        self.faults: list[tuple[int, str, str]] = []

    def start(self, ctx: FeedbackContext) -> None:
        if ctx.wristband is None:
            raise FeedbackError(
                "the haptic channel needs a wristband; pass wristband= in the FeedbackContext "
                "(a SimulatedWristband for simulated runs)"
            )
        self._ctx = ctx
        self._seq = 0
        self._pending = {}
        self._active_id = -1
        self._last_index = 0
        self._next_poll_ns = ctx.start_ns
        self._duration_s = ctx.haptic_squeeze_s + ctx.haptic_pattern_s
        self.active_cue = None
        self.last_cue = None
        self.sent = 0
        self.acknowledged = 0
        self.finished = 0
        self.faults = []
        # A serial wristband keeps its raw frames for /wristband/frames; those from before the
        # trial (the heartbeat between trials) are not this trial's.
        self._take_frames = getattr(ctx.wristband, "take_frames", None)
        if self._take_frames is not None:
            self._take_frames()
        if not ctx.wristband.connected:
            # Down before the trial began (lost between trials, still reconnecting): the
            # record says so, since nothing will go over the link until it is back.
            self._fault(
                ctx.start_ns,
                "link_down",
                "the wristband's link was down when the trial started",
                "reconnecting",
                "warning",
            )

    def idle_until_ns(self) -> int:
        # Without a prompt, on_tick polls the wristband: every tick while a cue is pending or
        # playing, else at the next fault poll. A poll before the wristband's next event
        # changes nothing but the poll schedule (idle_ticks_skipped keeps it); a driver that
        # cannot tell when that is, or keeps raw frames, is polled on every tick.
        if not (self._pending or self._active_id >= 0):
            return self._next_poll_ns
        ctx = self._ctx
        band = None if ctx is None else ctx.wristband
        next_event = None if band is None or self._take_frames else band.next_event_ns()
        return -1 if next_event is None else next_event

    def idle_ticks_skipped(self, last_ns: int) -> None:
        if self._pending or self._active_id >= 0:  # on_tick polled at each of those ticks
            self._next_poll_ns = last_ns + _FAULT_POLL_NS

    def on_tick(self, index: int, tick: Tick, state: np.ndarray, t_ns: int) -> None:
        self._last_index = index
        if tick.prompt is not None:
            self._send(index, tick.prompt, tick.information_gain, t_ns)
        if self._pending or self._active_id >= 0 or t_ns >= self._next_poll_ns:
            self._next_poll_ns = t_ns + _FAULT_POLL_NS
            self._poll(index, t_ns)

    def _send(self, index: int, u: int, gain: Any, t_ns: int) -> None:
        ctx = self._ctx
        if ctx is None or ctx.wristband is None:
            raise FeedbackError("the haptic channel got a tick before start(); start it first")
        seq = self._seq
        self._seq += 1
        cue = HapticCue(
            ctx.prompt_ids[u],
            ctx.prompt_responses[u],
            onset_s=(t_ns - ctx.start_ns) / 1e9,
            duration_s=self._duration_s,
        )
        try:
            cid = ctx.wristband.play(cue)
        except DeviceError as error:
            ctx.write(
                PROMPT,
                t_ns,
                self._payload(ctx, index, seq, u, gain, "failed", False, None, detail=str(error)),
            )
            self._fault(t_ns, "send_failed", str(error), "fault")
            return
        self.sent += 1
        self._pending[cid] = (seq, u, gain, cue, t_ns)

    def _fault(
        self, t_ns: int, code: str, detail: str, status: str, severity: str = "error"
    ) -> None:
        """Record a wristband fault: on /device/status now, and for the ledger at the end."""
        ctx = self._ctx
        if ctx is None or ctx.wristband is None:
            return
        fault: dict[str, Any] = {"code": code, "severity": severity}
        if detail:
            fault["detail"] = detail
        ctx.write(
            DEVICE_STATUS, t_ns, {"device": ctx.wristband.name, "status": status, "faults": [fault]}
        )
        self.faults.append((t_ns, code, detail))

    def _poll(self, index: int, t_ns: int) -> None:
        ctx = self._ctx
        if ctx is None or ctx.wristband is None:
            return
        band = ctx.wristband
        if self._take_frames is not None:
            for frame_ns, frame in self._take_frames():
                ctx.write(WRISTBAND_FRAMES, frame_ns, frame)
        for event in band.poll():
            cid = event.command_id
            entry = self._pending.get(cid)
            if entry is not None:
                seq, u, gain, cue, sent_ns = entry
                since_ns = max(0, event.t_ns - sent_ns)
            if event.kind == "ack" and entry is not None:
                ctx.write(
                    PROMPT,
                    t_ns,
                    self._payload(
                        ctx,
                        index,
                        seq,
                        u,
                        gain,
                        "acknowledged",
                        True,
                        event.latency_ns,
                        latency_ns=event.latency_ns,
                    ),
                )
                self.acknowledged += 1
                self._active_id = cid
                self.active_cue = cue
                self.last_cue = cue
            elif event.kind in ("finished", "preempted") and entry is not None:
                del self._pending[cid]
                ctx.write(
                    PROMPT,
                    t_ns,
                    self._payload(
                        ctx,
                        index,
                        seq,
                        u,
                        gain,
                        event.kind,
                        None,
                        None,
                        latency_ns=since_ns,
                        detail=event.detail,
                    ),
                )
                if event.kind == "finished":
                    self.finished += 1
                if cid == self._active_id:
                    self._active_id = -1
                    self.active_cue = None
            elif event.kind in ("timeout", "failed") and entry is not None:
                del self._pending[cid]
                detail = event.detail or f"prompt {seq} was not acknowledged"
                ctx.write(
                    PROMPT,
                    t_ns,
                    self._payload(
                        ctx,
                        index,
                        seq,
                        u,
                        gain,
                        "failed",
                        False,
                        None,
                        latency_ns=since_ns,
                        detail=detail,
                    ),
                )
                if cid == self._active_id:
                    self._active_id = -1
                    self.active_cue = None
                code = "ack_timeout" if event.kind == "timeout" else "prompt_failed"
                self._fault(t_ns, code, f"prompt {seq}: {detail}", "degraded", "warning")
            elif event.kind == "fault":
                code, _, detail = (event.detail or "fault").partition(": ")
                self._fault(t_ns, code, detail, "degraded" if band.connected else "fault")
            elif event.kind == "status":
                state, _, detail = event.detail.partition(": ")
                ctx.write(
                    DEVICE_STATUS,
                    t_ns,
                    {
                        "device": band.name,
                        "detail": event.detail,
                        "status": "reconnecting" if state == "reconnecting" else "connected",
                    },
                )

    def _end_pending(self, ctx: FeedbackContext) -> None:
        """Record each prompt the device has not reported the end of as pre-empted by the
        trial's end (``detail`` says whether it was playing or not yet acknowledged)."""
        now_ns = ctx.clock.now_ns()
        for cid, (seq, u, gain, _cue, sent_ns) in sorted(self._pending.items()):
            state = "playing" if cid == self._active_id else "not yet acknowledged"
            payload = self._payload(
                ctx,
                self._last_index,
                seq,
                u,
                gain,
                "preempted",
                None,
                None,
                latency_ns=max(0, now_ns - sent_ns),
                detail=f"trial_end: the trial ended while the prompt was {state}",
            )
            ctx.write(PROMPT, now_ns, payload)
        self._pending = {}

    @staticmethod
    def _payload(
        ctx: FeedbackContext,
        index: int,
        seq: int,
        u: int,
        gain: Any,
        event: str,
        ack: bool | None,
        ack_latency_ns: int | None,
        *,
        latency_ns: int | None = None,
        detail: str = "",
    ) -> dict[str, Any]:
        payload = {
            "tick": index,
            "seq": seq,
            "event": event,
            "prompt_id": ctx.prompt_ids[u],
            "prompt_index": u,
            "candidate_ids": ctx.prompt_ids,
            "info_gain_bits": gain if gain is not None else [],
            "pattern": pattern_sent(ctx.prompt_patterns[u]),
            "delivered": True,
            "ack": ack,
            "ack_latency_ns": ack_latency_ns,
        }
        if latency_ns is not None:
            payload["latency_ns"] = latency_ns
        if detail:
            payload["detail"] = detail
        return payload

    def stop(self) -> None:
        """End the trial's haptics: every motor off, and each prompt still pending or playing
        recorded as ``preempted`` by the trial's end, so that every delivered prompt's life
        ends in the file (on a slow machine a pattern may still be playing at the end)."""
        ctx = self._ctx
        if ctx is not None and ctx.wristband is not None and ctx.wristband.connected:
            ctx.wristband.stop_all()
        if ctx is not None:
            self._end_pending(ctx)
        if ctx is not None and self._take_frames is not None:
            for frame_ns, frame in self._take_frames():  # what came before the trial ended
                ctx.write(WRISTBAND_FRAMES, frame_ns, frame)
        self._ctx = None
        self.active_cue = None
        self._active_id = -1
