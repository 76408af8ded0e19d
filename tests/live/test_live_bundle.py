"""The headset page shipped in the Python package is exactly what ``hololens/`` builds."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from live_support import HOLOLENS, REPO

SHIPPED = REPO / "labkit" / "live" / "web"
FILES = ("index.html", "assets/labkit-ar.js", "assets/LICENSES.txt")


@pytest.mark.external
def test_the_shipped_bundle_matches_a_fresh_build(hololens_modules: Path, tmp_path: Path) -> None:
    result = subprocess.run(
        ["node", str(HOLOLENS / "build.mjs"), str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=180,
        cwd=HOLOLENS,
    )
    assert result.returncode == 0, result.stderr
    for name in FILES:
        fresh, shipped = (tmp_path / name).read_bytes(), (SHIPPED / name).read_bytes()
        assert fresh == shipped, f"{name} differs from a fresh build: `npm run build` in hololens/"
    assert sorted(
        p.relative_to(SHIPPED).as_posix() for p in SHIPPED.rglob("*") if p.is_file()
    ) == sorted(FILES)


def test_the_bundle_is_package_data_and_needs_no_network() -> None:
    from labkit.live.transport import web_file

    page, kind = web_file("/")
    assert kind.startswith("text/html") and b'src="assets/labkit-ar.js"' in page
    bundle, kind = web_file("/assets/labkit-ar.js")
    assert kind.startswith("text/javascript") and len(bundle) > 100_000
    # Nothing is fetched from elsewhere at run time: no CDN, no absolute http(s) URL loaded.
    for text in (page.decode(), bundle.decode()):
        assert "cdn." not in text and "unpkg" not in text and "jsdelivr" not in text
    licences = web_file("/assets/LICENSES.txt")[0].decode()
    for package in ("three", "@foxglove/ws-protocol", "eventemitter3"):
        assert f"== {package} " in licences
    assert web_file("/assets/../server.py") is None and web_file("/etc/passwd") is None


def test_the_page_takes_its_channel_names_from_the_server_not_a_copy() -> None:
    import orjson

    from labkit.channels import (
        AR_CALIBRATION,
        AR_RENDERED,
        AR_SCENE,
        CHANNELS,
        TF,
        TRIAL_EVENTS,
    )
    from labkit.live.transport import PAGE_CHANNELS_PATH, TRIAL_OVER_EVENTS, web_file

    served = web_file(PAGE_CHANNELS_PATH)
    assert served is not None and served[1] == "application/json"
    names = orjson.loads(served[0])
    assert names == {
        "scene": AR_SCENE,
        "tf": TF,
        "events": TRIAL_EVENTS,
        "calibration": AR_CALIBRATION,
        "rendered": AR_RENDERED,
        "trial_over": list(TRIAL_OVER_EVENTS),
    }
    assert all(names[k] in CHANNELS for k in ("scene", "tf", "events", "calibration", "rendered"))
    # The page's URL for them is the server's path (relative to the page at /).
    assert f'"{PAGE_CHANNELS_PATH[1:]}"' in (HOLOLENS / "src" / "channels.js").read_text()
    # No topic is spelled out in the page's sources (the tests' own copies aside).
    for source in sorted((HOLOLENS / "src").glob("*.js")):
        text = source.read_text()
        for topic in CHANNELS:
            assert f'"{topic}"' not in text and f"'{topic}'" not in text, (source.name, topic)


def test_the_trial_over_events_are_the_ones_a_trial_ends_with() -> None:
    # What labkit writes on /trial/events when a trial ends (trial_messages.end): "end", or
    # "abort" when aborted, with the end reason in data.
    import inspect

    from labkit.live.transport import TRIAL_OVER_EVENTS
    from labkit.study import trial_messages

    source = inspect.getsource(trial_messages)
    assert '"event": "abort" if aborted else "end"' in source
    assert set(TRIAL_OVER_EVENTS) == {"end", "abort"}
