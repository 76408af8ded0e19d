"""Import the raw logs of Mullen et al. (RA-L 2021) into a labkit study.

The authors published one pickle per trial (``users/userN/taskT/data_method_M[_prior_P].pkl``,
rows every 0.1 s) and one per distractor score (``game_...pkl``); the format is in
``users/README.md`` beside the data. :func:`import_mullen2021` creates a study with the protocol
``protocols/mullen2021-original.yaml`` and, per participant, one session with four blocks (one
per condition) of five trials:

=============  =====================  ========================================================
source         labkit task            paper
=============  =====================  ========================================================
task1          ``placing``            Placing (8 goals; true goal index 5)
task2          ``avoiding``           Avoiding (4 moving goals; true goal index 2)
task3 prior A  ``sorting``            Sorting (4 goals; true goal index 3)
task3 prior B  ``sorting_certain``    not one of the paper's four names: belief set to
                                      certainty after 1.5 s of effort (the authors' task 4)
task3 prior C  ``forgetting``         Forgetting: the depth is confused part-way (the
                                      authors' task 5)
=============  =====================  ========================================================

Method letters map to conditions: A → ``gui``, B → ``haptic``, C → ``ar``, D → ``ar_haptic``.

Each logged row becomes one control tick, written at its logged time (seconds since the
authors' start, on labkit's virtual epoch: the wall-clock date was not logged) on
``/control/tick`` (scheduled on the nominal 10 Hz grid, so ``lateness_ns`` shows the real
0.100-0.120 s spacing), ``/joystick`` (a_h in m/s: the logged joystick value times the
original code's ``action_scale``, :data:`LOGGED_ACTION_UNIT_MPS`; raw axes were not logged),
``/autonomy/belief``, ``/autonomy/assistance`` (a_r as logged, m/s; the blended ``a``
recomputed with the protocol's alpha, since the logs do not hold it), ``/autonomy/criticality``
(the logged cost; ``critical`` against the protocol's sigma, a placeholder), ``/robot/state``
(position and state; joint states are not imported), ``/gui/state`` in the GUI condition, a
``/autonomy/prompt`` decision where a haptic trigger flag first turns true, and ``start`` /
``end`` events carrying the source file's name and sha256. No ``/ar/scene`` is written: the
HoloLens frames were not logged.

Metrics stored with each trial (ledger ``trial_metric``): every measure of
:func:`labkit.record.measures.trial_metrics` from the same ticks, so ``interaction_time_nominal_s``
and ``teaching_efficiency_nominal`` are the authors' definitions (0.1 s per row with
‖a_h‖ > 0.01 authors' units, the protocol's input_deadband of 0.0005 m/s) and
``interaction_time_s`` the time-based one; ``distractor_points_per_s`` is the game pickle's
value: the original game's count of events with the cursor on the target per second of play
("points per second"), a measure of its own, not labkit's fraction of time
(``distractor_play_fraction``).

Pickles run code of their author's choosing when loaded; :func:`load_pickle` admits only the
four numpy constructors these files use and refuses anything else with
:class:`UnsafePickleError`.
"""

from __future__ import annotations

import hashlib
import importlib
import io
import math
import os
import pickle
import re
import secrets
import shutil
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeAlias, TypedDict

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from labkit.channels import (
    ASSISTANCE,
    BELIEF,
    CLOCK_ANCHOR,
    CONTROL_TICK,
    CRITICALITY,
    GUI_STATE,
    JOYSTICK,
    PROMPT,
    ROBOT_STATE,
    TRIAL_EVENTS,
)
from labkit.clock import VIRTUAL_EPOCH_NS
from labkit.errors import RecordError
from labkit.protocol.model import Condition, Protocol, bundled_protocol, parse_protocol
from labkit.protocol.tasks import Task, rotvec_from_rpy
from labkit.record.ledger import Ledger
from labkit.record.measures import trial_metrics
from labkit.record.models import Trial
from labkit.record.paths import inside
from labkit.record.planned_trial import PlannedTrial
from labkit.record.recorder import RecordingSummary, TrialRecorder
from labkit.record.study_folder import create_study

__all__ = [
    "CONDITIONS",
    "LOGGED_ACTION_UNIT_MPS",
    "PROTOCOL_ID",
    "TASKS",
    "ImportReport",
    "UnsafePickleError",
    "default_protocol_path",
    "import_mullen2021",
    "load_pickle",
]

#: Method letter → labkit condition id.
CONDITIONS = {"A": "gui", "B": "haptic", "C": "ar", "D": "ar_haptic"}

