"""The haptic channel: on each prompt, a squeeze and then the prompt's pattern on the wristband.

When the inference chooses a prompt, the channel sends a
:class:`~labkit.devices.views.HapticCue` to the wristband driver without waiting (patterns are
non-blocking) and then follows the driver's reports on later ticks: the acknowledgement, with
its latency, is recorded on ``/autonomy/prompt`` as an ``acknowledged`` event of the same
``seq`` as the decision; a command never acknowledged is recorded as ``failed``; device faults go
to ``/device/status``. The decision itself is recorded by the trial's
:class:`~labkit.feedback.prompts.PromptLog` (with ``delivered: true`` because this channel is
in the stack).

While a cue plays (from its acknowledgement until the pattern ends) :attr:`HapticChannel.
active_cue` holds it: that is what the participant feels, wherever they look.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from labkit.devices.views import HapticCue
from labkit.errors import DeviceError
from labkit.feedback.channel import (
    FeedbackChannel,
    FeedbackContext,
    FeedbackError,
)
from labkit.feedback.prompts import pattern_sent
from labkit.spec.channels import DEVICE_STATUS, PROMPT

if TYPE_CHECKING:
    from labkit.autonomy import Tick

__all__ = ["HapticChannel"]

# Even without a command in flight, ask the driver for faults this often (session time).
_FAULT_POLL_NS = 100_000_000


class HapticChannel(FeedbackChannel):
    """Sends each prompt to the wristband and records its acknowledgement and latency."""

    id = "haptic"
    delivers_prompts = True

    def __init__(self) -> None:
        self._ctx: FeedbackContext | None = None
        self._seq = 0
        self._pending: dict[int, tuple[int, int, Any, HapticCue]] = {}
        self._active_id = -1
        self._next_poll_ns = 0
        #: The cue the participant feels now, or None.
        self.active_cue: HapticCue | None = None
        #: The latest cue the device started playing (kept after it ended), or None.
        self.last_cue: HapticCue | None = None
        #: Cues sent this trial, and how many the device acknowledged.
        self.sent = 0
        self.acknowledged = 0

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
        self._next_poll_ns = ctx.start_ns
        self._duration_s = ctx.haptic_squeeze_s + ctx.haptic_pattern_s
        self.active_cue = None
        self.last_cue = None
        self.sent = 0
        self.acknowledged = 0

    def on_tick(self, index: int, tick: Tick, state: np.ndarray, t_ns: int) -> None:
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
        cue = HapticCue(ctx.prompt_ids[u], ctx.prompt_responses[u],
                        onset_s=(t_ns - ctx.start_ns) / 1e9, duration_s=self._duration_s)
        try:
            cid = ctx.wristband.play(cue)
        except DeviceError as error:
            ctx.write(PROMPT, t_ns, self._payload(ctx, index, seq, u, gain,
                                                  "failed", False, None))
            ctx.write(DEVICE_STATUS, t_ns, {
                "device": ctx.wristband.name, "status": "fault",
                "faults": [{"code": "send_failed", "detail": str(error), "severity": "error"}],
            })
            return
        self.sent += 1
        self._pending[cid] = (seq, u, gain, cue)

    def _poll(self, index: int, t_ns: int) -> None:
        ctx = self._ctx
        if ctx is None or ctx.wristband is None:
            return
        for event in ctx.wristband.poll():
            cid = event.command_id
            if event.kind == "ack" and cid in self._pending:
                seq, u, gain, cue = self._pending[cid]
                ctx.write(PROMPT, t_ns, self._payload(
                    ctx, index, seq, u, gain, "acknowledged", True, event.latency_ns))
                self.acknowledged += 1
                self._active_id = cid
                self.active_cue = cue
                self.last_cue = cue
            elif event.kind == "timeout" and cid in self._pending:
                seq, u, gain, _ = self._pending.pop(cid)
                ctx.write(PROMPT, t_ns, self._payload(
                    ctx, index, seq, u, gain, "failed", False, None))
                ctx.write(DEVICE_STATUS, t_ns, {
                    "device": ctx.wristband.name, "status": "degraded",
                    "faults": [{"code": "ack_timeout", "severity": "warning",
                                "detail": f"prompt {seq} was not acknowledged"}],
                })
            elif event.kind in ("finished", "preempted"):
                self._pending.pop(cid, None)
                if cid == self._active_id:
                    self._active_id = -1
                    self.active_cue = None
            elif event.kind == "fault":
                ctx.write(DEVICE_STATUS, t_ns, {
                    "device": ctx.wristband.name,
                    "status": "fault" if not ctx.wristband.connected else "degraded",
                    "faults": [{"code": event.detail or "fault", "severity": "error"}],
                })

    @staticmethod
    def _payload(
        ctx: FeedbackContext, index: int, seq: int, u: int, gain: Any, event: str, ack: bool | None,
        latency_ns: int | None,
    ) -> dict[str, Any]:
        return {
            "tick": index, "seq": seq, "event": event, "prompt_id": ctx.prompt_ids[u],
            "prompt_index": u, "candidate_ids": ctx.prompt_ids,
            "info_gain_bits": gain if gain is not None else [],
            "pattern": pattern_sent(ctx.prompt_patterns[u]), "delivered": True,
            "ack": ack, "ack_latency_ns": latency_ns,
        }

    def stop(self) -> None:
        ctx = self._ctx
        self._ctx = None
        self.active_cue = None
        self._active_id = -1
        if ctx is not None and ctx.wristband is not None and ctx.wristband.connected:
            ctx.wristband.stop_all()
