"""``labkit devices check --live``: the page URL and its QR code, the headset's state."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time

import numpy as np
from live_support import DEADLINE_S, FoxgloveClient
from typer.testing import CliRunner

from labkit.cli import app


def test_devices_check_prints_the_page_url_and_a_qr_code() -> None:
    result = CliRunner().invoke(
        app,
        ["devices", "check", "--participant", "sim", "--no-window", "--live", "127.0.0.1:0"],
        env={"COLUMNS": "250"},
    )
    assert result.exit_code == 0, result.output
    [line] = [x for x in result.output.splitlines() if x.startswith("Live: headset page ")]
    url = line.split()[-1]
    assert url.startswith("http://127.0.0.1:") and "?token=" in url
    assert sum("█" in x for x in result.output.splitlines()) > 10  # the QR code
    # The table wraps a long cell at the console's width (which an earlier test in the same
    # process may have set): read the cells' words without the borders and line breaks.
    words = " ".join(re.sub(r"[│┃]", " ", result.output).split())
    assert "AR headset" in words and "not connected yet, not calibrated" in words


def test_devices_check_waits_for_a_headset_and_reports_its_calibration() -> None:
    env = dict(os.environ, COLUMNS="250")
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "labkit",
            "devices",
            "check",
            "--participant",
            "sim",
            "--no-window",
            "--live",
            "127.0.0.1:0",
            "--wait",
            str(int(DEADLINE_S)),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        line = ""
        while not line.startswith("Live: headset page "):
            line = proc.stdout.readline()
            assert line, proc.stderr.read()
        page = line.split()[-1]
        headset = FoxgloveClient(page.replace("http://", "ws://").replace("/?token", "/ws?token"))
        headset.pump(0.3)
        headset.advertise(1, "/ar/rendered")
        headset.advertise(2, "/ar/calibration")
        time.sleep(0.3)
        robot = np.array([[0.3, -0.3, 0.2], [0.6, 0.2, 0.2], [0.4, 0.0, 0.7]])
        headset.publish(
            2,
            {
                "robot_points": robot.tolist(),
                "headset_points": (robot + np.array([0.1, 1.0, -0.5])).tolist(),
            },
        )
        out, err = proc.communicate(timeout=3 * DEADLINE_S)
        headset.close()
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, out + err
    assert "connected, calibrated (RMS 0.0 mm)" in out
