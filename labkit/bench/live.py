"""The live server's cost to the 1 kHz loop, and the overlay's publish → render latency.

Four measurements, each printed as a table row:

* ``offer``: what publishing adds to the loop thread per control tick — a trial recorder's
  ``write_many`` of one tick's six messages through :class:`~labkit.live.tap.LiveTap` into a
  running :class:`~labkit.live.server.LiveServer` with a Foxglove client subscribed to every
  channel, against the same call on the recorder alone;
* ``loop``: the wall-clock trial loop (``labkit bench loop``'s Placing trial in AR+Haptic, every
  stream recorded) without and with the live server and a subscribed client: tick lateness;
* ``latency``: publish → render → echo round trip of AR frames at 30 Hz on loopback, as the
  headset page in Debian's Chromium reports it on ``/ar/rendered`` (needs ``/usr/bin/chromium``
  and the ``playwright`` package, the test extra; otherwise that row says why it is missing);
* ``stalled``: while a second client is subscribed and never reads, what share of a 30 Hz AR
  stream the headset page receives and draws, and its frames drawn per second (the same
  Chromium). These depend on the machine and its load, which is why the tests
  (``tests/live/``) do not assert them: they only require the newest frame to arrive and be
  drawn.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
import threading
import time
from collections.abc import Iterator
from typing import Any

import numpy as np

from labkit.feedback.ar import build_scene_update
from labkit.live.server import LiveServer
from labkit.preflight.loop_run import run_loop

__all__ = ["CHROMIUM", "CHROMIUM_ARGS", "main"]

#: Debian's Chromium, driven by Playwright's Python package (no browser download).
CHROMIUM = "/usr/bin/chromium"
#: The launch flags that work here (DEVICES.md): no GPU, no network chatter, no sandbox (root).
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


class _NullRecorder:
    def write(self, topic: str, t: int, payload: Any) -> None:
        pass

    def write_many(self, t: int, messages: Any) -> None:
        pass


def _viewer(url: str, stop: threading.Event) -> threading.Thread:
    """A Foxglove client subscribed to every channel, reading until ``stop``."""
    import orjson
    from websockets.sync.client import connect
    from websockets.typing import Subprotocol

    def run() -> None:
        with connect(url, subprotocols=[Subprotocol("foxglove.sdk.v1")], max_size=None) as ws:
            subscribed = False
            while not stop.is_set():
                try:
                    msg = ws.recv(timeout=0.1)
                except TimeoutError:
                    continue
                if isinstance(msg, str) and not subscribed:
                    obj = orjson.loads(msg)
                    if obj.get("op") == "advertise":
                        subs = [
                            {"id": k, "channelId": c["id"]} for k, c in enumerate(obj["channels"])
                        ]
                        ws.send(orjson.dumps({"op": "subscribe", "subscriptions": subs}).decode())
                        subscribed = True

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    return thread


def _tick(i: int) -> tuple[tuple[str, dict[str, Any]], ...]:
    s = np.zeros(6)
    return (
        ("/joystick", {"tick": i, "axes": [0.0, 1.0], "buttons": [0], "a_h": s}),
        ("/robot/state", {"tick": i, "state": s, "position_m": s[:3]}),
        ("/autonomy/belief", {"tick": i, "belief": np.full(8, 0.125), "updated": True}),
        ("/autonomy/assistance", {"tick": i, "a_h": s, "a_r": s, "a": s, "alpha": 0.4}),
        ("/autonomy/criticality", {"tick": i, "C": 0.01, "sigma": 0.02, "critical": False}),
        ("/control/tick", {"tick": i, "scheduled_ns": i, "actual_ns": i, "lateness_ns": 0}),
    )


def offer_cost(ticks: int) -> dict[str, float]:
    """ns per tick on the loop thread: recorder alone vs through the tap to a live server."""

    stop = threading.Event()
    with LiveServer(port=0) as live:
        viewer = _viewer(live.ws_url, stop)
        time.sleep(0.5)
        plain, tapped = _NullRecorder(), live.tap(_NullRecorder())
        out = {}
        for name, rec in (("recorder", plain), ("tap", tapped)):
            samples = np.empty(ticks)
            perf = time.perf_counter_ns
            for i in range(ticks):
                msgs = _tick(i)
                t0 = perf()
                rec.write_many(i, msgs)
                samples[i] = perf() - t0
                if i % 1000 == 0:
                    time.sleep(0.001)  # the publisher runs as it would beside a 1 kHz loop
            out[f"{name}_p50"], out[f"{name}_p99"] = np.percentile(samples, [50, 99])
            out[f"{name}_max"] = float(samples.max())
        out["published"] = float(sum(live.published.values()))
        stop.set()
        viewer.join(timeout=5)
    return out


def loop_lateness(duration_s: float) -> dict[str, dict[str, Any]]:
    """The bench loop's lateness without and with a live server and a subscribed client."""

    out = {"without": run_loop(duration_s).result.lateness}
    stop = threading.Event()
    with LiveServer(port=0) as live:
        viewer = _viewer(live.ws_url, stop)
        time.sleep(0.5)
        out["with"] = run_loop(duration_s, wrap_recorder=live.tap).result.lateness
        published = dict(live.published)
        stop.set()
        viewer.join(timeout=5)
    out["published"] = published
    return out


