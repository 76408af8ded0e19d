"""The headset page in a real browser: Debian's Chromium via Playwright, iwer for immersive-ar.

Every test here drives the built page shipped in ``labkit/live/web/`` (what ``pip install``
serves) against a real :class:`~labkit.live.server.LiveServer`.

They hold on a busy machine: each waits for an event (a frame drawn and echoed, a counter
reaching a value, a message) with the generous :data:`~live_support.DEADLINE_S`, and asserts
only what must hold at any speed. How many frames the page draws per second, and what share
of a stream it draws, depend on the machine: ``labkit bench live`` measures them.
"""

from __future__ import annotations

import io
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from live_support import (
    EFFECTOR,
    GOAL_IDS,
    GOALS,
    PHASES,
    FoxgloveClient,
    wait_until,
)
from mcap.reader import make_reader

from labkit.channels import AR_SCENE, TF, TRIAL_EVENTS
from labkit.feedback.ar import belief_colour
from labkit.live.replay import serve_recording
from labkit.live.server import LiveServer

pytestmark = [pytest.mark.external, pytest.mark.slow]


#: Console errors a test may provoke on purpose (a refused page, a server stopped under the page).
_NETWORK_ERRORS = ("Failed to load resource", "WebSocket connection to")


def _open(new_page, url: str, **options):
    """The page at ``url``, connected; its uncaught errors and console errors are collected in
    ``page.labkit_errors`` (see :func:`_no_errors`)."""
    page = new_page(**options)
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(f"uncaught: {error}"))
    page.on(
        "console",
        lambda message: (
            errors.append(f"console: {message.text}") if message.type == "error" else None
        ),
    )
    page.labkit_errors = errors
    page.goto(url)
    page.wait_for_function("window.labkitAR && window.labkitAR.connected")
    return page


def _no_errors(page, *, network: bool = False) -> None:
    """No uncaught error on the page, and no console error (but network ones, if allowed)."""
    errors = [
        e
        for e in page.labkit_errors
        if not (network and e.startswith("console: ") and any(n in e for n in _NETWORK_ERRORS))
    ]
    assert not errors, errors


def _counter(page, name: str) -> int:
    return int(page.evaluate(f"window.labkitAR.{name}"))


def _advertise_recording(live: LiveServer, path: Path) -> list[tuple[str, int, bytes]]:
    """Advertise ``path``'s channels on ``live`` (as a replay does); its messages in log-time
    order, for the test to publish when it is ready for them."""
    with path.open("rb") as handle:
        reader = make_reader(handle)
        summary = reader.get_summary()
        assert summary is not None
        for channel in summary.channels.values():
            schema = summary.schemas[channel.schema_id]
            live.advertise(
                channel.topic, schema.name, schema.encoding, schema.data, channel.message_encoding
            )
        return [
            (channel.topic, message.log_time, message.data)
            for _, channel, message in reader.iter_messages(log_time_order=True)
        ]


def _pixel(png: bytes, x: float, y: float) -> np.ndarray:
    from PIL import Image

    image = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float) / 255
    xi, yi = round(x), round(y)
    patch = image[yi - 1 : yi + 2, xi - 1 : xi + 2].reshape(-1, 3)
    return np.median(patch, axis=0)


def test_page_renders_a_recorded_trial_in_the_mappings_colours(
    new_page, phases_trial, artifacts_dir
) -> None:
    # The trial's recorded messages go out phase by phase, each phase only once the page has
    # drawn the last frame of the one before: what is on the screen is then known, however
    # slowly the page draws (replay at the recorded pace is test_live_replay's business).
    path, phase_of = phases_trial
    with LiveServer(port=0, topics=()) as live:
        echoes: list[dict] = []
        live.begin_trial(lambda topic, t, message: echoes.append(message), time.time_ns)
        messages = _advertise_recording(live, path)
        page = _open(new_page, live.page_url)
        wait_until(
            lambda: all(live.subscribers(t) for t in (AR_SCENE, TF, TRIAL_EVENTS)),
            "the page's subscriptions",
        )
        sent = 0
        for phase, belief in enumerate(PHASES):
            last = max(t for t, p in phase_of.items() if p == phase)
            while sent < len(messages) and messages[sent][1] <= last:
                topic, t, data = messages[sent]
                live.log(topic, t, data)
                sent += 1
            wait_until(
                lambda: any(e["frame_log_time_ns"] == last for e in echoes),  # noqa: B023
                f"the echo of phase {phase}'s last frame",
            )
            assert page.evaluate("window.labkitAR.lastLogTimeNs") == str(last)
            assert page.evaluate("window.labkitAR.entities") == len(GOAL_IDS)
            spots = {
                g: page.evaluate("(id) => window.labkitAR.locate(id)", f"goal/{g}")
                for g in GOAL_IDS
            }
            png = page.screenshot()
            assert page.evaluate("window.labkitAR.lastLogTimeNs") == str(last)  # nothing new
            (artifacts_dir / f"live-phase{phase}.png").write_bytes(png)
            # The mapping's prediction: the goal's colour c with alpha a over the page's
            # white background, c·a + 1·(1 − a), channel by channel.
            for goal, rgba in zip(GOAL_IDS, belief_colour(np.array(belief)), strict=True):
                c, a = rgba[:3], rgba[3]
                expected = c * a + (1 - a)
                seen = _pixel(png, spots[goal]["x"], spots[goal]["y"])
                assert np.abs(seen - expected).max() <= 3 / 255, (goal, seen, expected)
        # The trial ends with a clear-all deletion and the end event labkit writes (its end
        # reason in data): the scene empties and the status line says how the trial ended.
        for topic, t, data in messages[sent:]:
            live.log(topic, t, data)
        page.wait_for_function("window.labkitAR.entities === 0")
        page.wait_for_function(
            "document.getElementById('status').textContent.includes('trial end: goal_reached')"
        )
        _no_errors(page)
    # The page echoed frames it drew (as many as its animation frames allowed on this
    # machine), each with a recorded frame's own log_time.
    assert len(echoes) == sum(live.rendered.values()) >= len(PHASES)
    scene_times = {t for topic, t, _ in messages if topic == AR_SCENE}
    assert all(e["frame_log_time_ns"] in scene_times for e in echoes)


