"""The distractor target is never drawn over the belief panel: a real window, screenshotted.

Observed (issue 12): in the GUI condition the target and the cursor were drawn over the
translucent belief panel at the top right. The game now keeps the target out of the panel's
rectangle (:data:`labkit.devices.distractor.layout.GUI_PANEL`) in every condition. Here the GUI
condition's window opens on a private X server (Xvfb), plays a seeded game up to the frame
where its target comes closest to the panel, and what the X server shows (a screenshot of the
display through Pillow's XCB grab, not pygame's own surface) is checked pixel by pixel: the
panel is there with its bars, the target is drawn beside it, and no target pixel lies inside
it.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from labkit.devices.distractor.screen import (
    BAR_COLOUR,
    TARGET_COLOUR,
    TARGET_ON_COLOUR,
)

_SCRIPT = textwrap.dedent("""
    import json, math, select, sys

    import numpy as np

    from labkit.devices.distractor import DistractorConfig, DistractorGame, DistractorScreen
    from labkit.devices.distractor.layout import GUI_PANEL
    from labkit.devices.views import GuiView

    SIZE = (960, 540)
    GOALS = ("front top upright", "front top side", "back top upright", "back top side",
             "front bottom upright", "front bottom side", "back bottom upright",
             "back bottom side")
    seed = int(sys.argv[1])
    config = DistractorConfig(size_px=SIZE, radius_px=0.05 * SIZE[1], mean_speed=0.15)

    def gap(xy):
        x, y = xy[0] * SIZE[0], xy[1] * SIZE[1]
        dx = max(GUI_PANEL.left * SIZE[0] - x, 0.0, x - GUI_PANEL.right * SIZE[0])
        dy = max(GUI_PANEL.top * SIZE[1] - y, 0.0, y - GUI_PANEL.bottom * SIZE[1])
        return math.hypot(dx, dy) - config.radius_px

    # The first seed from the given one whose target, in two minutes of play, passes within
    # 3 px of the panel, and that frame: the closest call, where an overlap would show.
    while True:
        probe = DistractorGame.from_seed(seed, "window", config=config)
        gaps = [gap(probe.step((0.0, 0.0)).target_xy) for _ in range(60 * 120)]
        k = int(np.argmin(gaps))
        if gaps[k] < 3.0:
            break
        seed += 1
    game = DistractorGame.from_seed(seed, "window", config=config)
    with DistractorScreen(game, gui_channel=True, title="labkit panel test") as screen:
        screen.show_gui(GuiView(GOALS, np.full(len(GOALS), 1 / len(GOALS))))
        for _ in range(k):
            game.step((0.0, 0.0))
        frame = screen.frame()  # frame k, drawn and flipped
        screen.pause()  # later frames draw the target where frame k left it
        print(json.dumps({"seed": seed, "frame": k, "gap_px": gaps[k], "target": frame.target_xy,
                          "radius_px": config.radius_px,
                          "panel": screen.panel_rect(len(GOALS)),
                          "window": screen.surface.get_size()}), flush=True)
        while not select.select([sys.stdin], [], [], 1 / 30)[0]:
            screen.frame()
""")


@pytest.mark.parametrize("seed", [0, 100, 200])
@pytest.mark.slow
def test_the_target_is_never_drawn_over_the_belief_panel(
    seed: int, x_display, tmp_path: Path, artifacts_dir: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from PIL import ImageGrab

    monkeypatch.setenv("XAUTHORITY", str(x_display.xauthority))

    script = tmp_path / "panel_window.py"
    script.write_text(_SCRIPT)
    child = subprocess.Popen(
        [sys.executable, str(script), str(seed)],
        env=x_display.env(),
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert child.stdout is not None and child.stdin is not None
        info = json.loads(child.stdout.readline())
        window = x_display.wait_for_window("labkit panel test")
        geometry = dict(
            line.split("=")
            for line in subprocess.run(
                ["xdotool", "getwindowgeometry", "--shell", window],
                env=x_display.env(),
                check=True,
                capture_output=True,
                text=True,
                timeout=10,
            ).stdout.split()
        )
        x, y = int(geometry["X"]), int(geometry["Y"])
        width, height = info["window"]
        screen = ImageGrab.grab(xdisplay=x_display.display)
        shot = artifacts_dir / f"distractor_panel_window_seed{info['seed']}.png"
        screen.crop((x, y, x + width, y + height)).convert("RGB").save(shot)
        child.stdin.write("\n")
        child.stdin.flush()
        assert child.wait(timeout=30) == 0
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()

    from PIL import Image

    pixels = np.asarray(Image.open(shot).convert("RGB"))
    assert pixels.shape == (height, width, 3)
    target = np.all(pixels == np.array(TARGET_COLOUR), axis=-1) | np.all(
        pixels == np.array(TARGET_ON_COLOUR), axis=-1
    )
    left, top, panel_w, panel_h = info["panel"]
    print(
        f"seed {info['seed']}: frame {info['frame']}, the target's circle "
        f"{info['gap_px']:.1f} px from the panel rect {info['panel']}"
    )
    # The panel is drawn, with its bars, and the target is drawn in full beside it.
    panel = pixels[top : top + panel_h, left : left + panel_w]
    assert np.any(np.all(panel == np.array(BAR_COLOUR), axis=-1))
    radius = info["radius_px"]
    assert target.sum() == pytest.approx(np.pi * radius**2, rel=0.15)
    # The target as drawn is as close as the game says (a few pixels): a near miss.
    rows, cols = np.nonzero(target)
    dx = max(left - cols.max(), 0, cols.min() - (left + panel_w))
    dy = max(top - rows.max(), 0, rows.min() - (top + panel_h))
    assert np.hypot(dx, dy) <= info["gap_px"] + 3
    # And no pixel of the target is inside the panel.
    assert not target[top : top + panel_h, left : left + panel_w].any()