#: (source folder, prior letter or None) → labkit task id, in the protocol's order.
TASKS = {
    ("task1", None): "placing",
    ("task2", None): "avoiding",
    ("task3", "A"): "sorting",
    ("task3", "B"): "sorting_certain",
    ("task3", "C"): "forgetting",
}

#: Per source task: the labkit prompt id of each trailing trigger flag, in row order.
PROMPT_FLAGS = {
    "task1": ("up_down", "circular", "left_right"),  # z_triggered, rot_triggered, x_triggered
    "task2": ("left_right",),  # y_triggered
    "task3": ("up_down", "left_right"),  # z_triggered, y_triggered
}

ROW_PERIOD_S = 0.1

#: m/s per unit of the logged a_h: the original code's ``action_scale`` (teleop_task1.py,
#: teleop_task3.py: ``a = (1 - alpha) * action_scale * a_h + alpha * a_r``), the speed of full
#: joystick deflection before the blend. Task 2 used 0.04; one protocol holds one unit.
LOGGED_ACTION_UNIT_MPS = 0.05

#: The id of ``protocols/mullen2021-original.yaml``: a study with it is an import of these logs.
PROTOCOL_ID = "mullen2021-original"

_NS = 1_000_000_000

# The only globals these pickles reference (numpy arrays and scalars, pickled by numpy 1.x).
# numpy 2 moved numpy.core to numpy._core; the old path still imports, with a warning.
_ALLOWED_GLOBALS = {
    ("numpy.core.multiarray", "_reconstruct"),
    ("numpy._core.multiarray", "_reconstruct"),
    ("numpy.core.multiarray", "scalar"),
    ("numpy._core.multiarray", "scalar"),
    ("numpy", "ndarray"),
    ("numpy", "dtype"),
}


class UnsafePickleError(RecordError):
    """A pickle referenced a global this importer does not admit."""


class _RestrictedUnpickler(pickle.Unpickler):
    """An unpickler that resolves only :data:`_ALLOWED_GLOBALS`."""

    def find_class(self, module: str, name: str) -> object:
        if (module, name) not in _ALLOWED_GLOBALS:
            raise UnsafePickleError(
                f"{self.source}: the pickle asks for {module}.{name}, which the mullen2021 "
                f"importer does not admit (only numpy arrays, dtypes and scalars); the file is "
                f"not one of the original study's logs, or was modified — refusing to load it"
            )
        if module == "numpy.core.multiarray":
            module = "numpy._core.multiarray" if hasattr(np, "_core") else module
        return getattr(importlib.import_module(module), name)

    source = "<pickle>"


def load_pickle(path: str | os.PathLike[str]) -> object:
    """Load one of the original study's pickles, admitting only numpy arrays and scalars.

    Raises
    ------
    UnsafePickleError
        When the pickle references any other global (a class, a function such as
        ``os.system``): nothing it asks for is imported or called.
    RecordError
        When the file is unreadable or not a pickle.

    Examples
    --------
    >>> import io, pickle, tempfile, pathlib, numpy as np
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "ok.pkl"
    >>> _ = path.write_bytes(pickle.dumps([0.1, np.arange(3), {"q": np.float64(2)}]))
    >>> load_pickle(path)[1].tolist()
    [0, 1, 2]
    """
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > MAX_PICKLE_BYTES:
            raise RecordError(
                f"{path} is {size} bytes; the original study's pickles are at most "
                f"a few MB (limit {MAX_PICKLE_BYTES}): not one of its logs"
            )
        data = path.read_bytes()
    except OSError as error:
        raise RecordError(f"cannot read {path}: {error.strerror or error}") from None
    unpickler = _RestrictedUnpickler(io.BytesIO(data))
    unpickler.source = str(path)
    try:
        value = unpickler.load()
    except UnsafePickleError:
        raise
    except Exception as error:  # a corrupt pickle can fail in many ways; say which file
        raise RecordError(f"{path} is not a readable pickle: {error}") from None
    _bounded(value, path)
    return value


#: Bounds on one pickle: its size, and the values it holds counted with repetition (a
#: reference to one list a million times counts a million), nested at most this deep.
MAX_PICKLE_BYTES = 64 << 20
MAX_PICKLE_ITEMS = 20_000_000
MAX_PICKLE_DEPTH = 8