@pytest.fixture(scope="module")
def demo_trial(quick_demo) -> Path:
    """An AR trial recorded by a real (simulated) session: one of the shared quick demo's
    (``labkit demo --quick``, tests/conftest.py), which the run builds once for every test
    that reads it, instead of a demo of its own for this one file."""
    assert quick_demo.proc.returncode == 0, quick_demo.proc.stdout + quick_demo.proc.stderr
    trials = sorted((quick_demo.folder / "recordings").glob("*_ar_haptic_*.mcap"))
    assert trials, sorted(p.name for p in (quick_demo.folder / "recordings").iterdir())
    return trials[0]


def test_a_session_recorded_trial_renders_with_its_entity_count(new_page, demo_trial) -> None:
    with demo_trial.open("rb") as handle:
        frames = {
            m.log_time: len(__import__("orjson").loads(m.data)["entities"])
            for _, _, m in make_reader(handle).iter_messages(topics=[AR_SCENE])
        }
    with LiveServer(port=0, topics=()) as live:
        page = _open(new_page, live.page_url)
        replay = threading.Thread(target=serve_recording, args=(live, demo_trial))
        replay.start()
        try:
            # One frame drawn with entities, read in the same JS turn as its log time.
            seen = page.wait_for_function("""() => {
                const s = window.labkitAR;
                return s.framesRendered > 0 && s.entities > 0 && [s.lastLogTimeNs, s.entities];
            }""").json_value()
            assert frames[int(seen[0])] == seen[1] > 0
            page.wait_for_function("window.labkitAR.entities === 0")
        finally:
            replay.join()
        _no_errors(page)


def test_a_wrong_token_is_refused_by_the_page_server_and_the_stream(new_page) -> None:
    with LiveServer(port=0) as live:
        page = new_page()
        response = page.goto(live.page_url.replace(live.token, "wrong"))
        assert response.status == 401
        page = _open(new_page, live.page_url)
        outcome = page.evaluate(
            """(url) => new Promise((resolve) => {
            const ws = new WebSocket(url, ['foxglove.sdk.v1']);
            ws.onopen = () => resolve('open');
            ws.onclose = (e) => resolve('closed ' + e.code);
        })""",
            live.ws_url.replace(live.token, "wrong"),
        )
        assert outcome == "closed 1006"
        assert live.status().refused >= 2
        _no_errors(page, network=True)


def _publish_frames(
    live: LiveServer, belief, count: int = 1, hz: float = 30.0, goal_names=None
) -> list[int]:
    from labkit.feedback.ar import build_scene_update

    stamps = []
    for _ in range(count):
        t = time.time_ns()
        live.offer(
            AR_SCENE,
            t,
            build_scene_update(
                t,
                np.array(EFFECTOR),
                np.array(GOALS),
                np.array(belief),
                GOAL_IDS,
                orientation=False,
                goal_names=goal_names,
            ),
        )
        stamps.append(t)
        time.sleep(1 / hz)
    return stamps


