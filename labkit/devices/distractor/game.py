"""The distractor game as a pure model: a moving target, the cursor, and time-on-target scoring.

The participant tracks a target with the mouse while teaching the robot with the joystick; the
paper's distractor score measures how much attention the feedback left for this secondary task.
This module holds the game's rules only, with no pygame and no clock, so that the window
(:mod:`labkit.devices.distractor.screen`) and the window-less demo play exactly the same game:

* The game advances in fixed frames of ``1 / frame_rate_hz`` seconds (60 Hz); frame ``k``
  ends at play time ``round(k * 1e9 / frame_rate_hz)`` ns, so frame times never drift.
* The target's centre follows a sum of sinusoids per axis with seeded frequencies, amplitudes
  and phases: smooth (bounded speed and acceleration), not periodic within a trial (the
  frequencies are incommensurate), and kept inside the screen with a margin of one radius.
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
from dataclasses import dataclass
from typing import Any

import numpy as np

from labkit.errors import DeviceError
from labkit.seeding import component_rng

__all__ = [
    "DistractorConfig",
    "DistractorError",
    "DistractorFrame",
    "DistractorGame",
    "DistractorScore",
]

_TAU = 2.0 * math.pi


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
            "final": self.final,
        }


class DistractorGame:
    """The distractor's state over one trial: call :meth:`step` once per frame.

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
    """

    def __init__(self, rng: np.random.Generator, config: DistractorConfig | None = None) -> None:
        self.config = config = config if config is not None else DistractorConfig()
        width, height = config.size_px
        self._size_px = (int(width), int(height))
        self._radius_px = float(config.radius_px)
        self._radius2_px = self._radius_px**2
        frequencies = _draw_frequencies(rng, config)
        self._paths = (
            _draw_path(rng, config, frequencies[0], axis_px=width, height_px=height),
            _draw_path(rng, config, frequencies[1], axis_px=height, height_px=height),
        )
        self._frame_ns_f = 1e9 / config.frame_rate_hz
        self._score_period_frames = max(1, round(config.score_period_s * config.frame_rate_hz))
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
    def step(self, cursor_xy: tuple[float, float]) -> DistractorFrame:
        """Play one frame with the cursor at ``cursor_xy`` (normalised) and return it.

        The cursor is scored against the target as drawn during this frame; the target then
        moves to where it will be drawn in the next frame.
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
                index, self._elapsed_ns, (tx, ty), self._radius_px, (cx, cy), False, False,
                self._size_px,
            )
        width, height = self._size_px
        dx = (cx - tx) * width
        dy = (cy - ty) * height
        on = dx * dx + dy * dy <= self._radius2_px
        start_ns = round(self._played * self._frame_ns_f)
        self._played += 1
        end_ns = round(self._played * self._frame_ns_f)
        self._elapsed_ns += end_ns - start_ns
        if on:
            self._on_ns += end_ns - start_ns
            self._played_on += 1
        if self._played % self._score_period_frames == 0:
            self._score_due = True
        self._target_xy = self._target_at(end_ns / 1e9)
        return DistractorFrame(
            index, self._elapsed_ns, (tx, ty), self._radius_px, (cx, cy), on, True, self._size_px
        )

    def _target_at(self, t_s: float) -> tuple[float, float]:
        return (_path_at(self._paths[0], t_s), _path_at(self._paths[1], t_s))

    def _check_not_stopped(self, action: str) -> None:
        if self._stopped:
            raise DistractorError(f"cannot {action} a distractor game that was stopped")


_Path = tuple[tuple[float, float, float], ...]  # (amplitude, angular frequency rad/s, phase)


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