def _bounded(value: object, path: Path) -> None:
    """Refuse a pickle whose content is too big or too deep before anything walks it.

    A few hundred bytes of pickle can describe a list that holds one shared list a million
    times, each holding it again: reading it is cheap, turning it into arrays is not. Its
    values are counted with repetition (:func:`pickle_extent`), each distinct list measured
    once, so such a pickle is refused at once rather than after walking its first
    :data:`MAX_PICKLE_ITEMS` values one by one.
    """
    values, height = pickle_extent(value, path)
    if height > MAX_PICKLE_DEPTH:
        raise _too_deep(path)
    if values > MAX_PICKLE_ITEMS:
        raise RecordError(
            f"{path} holds more than {MAX_PICKLE_ITEMS} values (shared values "
            f"counted each time they are used): not one of the original "
            f"study's logs"
        )


def _too_deep(path: Path) -> RecordError:
    return RecordError(
        f"{path}: values nested deeper than {MAX_PICKLE_DEPTH} levels; the "
        f"original study's rows are lists of arrays (users/README.md)"
    )


#: The values that hold other values (a dict's keys are not counted, only its values).
_CONTAINERS = (list, tuple, dict)
_Container: TypeAlias = list[object] | tuple[object, ...] | dict[object, object]


def _leaf_values(item: object, path: Path) -> int:
    """A leaf's count: an array's size (an array of Python objects is refused), else 1."""
    if not isinstance(item, np.ndarray):
        return 1
    if item.dtype.kind == "O":
        raise RecordError(
            f"{path}: an array of Python objects; the original study's arrays hold numbers"
        )
    return int(item.size)


def pickle_extent(value: object, path: Path) -> tuple[int, int]:
    """``(values, height)`` of an unpickled ``value``, as if every shared list were copied.

    With :math:`n(x) = 1` for a scalar, :math:`n(x) =` ``x.size`` for an array and
    :math:`n(x) = |x| + \\sum_{c \\in x} n(c)` for a list, tuple or dict (its values), and the
    height :math:`h(x) = 0` for a value without children, :math:`1 + \\max_c h(c)` otherwise
    (a value at depth :math:`d` below ``value`` exists exactly when :math:`h(\\text{value})
    \\ge d`). Each distinct container is measured once, by identity, so the cost is the
    count of distinct objects, not of :math:`n`. The walk stops (raising the
    :data:`MAX_PICKLE_DEPTH` error) as soon as it would go deeper than that, which also ends
    a cycle (a list that holds itself is infinitely deep), and at an array of Python objects.
    """
    if not isinstance(value, _CONTAINERS):
        return _leaf_values(value, path), 0
    measured: dict[int, tuple[int, int]] = {}
    # (container, its depth, None) to measure; (container, depth, (values, height, the
    # containers it holds)) once those are measured, to add them up.
    stack: list[tuple[_Container, int, tuple[int, int, list[_Container]] | None]]
    stack = [(value, 0, None)]
    while stack:
        item, depth, inner = stack.pop()
        if inner is not None:
            values, height, subs = inner
            for sub in subs:
                n, h = measured[id(sub)]
                values += n
                height = max(height, h + 1)
            measured[id(item)] = (values, height)
            continue
        if id(item) in measured:
            continue
        children = item.values() if isinstance(item, dict) else item
        if not children:
            measured[id(item)] = (0, 0)
            continue
        if depth + 1 > MAX_PICKLE_DEPTH:
            raise _too_deep(path)
        values, subs = len(children), list[_Container]()
        for child in children:
            if isinstance(child, _CONTAINERS):
                subs.append(child)
            else:
                values += _leaf_values(child, path)
        stack.append((item, depth, (values, 1, subs)))
        stack.extend((sub, depth + 1, None) for sub in subs)
    return measured[id(value)]


@dataclass
class ImportReport:
    """What :func:`import_mullen2021` did.

    Attributes
    ----------
    study : Path
        The new study folder.
    participants : list of str
        Participant codes imported (the source folder names, e.g. ``user1``).
    skipped : dict of str to str
        Source folders not imported, with the reason.
    trials : int
        Trials imported.
    messages : int
        MCAP messages written over all trials.
    """

    study: Path
    participants: list[str] = field(default_factory=list)
    skipped: dict[str, str] = field(default_factory=dict)
    trials: int = 0
    messages: int = 0


def default_protocol_path() -> Path:
    """The bundled ``mullen2021-original.yaml``."""
    return bundled_protocol(PROTOCOL_ID)


