"""The distractor as the trial loop drives it: a game model stepped in the loop, or a screen.

Either way the game advances by session time, not by frames (see
:mod:`labkit.devices.distractor.game`), and the trial's achieved frame rate is the final
score's :attr:`~labkit.devices.distractor.game.DistractorScore.frame_rate_hz`.

:func:`make_distractor` picks the driver of a trial's devices. Both keep their cadence with the
one :class:`~labkit.feedback.Pacer` the feedback channels use: the model steps a frame at the
game's frame rate, the screen is polled for what it drew at ``SCREEN_POLL_HZ``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from labkit.channels import DISTRACTOR_FRAME, DISTRACTOR_SCORE
from labkit.devices.distractor import DistractorConfig, DistractorGame
from labkit.devices.distractor.robot_view import RobotScene
from labkit.feedback import Pacer
from labkit.protocol.model import DistractorSettings
from labkit.protocol.model import Protocol as StudyProtocol
from labkit.record.recorder import Payload
from labkit.study.trial import ExternalScreen, TrialDevices, TrialSpec

__all__ = [
    "SCREEN_POLL_HZ",
    "SIMULATED_ROBOTS",
    "DistractorDriver",
    "ModelDistractor",
    "ScreenDistractor",
    "distractor_config",
    "make_distractor",
    "robot_scene",
]

#: How often an external screen's messages are collected, hertz (it paces itself).
SCREEN_POLL_HZ = 62.5

WriteFn = Callable[[str, int, Payload], None]


def distractor_config(
    settings: DistractorSettings, size_px: tuple[int, int] = (1280, 720)
) -> DistractorConfig:
    """The :class:`DistractorConfig` of a protocol's ``distractor`` section.

    The protocol gives the target's radius and speed in screen heights (normalised units).
    """
    return DistractorConfig(
        size_px=size_px,
        radius_px=float(settings.target_radius) * size_px[1],
        frame_rate_hz=float(settings.frame_rate_hz),
        points_per_s=float(settings.points_per_s),
        mean_speed=float(settings.target_speed),
    )


class DistractorDriver:
    """The distractor of one trial: started, ticked with the cursor, stopped for its score."""

    #: The target's centre (normalised screen coordinates) and radius, for the participant.
    target_xy: tuple[float, float] = (0.5, 0.5)
    radius: float = 0.05

    def start(self, t_ns: int) -> None:
        """Begin at session time ``t_ns``."""

    def frame_due(self, t_ns: int) -> bool:
        """Whether the next tick at ``t_ns`` steps a frame (then the cursor is worth reading)."""
        return False

    def on_tick(self, t_ns: int, cursor: tuple[float, float]) -> None:
        """A control tick at ``t_ns`` with the participant's cursor."""

    def idle_until_ns(self) -> int:
        """Before this session time :meth:`on_tick` does nothing (-1: it acts on every tick;
        the quiet-tick fast path skips the calls before then)."""
        return -1

    def stop(self, t_ns: int) -> float | None:
        """End the game; its final score (``None`` when there is none)."""
        return None

    #: The achieved frame rate of the trial's game, frames per second (set by :meth:`stop`).
    frame_rate_hz: float | None = None


#: Robot backends the participant cannot see in the room: the screen draws them.
SIMULATED_ROBOTS = frozenset({"sim", "pybullet"})


def robot_scene(protocol: StudyProtocol, task_id: str) -> RobotScene | None:
    """What the participant's robot view shows of task ``task_id``: its static goals and the
    workspace; ``None`` when its state is not a position (x, y, z first)."""
    task = protocol.task(task_id)
    if tuple(task.state[:3]) != ("x", "y", "z"):
        return None
    goals = [g for g in task.goals if g.position is not None]
    box = protocol.workspace
    return RobotScene(
        tuple(
            (float(p[0]), float(p[1]), float(p[2]))
            for p in (g.position for g in goals)
            if p is not None
        ),
        tuple(g.name for g in goals),
        (float(box.min[0]), float(box.min[1]), float(box.min[2])),
        (float(box.max[0]), float(box.max[1]), float(box.max[2])),
    )