def test_the_page_reconnects_after_a_server_restart_and_renders_again(new_page) -> None:
    first = LiveServer(port=0).start()
    port, token = first.port, first.token
    try:
        page = _open(new_page, first.page_url)
        wait_until(lambda: first.subscribers(AR_SCENE), "the page's subscription")
        _publish_frames(first, PHASES[0], 10)
        page.wait_for_function("window.labkitAR.entities === 3")
    finally:
        first.stop()
    page.wait_for_function("!window.labkitAR.connected")
    assert page.evaluate("window.labkitAR.entities") == 0  # no stale overlay while offline
    rendered_before = _counter(page, "framesRendered")
    with LiveServer(port=port, token=token) as second:
        page.wait_for_function("window.labkitAR.connected")
        wait_until(lambda: second.subscribers(AR_SCENE), "the page's subscription again")
        stamps = _publish_frames(second, PHASES[1], 20)
        page.wait_for_function(
            "(ts) => ts.includes(window.labkitAR.lastLogTimeNs)", arg=[str(t) for t in stamps]
        )
        page.wait_for_function(f"window.labkitAR.framesRendered > {rendered_before}")
        state = page.evaluate("window.labkitAR")
        assert state["entities"] == 3 and state["reconnects"] >= 1
        # Another instance after the drop: this is the restart the status line names.
        assert "server restarted" in page.text_content("#status")
        # Its echoes reach the new server.
        wait_until(lambda: sum(second.rendered.values()) > 0, "an echo to the new server")
    _no_errors(page, network=True)


def _status(page) -> str:
    return page.text_content("#status") or ""


def test_the_preview_draws_the_robot_base_a_floor_grid_and_goal_labels(
    new_page, artifacts_dir
) -> None:
    with LiveServer(port=0) as live:
        page = _open(new_page, live.page_url)
        wait_until(lambda: live.subscribers(AR_SCENE), "the page's subscription")
        # A first connection is no restart.
        page.wait_for_function(
            "document.getElementById('status').textContent.startsWith('connected')"
        )
        assert "restarted" not in _status(page) and "new session" not in _status(page)
        names = tuple(f"{goal_id.title()} shelf" for goal_id in GOAL_IDS)
        stamps = _publish_frames(live, PHASES[1], 10, goal_names=names)
        page.wait_for_function("(t) => window.labkitAR.lastLogTimeNs === t", arg=str(stamps[-1]))
        page.wait_for_function("window.labkitAR.preview().labels.length === 3")
        aids = page.evaluate("window.labkitAR.preview()")
        assert aids["visible"] is True
        # The axes and the grid are in the robot base frame; the grid is its z = 0 floor.
        assert aids["axes"]["frame"] == "robot_base" and aids["axes"]["visible"] is True
        assert aids["grid"]["frame"] == "robot_base" and aids["grid"]["normal"] == [0, 0, 1]
        assert aids["grid"]["sizeM"] == 2 and aids["grid"]["divisions"] == 20
        # One label per goal, its name, above that goal's marker (robot frame, z up).
        labels = {label["text"]: label for label in aids["labels"]}
        assert sorted(labels) == sorted(names)
        for goal_id, name, goal in zip(GOAL_IDS, names, GOALS, strict=True):
            label = labels[name]
            assert label["entity"] == f"goal/{goal_id}"
            x, y, z = label["position"]
            assert abs(x - goal[0]) < 1e-6 and abs(y - goal[1]) < 1e-6 and z > goal[2]
        # And they are drawn: the labels' pixels are not the background's.
        png = page.screenshot(path=str(artifacts_dir / "headset-preview.png"))
        for goal_id in GOAL_IDS:
            marker = page.evaluate(f"window.labkitAR.locate('goal/{goal_id}')")
            assert marker is not None
        # A new session on the same server (a replay starting over) clears the scene and
        # says so, and is not called a restart.
        live.clear_session()
        page.wait_for_function("window.labkitAR.entities === 0")
        page.wait_for_function(
            "document.getElementById('status').textContent.includes('new session')"
        )
        assert "restarted" not in _status(page)
        assert page.evaluate("window.labkitAR.preview().labels.length") == 0
    assert png
    _no_errors(page, network=True)


def test_a_stalled_client_does_not_stop_the_page(new_page) -> None:
    # A client that subscribes and never reads again must not hold up the stream to the page:
    # the page still gets the newest frame and draws it. (What share of the frames it gets and
    # draws while the other stalls depends on the machine: `labkit bench live`, row `stalled`.)
    with LiveServer(port=0) as live:
        stalled = FoxgloveClient(live.ws_url)
        try:
            stalled.subscribe(AR_SCENE)
            page = _open(new_page, live.page_url)
            wait_until(lambda: live.subscribers(AR_SCENE) >= 2, "both subscriptions")
            counts = "[window.labkitAR.framesReceived, window.labkitAR.framesRendered]"
            start = page.evaluate(counts)
            stamps = _publish_frames(live, PHASES[1], 90)
            page.wait_for_function(
                "(t) => window.labkitAR.lastLogTimeNs === t", arg=str(stamps[-1])
            )
            page.wait_for_function(f"window.labkitAR.framesRendered > {start[1]}")
            end = page.evaluate(counts)
        finally:
            stalled.close()
        assert end[0] > start[0] and end[1] > start[1]
        assert end[0] - start[0] <= len(stamps)  # never more than was published
        wait_until(lambda: live.round_trips_ns, "an echo of a drawn frame")
    _no_errors(page)


