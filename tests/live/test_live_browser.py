"""The headset page in a real browser: Debian's Chromium via Playwright, iwer for immersive-ar.

Every test here drives the built page shipped in ``labkit/live/web/`` (what ``pip install``
serves) against a real :class:`~labkit.live.server.LiveServer`.
"""

from __future__ import annotations

import io
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from live_support import EFFECTOR, GOAL_IDS, GOALS, PHASES, FoxgloveClient
from mcap.reader import make_reader

from labkit.feedback.ar import belief_colour
from labkit.live.replay import serve_recording
from labkit.live.server import LiveServer
from labkit.spec.channels import AR_SCENE

pytestmark = [pytest.mark.external, pytest.mark.slow]


def _open(new_page, url: str, **options):
    page = new_page(**options)
    page.goto(url)
    page.wait_for_function("window.labkitAR && window.labkitAR.connected", timeout=15_000)
    return page


def _pixel(png: bytes, x: float, y: float) -> np.ndarray:
    from PIL import Image

    image = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float) / 255
    xi, yi = round(x), round(y)
    patch = image[yi - 1:yi + 2, xi - 1:xi + 2].reshape(-1, 3)
    return np.median(patch, axis=0)


def test_page_renders_a_replayed_trial_in_the_mappings_colours(new_page, phases_trial,
                                                              artifacts_dir) -> None:
    path, phase_of = phases_trial
    with LiveServer(port=0, topics=()) as live:
        echoes: list[dict] = []
        live.begin_trial(lambda topic, t, message: echoes.append(message), time.time_ns)
        page = _open(new_page, live.page_url)
        replay = threading.Thread(target=serve_recording, args=(live, path))
        replay.start()
        try:
            for phase, belief in enumerate(PHASES):
                # Wait for a frame of this phase to be rendered, then look at its pixels.
                page.wait_for_function(
                    "(ts) => ts.includes(window.labkitAR.lastLogTimeNs) && "
                    "window.labkitAR.framesRendered > 0",
                    arg=[str(t) for t, p in phase_of.items() if p == phase], timeout=10_000)
                page.wait_for_timeout(100)
                spots = {g: page.evaluate("(id) => window.labkitAR.locate(id)", f"goal/{g}")
                         for g in GOAL_IDS}
                shown = page.evaluate("window.labkitAR.lastLogTimeNs")
                png = page.screenshot()
                after = page.evaluate("window.labkitAR.lastLogTimeNs")
                assert phase_of[int(shown)] == phase_of[int(after)] == phase
                assert page.evaluate("window.labkitAR.entities") == len(GOAL_IDS)
                (artifacts_dir / f"live-phase{phase}.png").write_bytes(png)
                # The mapping's prediction: the goal's colour c with alpha a over the page's
                # white background, c·a + 1·(1 − a), channel by channel.
                for goal, rgba in zip(GOAL_IDS, belief_colour(np.array(belief)), strict=True):
                    c, a = rgba[:3], rgba[3]
                    expected = c * a + (1 - a)
                    seen = _pixel(png, spots[goal]["x"], spots[goal]["y"])
                    assert np.abs(seen - expected).max() <= 3 / 255, (goal, seen, expected)
            # The trial ends with a clear-all deletion and an end event: the scene empties.
            page.wait_for_function("window.labkitAR.entities === 0", timeout=10_000)
        finally:
            replay.join()
        # The page echoed the frames it drew (as many as its animation frames allowed on this
        # machine's software renderer), each with a recorded frame's own log_time.
        assert len(echoes) == sum(live.rendered.values()) >= len(PHASES)
        with path.open("rb") as handle:
            scene_times = {m.log_time for _, _, m in make_reader(handle).iter_messages(
                topics=[AR_SCENE])}
        assert all(e["frame_log_time_ns"] in scene_times for e in echoes)


@pytest.fixture(scope="module")
def demo_trial(tmp_path_factory) -> Path:
    """An AR trial recorded by a real (simulated) session: ``labkit demo --quick``."""
    out = tmp_path_factory.mktemp("demo") / "study"
    result = subprocess.run(
        [sys.executable, "-m", "labkit", "demo", "-n", "1", "--quick", "--out", str(out),
         "--workers", "1"], capture_output=True, text=True, timeout=300)
    trials = sorted((out / "recordings").glob("*_ar_haptic_*.mcap"))
    assert trials, result.stderr
    return trials[0]


def test_a_session_recorded_trial_renders_with_its_entity_count(new_page, demo_trial) -> None:
    with demo_trial.open("rb") as handle:
        frames = {m.log_time: len(__import__("orjson").loads(m.data)["entities"])
                  for _, _, m in make_reader(handle).iter_messages(topics=[AR_SCENE])}
    with LiveServer(port=0, topics=()) as live:
        page = _open(new_page, live.page_url)
        replay = threading.Thread(target=serve_recording, args=(live, demo_trial))
        replay.start()
        try:
            page.wait_for_function("window.labkitAR.framesRendered > 5", timeout=15_000)
            seen = page.evaluate("[window.labkitAR.lastLogTimeNs, window.labkitAR.entities]")
            assert frames[int(seen[0])] == seen[1] > 0
            page.wait_for_function("window.labkitAR.entities === 0", timeout=60_000)
        finally:
            replay.join()


def test_a_wrong_token_is_refused_by_the_page_server_and_the_stream(new_page) -> None:
    with LiveServer(port=0) as live:
        page = new_page()
        response = page.goto(live.page_url.replace(live.token, "wrong"))
        assert response.status == 401
        page = _open(new_page, live.page_url)
        outcome = page.evaluate("""(url) => new Promise((resolve) => {
            const ws = new WebSocket(url, ['foxglove.sdk.v1']);
            ws.onopen = () => resolve('open');
            ws.onclose = (e) => resolve('closed ' + e.code);
        })""", live.ws_url.replace(live.token, "wrong"))
        assert outcome == "closed 1006"
        assert live.status().refused >= 2