def make_distractor(
    spec: TrialSpec,
    devices: TrialDevices,
    protocol: StudyProtocol,
    write: WriteFn,
    robot_position: Callable[[], Sequence[float]] | None = None,
) -> DistractorDriver:
    """The trial's driver: the external screen if the devices have one, else the game model;
    a condition without the game (``distractor: {enabled: false}``) gets the idle driver.

    With a simulated robot the screen also draws it (:func:`robot_scene`), the end effector
    read from ``robot_position`` (metres, x y z first) each time the screen is polled.
    """
    settings = protocol.distractor_for(spec.condition_id)
    if not settings.enabled:
        return DistractorDriver()
    if devices.screen is not None:
        scene = (
            robot_scene(protocol, spec.task_id)
            if devices.robot.kind in SIMULATED_ROBOTS and robot_position is not None
            else None
        )
        return ScreenDistractor(
            devices.screen,
            write,
            (*spec.names, spec.task_id),
            robot=(scene, robot_position) if scene is not None and robot_position else None,
        )
    game = devices.distractor
    if game is None:
        game = DistractorGame.from_seed(
            spec.seed, *spec.names, spec.task_id, config=distractor_config(settings)
        )
    return ModelDistractor(game, write)


class ModelDistractor(DistractorDriver):
    """The game model, stepped in the loop at its frame rate and recorded frame by frame."""

    def __init__(self, game: DistractorGame, write: WriteFn) -> None:
        self._game = game
        self._write = write
        config = game.config
        self._rate_hz = config.frame_rate_hz
        self._pacer = Pacer(self._rate_hz, 0)
        self._last_frame_ns: int | None = None
        self.radius = config.radius_px / config.size_px[1]
        self.target_xy = game.target_xy

    def start(self, t_ns: int) -> None:
        self._pacer = Pacer(self._rate_hz, t_ns)
        self._last_frame_ns = None

    def frame_due(self, t_ns: int) -> bool:
        return t_ns >= self._pacer.next_ns

    def idle_until_ns(self) -> int:
        return self._pacer.next_ns

    def on_tick(self, t_ns: int, cursor: tuple[float, float]) -> None:
        if t_ns < self._pacer.next_ns or not self._pacer.due(t_ns):
            return
        game, write = self._game, self._write
        # Game time is session time: each frame plays the time since the previous one (the
        # first, one nominal frame), so on the virtual clock it is deterministic, and on the
        # wall clock a stalled loop does not slow the game down.
        last, self._last_frame_ns = self._last_frame_ns, t_ns
        frame = game.step(cursor, None if last is None else t_ns - last)
        write(DISTRACTOR_FRAME, t_ns, frame.to_payload())
        score = game.take_score()
        if score is not None:
            write(DISTRACTOR_SCORE, t_ns, score.to_payload())
        self.target_xy = game.target_xy

    def stop(self, t_ns: int) -> float | None:
        score = self._game.stop()
        self._write(DISTRACTOR_SCORE, t_ns, score.to_payload())
        self.frame_rate_hz = score.frame_rate_hz
        return float(score.score)


class ScreenDistractor(DistractorDriver):
    """An external screen (``ScreenProcess``): record what it reports; it paces itself."""

    def __init__(
        self,
        screen: ExternalScreen,
        write: WriteFn,
        names: tuple[str | int, ...],
        robot: tuple[RobotScene, Callable[[], Sequence[float]]] | None = None,
    ) -> None:
        self._screen = screen
        self._write = write
        self._names = names
        self._pacer = Pacer(SCREEN_POLL_HZ, 0)
        self._last_ns = 0
        self._robot = robot

    def start(self, t_ns: int) -> None:
        # The trial's game, its path seeded by the same names as the in-loop model's.
        self._screen.start_trial(*self._names)
        self._screen.show_robot_scene(self._robot[0] if self._robot is not None else None)
        self._pacer = Pacer(SCREEN_POLL_HZ, t_ns)
        self._last_ns = t_ns

    def on_tick(self, t_ns: int, cursor: tuple[float, float]) -> None:
        if self._pacer.due(t_ns):
            if self._robot is not None:
                x, y, z = self._robot[1]()[:3]
                self._screen.show_robot((float(x), float(y), float(z)))
            self._drain()

    def _drain(self) -> None:
        for message in self._screen.poll():
            # Stamped by the screen on the session clock; never before what was written.
            log_ns = max(int(message.log_time_ns), self._last_ns)
            self._last_ns = log_ns
            if message.frame is not None:
                self._write(DISTRACTOR_FRAME, log_ns, message.frame.to_payload())
            if message.score is not None:
                self._write(DISTRACTOR_SCORE, log_ns, message.score.to_payload())

    def stop(self, t_ns: int) -> float | None:
        final = self._screen.stop()
        self._drain()
        self.frame_rate_hz = final.frame_rate_hz
        return float(final.score)
