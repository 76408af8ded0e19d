"""Hostile or broken input (issue 11): one clear line, never a traceback, never a hang.

Each case is what the issue found, given to the ``labkit`` command in a subprocess as a person
would: protocol files (a YAML alias bomb, deep nesting, semantic mistakes that used to fail
only at run time), the Mullen importer (pickles that are too big or wrong in type, shape or
range; a refused import must leave no half-made study), and the commands whose tracebacks the
issue listed.
"""

from __future__ import annotations

import json
import os
import pickle
import shutil
from pathlib import Path

import numpy as np
import pytest
from faultkit import assert_one_line_error, labkit, labkit_in_process, new_quick_study

from labkit.errors import RecordError
from labkit.protocol.model import bundled_protocol, load_protocol, validate_protocol
from labkit.record.importers.mullen2021 import (
    CONDITIONS,
    PROMPT_FLAGS,
    TASKS,
    _check_rows,
    _field_shapes,
    _rows_pass,
)

pytestmark = pytest.mark.slow  # many labkit processes

# The issue's 342-byte "billion laughs": 9 levels of 9 aliases, 9^9 strings once expanded.
BOMB = "".join(
    f"{chr(97 + i)}: &{chr(97 + i)} ["
    + ",".join([f"*{chr(96 + i)}"] * 9 if i else ['"lol"'] * 9)
    + "]\n"
    for i in range(9)
)


def test_protocol_bombs_are_refused_before_they_are_built(tmp_path: Path):
    assert len(BOMB.encode()) == 342
    cases = {"bomb.yaml": BOMB, "deep.yaml": "[" * 50_000, "huge.yaml": "id: x\n" + "#" * (2 << 20)}
    for name, text in cases.items():
        path = tmp_path / name
        path.write_text(text)
        proc = labkit("protocol", "validate", path, timeout=60)
        assert proc.returncode == 2 and "Traceback" not in proc.stdout + proc.stderr, proc
        assert "refused" in proc.stdout + proc.stderr or "too large" in proc.stdout + proc.stderr
        assert_one_line_error(
            labkit(
                "study",
                "init",
                tmp_path / name.replace(".yaml", ""),
                "--protocol",
                path,
                timeout=60,
            )
        )
        assert not (tmp_path / name.replace(".yaml", "")).exists()


def _edited(tmp_path: Path, name: str, old: str, new: str) -> Path:
    text = bundled_protocol("demo-quick").read_text()
    assert text.count(old) == 1, old
    path = tmp_path / name
    path.write_text(text.replace(old, new))
    return path


SEMANTIC = {
    # familiarisation task that does not exist
    "familiarisation.task": (
        "familiarisation: {max_s_per_condition: 10, task: sorting}",
        "familiarisation: {max_s_per_condition: 10, task: sortin}",
    ),
    # start pose outside the workspace (z = 1.5 m)
    "tasks[0].start.position": (
        "start: {position: [0.45, -0.5, 0.436]}",
        "start: {position: [0.45, -0.5, 1.5]}",
    ),
    # a workspace that leaves the goals outside it
    "tasks[0].goals[0].position": (
        "control_rate_hz: 1000",
        "control_rate_hz: 1000\nrobot: {workspace: "
        "{min: [0.2, -0.8, 0.05], max: [0.75, 0.3, 0.4]}}",
    ),
    # goals apart by less than the protocol's minimum
    "tasks[0].goals[1]": (
        "control_rate_hz: 1000",
        "control_rate_hz: 1000\nrobot: {min_goal_separation_m: 0.18}",
    ),
}


def test_semantic_mistakes_are_found_by_validate_and_study_init(tmp_path: Path):
    text = bundled_protocol("demo-quick").read_text()
    for key, (old, new) in SEMANTIC.items():
        path = _edited(tmp_path, f"{len(os.listdir(tmp_path))}.yaml", old, new)
        problems = validate_protocol(path)
        assert any(p.key_path.startswith(key) for p in problems), (key, problems)
    # The stop and mode buttons must differ.
    stop = next(line for line in text.splitlines() if "stop_button:" in line)
    button = stop.split("stop_button:")[1].split()[0].strip(",}")
    mode = next(line for line in text.splitlines() if "mode_button:" in line)
    same = _edited(
        tmp_path, "buttons.yaml", mode, mode.split("mode_button:")[0] + f"mode_button: {button}"
    )
    assert [p.key_path for p in validate_protocol(same)] == ["joystick.mode_button"]
    line = assert_one_line_error(labkit("study", "init", tmp_path / "T", "--protocol", same))
    assert "mode and stop buttons" in line or "problem" in line
    assert not (tmp_path / "T").exists()
    for name in ("mullen2021", "mullen2021-original", "demo-quick"):
        assert validate_protocol(bundled_protocol(name)) == []


