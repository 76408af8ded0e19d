"""Where the robot stands in the headset's space: a least-squares rigid fit of placed points.

The experimenter places a point in the headset at each of three or more known robot positions
(the end effector moved there, its position read from ``/tf``). :func:`fit_rigid` finds the
rotation and translation that carry the robot-frame points onto the headset-frame points with
the least squared error (Kabsch's method), and :func:`check_fit` refuses a fit whose residual
says the points were placed badly. The page (``hololens/src/calibration.js``) computes the same
fit for display; labkit recomputes it here and its verdict is the one recorded.

:class:`HeadsetCalibration` is the calibration a live server uses: it judges what a page sends
(:meth:`~HeadsetCalibration.judge`, the ``/ar/calibration`` verdict), keeps an accepted one,
stores it with the session and restores it (checked again) when the session's server starts,
and gives the ``/tf`` transform headset → robot_base that the page places the scene with.

Examples
--------
>>> import numpy as np
>>> robot = np.array([[0.0, 0, 0], [0.5, 0, 0], [0, 0.4, 0], [0, 0, 0.3]])
>>> turn = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])  # 90° about z
>>> fit = fit_rigid(robot, robot @ turn.T + [1.0, 2.0, 0.5])
>>> np.round(fit.rotation, 6).tolist() == turn.tolist(), np.round(fit.translation, 6).tolist()
(True, [1.0, 2.0, 0.5])
>>> fit.rms_residual_m < 1e-12
True
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypedDict, cast

import numpy as np
import orjson

from labkit.errors import DeviceError

__all__ = [
    "MAX_COORDINATE_M",
    "MAX_POINTS",
    "MAX_RMS_RESIDUAL_M",
    "CalibrationError",
    "CalibrationVerdict",
    "HeadsetCalibration",
    "HeadsetTransform",
    "Quaternion",
    "RigidFit",
    "Stamp",
    "Vector3",
    "check_fit",
    "fit_rigid",
    "quaternion_from_matrix",
]

_log = logging.getLogger("labkit.live")

#: Largest RMS residual accepted, metres: a hand-placed point is good to about a centimetre,
#: and the overlay's waypoints are 2 cm spheres, so 2 cm RMS still draws them on their targets.
MAX_RMS_RESIDUAL_M = 0.02
#: Largest coordinate accepted, metres: a lab room is a few metres across, so a point beyond
#: 100 m was not placed in it (and 1e308 would overflow the fit's sums to infinity).
MAX_COORDINATE_M = 100.0
#: Most points a calibration may have: one per robot position, a handful in practice.
MAX_POINTS = 64


class CalibrationError(DeviceError):
    """Calibration points that cannot give a trustworthy robot-to-headset transform."""


class Vector3(TypedDict):
    """A point or translation, metres (foxglove's ``Vector3``)."""

    x: float
    y: float
    z: float


class Quaternion(TypedDict):
    """A rotation as a unit quaternion (foxglove's ``Quaternion``)."""

    x: float
    y: float
    z: float
    w: float


class Stamp(TypedDict):
    """A time as foxglove writes it: whole seconds and nanoseconds."""

    sec: int
    nsec: int


class CalibrationVerdict(TypedDict):
    """labkit's answer to a calibration request: the ``/ar/calibration`` message as recorded
    (schema ``labkit.ARCalibration``); the fit's fields are None when no fit was possible."""

    accepted: bool
    reason: str | None
    rotation: Quaternion | None
    translation: Vector3 | None
    rms_residual_m: float | None
    max_residual_m: float | None
    max_rms_residual_m: float
    client: str | None
    robot_points: list[list[float]]
    headset_points: list[list[float]]


class HeadsetTransform(TypedDict):
    """Where the robot base stands in the headset's space: the ``/tf`` message (schema
    ``foxglove.FrameTransform``) headset → robot_base."""

    timestamp: Stamp
    parent_frame_id: str
    child_frame_id: str
    translation: Vector3
    rotation: Quaternion


@dataclass(frozen=True)
class RigidFit:
    """A rigid transform ``y ≈ R·x + t`` from robot-base coordinates to headset coordinates.

    Attributes
    ----------
    rotation : numpy.ndarray
        R, shape (3, 3), a proper rotation (det = +1).
    translation : numpy.ndarray
        t, shape (3,), metres.
    residuals_m : numpy.ndarray
        ‖R·x_i + t − y_i‖ per point, metres.
    """

    rotation: np.ndarray
    translation: np.ndarray
    residuals_m: np.ndarray

    @property
    def rms_residual_m(self) -> float:
        """Root-mean-square residual, metres."""
        return float(np.sqrt(np.mean(self.residuals_m**2)))

    @property
    def max_residual_m(self) -> float:
        """Largest single residual, metres."""
        return float(np.max(self.residuals_m))

    def as_message(self) -> dict[str, Any]:
        """Rotation (quaternion x, y, z, w) and translation as JSON-ready dicts."""
        return {
            "rotation": self.quaternion(),
            "translation": self.translation_m(),
            "rms_residual_m": self.rms_residual_m,
            "max_residual_m": self.max_residual_m,
        }

    def quaternion(self) -> Quaternion:
        """The rotation as a unit quaternion (w ≥ 0)."""
        qx, qy, qz, qw = quaternion_from_matrix(self.rotation)
        return {"x": qx, "y": qy, "z": qz, "w": qw}

    def translation_m(self) -> Vector3:
        """The translation, metres."""
        tx, ty, tz = (float(v) for v in self.translation)
        return {"x": tx, "y": ty, "z": tz}


def _points(name: str, value: Any) -> np.ndarray:
    try:
        pts = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise CalibrationError(
            f"calibration: {name} must be a list of [x, y, z] points in metres; got {value!r:.80}"
        ) from None
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise CalibrationError(
            f"calibration: {name} must have shape (N, 3); got {pts.shape}; give [x, y, z] per point"
        )
    if pts.shape[0] > MAX_POINTS:
        raise CalibrationError(
            f"calibration: {name} has {pts.shape[0]} points; give at most {MAX_POINTS} points "
            "(a calibration needs 3 or more)"
        )
    if not np.all(np.isfinite(pts)):
        raise CalibrationError(f"calibration: {name} holds a NaN or infinite coordinate")
    worst = float(np.max(np.abs(pts), initial=0.0))
    if worst > MAX_COORDINATE_M:
        raise CalibrationError(
            f"calibration: {name} must be within ±{MAX_COORDINATE_M:g} m of their origin; got a "
            f"coordinate of {worst:.3g} m; place the points in the room, in metres"
        )
    return pts


def fit_rigid(robot_points: Any, headset_points: Any) -> RigidFit:
    """Least-squares rigid transform carrying ``robot_points`` onto ``headset_points``.

    Parameters
    ----------
    robot_points : array_like
        Shape (N, 3), N ≥ 3: the known positions in the robot base frame, metres.
    headset_points : array_like
        Shape (N, 3): where the experimenter placed each one in the headset's space, metres.

    Returns
    -------
    RigidFit
        R, t and the residual of each point.

    Raises
    ------
    CalibrationError
        Fewer than three points, mismatched counts, or points (nearly) on one line, for which
        the rotation about that line is undetermined.

    Notes
    -----
    Kabsch's method: with centroids :math:`\\bar x, \\bar y` and the cross-covariance
    :math:`H = \\sum_i (x_i - \\bar x)(y_i - \\bar y)^T = U S V^T`,

    .. math::

        R = V \\,\\mathrm{diag}(1, 1, \\det(V U^T))\\, U^T, \\qquad t = \\bar y - R \\bar x

    minimises :math:`\\sum_i \\lVert R x_i + t - y_i \\rVert^2` over proper rotations (the
    diagonal factor turns a reflection into the nearest rotation).

    References
    ----------
    W. Kabsch, "A solution for the best rotation to relate two sets of vectors", Acta Cryst.
    A32 (1976) 922–923.

    Examples
    --------
    >>> pts = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    >>> fit_rigid(pts, [[p[0] + 0.1, p[1], p[2]] for p in pts]).translation.round(6).tolist()
    [0.1, 0.0, 0.0]
    """
    x = _points("robot_points", robot_points)
    y = _points("headset_points", headset_points)
    if x.shape[0] != y.shape[0]:
        raise CalibrationError(
            f"calibration: {x.shape[0]} robot points but {y.shape[0]} headset points; place one "
            "headset point per robot position"
        )
    if x.shape[0] < 3:
        raise CalibrationError(
            f"calibration needs at least 3 points; got {x.shape[0]}; place more points"
        )
    xc, yc = x.mean(axis=0), y.mean(axis=0)
    dx, dy = x - xc, y - yc
    # Points on (nearly) one line leave the rotation about it free: the second singular value
    # of the robot points' spread is then ~0. 1 cm of spread off the line is enough to fix it.
    spread = np.linalg.svd(dx, compute_uv=False)
    if spread.shape[0] < 2 or spread[1] < 0.01:
        raise CalibrationError(
            "calibration: the robot points lie on one line (less than 1 cm off it); place points "
            "at robot positions that span a triangle of at least a few centimetres"
        )
    u, _, vt = np.linalg.svd(dx.T @ dy)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rotation = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    translation = yc - rotation @ xc
    residuals = np.linalg.norm(x @ rotation.T + translation - y, axis=1)
    return RigidFit(rotation, translation, residuals)


def check_fit(fit: RigidFit, max_rms_m: float = MAX_RMS_RESIDUAL_M) -> RigidFit:
    """``fit`` if its RMS residual is at most ``max_rms_m``; otherwise a clear refusal.

    Examples
    --------
    >>> fit = fit_rigid([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
    ...                 [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.2]])
    >>> check_fit(fit)
    Traceback (most recent call last):
    ...
    labkit.live.calibration.CalibrationError: calibration refused: RMS residual 0.081 m ...
    """
    if fit.rms_residual_m > max_rms_m:
        worst = int(np.argmax(fit.residuals_m))
        raise CalibrationError(
            f"calibration refused: RMS residual {fit.rms_residual_m:.3f} m exceeds "
            f"{max_rms_m:.3f} m (point {worst + 1} is off by {fit.max_residual_m:.3f} m); "
            "place the points again, on the robot positions shown"
        )
    return fit


def quaternion_from_matrix(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """Unit quaternion (x, y, z, w), w ≥ 0, of a rotation matrix.

    Notes
    -----
    Shepperd's method: take the largest of :math:`4w^2 = 1 + \\mathrm{tr} R` and
    :math:`4q_i^2 = 1 + 2R_{ii} - \\mathrm{tr} R`, and the others from the off-diagonal sums,
    which avoids dividing by a small number.

    Examples
    --------
    >>> np.round(quaternion_from_matrix(np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])), 6)
    array([0.      , 0.      , 0.707107, 0.707107])
    """
    m = np.asarray(rotation, dtype=float)
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    candidates = (1 + tr, 1 + 2 * m[0, 0] - tr, 1 + 2 * m[1, 1] - tr, 1 + 2 * m[2, 2] - tr)
    k = int(np.argmax(candidates))
    s = 2.0 * np.sqrt(candidates[k])
    if k == 0:
        q = ((m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, s / 4)
    elif k == 1:
        q = (s / 4, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s)
    elif k == 2:
        q = ((m[0, 1] + m[1, 0]) / s, s / 4, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s)
    else:
        q = ((m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, s / 4, (m[1, 0] - m[0, 1]) / s)
    sign = -1.0 if q[3] < 0 else 1.0
    x, y, z, w = (float(sign * v) for v in q)
    return (x, y, z, w)


class HeadsetCalibration:
    """The calibration a live server uses: judged, kept, stored with the session, restored.

    Parameters
    ----------
    file : path, optional
        Where an accepted calibration is stored (``<study>/live/calibration.json``) and restored
        from; None keeps it in memory only.
    max_rms_residual_m : float
        Calibrations with a larger RMS residual are refused, metres.

    Examples
    --------
    >>> cal = HeadsetCalibration()
    >>> pts = [[0, 0, 0], [0.5, 0, 0], [0, 0.4, 0], [0, 0, 0.3]]
    >>> verdict = cal.judge("ws-1", orjson.dumps({"robot_points": pts, "headset_points": pts}))
    >>> verdict["accepted"], cal.current is verdict, cal.transform(5)["child_frame_id"]
    (True, True, 'robot_base')
    >>> cal.judge(None, b"[]")["reason"].endswith("got a malformed message")
    True
    """

    def __init__(
        self, file: Path | None = None, max_rms_residual_m: float = MAX_RMS_RESIDUAL_M
    ) -> None:
        self.file = file
        self.max_rms_residual_m = max_rms_residual_m
        #: The accepted verdict in use, or None (not calibrated).
        self.current: CalibrationVerdict | None = None

    def judge(self, client: str | None, data: bytes) -> CalibrationVerdict:
        """Fit and check a page's request ``data``; keep and store it if accepted.

        The verdict is returned either way (a refusal says why), for the caller to record.
        """
        verdict: CalibrationVerdict = {
            "accepted": False,
            "reason": None,
            "rotation": None,
            "translation": None,
            "rms_residual_m": None,
            "max_residual_m": None,
            "max_rms_residual_m": self.max_rms_residual_m,
            "client": client,
            "robot_points": [],
            "headset_points": [],
        }
        robot: object = []
        headset: object = []
        try:
            request = orjson.loads(data)
            robot, headset = request["robot_points"], request["headset_points"]
            fit = fit_rigid(robot, headset)
            verdict["rotation"], verdict["translation"] = fit.quaternion(), fit.translation_m()
            verdict["rms_residual_m"] = fit.rms_residual_m
            verdict["max_residual_m"] = fit.max_residual_m
            check_fit(fit, self.max_rms_residual_m)
        except CalibrationError as error:
            verdict["reason"] = str(error)
        except np.linalg.LinAlgError as error:  # the checks above should leave none
            verdict["reason"] = f"calibration: the fit failed ({error}); place the points again"
        except (orjson.JSONDecodeError, KeyError, TypeError):
            verdict["reason"] = (
                "calibration: expected {robot_points: [[x, y, z], ...], "
                "headset_points: [[x, y, z], ...]}; got a malformed message"
            )
        else:
            verdict["accepted"] = True
        verdict["robot_points"] = _point_list(robot)
        verdict["headset_points"] = _point_list(headset)
        if verdict["accepted"]:
            self.current = verdict
            self._store(verdict)
            _log.info(
                "live: calibration accepted from %s (RMS %.4f m)", client, verdict["rms_residual_m"]
            )
        else:
            _log.warning("live: %s", verdict["reason"])
        return verdict

    def transform(self, t_ns: int) -> HeadsetTransform:
        """The ``/tf`` message headset → robot_base at ``t_ns`` for the calibration in use."""
        cal = self.current
        if cal is None or cal["rotation"] is None or cal["translation"] is None:
            raise CalibrationError("calibration: no accepted calibration to place the robot")
        return {
            "timestamp": {"sec": t_ns // 1_000_000_000, "nsec": t_ns % 1_000_000_000},
            "parent_frame_id": "headset",
            "child_frame_id": "robot_base",
            "translation": cal["translation"],
            "rotation": cal["rotation"],
        }

    def _store(self, verdict: CalibrationVerdict) -> None:
        path = self.file
        if path is None:
            return
        tmp = path.with_suffix(".tmp")
        tmp.write_bytes(orjson.dumps(verdict, option=orjson.OPT_INDENT_2))
        tmp.replace(path)

    def restore(self) -> None:
        """Use the stored calibration if there is one and it still passes the check (a file
        edited by hand or a stricter limit since: a warning, and the headset is calibrated
        again)."""
        path = self.file
        if path is None or not path.is_file():
            return
        try:
            stored = orjson.loads(path.read_bytes())
            check_fit(
                fit_rigid(stored["robot_points"], stored["headset_points"]), self.max_rms_residual_m
            )
        except (CalibrationError, orjson.JSONDecodeError, KeyError, TypeError) as error:
            _log.warning(
                "live: ignored the stored calibration %s (%s); calibrate again", path, error
            )
            return
        # The file was written by _store from an accepted verdict, and its points fit again.
        self.current = cast(CalibrationVerdict, {**stored, "client": None})


def _point_list(points: object) -> list[list[float]]:
    """The [x, y, z] points of a request as recorded (anything else left out)."""
    if not isinstance(points, list):
        return []
    try:
        kept = [
            [float(v) for v in p]
            for p in points[:MAX_POINTS]
            if isinstance(p, list) and len(p) == 3
        ]
    except (TypeError, ValueError, OverflowError):
        return []
    # What a JSON number cannot hold is not recorded as one.
    return kept if all(math.isfinite(v) for p in kept for v in p) else []