def _browser_missing() -> str | None:
    if not os.path.exists(CHROMIUM):
        return f"{CHROMIUM} missing (apt-get install chromium)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the playwright package is missing (pip install -e '.[test]')"
    return None


@contextlib.contextmanager
def _headset_page(url: str) -> Iterator[Any]:
    """The headset page at ``url`` in a fresh headless Chromium profile, connected."""
    from playwright.sync_api import sync_playwright

    profile = tempfile.mkdtemp(prefix="labkit-bench-chromium-")
    try:
        with sync_playwright() as p:
            context = p.chromium.launch_persistent_context(
                profile,
                executable_path=CHROMIUM,
                args=CHROMIUM_ARGS,
                headless=True,
                viewport={"width": 800, "height": 600},
                timeout=120_000,
            )
            try:
                page = context.pages[0] if context.pages else context.new_page()
                page.goto(url, timeout=120_000)
                page.wait_for_function(
                    "window.labkitAR && window.labkitAR.connected", timeout=120_000
                )
                yield page
            finally:
                context.close()
    finally:
        shutil.rmtree(profile, ignore_errors=True)


_GOALS = np.array(
    [
        [0.55, -0.35, 0.55, 0, 0, 0],
        [0.55, 0.35, 0.55, 0, 0, 0],
        [0.35, 0.0, 0.15, 0, 0, 0],
        [0.6, 0.0, 0.3, 0, 0, 0],
    ]
)


def _stream(live: Any, duration_s: float) -> tuple[int, int]:
    """AR frames at 30 Hz for ``duration_s``; (frames offered, log time of the last)."""

    end = time.monotonic() + duration_s
    frames, t = 0, 0
    while time.monotonic() < end:
        t = time.time_ns()
        belief = np.random.default_rng(frames).dirichlet(np.ones(4))
        live.offer(
            "/ar/scene",
            t,
            build_scene_update(
                t,
                np.array([0.3, 0, 0.45, 0, 0, 0]),
                _GOALS,
                belief,
                ("a", "b", "c", "d"),
                orientation=False,
            ),
        )
        frames += 1
        time.sleep(1 / 30)
    return frames, t


def render_latency(duration_s: float) -> dict[str, float] | str:
    """Round trips publish → render in Chromium → echo, ms; or why it could not run."""
    missing = _browser_missing()
    if missing:
        return missing

    with LiveServer(port=0) as live:
        with _headset_page(live.page_url):
            frames, _ = _stream(live, duration_s)
            time.sleep(0.5)
        trips = np.asarray(live.round_trips_ns, dtype=float) / 1e6
    if trips.size == 0:
        return "no frame was echoed"
    p50, p99 = np.percentile(trips, [50, 99])
    return {
        "frames": frames,
        "echoed": int(trips.size),
        "p50": p50,
        "p99": p99,
        "max": float(trips.max()),
    }


