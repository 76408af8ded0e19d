"""What the live tests share: a Foxglove-protocol test client and a trial with known frames.

:class:`FoxgloveClient` is a small synchronous client of the Foxglove WebSocket protocol (the
subset a viewer uses: advertise/subscribe/message data, client advertise/publish), written here
from the protocol's spec so the tests do not trust labkit's own encoder for what they check.
(Imported as ``live_support``: a name of its own, since every test folder has a ``conftest``.)
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import orjson

REPO = Path(__file__).resolve().parents[2]
HOLOLENS = REPO / "hololens"

#: How long a test waits for something that must happen, seconds. Generous on purpose: the
#: tests wait on events (a frame drawn, a message received) and never on the clock, so a busy
#: machine makes them slower, not red; the deadline only ends a test whose event never comes.
DEADLINE_S = 120.0
DEADLINE_MS = int(DEADLINE_S * 1000)


def wait_until(condition: Callable[[], Any], what: str, timeout_s: float = DEADLINE_S) -> Any:
    """Poll ``condition()`` until it is truthy and return its value; fail saying ``what`` did
    not happen within ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() >= deadline:
            raise AssertionError(f"{what}: not within {timeout_s:.0f} s")
        time.sleep(0.02)


class FoxgloveClient:
    """A synchronous Foxglove WebSocket client for tests."""

    def __init__(self, url: str, subprotocol: str = "foxglove.sdk.v1", **options: Any) -> None:
        from websockets.sync.client import connect

        self._opened = connect(
            url,
            subprotocols=[subprotocol],
            compression=None,
            max_size=None,
            open_timeout=DEADLINE_S,
            **options,
        )
        self.ws = self._opened.__enter__()
        self.channels: dict[str, dict[str, Any]] = {}
        self.subs: dict[int, str] = {}
        self.messages: list[tuple[str, int, bytes]] = []
        self.control: list[dict[str, Any]] = []
        self._next = 0

    def pump(self, timeout: float = 0.5, until: Any = None) -> None:
        """Read what arrives for ``timeout`` seconds (or until ``until()`` is true)."""
        end = time.monotonic() + timeout
        while time.monotonic() < end and not (until and until()):
            try:
                msg = self.ws.recv(timeout=max(0.01, end - time.monotonic()))
            except TimeoutError:
                break
            if isinstance(msg, str):
                obj = orjson.loads(msg)
                self.control.append(obj)
                if obj.get("op") == "advertise":
                    for ch in obj["channels"]:
                        self.channels[ch["topic"]] = ch
            elif msg[0] == 1:
                sub = int.from_bytes(msg[1:5], "little")
                t = int.from_bytes(msg[5:13], "little")
                self.messages.append((self.subs.get(sub, "?"), t, bytes(msg[13:])))

    def pump_until(self, until: Callable[[], Any], what: str) -> None:
        """Read until ``until()`` is true; fail saying ``what`` did not arrive by the deadline."""
        self.pump(DEADLINE_S, until=until)
        if not until():
            raise AssertionError(f"{what}: not within {DEADLINE_S:.0f} s")

    def subscribe(self, *topics: str) -> None:
        self.pump_until(
            lambda: all(t in self.channels for t in topics),
            f"the server's advertisement of {topics}",
        )
        subs = []
        for topic in topics:
            self._next += 1
            self.subs[self._next] = topic
            subs.append({"id": self._next, "channelId": self.channels[topic]["id"]})
        self.ws.send(orjson.dumps({"op": "subscribe", "subscriptions": subs}).decode())

    def advertise(self, channel_id: int, topic: str) -> None:
        self.ws.send(
            orjson.dumps(
                {
                    "op": "advertise",
                    "channels": [
                        {"id": channel_id, "topic": topic, "encoding": "json", "schemaName": topic}
                    ],
                }
            ).decode()
        )

    def publish(self, channel_id: int, value: Any) -> None:
        self.ws.send(b"\x01" + channel_id.to_bytes(4, "little") + orjson.dumps(value))

    def on(self, topic: str) -> list[tuple[int, Any]]:
        return [(t, orjson.loads(d)) for tp, t, d in self.messages if tp == topic]

    def close(self) -> None:
        self._opened.__exit__(None, None, None)


# -- a recorded trial with known AR frames ------------------------------------------------------
#: Goals of the synthetic trial (x, y, z, rotation vector), metres: far apart, so each goal's
#: marker sphere is alone on the screen.
GOALS = ((0.55, -0.35, 0.55, 0, 0, 0), (0.55, 0.35, 0.55, 0, 0, 0), (0.35, 0.0, 0.15, 0, 0, 0))
GOAL_IDS = ("left", "right", "low")
EFFECTOR = (0.3, 0.0, 0.45, 0, 0, 0)
#: The two phases of the trial: a uniform belief, then a confident one (2 s each, 30 Hz).
PHASES = ((1 / 3, 1 / 3, 1 / 3), (0.9, 0.06, 0.04))
PHASE_S = 2.0
FRAME_HZ = 30


def record_phases(path: Path, start_ns: int = 1_800_000_000_000_000_000) -> dict[int, int]:
    """Record the two-phase trial to ``path``; return {frame log_time: phase index}.

    The frames are built by labkit's AR channel (``build_scene_update``), so their colours are
    the mapping's, and recorded by the real ``TrialRecorder``; the trial ends with the channel's
    clear-all deletion and an ``end`` event, as a real trial does.
    """
    import numpy as np

    from labkit.channels import AR_SCENE, TF, TRIAL_EVENTS
    from labkit.feedback.ar import build_scene_update
    from labkit.record.recorder import TrialRecorder

    phase_of: dict[int, int] = {}
    meta = {
        "study": "live-test",
        "participant": "P01",
        "session": 1,
        "condition": "ar",
        "task": "placing",
        "trial": 1,
        "protocol_sha256": "0" * 64,
        "seed": 0,
    }
    with TrialRecorder(path, metadata=meta) as rec:
        rec.write(TRIAL_EVENTS, start_ns, {"event": "start"})
        t = start_ns
        step = 1_000_000_000 // FRAME_HZ
        for phase, belief in enumerate(PHASES):
            for _ in range(int(PHASE_S * FRAME_HZ)):
                t += step
                frame = build_scene_update(
                    t,
                    np.array(EFFECTOR),
                    np.array(GOALS),
                    np.array(belief),
                    GOAL_IDS,
                    orientation=False,
                )
                rec.write(AR_SCENE, t, frame)
                rec.write(
                    TF,
                    t,
                    {
                        "timestamp": {"sec": t // 10**9, "nsec": t % 10**9},
                        "parent_frame_id": "robot_base",
                        "child_frame_id": "end_effector",
                        "translation": dict(zip("xyz", EFFECTOR[:3], strict=True)),
                        "rotation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0},
                    },
                )
                phase_of[t] = phase
        t += step
        rec.write(
            AR_SCENE,
            t,
            {
                "deletions": [
                    {"timestamp": {"sec": t // 10**9, "nsec": t % 10**9}, "type": 1, "id": ""}
                ],
                "entities": [],
            },
        )
        # As labkit.study.trial_messages writes a trial's end: how it ended in data.end_reason.
        rec.write(
            TRIAL_EVENTS,
            t,
            {"event": "end", "detail": "goal_reached", "data": {"end_reason": "goal_reached"}},
        )
    return phase_of