def _users_folder(src: Path) -> Path:
    for candidate in (src, src / "users"):
        if candidate.is_dir() and any(candidate.glob("user*")):
            return candidate
    raise RecordError(
        f"{src} holds no user* folders; pass the dataset's users/ folder "
        f"(../shared/datasets/mullen2021/users)"
    )


def _trial_files(user: Path, method: str) -> list[tuple[str, Path, Path]]:
    files = []
    for (folder, prior), task in TASKS.items():
        suffix = f"method_{method}" + (f"_prior_{prior}" if prior else "")
        files.append(
            (task, user / folder / f"data_{suffix}.pkl", user / folder / f"game_{suffix}.pkl")
        )
    return files


def _missing(user: Path) -> list[str]:
    return [
        str(p.relative_to(user))
        for method in CONDITIONS
        for _, data, game in _trial_files(user, method)
        for p in (data, game)
        if not p.is_file()
    ]


def _participants(users: Path) -> tuple[list[Path], dict[str, str]]:
    found, skipped = [], {}
    for folder in sorted(p for p in users.iterdir() if p.is_dir()):
        match = re.fullmatch(r"user(\d+)", folder.name)
        missing = _missing(folder)
        if match is None or missing:
            total = len(CONDITIONS) * len(TASKS) * 2
            reasons = (
                [f"incomplete: {total - len(missing)} of {total} trial files present"]
                if missing
                else []
            )
            if match is None:
                reasons.append("not a numbered participant folder (user<N>)")
            skipped[folder.name] = "; ".join(reasons)
            continue
        found.append(folder)
    found.sort(key=lambda p: int(p.name[4:]))
    return found, skipped


#: One logged row's field once :func:`_check_rows` passed it: a real number (time, cost, a
#: trigger flag) or a real array (pose, goals, commands, belief; a list reads as one).
_Field: TypeAlias = float | NDArray[np.float64]


class _Ticks(TypedDict):
    """A trial's logged rows as arrays (:func:`_rows_to_ticks`), one row per tick."""

    t: NDArray[np.float64]
    state: NDArray[np.float64]
    position: NDArray[np.float64]
    targets: NDArray[np.float64]
    a_h: NDArray[np.float64]
    a_r: NDArray[np.float64]
    belief: NDArray[np.float64]
    cost: NDArray[np.float64]
    triggered: NDArray[np.bool_]


def _rows_to_ticks(rows: Sequence[Sequence[_Field]], task: Task, flags: tuple[str, ...]) -> _Ticks:
    """The logged rows as arrays, in labkit's state space where poses are involved."""
    t = np.array([float(r[0]) for r in rows])
    pose = np.array([np.asarray(r[2], dtype=float) for r in rows])
    goals = np.array([np.asarray(r[3], dtype=float) for r in rows])  # (T, G, pose dim)
    if pose.shape[1] == 6:  # x, y, z, roll, pitch, yaw -> position + weighted rotation vector
        state = np.hstack([pose[:, :3], rotvec_from_rpy(pose[:, 3:]) * task.orientation_weight])
        flat = goals.reshape(-1, 6)
        targets = np.hstack([flat[:, :3], rotvec_from_rpy(flat[:, 3:]) * task.orientation_weight])
        targets = targets.reshape(goals.shape)
    else:
        state, targets = pose, goals
    triggered = np.array([[bool(x) for x in r[9 : 9 + len(flags)]] for r in rows])
    return {
        "t": t,
        "state": state,
        "position": pose[:, :3],
        "targets": targets,
        # The authors' joystick units (|a_h| <= 1) in m/s, the unit of the protocol.
        "a_h": np.array([np.asarray(r[4], dtype=float) for r in rows]) * LOGGED_ACTION_UNIT_MPS,
        "a_r": np.array([np.asarray(r[6], dtype=float) for r in rows]),
        "belief": np.array([np.asarray(r[7], dtype=float) for r in rows]),
        "cost": np.array([float(r[8]) for r in rows]),
        "triggered": triggered,
    }


def _check_rows(rows: object, path: Path, task: Task, n_flags: int) -> list[Sequence[_Field]]:
    """Every field the importer uses: its type, shape and range (users/README.md's format);
    returns the rows as checked.

    The rows are checked a column at a time (:func:`_rows_pass`); only when a column fails
    are they walked row by row (:func:`_first_bad_row`), which names the first bad field.
    """
    if not isinstance(rows, list) or not rows:
        raise RecordError(f"{path}: expected a non-empty list of rows; found {type(rows).__name__}")
    shapes = _field_shapes(task, n_flags)
    if not _rows_pass(rows, shapes, 9 + n_flags):
        _first_bad_row(rows, path, shapes, 9 + n_flags)
    return rows