# --------------------------------------------------------------------------- the importer
def _rows(folder: str, n: int = 12) -> list:
    """Synthetic rows in the format of users/README.md (times every 0.1 s)."""
    dim, goals, flags = {"task1": (6, 8, 3), "task2": (3, 4, 1), "task3": (3, 4, 2)}[folder]
    rng = np.random.default_rng(1)
    rows = []
    for k in range(n):
        belief = np.full(goals, 1.0 / goals)
        rows.append(
            [
                0.1 * k,
                {"q": np.zeros(7)},
                np.r_[0.45, -0.5, 0.4, np.zeros(dim - 3)],
                [list(np.r_[0.45, -0.6, 0.3, np.zeros(dim - 3)]) for _ in range(goals)],
                rng.normal(0, 0.01, dim),
                np.zeros((goals, dim)),
                np.zeros(dim),
                belief,
                np.float64(0.001),
                *([False] * flags),
            ]
        )
    return rows


def _users(root: Path) -> Path:
    users = root / "users" / "user1"
    for method in CONDITIONS:
        for (folder, prior), _task in TASKS.items():
            (users / folder).mkdir(parents=True, exist_ok=True)
            suffix = f"method_{method}" + (f"_prior_{prior}" if prior else "")
            (users / folder / f"data_{suffix}.pkl").write_bytes(pickle.dumps(_rows(folder)))
            (users / folder / f"game_{suffix}.pkl").write_bytes(pickle.dumps(3.5))
    return root / "users"


def _shared_lists_bomb() -> bytes:
    # A list holding one list 60 times, each holding the next: 60^6 elements to walk.
    leaf: list = [0.0] * 60
    for _ in range(5):
        leaf = [leaf] * 60
    return pickle.dumps(leaf)


def _corrupt(row_field: int, value) -> bytes:
    rows = _rows("task1")
    rows[3][row_field] = value
    return pickle.dumps(rows)


BROKEN = {
    "nested shared lists": _shared_lists_bomb(),
    "NaN belief": _corrupt(7, np.full(8, np.nan)),
    "complex belief": _corrupt(7, np.full(8, 0.125 + 1j)),
    "wrong-dimension pose": _corrupt(2, np.zeros(5)),
    "string time": _corrupt(0, "0.3"),
    "decreasing time": _corrupt(0, -1.0),
}


def test_the_importer_refuses_broken_pickles_and_leaves_no_half_made_study(tmp_path: Path):
    users = _users(tmp_path / "src")
    first = users / "user1" / "task1" / "data_method_A.pkl"  # the first trial imported
    good = first.read_bytes()
    out = tmp_path / "imported"
    for what, data in BROKEN.items():
        first.write_bytes(data)
        # The first (the pickle bomb) through a real `labkit` process, which a hang or a
        # runaway walk would time out; the others through the same command in this process.
        run = labkit if what == next(iter(BROKEN)) else labkit_in_process
        line = assert_one_line_error(run("import", "mullen2021", users, out))
        assert "data_method_A.pkl" in line, (what, line)
        assert not out.exists() and not list(tmp_path.glob(".imported.*")), what
    first.write_bytes(good)
    (users / "user1" / "task1" / "game_method_A.pkl").write_bytes(pickle.dumps(float("nan")))
    line = assert_one_line_error(labkit_in_process("import", "mullen2021", users, out))
    assert "distractor score" in line and not out.exists()
    (users / "user1" / "task1" / "game_method_A.pkl").write_bytes(pickle.dumps(3.5))
    done = labkit_in_process("import", "mullen2021", users, out)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr
    assert labkit_in_process("audit", out).returncode == 0


#: A field of row 3 of a Placing log made wrong in each way the row walk names.
WRONG_FIELDS = {
    "NaN belief": (7, np.full(8, np.nan)),
    "complex belief": (7, np.full(8, 0.125 + 1j)),
    "belief above 1": (7, np.full(8, 1.5)),
    "wrong-dimension pose": (2, np.zeros(5)),
    "ragged goals": (3, [[0.0] * 6] * 7 + [[0.0] * 5]),
    "string time": (0, "0.3"),
    "decreasing time": (0, -1.0),
    "infinite a_h": (4, np.full(6, np.inf)),
    "object a_r": (6, np.array([{}] * 6, dtype=object)),
    "missing cost": (8, None),
    "cost an array": (8, np.zeros(2)),
    "flag 2": (9, 2),
    "flag text": (11, "yes"),
    "flag an array": (9, np.array([1, 0])),
}