def _publish_frames(live: LiveServer, belief, count: int = 1, hz: float = 30.0) -> list[int]:
    from labkit.feedback.ar import build_scene_update

    stamps = []
    for _ in range(count):
        t = time.time_ns()
        live.offer(AR_SCENE, t, build_scene_update(t, np.array(EFFECTOR), np.array(GOALS),
                                                   np.array(belief), GOAL_IDS,
                                                   orientation=False))
        stamps.append(t)
        time.sleep(1 / hz)
    return stamps


def test_the_page_reconnects_after_a_server_restart_and_renders_again(new_page) -> None:
    first = LiveServer(port=0).start()
    port, token = first.port, first.token
    try:
        page = _open(new_page, first.page_url)
        _publish_frames(first, PHASES[0], 10)
        page.wait_for_function("window.labkitAR.entities === 3", timeout=10_000)
    finally:
        first.stop()
    page.wait_for_function("!window.labkitAR.connected", timeout=10_000)
    assert page.evaluate("window.labkitAR.entities") == 0  # no stale overlay while offline
    rendered_before = page.evaluate("window.labkitAR.framesRendered")
    with LiveServer(port=port, token=token) as second:
        page.wait_for_function("window.labkitAR.connected", timeout=15_000)
        stamps = _publish_frames(second, PHASES[1], 20)
        page.wait_for_function(
            "(ts) => ts.includes(window.labkitAR.lastLogTimeNs)", arg=[str(t) for t in stamps],
            timeout=10_000)
        state = page.evaluate("window.labkitAR")
        assert state["entities"] == 3 and state["framesRendered"] > rendered_before
        assert state["reconnects"] >= 1
        assert sum(second.rendered.values()) > 0  # its echoes reach the new server


def test_a_stalled_client_does_not_slow_the_page(new_page) -> None:
    with LiveServer(port=0) as live:
        stalled = FoxgloveClient(live.ws_url)
        try:
            stalled.subscribe(AR_SCENE)
            page = _open(new_page, live.page_url)
            time.sleep(0.3)
            counts = "[window.labkitAR.framesReceived, window.labkitAR.framesRendered]"
            start = page.evaluate(counts)
            stamps = _publish_frames(live, PHASES[1], 90)
            page.wait_for_function(
                "(t) => window.labkitAR.lastLogTimeNs === t", arg=str(stamps[-1]),
                timeout=10_000)
            end = page.evaluate(counts)
        finally:
            stalled.close()
        # The page received (nearly) every frame, and drew the newest at each of its own
        # animation frames, while the other client read nothing.
        received, rendered = end[0] - start[0], end[1] - start[1]
        assert received >= 0.95 * len(stamps), received
        assert rendered >= 0.5 * len(stamps), rendered


def test_calibration_fit_in_the_page_recovers_a_known_transform_and_refuses_bad_points(
        new_page) -> None:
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
        fit = page.evaluate("([r, h]) => window.labkitAR.fitRigid(r, h)",
                            [robot.tolist(), headset.tolist()])
        np.testing.assert_allclose(fit["rotation"], rotation, atol=1e-9)
        np.testing.assert_allclose(fit["translation"], translation, atol=1e-9)
        assert fit["rmsResidual"] < 1e-9
        # The page's fit and labkit's agree on noisy points too.
        js = page.evaluate("([r, h]) => window.labkitAR.fitRigid(r, h)",
                           [robot.tolist(), noisy.tolist()])
        py = fit_rigid(robot, noisy)
        np.testing.assert_allclose(js["rotation"], py.rotation, atol=1e-9)
        np.testing.assert_allclose(js["translation"], py.translation, atol=1e-9)
        assert js["rmsResidual"] == pytest.approx(py.rms_residual_m, abs=1e-12)
        refusals = page.evaluate("""([r, h]) => {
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
        }""", [robot.tolist(), headset.tolist()])
        assert refusals[0].startswith("true: calibration needs at least 3 points")
        assert "one line" in refusals[1]
        assert "calibration refused: RMS residual" in refusals[2]
        assert "5 robot points but 4 headset points" in refusals[3]
        # Sent from the page, labkit checks it again and the page shows the verdict.
        page.evaluate("([r, h]) => { window.labkitAR.calibrate(r, h); }",
                      [robot.tolist(), noisy.tolist()])
        page.wait_for_function("window.labkitAR.calibrated", timeout=10_000)
        assert live.status().calibrated
        assert "calibrated (RMS" in page.inner_text("#status")


def test_immersive_ar_session_under_iwer_renders_the_stream(new_page, iwer_script) -> None:
    with LiveServer(port=0) as live:
        page = _open(new_page, live.page_url, init_script=iwer_script)
        page.wait_for_function("document.getElementById('enter-ar').textContent === 'Enter AR'",
                               timeout=30_000)
        page.click("#enter-ar")
        page.wait_for_function("window.labkitAR.xr", timeout=30_000)
        assert page.evaluate("window.labkitAR.blendMode") == "alpha-blend"
        start = page.evaluate("window.labkitAR.framesRendered")
        stamps = _publish_frames(live, PHASES[1], 30)
        page.wait_for_function("(t) => window.labkitAR.lastLogTimeNs === t",
                               arg=str(stamps[-1]), timeout=30_000)
        # Drawn by the XR frame loop (iwer's), echoed to labkit.
        page.wait_for_function(f"window.labkitAR.framesRendered > {start + 5}", timeout=30_000)
        assert page.evaluate("window.labkitAR.entities") == 3