#: The real fields of a logged row the importer uses: (field, what it is), in row order.
_REAL_FIELDS = ((0, "time"), (2, "pose"), (3, "goals"), (4, "a_h"), (6, "a_r"), (7, "belief"))
_COST = 8


def _field_shapes(task: Task, n_flags: int) -> dict[int, tuple[int, ...]]:
    """Each real field's shape in a row of ``task``'s log (its time and cost are scalars)."""
    n_goals = len(task.goals)
    dim = 6 if set(task.state) & {"rx", "ry", "rz"} else 3
    return {0: (), 2: (dim,), 3: (n_goals, dim), 4: (dim,), 6: (dim,), 7: (n_goals,), _COST: ()}


def _rows_pass(rows: list[object], shapes: dict[int, tuple[int, ...]], width: int) -> bool:
    """Whether every row passes :func:`_first_bad_row`'s checks, tested a column at a time.

    Never looser than the row-by-row walk: a column of real numbers of shape
    ``(rows, *shape)`` means each row's field is real numbers of ``shape``; anything else
    (text, objects, ragged rows, complex numbers) fails here and is walked row by row.
    """
    if not all(isinstance(row, list | tuple) and len(row) == width for row in rows):
        return False
    columns = {}
    for k, shape in shapes.items():
        try:
            column = np.asarray([row[k] for row in rows])  # type: ignore[index]
        except (ValueError, TypeError):
            return False
        if column.dtype.kind not in "biuf" or column.shape != (len(rows), *shape):
            return False
        if not np.all(np.isfinite(column)):
            return False
        columns[k] = column
    # Compared as the walk compares them, in float64: unsigned times would wrap around in
    # their own type, bools would be "not equal", and int64 times overflow.
    t, belief = columns[0].astype(np.float64), columns[7]
    if np.any(t[1:] < t[:-1]) or np.any(belief < 0) or np.any(belief > 1):
        return False
    for k in range(9, width):
        try:
            flag = np.asarray([row[k] for row in rows])  # type: ignore[index]
        except (ValueError, TypeError):
            return False
        if flag.shape != (len(rows),) or flag.dtype.kind not in "biuf":
            return False
        if flag.dtype.kind != "b" and not np.all((flag == 0) | (flag == 1)):
            return False
    return True


def _first_bad_row(
    rows: list[object], path: Path, shapes: dict[int, tuple[int, ...]], width: int
) -> None:
    """Walk the rows in order and raise a :class:`RecordError` naming the first bad field."""
    previous = -math.inf
    for i, row in enumerate(rows):
        if not isinstance(row, list | tuple) or len(row) != width:
            raise RecordError(
                f"{path}: row {i} has {len(row) if hasattr(row, '__len__') else '?'}"
                f" fields; the format (users/README.md) has {width}"
            )
        where = f"{path}: row {i}'s"
        for k, what in _REAL_FIELDS:
            value = _real_field(row[k], shapes[k], f"{where} {what} (field {k})")
            if k == 0:
                if float(value) < previous:
                    raise RecordError(
                        f"{where} time {float(value)} s is before row {i - 1}'s "
                        f"{previous} s; the rows must be in time order"
                    )
                previous = float(value)
            # Not checked to sum to 1: the authors' Forgetting manipulation logs beliefs
            # that do not (user8, task3 prior C, sums up to 1.75).
            if k == 7 and (np.any(value < 0) or np.any(value > 1)):
                raise RecordError(
                    f"{where} belief {value.tolist()} has entries outside "
                    f"[0, 1]; a belief is a probability per goal"
                )
        _real_field(row[_COST], (), f"{where} cost (field {_COST})")
        for k in range(9, width):
            if not _is_flag(row[k]):
                raise RecordError(
                    f"{where} field {k} is {row[k]!r}; a trigger flag is true or false"
                )


def _is_flag(value: object) -> bool:
    """Whether ``value`` is one trigger flag: a bool, or a single number that is 0 or 1."""
    if isinstance(value, bool | np.bool_):
        return True
    if isinstance(value, str | bytes):
        return False
    try:
        return np.ndim(value) == 0 and bool(value in (0, 1))  # type: ignore[arg-type]
    except (TypeError, ValueError):  # not a number, or not one (a ragged list)
        return False