@pytest.mark.parametrize("what", [*WRONG_FIELDS, "a short row"])
def test_the_column_check_is_never_looser_than_the_row_walk(what: str, tmp_path: Path):
    # The importer checks a log's rows a column at a time and walks them row by row only when
    # a column fails: each wrong field must fail the columns and be named by the walk.
    task = load_protocol(bundled_protocol("mullen2021")).task(TASKS[("task1", None)])
    path, flags = tmp_path / "data_method_A.pkl", len(PROMPT_FLAGS["task1"])
    shapes, width = _field_shapes(task, flags), 9 + flags
    good = _rows("task1")
    assert _rows_pass(good, shapes, width) and _check_rows(good, path, task, flags) is good
    assert _rows_pass([tuple(row) for row in good], shapes, width)
    bad = _rows("task1")
    if what == "a short row":
        bad[3] = bad[3][:5]
    else:
        field, value = WRONG_FIELDS[what]
        bad[3][field] = value
    assert not _rows_pass(bad, shapes, width)
    with pytest.raises(RecordError, match=r"data_method_A\.pkl: row 3"):
        _check_rows(bad, path, task, flags)


@pytest.mark.parametrize(
    "times",
    [
        [np.uint8(20 - k) for k in range(12)],  # wraps around in its own type
        [True] * 6 + [False] * 6,  # bools: numpy's difference is "not equal"
        [2**63 - 1] + [-2] * 11,  # overflows int64
    ],
    ids=["uint8", "bool", "int64 overflow"],
)
def test_times_of_any_number_type_are_ordered_as_the_walk_orders_them(times, tmp_path: Path):
    task = load_protocol(bundled_protocol("mullen2021")).task(TASKS[("task1", None)])
    flags = len(PROMPT_FLAGS["task1"])
    rows = _rows("task1")
    for row, t in zip(rows, times, strict=True):
        row[0] = t
    assert not _rows_pass(rows, _field_shapes(task, flags), 9 + flags)
    with pytest.raises(RecordError, match=r"row \d+'s time .* the rows must be in time order"):
        _check_rows(rows, tmp_path / "data_method_A.pkl", task, flags)


# --------------------------------------------------------------------------- the commands
def test_the_issues_tracebacks_are_one_line_errors(tmp_path: Path):
    study = new_quick_study(tmp_path, enrolled=("P01",))
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    protocol = bundled_protocol("demo-quick")
    checks = [
        (("study", "init", a_file, "--protocol", protocol), "is a file"),
        (("export", study, "--out", a_file), "is a file"),
        (
            ("session", "run", study, "P01", "--participant", "sim", "--yes", "--seed", str(2**64)),
            "--seed",
        ),
        (("session", "status", study, "PXX"), "no participant 'PXX'"),
        (("recover", study / "recordings"), "is a directory"),
        (("recover", a_file, "--out", tmp_path / "missing" / "x.mcap"), "does not exist"),
        (
            ("study", "init", tmp_path / "mem", "--protocol", protocol, "--db", "sqlite://"),
            "in-memory",
        ),
        (
            (
                "study",
                "init",
                tmp_path / "rel",
                "--protocol",
                protocol,
                "--db",
                "sqlite:///relative.db",
            ),
            "relative",
        ),
    ]
    # The first through a real `labkit` process (exit status, stderr, no traceback as a person
    # sees them), every one through the same commands in this process.
    assert_one_line_error(labkit(*checks[0][0]), checks[0][1])
    for args, needle in checks:
        assert_one_line_error(labkit_in_process(*args), needle)
    assert not (tmp_path / "mem").exists() and not (tmp_path / "rel").exists()
    # A note that is not UTF-8 (as bytes from a terminal with another encoding): a real
    # process, whose argv Python decodes from those bytes.
    proc = labkit("note", study, "P01", os.fsdecode(b"named \xff\xfe here"))
    assert_one_line_error(proc, "not valid UTF-8")
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    assert_one_line_error(labkit("recover", fifo, timeout=30), "FIFO")

    # A malformed study.json, for audit and session status; then a lost or empty study.db.
    broken = tmp_path / "broken"
    shutil.copytree(study, broken)
    for content in ("{not json", "[]", json.dumps({"study_id": "one"})):
        (broken / "study.json").write_text(content)
        for args in (("audit", broken), ("session", "status", broken)):
            assert_one_line_error(labkit_in_process(*args), "study.json is damaged")
    shutil.copy(study / "study.json", broken / "study.json")
    (broken / "study.db").unlink()
    for args in (("audit", broken), ("session", "status", broken), ("note", broken, "P01", "x")):
        assert_one_line_error(labkit_in_process(*args), "study.db is missing")
    assert not (broken / "study.db").exists()  # never replaced by a new empty ledger
    (broken / "study.db").write_bytes(b"")
    assert_one_line_error(labkit_in_process("audit", broken), "is empty")
    assert (broken / "study.db").stat().st_size == 0
