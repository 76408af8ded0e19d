"""The trial-file reader gives the same tables as before it was made faster, bit for bit.

``_reference_read`` below is a verbatim copy of :func:`labkit.record.tables.read_trial_samples`
as it was before its rewrite for speed (a per-message loop building dicts and pandas maps); the
metrics are computed from these tables, so the reader must keep every column, dtype, order
and value: compared on the seeded quick demo's real trial files and on a small hand-made file
whose ticks miss some channels' messages and whose vectors are ragged. One difference is meant:
where a tick has no control tick, the old reader took every tick's session-clock time through
float64 (times above 2**53 ns lost their last bits); this one keeps the recorded integers.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Protocol

import numpy as np
import orjson
import pandas as pd
import pytest

from labkit.autonomy import kernel
from labkit.channels import (
    BELIEF,
    CONTROL_TICK,
    CRITICALITY,
    DISTRACTOR_FRAME,
    JOYSTICK,
    PROMPT,
    ROBOT_STATE,
    TRIAL_EVENTS,
)
from labkit.record.mcap_scan import scan_mcap
from labkit.record.mcap_writer import McapWriter
from labkit.record.tables import Samples, TrialFileError, read_trial_samples


class DemoRunLike(Protocol):
    """What this module reads of the shared ``quick_demo`` fixture (tests/conftest.py)."""

    folder: Path


_TICK_TOPICS = (CONTROL_TICK, JOYSTICK, BELIEF, CRITICALITY, ROBOT_STATE)


def _reference_spread(frame: pd.DataFrame, column: str, prefix: str) -> pd.DataFrame:
    """Replace a column of equal-or-ragged lists by ``prefix_0 ... prefix_{n-1}`` columns."""
    if column not in frame:
        return frame
    values = frame.pop(column).tolist()
    width = max((len(v) for v in values if isinstance(v, list)), default=0)
    matrix = np.full((len(values), width), np.nan)
    for i, v in enumerate(values):
        if isinstance(v, list):
            matrix[i, : len(v)] = v
    spread = pd.DataFrame(
        matrix, columns=[f"{prefix}_{j}" for j in range(width)], index=frame.index
    )
    return pd.concat([frame, spread], axis=1)


def _reference_read(
    path: str | os.PathLike[str], trial: int, *, robot_state: bool = True
) -> Samples:
    """Read one trial's MCAP file into :class:`Samples` (``trial`` labels its rows).

    ``robot_state=False`` skips ``/robot/state`` (no ``state_<i>`` columns), which the
    metrics do not need, for a faster read.

    Ticks are joined on the ``tick`` index of ``/joystick``, ``/autonomy/belief``,
    ``/autonomy/criticality`` and ``/robot/state``; a tick's time is its ``/control/tick``
    log time, else its belief's.
    """
    path = Path(path)
    if not path.is_file():
        raise TrialFileError(f"trial {trial}: recording {path} does not exist")
    topics = frozenset(
        t
        for t in (*_TICK_TOPICS, PROMPT, DISTRACTOR_FRAME, TRIAL_EVENTS)
        if robot_state or t != ROBOT_STATE
    )
    batches: list[list[tuple[int, int, bytes]]] = []
    try:
        # labkit's own scanner, not the mcap package's reader: ~1 µs a message instead of
        # ~25 µs, which decides whether a 3-million-tick study is analysed in seconds.
        scan = scan_mcap(path, on_messages=batches.append, keep_data=topics)
    except OSError as error:
        raise TrialFileError(f"trial {trial}: cannot read {path}: {error}") from error
    if not scan.complete:
        raise TrialFileError(
            f"trial {trial}: {path} is damaged ({'; '.join(scan.problems)}); "
            f"check it with `labkit audit` or rebuild it with `labkit recover`"
        )
    wanted = {cid: c.topic for cid, c in scan.channels.items() if c.topic in topics}
    per_topic: dict[str, list[tuple[int, dict]]] = {topic: [] for topic in wanted.values()}
    loads = orjson.loads
    for batch in batches:
        for channel_id, log_time, data in batch:
            topic = wanted.get(channel_id)
            if topic is not None:
                per_topic[topic].append((log_time, loads(data)))
    # The trial ends at its end (or abort) event, as the trial loop's measures say; a file
    # cut short by a crash ends at its last message.
    last_ns: int | None = next(
        (
            t
            for t, p in reversed(per_topic.get(TRIAL_EVENTS, []))
            if p.get("event") in ("end", "abort")
        ),
        scan.end_ns,
    )
    beliefs = per_topic.get(BELIEF, [])
    if not beliefs:
        raise TrialFileError(f"trial {trial}: {path} has no {BELIEF} messages")
    ticks = pd.DataFrame(
        {
            "tick": [p["tick"] for _, p in beliefs],
            "updated": [bool(p.get("updated", False)) for _, p in beliefs],
            "log_time_ns": [t for t, _ in beliefs],
            "belief": [p["belief"] for _, p in beliefs],
        }
    )
    timing = per_topic.get(CONTROL_TICK)
    if timing:
        times = pd.Series({p["tick"]: t for t, p in timing}, name="tick_ns")
        ticks["log_time_ns"] = ticks["tick"].map(times).fillna(ticks["log_time_ns"]).astype("int64")
    joystick = per_topic.get(JOYSTICK, [])
    a_h = pd.Series({p["tick"]: p["a_h"] for _, p in joystick}, dtype=object)
    ticks["a_h"] = ticks["tick"].map(a_h)
    crit = per_topic.get(CRITICALITY, [])
    ticks["C"] = ticks["tick"].map(pd.Series({p["tick"]: p["C"] for _, p in crit}, dtype=float))
    ticks["critical"] = (
        ticks["tick"]
        .map(pd.Series({p["tick"]: p["critical"] for _, p in crit}, dtype=object))
        .fillna(False)
        .astype(bool)
    )
    if robot_state:
        robot = per_topic.get(ROBOT_STATE, [])
        ticks["state"] = ticks["tick"].map(
            pd.Series({p["tick"]: p["state"] for _, p in robot}, dtype=object)
        )
    ticks = ticks.sort_values("tick").reset_index(drop=True)
    t0 = int(ticks["log_time_ns"].iloc[0])
    ticks.insert(0, "trial", trial)
    ticks.insert(3, "t_s", (ticks["log_time_ns"] - t0) / 1e9)
    norms = [
        kernel.norm(np.asarray(v, dtype=np.float64)) if isinstance(v, list) else np.nan
        for v in ticks["a_h"]
    ]
    ticks = _reference_spread(ticks, "a_h", "a_h")
    ticks["a_h_norm"] = norms
    ticks = _reference_spread(_reference_spread(ticks, "belief", "belief"), "state", "state")
    prompts = pd.DataFrame(
        [
            {
                "trial": trial,
                "tick": p["tick"],
                "log_time_ns": t,
                "t_s": (t - t0) / 1e9,
                "prompt_id": p["prompt_id"],
                "delivered": bool(p["delivered"]),
            }
            for t, p in per_topic.get(PROMPT, [])
            if p.get("event", "decided") == "decided"
        ],
        columns=["trial", "tick", "log_time_ns", "t_s", "prompt_id", "delivered"],
    )
    frames = (
        pd.DataFrame(
            [
                {
                    "trial": trial,
                    "frame": p["frame"],
                    "log_time_ns": t,
                    "t_s": (t - t0) / 1e9,
                    "on_target": bool(p["on_target"]),
                    "running": bool(p.get("running", True)),
                }
                for t, p in per_topic.get(DISTRACTOR_FRAME, [])
            ],
            columns=["trial", "frame", "log_time_ns", "t_s", "on_target", "running"],
        )
        .sort_values("log_time_ns", kind="stable")
        .reset_index(drop=True)
    )
    prompts = prompts.sort_values("log_time_ns", kind="stable").reset_index(drop=True)
    end = (last_ns - t0) / 1e9 if last_ns is not None else float(ticks["t_s"].iloc[-1])
    return Samples(ticks, prompts, frames, {trial: end})


def _assert_same(new: Samples, old: Samples) -> None:
    """Same columns in the same order, same dtypes, same values bit for bit (NaN included)."""
    for name in ("ticks", "prompts", "frames"):
        a, b = getattr(new, name), getattr(old, name)
        assert list(a.columns) == list(b.columns), name
        assert a.dtypes.to_dict() == b.dtypes.to_dict(), name
        pd.testing.assert_frame_equal(a, b, check_exact=True)
        for column in a.columns:
            if a[column].dtype.kind in "fiub":
                assert a[column].to_numpy().tobytes() == b[column].to_numpy().tobytes(), column
    assert new.end_s == old.end_s


#: One trial of each kind the quick demo runs (GUI and AR+haptic, Sorting and Placing).
_DEMO_TRIALS = (
    "P01_s1_p00_gui_sorting_trial01_a1.mcap",
    "P01_s1_p03_ar_haptic_placing_trial04_a1.mcap",
    "P02_s2_p00_ar_haptic_sorting_trial01_a1.mcap",
)


@pytest.mark.parametrize("robot_state", [True, False], ids=["with-state", "no-state"])
def test_the_reader_gives_todays_tables_for_the_demos_trial_files(
    quick_demo: DemoRunLike, robot_state: bool
) -> None:
    folder = quick_demo.folder / "recordings"
    for k, name in enumerate(_DEMO_TRIALS, start=1):
        path = folder / name
        new = read_trial_samples(path, k, robot_state=robot_state)
        assert len(new.ticks) > 1000 and len(new.frames) > 100 and len(new.prompts) >= 1
        _assert_same(new, _reference_read(path, k, robot_state=robot_state))


def _hand_made_trial(path: Path) -> None:
    """A small trial file whose ticks are out of order and miss some channels' messages.

    Ticks 0-5 have beliefs (tick 3 of three goals, the rest of two; tick 5 recorded before
    tick 4); tick 2 has no joystick message and tick 4 a 3-D one (whose norm has other bits
    when its squares are added in another order); ticks 1 and 4 have no
    criticality; tick 5 has no control tick (its time is its belief's); ticks 0 and 3 have
    no robot state. Two prompt messages (one a delivery, not a decision), three distractor
    frames (one without ``running``, logged out of order), and an end event before a last
    joystick message.
    """
    with open(path, "wb") as f:
        w = McapWriter(f)
        schema = w.add_schema("any", "jsonschema", b"{}")
        ch = {
            t: w.add_channel(t, schema)
            for t in (*_TICK_TOPICS, PROMPT, DISTRACTOR_FRAME, TRIAL_EVENTS)
        }

        def put(topic: str, t: int, payload: dict[str, object]) -> None:
            w.add_message(ch[topic], t, orjson.dumps(payload))

        put(TRIAL_EVENTS, 900, {"event": "start"})
        for tick in (0, 1, 2, 3, 5, 4):
            t = 1_000 + 10_000_000 * tick
            if tick != 5:
                put(CONTROL_TICK, t, {"tick": tick})
            if tick != 2:
                a_h = [0.1, 0.1, 0.3] if tick == 4 else [0.1 * tick, 0.2 / 3]
                put(JOYSTICK, t + 1, {"tick": tick, "a_h": a_h})
            belief = [0.2, 0.3, 0.5] if tick == 3 else [1 / 3 + tick / 7, 2 / 3 - tick / 7]
            put(BELIEF, t + 2, {"tick": tick, "belief": belief, "updated": tick % 2 == 0})
            if tick not in (1, 4):
                put(CRITICALITY, t + 3, {"tick": tick, "C": 0.01 * tick, "critical": tick > 2})
            if tick not in (0, 3):
                put(ROBOT_STATE, t + 4, {"tick": tick, "state": [0.5, tick / 3.0, -1.0]})
        put(PROMPT, 25_000_000, {"tick": 2, "prompt_id": "p1", "delivered": True})
        put(PROMPT, 26_000_000, {"tick": 2, "prompt_id": "p1", "event": "shown"})
        put(DISTRACTOR_FRAME, 30_000_000, {"frame": 2, "on_target": True})
        put(DISTRACTOR_FRAME, 20_000_000, {"frame": 1, "on_target": False, "running": False})
        put(TRIAL_EVENTS, 60_000_000, {"event": "end"})
        put(JOYSTICK, 70_000_000, {"tick": 6, "a_h": [0.0, 0.0]})
        w.finish()


@pytest.mark.parametrize("robot_state", [True, False], ids=["with-state", "no-state"])
def test_the_reader_gives_todays_tables_for_ragged_and_missing_messages(
    tmp_path: Path, robot_state: bool
) -> None:
    path = tmp_path / "hand.mcap"
    _hand_made_trial(path)
    new = read_trial_samples(path, 7, robot_state=robot_state)
    assert new.ticks["tick"].tolist() == [0, 1, 2, 3, 4, 5]
    assert np.isnan(new.ticks["a_h_norm"].iloc[2]) and np.isnan(new.ticks["a_h_2"].iloc[0])
    _assert_same(new, _reference_read(path, 7, robot_state=robot_state))


def test_a_file_without_beliefs_is_still_a_clear_error(tmp_path: Path) -> None:
    path = tmp_path / "none.mcap"
    with open(path, "wb") as f:
        w = McapWriter(f)
        cid = w.add_channel(TRIAL_EVENTS, w.add_schema("any", "jsonschema", b"{}"))
        w.add_message(cid, 5, b'{"event": "start"}')
        w.finish()
    with pytest.raises(TrialFileError, match="has no /autonomy/belief messages"):
        read_trial_samples(path, 3)


def _three_ticks(path: Path, base_ns: int, belief_body: bytes | None = None) -> None:
    """Three ticks at 100 Hz from ``base_ns``; tick 2 has no control tick (its time is its
    belief's). ``belief_body`` replaces tick 1's belief message as written."""
    with open(path, "wb") as f:
        w = McapWriter(f)
        schema = w.add_schema("any", "jsonschema", b"{}")
        ch = {t: w.add_channel(t, schema) for t in (CONTROL_TICK, BELIEF, TRIAL_EVENTS)}
        for tick in range(3):
            t = base_ns + 10_000_000 * tick
            if tick != 2:
                w.add_message(ch[CONTROL_TICK], t, orjson.dumps({"tick": tick}))
            body = orjson.dumps({"tick": tick, "belief": [0.5, 0.5], "updated": True})
            if tick == 1 and belief_body is not None:
                body = belief_body
            w.add_message(ch[BELIEF], t + 7, body)
        w.add_message(ch[TRIAL_EVENTS], base_ns + 30_000_000, b'{"event": "end"}')
        w.finish()


@pytest.mark.filterwarnings("ignore:'bool' is not supported as a fill value")  # the old reader
def test_session_clock_times_stay_exact_where_a_tick_has_no_control_tick(tmp_path: Path) -> None:
    # Session-clock times are nanoseconds since 1970, above 2**53. Where a tick had no control
    # tick the old reader took every tick's time through float64 (multiples of 256 ns there);
    # this one keeps the recorded integers.
    base = 1_766_534_400_123_456_789
    path = tmp_path / "epoch.mcap"
    _three_ticks(path, base)
    new = read_trial_samples(path, 1)
    expected = [base, base + 10_000_000, base + 20_000_007]
    assert new.ticks["log_time_ns"].tolist() == expected
    assert new.ticks["t_s"].tolist() == [(t - base) / 1e9 for t in expected]
    assert new.end_s == {1: 30_000_000 / 1e9}
    old = _reference_read(path, 1, robot_state=True)
    assert old.ticks["log_time_ns"].tolist() != expected  # what changed, and why


@pytest.mark.parametrize(
    "body",
    [b'{"tick": 1, "belief": [0.5, 0.5]},{"tick": 9, "belief": [1, 0]}', b"", b'{"tick": 1'],
    ids=["two values", "empty", "cut short"],
)
def test_a_body_that_is_not_one_json_document_is_refused_as_before(
    tmp_path: Path, body: bytes
) -> None:
    import gc

    path = tmp_path / "bad.mcap"
    _three_ticks(path, 1_000, belief_body=body)
    with pytest.raises(orjson.JSONDecodeError):
        _reference_read(path, 1, robot_state=True)
    with pytest.raises(orjson.JSONDecodeError):
        read_trial_samples(path, 1)
    assert gc.isenabled()  # the read paused the collector and resumed it on the way out