def _real_field(value: object, shape: tuple[int, ...], where: str) -> NDArray[np.float64]:
    """``value`` as a finite real array of ``shape``, or a :class:`RecordError` naming it."""
    if isinstance(value, str | bytes):
        raise RecordError(f"{where} is the text {value!r:.40}; expected a number")
    try:
        array = np.asarray(value)
    except (ValueError, TypeError) as error:
        raise RecordError(f"{where} is not an array of numbers: {error}") from None
    if array.dtype.kind not in "biuf":
        kind = "complex" if array.dtype.kind == "c" else str(array.dtype)
        raise RecordError(f"{where} holds {kind} values; expected real numbers")
    if array.shape != shape:
        raise RecordError(f"{where} has shape {array.shape}; expected {shape}")
    if not np.all(np.isfinite(array)):
        raise RecordError(f"{where} holds NaN or infinity; expected finite numbers")
    return array.astype(float)


def _write_trial(
    recorder: TrialRecorder,
    ticks: _Ticks,
    task: Task,
    condition: Condition,
    protocol: Protocol,
    source: Path,
    source_sha256: str,
    flags: tuple[str, ...],
) -> None:
    t0 = ticks["t"][0]
    log_ns = VIRTUAL_EPOCH_NS + np.round((ticks["t"] - t0) * _NS).astype(np.int64)
    period_ns = round(ROW_PERIOD_S * _NS)
    alpha = protocol.autonomy.alpha
    sigma = protocol.autonomy.for_task(task).sigma
    deadband = protocol.autonomy.input_deadband
    goal_ids = list(task.goal_ids)
    candidates = list(task.prompt_ids)
    shown_gui = condition.has("gui")
    recorder.write(
        CLOCK_ANCHOR,
        int(log_ns[0]),
        {
            "clock": "virtual",
            "anchor_utc_ns": VIRTUAL_EPOCH_NS,
            "utc_ns": None,
            "monotonic_ns": None,
            "source": "session",
        },
    )
    recorder.write(
        TRIAL_EVENTS,
        int(log_ns[0]),
        {
            "event": "start",
            "tick": 0,
            "detail": f"imported from {source.name}",
            "data": {
                "source_file": source.as_posix(),
                "source_sha256": source_sha256,
                "true_goal": task.true_goal,
                "rows": len(log_ns),
            },
        },
    )
    fired = np.zeros(ticks["triggered"].shape[1], dtype=bool)
    seq = 0
    for k, now in enumerate(log_ns.tolist()):
        a_h, a_r = ticks["a_h"][k], ticks["a_r"][k]
        belief = ticks["belief"][k]
        cost = float(ticks["cost"][k])
        critical = cost > sigma
        messages: list[tuple[str, dict[str, object]]] = [
            (
                CONTROL_TICK,
                {
                    "tick": k,
                    "scheduled_ns": int(log_ns[0]) + k * period_ns,
                    "actual_ns": now,
                    "lateness_ns": now - int(log_ns[0]) - k * period_ns,
                },
            ),
            (JOYSTICK, {"tick": k, "axes": [], "buttons": [], "a_h": a_h, "source": "gamepad"}),
            (
                BELIEF,
                {
                    "tick": k,
                    "belief": belief,
                    "goal_ids": goal_ids,
                    "updated": bool(np.linalg.norm(a_h) > deadband),
                    "targets": ticks["targets"][k],
                },
            ),
            (
                ASSISTANCE,
                {
                    "tick": k,
                    "a_h": a_h,
                    "a_r": a_r,
                    "a": (1 - alpha) * a_h + alpha * a_r,
                    "alpha": alpha,
                },
            ),
            (
                CRITICALITY,
                {"tick": k, "C": max(cost, 0.0), "sigma": sigma, "critical": bool(critical)},
            ),
            (
                ROBOT_STATE,
                {
                    "tick": k,
                    "state": ticks["state"][k],
                    "position_m": ticks["position"][k],
                    "backend": "franka",
                },
            ),
        ]
        if shown_gui:
            messages.append(
                (
                    GUI_STATE,
                    {
                        "tick": k,
                        "shown": True,
                        "belief": belief,
                        "goal_ids": goal_ids,
                        "alert": bool(critical),
                        "alert_text": None,
                    },
                )
            )
        for j in np.flatnonzero(ticks["triggered"][k] & ~fired):
            prompt_id = flags[j]
            messages.append(
                (
                    PROMPT,
                    {
                        "tick": k,
                        "seq": seq,
                        "event": "decided",
                        "prompt_id": prompt_id,
                        "prompt_index": candidates.index(prompt_id)
                        if prompt_id in candidates
                        else 0,
                        "candidate_ids": candidates,
                        "info_gain_bits": [],
                        "pattern": protocol.prompt_patterns.get(prompt_id),
                        "delivered": True,
                        "ack": None,
                        "ack_latency_ns": None,
                    },
                )
            )
            fired[j] = True
            seq += 1
        recorder.write_many(now, messages)
    recorder.write(
        TRIAL_EVENTS,
        int(log_ns[-1]),
        {"event": "end", "tick": len(log_ns) - 1, "detail": "end of the logged rows"},
    )


