"""The pattern table: one source of truth shared by the firmware build and labkit."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from labkit.devices.wristband_patterns import PatternTable, duty_of_power
from labkit.errors import DeviceError

REPO = Path(__file__).resolve().parents[2]
FIRMWARE_TABLE = REPO / "firmware" / "patterns.json"


def test_generated_c_header_carries_the_same_table_crc(tmp_path):
    # The C build's generator, run as the Makefile runs it: the CRC the firmware reports in
    # HELLO is the CRC labkit computes for the table it loads (tests/test_bundled.py: the same
    # file in a checkout, its copy in a wheel).
    subprocess.run(
        [
            sys.executable,
            str(REPO / "firmware/tools/gen_patterns.py"),
            str(FIRMWARE_TABLE),
            str(tmp_path),
        ],
        check=True,
    )
    header = (tmp_path / "wb_table.h").read_text()
    assert f'#define WB_TABLE_CRC_HEX "{PatternTable.load().crc_hex}"' in header
    body = (tmp_path / "wb_table.c").read_text()
    for name in ("off", "up_down", "left_right", "circular", "squeeze", "all_on", "test"):
        assert f'{{"{name}",' in body


def test_original_timelines_from_devices_md():
    table = PatternTable.load()
    # DEVICES.md, the original at D = 1: tense 1 s -> all six on 1 s -> off 0.5 s -> pairs
    # alternating 250 ms x 8 -> relax 1 s, about 5.5 s in all.
    up = table.timeline("up_down", squeeze_ms=1000, pattern_ms=0)
    assert up.end_ms == 5500
    assert up.on("tighten") == [(0, 1000)] and up.on("loosen") == [(4500, 5500)]
    assert up.on("m0")[0] == (1000, 2000)
    assert up.on("m0")[1:] == [(2500 + 500 * k, 2750 + 500 * k) for k in range(4)]
    assert up.on("m2")[1:] == [(2750 + 500 * k, 3000 + 500 * k) for k in range(4)]
    assert up.on("m1") == [(1000, 2000)]  # not in either pair
    lr = table.timeline("left_right", squeeze_ms=1000, pattern_ms=0)
    assert lr.on("m4")[1] == (2500, 2750) and lr.on("m0")[1] == (2750, 3000)
    circ = table.timeline("circular", squeeze_ms=1000, pattern_ms=0)
    # two rotations of single motors, 100 ms on and a 10 ms gap
    assert circ.on("m0")[1:] == [(2500, 2600), (3160, 3260)]
    assert circ.on("m5")[1:] == [(3050, 3150), (3710, 3810)]
    assert circ.end_ms == 1000 + 1500 + 12 * 110 + 1000


def test_protocol_durations_rescale_the_timeline():
    table = PatternTable.load()
    # The protocol's haptic: {squeeze_s: 1.0, pattern_s: 2.0}: 3.5 s of steps squeezed into 2 s.
    tl = table.timeline("up_down", squeeze_ms=1000, pattern_ms=2000)
    assert tl.end_ms == 4000
    assert tl.on("m0")[0] == (1000, 1000 + 1000 * 2000 // 3500)
    assert tl.on("loosen") == [(3000, 4000)]
    # A squeeze beyond the hard maximum on-time is clamped by the timeline as by the firmware.
    assert table.timeline("squeeze", squeeze_ms=5000, pattern_ms=100).on("tighten") == [(0, 1500)]


def test_duty_and_command_limits():
    table = PatternTable.load()
    assert [round(1000 * duty_of_power(p)) for p in range(10)] == [
        0,
        111,
        222,
        333,
        444,
        556,
        667,
        778,
        889,
        1000,
    ]
    table.check_command("circular", 9, 1500, 60000)
    for bad in (
        ("spin", 5, 0, 0),
        ("up_down", 10, 0, 0),
        ("up_down", 5, 1501, 0),
        ("up_down", 5, 0, 60001),
    ):
        with pytest.raises(DeviceError):
            table.check_command(*bad)


def test_a_broken_table_is_one_clear_error(tmp_path):
    bad = tmp_path / "patterns.json"
    bad.write_text('{"version": 1}')
    with pytest.raises(DeviceError, match="not a wristband pattern table"):
        PatternTable.load(bad)