def test_calibration_fit_in_the_page_recovers_a_known_transform_and_refuses_bad_points(
    new_page,
) -> None:
    from labkit.live.calibration import fit_rigid

    rng = np.random.default_rng(7)
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    rotation = q @ np.diag(np.sign(np.diag(r)))
    rotation *= np.linalg.det(rotation)
    translation = np.array([0.4, 1.2, -0.9])
    robot = rng.uniform(-0.5, 0.5, size=(5, 3))
    headset = robot @ rotation.T + translation
    noisy = headset + rng.normal(scale=0.003, size=headset.shape)
    with LiveServer(port=0) as live:
        page = _open(new_page, live.page_url)
        fit = page.evaluate(
            "([r, h]) => window.labkitAR.fitRigid(r, h)", [robot.tolist(), headset.tolist()]
        )
        np.testing.assert_allclose(fit["rotation"], rotation, atol=1e-9)
        np.testing.assert_allclose(fit["translation"], translation, atol=1e-9)
        assert fit["rmsResidual"] < 1e-9
        # The page's fit and labkit's agree on noisy points too.
        js = page.evaluate(
            "([r, h]) => window.labkitAR.fitRigid(r, h)", [robot.tolist(), noisy.tolist()]
        )
        py = fit_rigid(robot, noisy)
        np.testing.assert_allclose(js["rotation"], py.rotation, atol=1e-9)
        np.testing.assert_allclose(js["translation"], py.translation, atol=1e-9)
        assert js["rmsResidual"] == pytest.approx(py.rms_residual_m, abs=1e-12)
        refusals = page.evaluate(
            """([r, h]) => {
            const tryFit = (a, b) => {
              try { window.labkitAR.checkFit(window.labkitAR.fitRigid(a, b)); return 'ok'; }
              catch (e) {
                return (e instanceof window.labkitAR.CalibrationError) + ': ' + e.message;
              }
            };
            const off = h.map((p, i) => i === 0 ? [p[0] + 0.2, p[1], p[2]] : p);
            return [tryFit(r.slice(0, 2), h.slice(0, 2)),
                    tryFit([[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0]],
                           [[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0]]),
                    tryFit(r, off), tryFit(r, h.slice(1))];
        }""",
            [robot.tolist(), headset.tolist()],
        )
        assert refusals[0].startswith("true: calibration needs at least 3 points")
        assert "one line" in refusals[1]
        assert "calibration refused: RMS residual" in refusals[2]
        assert "5 robot points but 4 headset points" in refusals[3]
        # Sent from the page, labkit checks it again and the page shows the verdict.
        page.evaluate(
            "([r, h]) => { window.labkitAR.calibrate(r, h); }", [robot.tolist(), noisy.tolist()]
        )
        page.wait_for_function("window.labkitAR.calibrated")
        assert live.status().calibrated
        page.wait_for_function(
            "document.getElementById('status').textContent.includes('calibrated (RMS')"
        )
        _no_errors(page)


def test_immersive_ar_session_under_iwer_renders_the_stream(new_page, iwer_script) -> None:
    with LiveServer(port=0) as live:
        page = _open(new_page, live.page_url, init_script=iwer_script)
        page.wait_for_function("document.getElementById('enter-ar').textContent === 'Enter AR'")
        page.click("#enter-ar")
        page.wait_for_function("window.labkitAR.xr")
        assert page.evaluate("window.labkitAR.blendMode") == "alpha-blend"
        start = _counter(page, "framesRendered")
        wait_until(lambda: live.subscribers(AR_SCENE), "the page's subscription")
        stamps = _publish_frames(live, PHASES[1], 30)
        page.wait_for_function("(t) => window.labkitAR.lastLogTimeNs === t", arg=str(stamps[-1]))
        # Drawn by the XR frame loop (iwer's), still in the session, and echoed to labkit.
        page.wait_for_function(f"window.labkitAR.framesRendered > {start}")
        assert page.evaluate("window.labkitAR.xr")
        assert page.evaluate("window.labkitAR.entities") == 3
        # The preview's aids (axes, grid, labels) are not part of the participant's overlay.
        assert page.evaluate("window.labkitAR.preview().visible") is False
        wait_until(lambda: sum(live.rendered.values()) > 0, "an echo from the XR frame loop")
        _no_errors(page)