def _metrics(
    ticks: _Ticks, task: Task, condition: str, code: str, protocol: Protocol, distractor: float
) -> dict[str, float | None]:
    n = len(ticks["t"])
    table = pd.DataFrame(
        {
            "trial": 0,
            "t_s": ticks["t"] - ticks["t"][0],
            "a_h_norm": np.linalg.norm(ticks["a_h"], axis=1),
            "critical": ticks["cost"] > protocol.autonomy.for_task(task).sigma,
        }
    )
    for g in range(ticks["belief"].shape[1]):
        table[f"belief_{g}"] = ticks["belief"][:, g]
    # A trigger flag turns true when the wristband played the prompt: each one delivered.
    rows = _first_true_rows(ticks["triggered"])
    prompts = pd.DataFrame(
        {"trial": 0, "t_s": [table["t_s"].iloc[i] for i in rows], "delivered": True}
    )
    trials = pd.DataFrame(
        {
            "trial": [0],
            "participant": [code],
            "condition": [condition],
            "task": [task.id],
            "practice": [False],
            "true_goal_index": [task.true_goal_index],
            "end_s": [float(table["t_s"].iloc[n - 1])],
            "distractor_score": [distractor],
        }
    )
    long = trial_metrics(
        trials,
        table,
        input_deadband=protocol.autonomy.input_deadband,
        prompts=prompts,
        nominal_period_s=ROW_PERIOD_S,
        distractor_measure=protocol.analysis.distractor_measure,
    )
    return {
        m: (None if not np.isfinite(v) else float(v))
        for m, v in zip(long["measure"], long["value"], strict=True)
    }


def _first_true_rows(triggered: NDArray[np.bool_]) -> list[int]:
    rows = []
    for j in range(triggered.shape[1]):
        hits = np.flatnonzero(triggered[:, j])
        if hits.size:
            rows.append(int(hits[0]))
    return sorted(rows)


def _import_trial(
    ledger: Ledger,
    spec: Protocol,
    users: Path,
    code: str,
    session_id: int,
    row: Trial,
    data_path: Path,
    game_path: Path,
) -> RecordingSummary:
    """One planned trial: load and check its two pickles, record its MCAP, complete it."""
    task = spec.task(row.task)
    flags = PROMPT_FLAGS[data_path.parent.name]
    rows = _check_rows(load_pickle(data_path), data_path, task, len(flags))
    distractor = load_pickle(game_path)
    if isinstance(distractor, bool) or not isinstance(distractor, float | int | np.floating):
        raise RecordError(
            f"{game_path}: expected a number (the distractor score); found "
            f"{type(distractor).__name__}"
        )
    if not math.isfinite(float(distractor)) or distractor < 0:
        raise RecordError(
            f"{game_path}: the distractor score is {distractor}; expected a finite number >= 0"
        )
    ticks = _rows_to_ticks(rows, task, flags)
    mcap_path = inside(ledger.folder, "recordings", f"{code}_{row.condition}_{row.task}.mcap")
    ledger.trial_running(row.id, mcap_path, nominal_rate_hz=spec.control_rate_hz)
    relative = data_path.relative_to(users)
    method = {c: m for m, c in CONDITIONS.items()}[row.condition]
    metadata = {
        "study": ledger.study().name,
        "participant": code,
        "session": session_id,
        "condition": row.condition,
        "task": row.task,
        "trial": row.id,
        "protocol_sha256": spec.sha256,
        "seed": 0,
        "source": "mullen2021",
        "source_method": method,
        "source_file": relative.as_posix(),
    }
    sha = hashlib.sha256(data_path.read_bytes()).hexdigest()
    with TrialRecorder(mcap_path, metadata=metadata) as recorder:
        _write_trial(
            recorder, ticks, task, spec.condition(row.condition), spec, relative, sha, flags
        )
    summary = recorder.close()
    metrics = _metrics(ticks, task, row.condition, code, spec, float(distractor))
    # The original logs do not say how a trial ended (goal, time limit or the experimenter).
    ledger.trial_complete(row.id, summary, metrics, end_reason="imported")
    return summary


