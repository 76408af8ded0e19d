"""The distractor game as a pure model: a moving target, the cursor, and time-on-target scoring.

The participant tracks a target with the mouse while teaching the robot with the joystick; the
paper's distractor score measures how much attention the feedback left for this secondary task.
This module holds the game's rules only, with no pygame and no clock, so that the window
(:mod:`labkit.devices.distractor.screen`) and the window-less demo play exactly the same game:

* The game advances by elapsed time, not by frames: each :meth:`DistractorGame.step` is given
  the time since the previous frame (the screen's monotonic clock, or the session's simulated
  clock), so a screen that draws 15 frames a second instead of 60 still plays the game in real
  time, and play time equals the time the trial ran (paused time excluded). Without a time
  the step is one nominal frame of ``1 / frame_rate_hz`` seconds (frame ``k`` ends at play time
  ``round(k * 1e9 / frame_rate_hz)`` ns).
* The achieved frame rate, frames played over play time, is part of the score
  (:attr:`DistractorScore.frame_rate_hz`), so a trial whose screen drew too few frames is
  known as such.
* The target's centre follows a sum of sinusoids per axis with seeded frequencies, amplitudes
  and phases: smooth (bounded speed and acceleration), not periodic within a trial (the
  frequencies are incommensurate), and kept inside the screen with a margin of one radius.
* The target never enters the GUI panel's rectangle
  (:data:`~labkit.devices.distractor.layout.GUI_PANEL`, top right), in every condition: the
  GUI condition draws its belief panel there, and the game is the same in all conditions so
  that the distractor score measures the same thing in each. The play area's right edge bends
  smoothly around the panel, so the path stays smooth, and the path plays a little faster to
  keep its RMS speed (the Notes of :class:`DistractorGame`).
* A frame is *on target* when the cursor lies inside the target's circle, measured in pixels
  so that the circle is round on a screen of any aspect ratio.
* Score: ``distractor_score`` is the fraction of play time with the cursor on the target;
  points accrue at ``points_per_s`` per second on target. Paused time counts for neither.

Positions are normalised screen coordinates, ``(0, 0)`` top-left and ``(1, 1)`` bottom-right
(as in :class:`~labkit.devices.inputs.PointerDevice`); the recorded payloads are in pixels of
the configured ``size_px``, as the ``labkit.DistractorFrame`` schema asks.

Examples
--------
>>> game = DistractorGame.from_seed(7, "P01", "trial-3")
>>> frame = game.step(game.target_xy)           # cursor exactly on the target
>>> frame.on_target, frame.frame, frame.running
(True, 0, True)
>>> for _ in range(59):
...     _ = game.step((0.0, 0.0))               # cursor in the corner, off target
>>> score = game.stop()
>>> score.frames, score.frames_on_target, round(score.score, 4), score.final
(60, 1, 0.0167, True)
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import Any

import numpy as np

from labkit.devices.distractor.layout import GUI_PANEL, Rect
from labkit.errors import DeviceError
from labkit.seeding import component_rng

__all__ = [
    "LOW_FRAME_RATE",
    "DistractorConfig",
    "DistractorError",
    "DistractorFrame",
    "DistractorGame",
    "DistractorScore",
]

_TAU = 2.0 * math.pi

#: The fault code of a trial whose game was drawn below the protocol's ``distractor.min_fps``
#: (device ``distractor``, severity warning: the trial is kept and marked degraded).
LOW_FRAME_RATE = "low_frame_rate"


class DistractorError(DeviceError):
    """The distractor game was asked for something its state does not allow (step after stop)."""


@dataclass(frozen=True, slots=True)
class DistractorConfig:
    """The distractor's parameters, as a protocol sets them.

    Attributes
    ----------
    size_px : tuple of int
        Screen (game area) width and height, pixels; recorded coordinates are in these pixels.
    radius_px : float
        Target radius, pixels.
    frame_rate_hz : float
        Frame rate of the game, frames per second.
    points_per_s : float
        Points earned per second with the cursor on the target.
    n_components : int
        Sinusoids summed per axis of the target's path.
    frequency_spread : float
        Ratio of the fastest to the slowest sinusoid (>= 1); the frequencies are drawn in
        ``[1, frequency_spread]`` and then scaled so that the path has the mean speed.
    mean_speed : float
        Root-mean-square speed of the target, screen heights per second.
    score_period_s : float
        A score message is due at least this often during play, seconds.
    """

    size_px: tuple[int, int] = (1280, 720)
    radius_px: float = 40.0
    frame_rate_hz: float = 60.0
    points_per_s: float = 10.0
    n_components: int = 3
    frequency_spread: float = 5.0
    mean_speed: float = 0.25
    score_period_s: float = 1.0

    def __post_init__(self) -> None:
        width, height = self.size_px
        if width <= 0 or height <= 0:
            raise DistractorError(f"size_px must be two positive pixel counts; got {self.size_px}")
        if not 0 < 2 * self.radius_px < min(width, height):
            raise DistractorError(
                f"radius_px must be positive and the target must fit on the {width}x{height} "
                f"screen; got radius_px={self.radius_px}"
            )
        if self.frame_rate_hz <= 0 or self.n_components < 1 or self.score_period_s <= 0:
            raise DistractorError(
                "frame_rate_hz and score_period_s must be positive and n_components >= 1; got "
                f"{self.frame_rate_hz}, {self.score_period_s}, {self.n_components}"
            )
        r_x, r_y = self.radius_px / width, self.radius_px / height
        if not (2 * r_x < GUI_PANEL.left and GUI_PANEL.bottom + 2 * r_y < 1):
            raise DistractorError(
                f"radius_px must let the target pass left of and below the GUI panel on the "
                f"{width}x{height} screen (less than {GUI_PANEL.left * width / 2:.1f} and "
                f"{(1 - GUI_PANEL.bottom) * height / 2:.1f} px); got radius_px={self.radius_px}"
            )
        if not self.frequency_spread >= 1 or not self.mean_speed > 0:
            raise DistractorError(
                "frequency_spread must be >= 1 and mean_speed > 0; got "
                f"{self.frequency_spread}, {self.mean_speed}"
            )


@dataclass(frozen=True, slots=True)
class DistractorFrame:
    """One frame of the game, as drawn and as recorded on ``/distractor/frame``.

    Attributes
    ----------
    frame : int
        Frame index within the trial, from 0 (paused frames are counted and recorded too).
    play_ns : int
        Play time at the end of this frame, nanoseconds (paused time excluded).
    target_xy : tuple of float
        Target centre, normalised screen coordinates.
    radius_px : float
        Target radius, pixels.
    cursor_xy : tuple of float
        Cursor position, normalised screen coordinates.
    on_target : bool
        The cursor is inside the target (always ``False`` while paused: nothing is scored).
    running : bool
        ``False`` while the game is paused.
    size_px : tuple of int
        The game's screen size, pixels, to convert the normalised coordinates.
    """

    frame: int
    play_ns: int
    target_xy: tuple[float, float]
    radius_px: float
    cursor_xy: tuple[float, float]
    on_target: bool
    running: bool
    size_px: tuple[int, int]

    def to_payload(self) -> dict[str, Any]:
        """The ``labkit.DistractorFrame`` message: pixels, origin top-left, y down."""
        width, height = self.size_px
        return {
            "frame": self.frame,
            "target_px": [self.target_xy[0] * width, self.target_xy[1] * height],
            "target_radius_px": self.radius_px,
            "cursor_px": [self.cursor_xy[0] * width, self.cursor_xy[1] * height],
            "on_target": self.on_target,
            "running": self.running,
        }


@dataclass(frozen=True, slots=True)
class DistractorScore:
    """The running score, as recorded on ``/distractor/score``.

    Attributes
    ----------
    points : float
        Points earned so far (``points_per_s`` per second on target).
    time_on_target_ns : int
        Play time with the cursor inside the target, nanoseconds.
    elapsed_ns : int
        Play time so far (paused time excluded), nanoseconds.
    frames : int
        Frames played so far (paused frames are recorded but not scored).
    frames_on_target : int
        Frames played with the cursor on the target.
    final : bool
        ``True`` for the trial's final score (after :meth:`DistractorGame.stop`).
    """

    points: float
    time_on_target_ns: int
    elapsed_ns: int
    frames: int
    frames_on_target: int
    final: bool = False

    @property
    def on_target_s(self) -> float:
        """Time on target, seconds."""
        return self.time_on_target_ns / 1e9

    @property
    def play_s(self) -> float:
        """Play time, seconds."""
        return self.elapsed_ns / 1e9

    @property
    def frame_rate_hz(self) -> float:
        """The achieved frame rate, frames played per second of play (0 before play)."""
        return self.frames / (self.elapsed_ns / 1e9) if self.elapsed_ns else 0.0

    @property
    def score(self) -> float:
        """``distractor_score``: the fraction of play time on target, in [0, 1] (0 before play)."""
        return self.time_on_target_ns / self.elapsed_ns if self.elapsed_ns else 0.0

    def to_payload(self) -> dict[str, Any]:
        """The ``labkit.DistractorScore`` message."""
        return {
            "points": self.points,
            "time_on_target_ns": self.time_on_target_ns,
            "elapsed_ns": self.elapsed_ns,
            "frames": self.frames,
            "frames_on_target": self.frames_on_target,
            "frame_rate_hz": self.frame_rate_hz,
            "final": self.final,
        }


class DistractorGame:
    """The distractor's state over one trial: call :meth:`step` once per frame, with the time
    since the previous frame.

    Parameters
    ----------
    rng : numpy.random.Generator
        The game's own generator (see :meth:`from_seed`); it is used only here, to draw the
        target's path, so the path depends on the seed alone.
    config : DistractorConfig
        The game's parameters.

    Notes
    -----
    Per axis the target follows

    .. math::

        x(t) = \\tfrac{1}{2} + \\sum_{i=1}^{n} A_i \\sin(\\omega_i t + \\varphi_i),
        \\qquad \\sum_i A_i = \\tfrac{1}{2} - r,

    so the target roams the whole screen and never leaves it (:math:`r` is the radius as a
    fraction of that axis), with random positive weights for the :math:`A_i`, phases
    :math:`\\varphi_i` uniform in :math:`[0, 2\\pi)`, and relative frequencies drawn one per
    slice of ``[1, frequency_spread]`` (so no two are close), all scaled by one factor per axis
    so that the axis's RMS speed :math:`\\sqrt{\\sum_i (A_i \\omega_i)^2 / 2}` carries half of
    ``mean_speed``'s square. ``t`` is play time: the target freezes while paused and moves on
    smoothly after :meth:`resume`.

    The point :math:`(x, y)` is then bent around the GUI panel, the rectangle
    :math:`[L, R] \\times [T, B]` of :data:`~labkit.devices.distractor.layout.GUI_PANEL` (top
    right), so that the target's circle never overlaps it. With :math:`r_x, r_y` the radius as a
    fraction of the width and of the height, the right edge of the play area is

    .. math::

        c(y) = (L - r_x) + (1 - L)\\, S\\!\\left(\\frac{y - y_a}{1 - r_y - y_a}\\right),
        \\qquad y_a = B + r_y, \\qquad S(u) = 3u^2 - 2u^3 \\text{ on } [0, 1]

    (:math:`S = 0` below and 1 above), and the target is drawn at

    .. math::

        x' = r_x + (x - r_x)\\, \\frac{c(y) - r_x}{1 - 2 r_x}, \\qquad y' = y.

    Level with the panel (:math:`y < y_a`) the circle stays left of it
    (:math:`x' + r_x \\le L`); below it (:math:`y \\ge y_a`) its top is under the panel's
    bottom; at the bottom edge the play area has its full width. The bend is the same in every
    condition, so the game (and the score) is the same whether or not the panel is shown.

    The bend slows the target's horizontal motion level with the panel (by about 4-12 % in
    RMS speed on the default 1280 x 720 game). So the path plays :attr:`speed_up` times faster,
    the ratio of the unbent to the bent path's RMS speed measured over 20 minutes of this path,
    and the target's RMS speed is ``mean_speed`` again.
    """

    def __init__(self, rng: np.random.Generator, config: DistractorConfig | None = None) -> None:
        self.config = config = config if config is not None else DistractorConfig()
        width, height = config.size_px
        self._size_px = (int(width), int(height))
        self._radius_px = float(config.radius_px)
        self._radius2_px = self._radius_px**2
        frequencies = _draw_frequencies(rng, config)
        paths = (
            _draw_path(rng, config, frequencies[0], axis_px=width, height_px=height),
            _draw_path(rng, config, frequencies[1], axis_px=height, height_px=height),
        )
        self._bend = _Bend.around(GUI_PANEL, self._radius_px / width, self._radius_px / height)
        # The bend slows the target level with the panel: speed the path up to make up for it.
        self._speed_up = 1.0 / self._bend.speed_loss(paths, width / height)
        self._paths = _faster(paths, self._speed_up)
        self._frame_ns_f = 1e9 / config.frame_rate_hz
        self._score_period_ns = round(config.score_period_s * 1e9)
        self._next_score_ns = self._score_period_ns
        self._points_per_ns = config.points_per_s / 1e9
        self._frame = 0  # frames produced, paused ones included
        self._played = 0  # frames played
        self._played_on = 0
        self._elapsed_ns = 0
        self._on_ns = 0
        self._paused = False
        self._stopped = False
        self._score_due = False
        self._target_xy = self._target_at(0.0)

    @classmethod
    def from_seed(
        cls, seed: int, *names: str | int, config: DistractorConfig | None = None
    ) -> DistractorGame:
        """The game whose path is drawn from ``component_rng(seed, "distractor", *names)``."""
        return cls(component_rng(seed, "distractor", *names), config)

    # --- state -------------------------------------------------------------------------
    @property
    def target_xy(self) -> tuple[float, float]:
        """The target's current centre, normalised screen coordinates."""
        return self._target_xy

    @property
    def speed_up(self) -> float:
        """How much faster than drawn the path plays (>= 1), so that bending it around the GUI
        panel keeps its RMS speed at ``mean_speed`` (see the Notes)."""
        return self._speed_up

    @property
    def paused(self) -> bool:
        return self._paused

    @property
    def stopped(self) -> bool:
        return self._stopped

    def pause(self) -> None:
        """Freeze the target and stop scoring until :meth:`resume`; idempotent."""
        self._check_not_stopped("pause")
        self._paused = True

    def resume(self) -> None:
        """Continue after :meth:`pause`; idempotent."""
        self._check_not_stopped("resume")
        self._paused = False

    def stop(self) -> DistractorScore:
        """End the trial's game and return its final score; later calls return it again."""
        self._stopped = True
        return self.score(final=True)

    def score(self, *, final: bool | None = None) -> DistractorScore:
        """The score so far (``final`` defaults to whether the game is stopped)."""
        return DistractorScore(
            points=self._on_ns * self._points_per_ns,
            time_on_target_ns=self._on_ns,
            elapsed_ns=self._elapsed_ns,
            frames=self._played,
            frames_on_target=self._played_on,
            final=self._stopped if final is None else final,
        )

    def take_score(self) -> DistractorScore | None:
        """The score when one is due (every ``score_period_s`` of play), else ``None``.

        A recorder calls this after each :meth:`step`; the final score comes from :meth:`stop`.
        """
        if not self._score_due:
            return None
        self._score_due = False
        return self.score()

    # --- the frame -----------------------------------------------------------------------
    def step(
        self, cursor_xy: tuple[float, float], elapsed_ns: int | None = None
    ) -> DistractorFrame:
        """Play one frame with the cursor at ``cursor_xy`` (normalised) and return it.

        ``elapsed_ns`` is the time since the previous frame (the play time this frame adds);
        ``None`` adds one nominal frame, ``1 / frame_rate_hz``. The cursor is scored against the
        target as drawn during this frame, for that time; the target then moves to where it is
        at the new play time. While paused the time is not played.

        Raises
        ------
        DistractorError
            After :meth:`stop`, or for a negative ``elapsed_ns``.
        """
        if self._stopped:
            raise DistractorError(
                "the distractor game was stopped; start a new DistractorGame for the next trial"
            )
        cx, cy = float(cursor_xy[0]), float(cursor_xy[1])
        tx, ty = self._target_xy
        index = self._frame
        self._frame = index + 1
        if self._paused:
            return DistractorFrame(
                index,
                self._elapsed_ns,
                (tx, ty),
                self._radius_px,
                (cx, cy),
                False,
                False,
                self._size_px,
            )
        width, height = self._size_px
        dx = (cx - tx) * width
        dy = (cy - ty) * height
        on = dx * dx + dy * dy <= self._radius2_px
        if elapsed_ns is None:
            played = self._played
            step_ns = round((played + 1) * self._frame_ns_f) - round(played * self._frame_ns_f)
        elif elapsed_ns < 0:
            raise DistractorError(
                f"a frame's elapsed time must be >= 0 ns (the clock went back?); got {elapsed_ns}"
            )
        else:
            step_ns = int(elapsed_ns)
        self._played += 1
        end_ns = self._elapsed_ns = self._elapsed_ns + step_ns
        if on:
            self._on_ns += step_ns
            self._played_on += 1
        if end_ns >= self._next_score_ns:
            self._score_due = True
            self._next_score_ns = (end_ns // self._score_period_ns + 1) * self._score_period_ns
        self._target_xy = self._target_at(end_ns / 1e9)
        return DistractorFrame(
            index, self._elapsed_ns, (tx, ty), self._radius_px, (cx, cy), on, True, self._size_px
        )

    def _target_at(self, t_s: float) -> tuple[float, float]:
        return self._bend.apply(_path_at(self._paths[0], t_s), _path_at(self._paths[1], t_s))

    def _check_not_stopped(self, action: str) -> None:
        if self._stopped:
            raise DistractorError(f"cannot {action} a distractor game that was stopped")


@dataclass(frozen=True, slots=True)
class _Bend:
    """The play area's right edge bent around a keep-out rectangle at the top right.

    See the Notes of :class:`DistractorGame` for the formulas; ``r_x`` and ``r_y`` are the
    target's radius as fractions of the width and the height.
    """

    r_x: float
    r_y: float
    edge_level: float  # c(y) level with the panel, L - r_x
    edge_rise: float  # 1 - L: how much further right the edge reaches at the bottom
    y_start: float  # y_a = B + r_y: the edge begins to widen here
    y_span: float  # 1 - r_y - y_a: and reaches the right side of the screen at the bottom

    @classmethod
    def around(cls, panel: Rect, r_x: float, r_y: float) -> _Bend:
        y_start = panel.bottom + r_y
        return cls(r_x, r_y, panel.left - r_x, 1.0 - panel.left, y_start, 1.0 - r_y - y_start)

    def apply(self, x: float, y: float) -> tuple[float, float]:
        """The bent point of the sinusoids' point ``(x, y)``."""
        return (self._bent_x(x, min(max((y - self.y_start) / self.y_span, 0.0), 1.0)), y)

    def _bent_x(self, x: Any, u: Any) -> Any:
        # Works on floats and on arrays alike (u already clipped to [0, 1]).
        edge = self.edge_level + self.edge_rise * u * u * (3.0 - 2.0 * u)
        return self.r_x + (x - self.r_x) * (edge - self.r_x) / (1.0 - 2.0 * self.r_x)

    def speed_loss(self, paths: tuple[_Path, _Path], aspect: float) -> float:
        """The bent path's RMS speed over the unbent one's, estimated over 20 minutes of play.

        Both speeds are measured from the same 24,000 pairs of points 1 ms apart (central
        differences), in screen heights per second (``aspect`` is width over height), so the
        ratio does not depend on how well the sinusoids' own RMS speed was hit.
        """
        t = np.linspace(0.0, 1200.0, 24_000)
        half_ms = 5e-4
        before = [
            (_path_array(path, t - half_ms), _path_array(path, t + half_ms)) for path in paths
        ]
        (x0, x1), (y0, y1) = before
        bent0 = self._bent_x(x0, np.clip((y0 - self.y_start) / self.y_span, 0.0, 1.0))
        bent1 = self._bent_x(x1, np.clip((y1 - self.y_start) / self.y_span, 0.0, 1.0))
        dy2 = (y1 - y0) ** 2
        raw = float(np.sum(((x1 - x0) * aspect) ** 2 + dy2))
        bent = float(np.sum(((bent1 - bent0) * aspect) ** 2 + dy2))
        return math.sqrt(bent / raw) if raw > 0 and bent > 0 else 1.0


_Path = tuple[tuple[float, float, float], ...]  # (amplitude, angular frequency rad/s, phase)


def _path_array(path: _Path, t_s: np.ndarray) -> np.ndarray:
    """:func:`_path_at` at many times at once (the sines: :func:`_sines`)."""
    position = np.full_like(t_s, 0.5)
    shape = position.shape
    for amplitude, omega, phase in path:
        angles = np.ascontiguousarray(omega * t_s + phase, dtype=np.float64).reshape(-1)
        position += amplitude * _sines(angles).reshape(shape)
    return position


def _sines(angles: np.ndarray) -> np.ndarray:
    """The C library's ``sin`` of each of ``angles`` (1-D float64), as :func:`_path_at` takes
    them (numpy's own sine picks a SIMD version by CPU).

    Where this process has loaded numba for labkit's compiled kernel (a trial loop, a design
    run), the kernel's :func:`~labkit.autonomy.kernel.sin_of` loops in machine code: a game's
    speed estimate takes 288,000 sines, 17 ms a trial through :func:`math.sin` one by one, a
    fifth of a simulated participant's CPU. Elsewhere (the screen's process, which draws a
    game as it starts) loading numba for it would cost 0.8 s, so they go through
    :func:`math.sin`. Both call the same C function: the same bits either way.
    """
    if "numba" in sys.modules:
        from labkit.autonomy import kernel

        return kernel.sin_of(angles)  # type: ignore[no-any-return]
    return np.fromiter(map(math.sin, angles.tolist()), dtype=np.float64, count=len(angles))


def _faster(paths: tuple[_Path, _Path], factor: float) -> tuple[_Path, _Path]:
    """``paths`` played ``factor`` times as fast (same shape, every frequency scaled)."""
    return tuple(  # type: ignore[return-value]
        tuple((a, w * factor, p) for a, w, p in path) for path in paths
    )


def _path_at(path: _Path, t_s: float) -> float:
    position = 0.5
    sin = math.sin
    for amplitude, omega, phase in path:
        position += amplitude * sin(omega * t_s + phase)
    return position


def _draw_frequencies(rng: np.random.Generator, config: DistractorConfig) -> np.ndarray:
    """Both axes' relative frequencies, shape (2, n): one per equal slice of the spread, shuffled.

    Stratifying keeps every pair of frequencies apart, so no two components beat slowly
    against each other and the x and y motions never lock into a fixed line.
    """
    n = config.n_components
    edges = np.linspace(1.0, config.frequency_spread, 2 * n + 1)
    frequencies = rng.uniform(edges[:-1], edges[1:])
    return rng.permutation(frequencies).reshape(2, n)


def _draw_path(
    rng: np.random.Generator,
    config: DistractorConfig,
    frequencies: np.ndarray,
    *,
    axis_px: int,
    height_px: int,
) -> _Path:
    """One axis's sinusoids (amplitude, rad/s, phase), amplitudes in this axis's units."""
    n = config.n_components
    phases = rng.uniform(0.0, _TAU, n)
    weights = rng.uniform(0.5, 1.0, n)
    reach = 0.5 - config.radius_px / axis_px
    amplitudes = weights * (reach / float(np.sum(weights)))
    # The RMS speed of sum A_i sin(w_i t + p_i) with distinct w_i is sqrt(sum (A_i w_i)^2 / 2);
    # each axis carries half of the 2-D speed's square. Speeds in this axis's units per second.
    speed_axis = config.mean_speed * height_px / axis_px / math.sqrt(2.0)
    scale = speed_axis / math.sqrt(float(np.sum((amplitudes * frequencies) ** 2)) / 2.0)
    omegas = frequencies * scale
    return tuple(
        (float(a), float(w), float(p)) for a, w, p in zip(amplitudes, omegas, phases, strict=True)
    )
