"""A standard instrument's items at the experimenter's terminal, through a real pseudo-terminal.

The questionnaire phase (:func:`labkit.study.questionnaire_phase.ask_person`) asks the
protocol's own Likert item, then raw NASA-TLX's six subscales, each with its own response
format (0 to 100 in steps of 5; performance anchored Perfect → Failure), on the session's
console (:class:`labkit.cli._session_ui.ConsoleUI`) in a child process on a pty: a rating off
the format's steps is refused in words, and a correction goes back one item.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest
import yaml

from labkit.protocol.model import bundled_protocol

pexpect = pytest.importorskip("pexpect")

CHILD = """
import json, sys
from rich.console import Console
from labkit.cli._session_ui import ConsoleUI
from labkit.protocol.model import load_protocol
from labkit.study.questionnaire_phase import ask_person

protocol = load_protocol(sys.argv[1])
ui = ConsoleUI(Console(), lambda *args: None, listen_keys=False)
print("ANSWERS " + json.dumps(ask_person(protocol, ui, "GUI")))
"""


def _protocol(tmp_path: Path) -> Path:
    """demo-quick with one Likert item of its own, then NASA-TLX."""
    data = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    scale = data["questionnaire"]["scales"][0]
    scale["items"] = scale["items"][:1]
    data["questionnaire"]["scales"] = [scale]
    data["questionnaire"]["instruments"] = ["nasa_tlx"]
    path = tmp_path / "tlx.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), "utf-8")
    return path


def test_nasa_tlx_is_asked_at_the_terminal_on_its_own_scale(tmp_path: Path) -> None:
    protocol = _protocol(tmp_path)
    child = pexpect.spawn(
        sys.executable,
        ["-c", CHILD, str(protocol)],
        encoding="utf-8",
        timeout=90,
        dimensions=(60, 200),
        env={"TERM": "dumb", "COLUMNS": "200", "PATH": "/usr/bin:/bin"},
    )
    child.expect(r"item 1 of 7")
    child.expect(r"1 \(strongly disagree\) … 7 \(strongly agree\)")
    child.sendline("5")
    child.expect(r"item 2 of 7 — Mental demand: How mentally demanding was the task\?")
    child.expect(r"0 \(Very low\) … 100 \(Very high\) in steps of 5")
    child.sendline("33")  # not a step of the rating scale
    child.expect(r"expected a whole number from 0 to 100 in steps of 5 or b; got '33'")
    child.sendline("35")
    child.expect(r"item 3 of 7 — Physical demand")
    child.sendline("b")  # back to mental demand, with what it was
    child.expect(r"item 2 of 7")
    child.expect(r"correcting: the answer given was 35")
    child.sendline("40")
    for subscale, rating in (("Physical demand", "10"), ("Temporal demand", "55")):
        child.expect(f"— {subscale}")
        child.sendline(rating)
    child.expect(r"item 5 of 7 — Performance")
    child.expect(r"0 \(Perfect\) … 100 \(Failure\) in steps of 5")  # anchored good → poor
    child.sendline("30")
    for subscale, rating in (("Effort", "65"), ("Frustration", "20")):
        child.expect(f"— {subscale}")
        child.sendline(rating)
    child.expect(r"ANSWERS (\{.*\})")
    answers = json.loads(child.match.group(1))
    child.expect(pexpect.EOF)
    own = yaml.safe_load(protocol.read_text("utf-8"))["questionnaire"]["scales"][0]["items"][0]
    assert answers == {
        own["id"]: 5,
        "nasa_tlx_mental": 40,
        "nasa_tlx_physical": 10,
        "nasa_tlx_temporal": 55,
        "nasa_tlx_performance": 30,
        "nasa_tlx_effort": 65,
        "nasa_tlx_frustration": 20,
    }