def import_mullen2021(
    src: str | os.PathLike[str],
    study: str | os.PathLike[str],
    *,
    protocol_path: str | os.PathLike[str] | None = None,
    participants: list[str] | None = None,
    progress: Callable[[str], None] | None = None,
) -> ImportReport:
    """Create the study ``study`` from the original study's logs in ``src``.

    Parameters
    ----------
    src : path-like
        The dataset's ``users/`` folder (or the folder holding it).
    study : path-like
        A new or empty folder for the study.
    protocol_path : path-like, optional
        Default :func:`default_protocol_path` (``protocols/mullen2021-original.yaml``).
    participants : list of str, optional
        Import only these source folders (e.g. ``["user1", "user2"]``); default all complete
        ones. Incomplete folders (``userx``) are reported in :attr:`ImportReport.skipped`.
    progress : callable, optional
        Called with a line of text per participant.

    Returns
    -------
    ImportReport
    """

    users = _users_folder(Path(src))
    protocol_file = Path(protocol_path) if protocol_path else default_protocol_path()
    folders, skipped = _participants(users)
    if participants is not None:
        unknown = sorted(set(participants) - {f.name for f in folders})
        if unknown:
            raise RecordError(f"no complete participant folders {unknown} in {users}")
        folders = [f for f in folders if f.name in participants]
    target = Path(study)
    if target.exists() and (not target.is_dir() or any(target.iterdir())):
        raise RecordError(
            f"{target} is not a new or empty folder; an import creates a study "
            "of its own: name a folder that does not exist yet"
        )
    # The study is built in a hidden folder beside the target and renamed into place only
    # when every trial imported: a refused (or killed) import leaves no half-made study.
    target.parent.mkdir(parents=True, exist_ok=True)
    for stale in target.parent.glob(f".{target.name}.import-*"):
        shutil.rmtree(stale, ignore_errors=True)
    staging = target.parent / f".{target.name}.import-{secrets.token_hex(4)}"
    try:
        report = _import_into(staging, target, users, protocol_file, folders, skipped, progress)
        os.replace(staging, target)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return report


def _import_into(
    staging: Path,
    target: Path,
    users: Path,
    protocol_file: Path,
    folders: list[Path],
    skipped: dict[str, str],
    progress: Callable[[str], None] | None,
) -> ImportReport:
    ledger = create_study(staging, protocol_file, name=target.resolve().name)
    report = ImportReport(study=target, skipped=skipped)
    try:
        spec = parse_protocol(ledger.protocol().content, str(protocol_file))
        order = list(spec.condition_ids)
        for name, reason in skipped.items():
            ledger.add_note(f"source folder {name} not imported: {reason}", kind="deviation")
        ledger.add_note(
            f"imported by `labkit import mullen2021` from {users} (Mullen et al. 2021 raw logs); "
            f"condition orders, wall-clock dates, joystick axes and AR frames were not logged: "
            f"each participant's order is recorded as the protocol's, times are relative to the "
            f"first row on labkit's virtual epoch"
        )
        ledger.add_note(
            "demographics were published only in aggregate (paper §V): 10 participants from "
            "the Virginia Tech community, 4 female, age 24.3 ± 3.0 years; half had used a robot "
            "arm before, two had used AR; none are stored per participant"
        )
        ledger.record_provenance(seeds={})
        for folder in folders:
            code = folder.name
            ledger.add_participant(code, consent=True, condition_order=order)
            session = ledger.start_session(
                code,
                seed=0,
                clock_kind="virtual",
                robot_backend="franka",
                clock_anchor_utc_ns=VIRTUAL_EPOCH_NS,
            )
            plan = [
                PlannedTrial(b, cond, task)
                for b, cond in enumerate(order)
                for task in TASKS.values()
            ]
            planned = ledger.plan_trials(session.id, plan)
            files = {
                (CONDITIONS[m], task): (data, game)
                for m in CONDITIONS
                for task, data, game in _trial_files(folder, m)
            }
            for row in planned:
                summary = _import_trial(
                    ledger, spec, users, code, session.id, row, *files[(row.condition, row.task)]
                )
                report.trials += 1
                report.messages += summary.message_count
            ledger.end_session(session.id)
            report.participants.append(code)
            if progress is not None:
                progress(f"{code}: {len(planned)} trials")
    finally:
        ledger.close()
    return report