def stalled_client(duration_s: float) -> dict[str, float] | str:
    """The page's share of a 30 Hz stream received and drawn while another client stalls."""
    missing = _browser_missing()
    if missing:
        return missing
    import orjson
    from websockets.sync.client import connect
    from websockets.typing import Subprotocol

    counts = "[window.labkitAR.framesReceived, window.labkitAR.framesRendered]"
    with (
        LiveServer(port=0) as live,
        connect(live.ws_url, subprotocols=[Subprotocol("foxglove.sdk.v1")], max_size=None) as ws,
    ):
        while True:  # subscribe to the scene, then never read again
            obj = orjson.loads(ws.recv(timeout=60))
            if obj.get("op") == "advertise":
                scene = next(c for c in obj["channels"] if c["topic"] == "/ar/scene")
                ws.send(
                    orjson.dumps(
                        {"op": "subscribe", "subscriptions": [{"id": 1, "channelId": scene["id"]}]}
                    ).decode()
                )
                break
        with _headset_page(live.page_url) as page:
            deadline = time.monotonic() + 60
            while live.subscribers("/ar/scene") < 2 and time.monotonic() < deadline:
                time.sleep(0.05)
            start = page.evaluate(counts)
            began = time.monotonic()
            frames, last = _stream(live, duration_s)
            page.wait_for_function(
                "(t) => window.labkitAR.lastLogTimeNs === t", arg=str(last), timeout=120_000
            )
            took = time.monotonic() - began
            end = page.evaluate(counts)
        dropped = live.status().dropped
    received, rendered = end[0] - start[0], end[1] - start[1]
    return {
        "frames": frames,
        "received": received,
        "rendered": rendered,
        "fps": rendered / took,
        "dropped": dropped,
    }


def main(quick: bool) -> None:
    """Print the three rows."""
    ticks = 5_000 if quick else 50_000
    loop_s = 5.0 if quick else 60.0
    latency_s = 5.0 if quick else 30.0
    stalled_s = 3.0 if quick else 10.0
    print(
        "labkit bench live — the live server beside the 1 kHz loop (loopback, one "
        "Foxglove client subscribed to every channel)"
    )
    cost = offer_cost(ticks)
    print(
        f"offer    write_many of one tick (6 messages), ns: recorder alone p50 "
        f"{cost['recorder_p50']:.0f} p99 {cost['recorder_p99']:.0f}; through the tap p50 "
        f"{cost['tap_p50']:.0f} p99 {cost['tap_p99']:.0f} max {cost['tap_max']:.0f} "
        f"({ticks} ticks; {cost['published']:.0f} messages published off the loop thread)"
    )
    lat = loop_lateness(loop_s)
    for name in ("without", "with"):
        row = lat[name]
        print(
            f"loop     {name:<8} live: lateness ms p50 {row['p50_ns'] / 1e6:.3f}  p99 "
            f"{row['p99_ns'] / 1e6:.3f}  p99.9 {row['p999_ns'] / 1e6:.3f}  max "
            f"{row['max_ns'] / 1e6:.3f}  > 5 ms {row['over_5ms']}  ({row['ticks']} ticks, "
            f"{loop_s:.0f} s)"
        )
    published = lat["published"]
    print(
        f"         published live during the trial: {published.get('/ar/scene', 0)} scene "
        f"frames, {published.get('/autonomy/belief', 0)} belief samples, "
        f"{sum(published.values())} messages in all"
    )
    trips = render_latency(latency_s)
    if isinstance(trips, str):
        print(f"latency  not measured: {trips}")
    else:
        print(
            f"latency  publish → render (Chromium, SwiftShader) → echo, ms: p50 "
            f"{trips['p50']:.1f}  p99 {trips['p99']:.1f}  max {trips['max']:.1f}  "
            f"({trips['echoed']} of {trips['frames']} frames echoed at 30 Hz)"
        )
    stalled = stalled_client(stalled_s)
    if isinstance(stalled, str):
        print(f"stalled  not measured: {stalled}")
    else:
        sent, got, drew = stalled["frames"], stalled["received"], stalled["rendered"]
        print(
            f"stalled  with a second client subscribed and never reading: the page received "
            f"{got:.0f} of {sent:.0f} frames ({100 * got / sent:.0f} %) and drew {drew:.0f} "
            f"({100 * drew / sent:.0f} %, {stalled['fps']:.1f} frames/s); "
            f"{stalled['dropped']:.0f} frames dropped for the stalled client"
        )
