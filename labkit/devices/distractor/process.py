"""The distractor screen in a process of its own, so that rendering never delays the controller.

Within one CPython process the 60 Hz window (event pumping, drawing, flipping, text rendering)
holds the interpreter lock for hundreds of microseconds to milliseconds at a time, and a 1 kHz
control tick that falls due meanwhile waits (``labkit bench screen`` measures it). So in a
session the screen, the game, the mouse and the keyboard fallback run in a child process
(started with ``spawn``, so it shares no pygame state with the parent), and the controller's
side talks to it without ever blocking:

=====================  =================================  ====================================
what                   direction, carrier                 controller side
=====================  =================================  ====================================
belief bars and alert  parent → child, shared memory      :meth:`ScreenProcess.show_gui`: a
                       (a sequence lock)                  few µs, never waits for the child
goal names, alert      parent → child, pipe, only when    :meth:`show_gui` when they change
text                   they change
pause/resume/stop,     parent → child, pipe               :meth:`pause`, :meth:`resume`,
next trial                                                :meth:`stop`, :meth:`start_trial`
the phase's card       parent → child, pipe               :meth:`show_card`
a question, a comment  parent → child, pipe; the answer   :meth:`ask`, :meth:`ask_comment`:
                       child → parent, queue              block until the participant answers
frames and scores      child → parent, queue              :meth:`poll`: drains what arrived
keyboard readings      child → parent, shared memory      :attr:`keyboard`, a JoystickDevice
=====================  =================================  ====================================

Between trials the window shows the session's phase (:mod:`~labkit.devices.distractor.cards`):
"please wait" until the first card, the game from :meth:`start_trial`, "trial done" from
:meth:`stop` until the session sends the next card; never a stale frame.

The game advances by elapsed time (:mod:`~labkit.devices.distractor.game`). Two environment
variables of the child serve tests and a lab's own checks: ``LABKIT_SCREEN_FPS_CAP`` draws at
most that many frames a second (a slow PC, on purpose), and ``LABKIT_SCREEN_REPORT`` names a
folder where the child reports every state it shows, as it shows it: one JSON line in
``states.jsonl`` (the phase, the card's words, the trial, the game's play time and frames) and
a screenshot of the window's first frame in that state (``NN_phase.png``).

Frames are stamped in the child with the system-wide monotonic clock when they were flipped,
and converted to the session clock in the parent, so they line up with the control ticks.

The child dies with the parent: on Linux the kernel sends it ``SIGTERM`` when the parent goes
(``PR_SET_PDEATHSIG``), and on every platform it exits when its parent's pid changes or its
command pipe closes.
"""

from __future__ import annotations

import contextlib
import ctypes
import json
import multiprocessing as mp
import os
import queue
import signal
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from labkit.clock import Clock, WallClock
from labkit.devices.distractor.card_view import BACK, DECLINE, TextEntry
from labkit.devices.distractor.cards import PhaseCard, ScreenQuestion
from labkit.devices.distractor.game import (
    DistractorConfig,
    DistractorFrame,
    DistractorGame,
    DistractorScore,
)
from labkit.devices.distractor.robot_view import RobotScene
from labkit.devices.distractor.screen import DistractorScreen, GuiChannelOffError
from labkit.devices.inputs import JoystickReading
from labkit.devices.keyboard import GAMEPAD_AXES, GAMEPAD_BUTTONS, KeyboardJoystick
from labkit.devices.views import GuiView
from labkit.errors import DeviceError

__all__ = [
    "FPS_CAP_ENV",
    "MAX_GOALS",
    "REPORT_ENV",
    "ScreenMessage",
    "ScreenProcess",
    "ScreenProcessError",
    "ScreenSpec",
    "SharedKeyboard",
]

#: The most goals the shared GUI slot holds.
MAX_GOALS = 32
#: How long a living screen process may take to open its window, seconds (see ScreenProcess).
START_TIMEOUT_S = 120.0
#: The child draws at most this many frames a second when set (see the module docstring).
FPS_CAP_ENV = "LABKIT_SCREEN_FPS_CAP"
#: The folder the child reports its states and screenshots to when set.
REPORT_ENV = "LABKIT_SCREEN_REPORT"

_GUI_HEADER = 4  # seq, layout version, alert, goal count
_KEY_HEADER = 2  # seq, connected
_N_AXES, _N_BUTTONS = len(GAMEPAD_AXES), len(GAMEPAD_BUTTONS)


class ScreenProcessError(DeviceError):
    """The screen process could not start, or died, or did not answer in time."""


@dataclass(frozen=True, slots=True)
class ScreenSpec:
    """What the screen process needs to build its window (must pickle: it crosses ``spawn``).

    Attributes
    ----------
    seed : int
        The session's seed; trial ``names`` draw the game's path from
        ``component_rng(seed, "distractor", *names)``.
    gui_channel : bool
        ``True`` only in the GUI condition.
    config : DistractorConfig
        The game's parameters.
    window_px : tuple of int, optional
        Window size, pixels (default: the game's size).
    fullscreen : bool
        Open a full-screen window.
    keyboard : bool
        Run the keyboard fallback in the window and share its readings.
    video_driver : str, optional
        ``SDL_VIDEODRIVER`` for the child (``"dummy"`` for tests and benchmarks).
    nice : int
        How much lower than the parent's the child's CPU priority is (``os.nice``): when the
        two compete for a core, the controller wins; 60 frames a second still get drawn.
    """

    seed: int
    gui_channel: bool
    config: DistractorConfig = field(default_factory=DistractorConfig)
    window_px: tuple[int, int] | None = None
    fullscreen: bool = False
    keyboard: bool = False
    video_driver: str | None = None
    nice: int = 5


@dataclass(frozen=True, slots=True)
class ScreenMessage:
    """What :meth:`ScreenProcess.poll` returns: a frame or a score, stamped on the session clock.

    Attributes
    ----------
    log_time_ns : int
        When the child flipped the frame (or computed the score), session-clock nanoseconds.
    frame : DistractorFrame, optional
        The frame, for ``/distractor/frame``.
    score : DistractorScore, optional
        A score, for ``/distractor/score`` (``score.final`` after :meth:`ScreenProcess.stop`).
    """

    log_time_ns: int
    frame: DistractorFrame | None = None
    score: DistractorScore | None = None


class ScreenProcess:
    """The parent's handle on the screen process (see the module docstring).

    Parameters
    ----------
    spec : ScreenSpec
        The window to build.
    clock : Clock, optional
        The session clock frames are stamped on (a wall clock; default a new one). Frames are
        stamped in the child with ``time.monotonic_ns`` (one clock for every process) and
        shifted by the session clock's offset from it, measured at :meth:`connect`.
    start_timeout_s : float
        How long :meth:`connect` waits for a living child to open the window, seconds. A
        child that fails or dies is reported at once; the bound is for one that hangs (a
        display server that never answers). Generous, because a busy lab PC can take tens of
        seconds to start a Python process and SDL: loaded test machines took over 30 s.
    """

    def __init__(
        self,
        spec: ScreenSpec,
        clock: Clock | None = None,
        *,
        start_timeout_s: float = START_TIMEOUT_S,
    ) -> None:
        if clock is not None and clock.virtual:
            raise ScreenProcessError(
                "the screen process paces itself in real time and needs a wall clock; a "
                "simulated run steps DistractorGame in the loop instead"
            )
        self.spec = spec
        self.clock = clock if clock is not None else WallClock()
        self.start_timeout_s = start_timeout_s
        self._ctx = mp.get_context("spawn")
        self._process: Any = None
        self._commands: Any = None
        self._events: Any = None
        self._gui = self._ctx.RawArray("d", _GUI_HEADER + MAX_GOALS)
        self._keys = self._ctx.RawArray("d", _KEY_HEADER + _N_AXES + _N_BUTTONS)
        self._robot = self._ctx.RawArray("d", 5)  # seq, shown, x, y, z (metres)
        self._layout: tuple[tuple[str, ...], str] | None = None
        self._layout_version = 0
        self._backlog: list[ScreenMessage] = []
        self._trial = 0  # trials started; the child tags every frame and score with it
        self._asked = 0  # questions asked; the child tags each answer with its number
        self._answers: dict[int, object] = {}
        self._mono_to_clock_ns = 0
        self.keyboard = SharedKeyboard(self)

    # --- lifecycle ----------------------------------------------------------------------
    def connect(self) -> None:
        """Start the child and wait until its window is open.

        Raises
        ------
        ScreenProcessError
            When the child fails to open the window (its error is in the message) or does not
            answer within ``start_timeout_s``.
        """
        if self._process is not None:
            return
        reader, writer = self._ctx.Pipe(duplex=False)
        self._commands = writer
        self._events = self._ctx.Queue()
        self._process = self._ctx.Process(
            target=_child_main,
            args=(
                self.spec,
                reader,
                self._events,
                (self._gui, self._keys, self._robot),
                os.getpid(),
            ),
            name="labkit-screen",
            daemon=True,
        )
        self._process.start()
        reader.close()  # the child has its own copy; the pipe reports EOF to it once we are gone
        self._mono_to_clock_ns = self.clock.now_ns() - time.monotonic_ns()
        kind, payload = self._first_event()
        if kind != "ready":
            self.close()
            raise ScreenProcessError(f"the screen process failed to start: {payload[2]}")

    def _first_event(self) -> tuple[str, Any]:
        """The child's first message (``ready`` or its error), waiting while it lives."""
        deadline = time.monotonic() + self.start_timeout_s
        while True:
            try:
                return self._events.get(timeout=0.25)
            except queue.Empty:
                pass
            if not self._process.is_alive():
                code = self._process.exitcode
                self.close()
                raise ScreenProcessError(
                    f"the screen process exited (code {code}) before it opened its window "
                    "(its own error, if it printed one, is above)"
                )
            if time.monotonic() > deadline:
                self.close()
                raise ScreenProcessError(
                    f"the screen process did not open its window within "
                    f"{self.start_timeout_s:.0f} s (it is still running: is the display "
                    "answering?)"
                )

    def close(self, timeout_s: float = 5.0) -> None:
        """Ask the child to close its window and exit; kill it if it does not. Idempotent."""
        if self._process is None:
            return
        with contextlib.suppress(OSError, ValueError):
            self._commands.send(("close", None))
        self._process.join(timeout_s)
        if self._process.is_alive():
            self._process.kill()
            self._process.join(timeout_s)
        self._commands.close()
        self._events.close()
        self._events.join_thread()
        self._process = None

    def __enter__(self) -> ScreenProcess:
        self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def alive(self) -> bool:
        return self._process is not None and self._process.is_alive()

    @property
    def pid(self) -> int | None:
        return None if self._process is None else self._process.pid

    @property
    def key_state(self) -> ctypes.Array[ctypes.c_double]:
        """The shared array the child writes the keyboard into (seqlock header, axes, buttons)."""
        return self._keys

    # --- what the session runner and the controller call ----------------------------------
    def start_trial(self, *names: str | int) -> None:
        """Start the trial's game, its path seeded by ``(seed, "distractor", *names)``.

        Call it before the trial loop first polls. Whatever the previous trial's game sent and
        was not polled is dropped: it belongs to that trial's recording, not this one's.
        """
        self._trial += 1
        self._backlog = []
        self.show_gui(None)  # nothing of the previous trial's view (its alert) carries over
        self._layout = None
        self._send("start", (self._trial, names))

    def show_robot_scene(self, scene: RobotScene | None) -> None:
        """Draw the simulated robot's goals and workspace (``None``: no robot view)."""
        self._send("robot_scene", scene)

    def show_robot(self, xyz: tuple[float, float, float]) -> None:
        """The end effector is at ``xyz`` (metres); never waits for the child."""
        robot = self._robot
        robot[0] += 1
        robot[1] = 1.0
        robot[2:5] = [float(xyz[0]), float(xyz[1]), float(xyz[2])]
        robot[0] += 1

    def show_card(self, card: PhaseCard) -> None:
        """Show ``card`` (a phase of the session) instead of the game until the next trial."""
        self._send("card", card)

    def ask(self, question: ScreenQuestion) -> int | str | None:
        """Ask ``question`` on the participant's screen and wait for the answer.

        Returns one of the question's values (``1..points`` for a Likert item), ``None`` for
        "prefer not to answer" or
        :data:`~labkit.devices.distractor.card_view.BACK`. Ctrl-C (or a stop request's SIGINT)
        interrupts the wait.

        Raises
        ------
        ScreenProcessError
            When the screen process dies while waiting.
        """
        value = self._wait_answer("ask", question)
        if value == DECLINE:
            return None
        if value == BACK or isinstance(value, int):
            return value
        raise ScreenProcessError(f"the screen answered {value!r} to a question")

    def ask_comment(self, prompt: str, condition_name: str) -> str | None:
        """Have the participant type a comment on their screen; ``None`` when they skip it."""
        value = self._wait_answer("comment", (prompt, condition_name))
        text = str(value).strip() if value is not None else ""
        return text or None

    def _wait_answer(self, command: str, payload: object) -> object:
        self._asked += 1
        seq = self._asked
        self._send(command, (seq, payload))
        while seq not in self._answers:
            try:
                message = self._receive(timeout_s=0.1)
            except queue.Empty:
                if not self.alive:
                    raise ScreenProcessError(
                        "the screen process died while the participant was answering"
                    ) from None
                continue
            if message is not None:
                self._backlog.append(message)
        return self._answers.pop(seq)

    def pause(self) -> None:
        self._send("pause")

    def resume(self) -> None:
        self._send("resume")

    def stop(self, timeout_s: float = 5.0) -> DistractorScore:
        """Stop the trial's game and return its final score (frames before it stay in :meth:`poll`).

        Raises
        ------
        ScreenProcessError
            When the child does not answer within ``timeout_s``.
        """
        self._require_trial("stop")
        self._send("stop")
        deadline = time.monotonic() + timeout_s
        while True:
            remaining = deadline - time.monotonic()
            try:
                message = self._receive(timeout_s=max(remaining, 0.0))
            except queue.Empty:
                raise ScreenProcessError(
                    f"the screen process did not report the final score within {timeout_s} s"
                ) from None
            if message is None:
                continue
            self._backlog.append(message)
            if message.score is not None and message.score.final:
                return message.score

    def show_gui(self, view: GuiView | None) -> None:
        """Show ``view`` on the screen from its next frame on; never waits for the child.

        Raises
        ------
        GuiChannelOffError
            When the screen's condition has no GUI channel and ``view`` is not ``None``.
        ScreenProcessError
            For more than :data:`MAX_GOALS` goals.
        """
        gui = self._gui
        if view is None:
            gui[0] += 1
            gui[3] = 0.0
            gui[0] += 1
            return
        if not self.spec.gui_channel:
            raise GuiChannelOffError()
        n = len(view.goal_names)
        if n > MAX_GOALS:
            raise ScreenProcessError(f"the screen shows at most {MAX_GOALS} goals; got {n}")
        layout = (view.goal_names, view.alert_text)
        if layout != self._layout:
            self._layout = layout
            self._layout_version += 1
            self._send("layout", (self._layout_version, *layout))
        gui[0] += 1  # odd: a write is under way
        gui[1] = self._layout_version
        gui[2] = 1.0 if view.alert else 0.0
        gui[3] = n
        gui[_GUI_HEADER : _GUI_HEADER + n] = [float(b) for b in view.belief]
        gui[0] += 1

    def poll(self) -> list[ScreenMessage]:
        """The frames and scores that arrived since the last call; never blocks.

        Raises
        ------
        ScreenProcessError
            When no trial was started (:meth:`start_trial`), or when the child has died without
            being closed (after returning what it sent).
        """
        self._require_trial("poll")
        out, self._backlog = self._backlog, []
        while True:
            try:
                message = self._receive(timeout_s=None)
            except queue.Empty:
                break
            if message is not None:
                out.append(message)
        if not out and self._process is not None and not self._process.is_alive():
            raise ScreenProcessError(
                f"the screen process died (exit code {self._process.exitcode}); the distractor "
                "is no longer recorded"
            )
        return out

    def screenshot(self, path: str | os.PathLike[str], timeout_s: float = 5.0) -> Path:
        """Have the child save its window as a PNG at ``path`` and wait until the file is there.

        Raises
        ------
        ScreenProcessError
            When the file does not appear within ``timeout_s``.
        """
        out = Path(path).resolve()
        out.unlink(missing_ok=True)
        self._send("screenshot", str(out))
        deadline = time.monotonic() + timeout_s
        while not out.exists():  # the child writes a temporary file and renames it
            if time.monotonic() > deadline or not self.alive:
                raise ScreenProcessError(f"the screen process did not save {out} in time")
            time.sleep(0.01)
        return out

    def inject_event(self, event_type: str, **attributes: Any) -> None:
        """Post a pygame event (e.g. ``"MOUSEMOTION"``, ``pos=(x, y)``) into the child's queue.

        For tests and for the experimenter's remote checks; the child handles it exactly like
        an event from the real mouse or keyboard.
        """
        self._send("event", (event_type, attributes))

    # --- internals -------------------------------------------------------------------------
    def _send(self, command: str, payload: Any = None) -> None:
        if self._process is None:
            raise ScreenProcessError("the screen process is not running; call connect() first")
        try:
            self._commands.send((command, payload))
        except (BrokenPipeError, OSError) as error:
            raise ScreenProcessError(f"the screen process is gone ({error})") from error

    def _require_trial(self, action: str) -> None:
        if self._trial == 0:
            raise ScreenProcessError(
                f"cannot {action}: no trial is playing on the distractor screen; call "
                "start_trial(*names) when the trial starts"
            )

    def _receive(self, timeout_s: float | None) -> ScreenMessage | None:
        """The next message, ``None`` for one of an earlier trial; raises queue.Empty."""
        if timeout_s is None:
            kind, payload = self._events.get_nowait()
        else:
            kind, payload = self._events.get(timeout=timeout_s)
        mono_ns, trial, item = payload
        if kind == "answer":  # tagged with the question's number instead of a trial
            self._answers[trial] = item
            return None
        if kind in ("frame", "score") and trial != self._trial:
            return None
        log_time_ns = mono_ns + self._mono_to_clock_ns
        if kind == "frame":
            return ScreenMessage(log_time_ns, frame=item)
        if kind == "score":
            return ScreenMessage(log_time_ns, score=item)
        raise ScreenProcessError(f"the screen process reported: {item}")


class SharedKeyboard:
    """The keyboard fallback of a :class:`ScreenProcess`, as a JoystickDevice in the parent.

    Readings are the child's latest (updated every frame, 60 Hz); while the screen process is
    not running they are ``connected=False``, so the trial loop stops the robot.
    """

    #: What the trial loop records as the input's ``source``.
    source = "keyboard"

    def __init__(self, owner: ScreenProcess) -> None:
        self._owner = owner
        self._last = JoystickReading((0.0,) * _N_AXES, (False,) * _N_BUTTONS, False)

    def connect(self) -> None:
        if not self._owner.spec.keyboard:
            raise DeviceError(
                "the screen process was started without the keyboard fallback; build its "
                "ScreenSpec with keyboard=True"
            )
        if not self._owner.alive:
            raise DeviceError("the keyboard lives in the screen process; connect it first")

    def close(self) -> None:
        """Nothing to release: the screen process owns the keyboard."""

    def __enter__(self) -> SharedKeyboard:
        self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def read(self) -> JoystickReading:
        keys = self._owner.key_state
        for _ in range(8):  # a write takes microseconds; retry a torn read
            seq = keys[0]
            if int(seq) % 2:
                continue
            values = keys[:]
            if keys[0] == seq:
                break
        else:
            return self._last
        connected = bool(values[1]) and self._owner.alive
        axes = tuple(values[_KEY_HEADER : _KEY_HEADER + _N_AXES])
        buttons = tuple(v > 0.5 for v in values[_KEY_HEADER + _N_AXES :])
        self._last = JoystickReading(axes, buttons, connected)
        return self._last


# --- the child -----------------------------------------------------------------------------
def _die_with_parent() -> None:
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG


def _child_main(
    spec: ScreenSpec, commands: Any, events: Any, shared: tuple[Any, Any, Any], parent_pid: int
) -> None:
    _die_with_parent()
    # Ctrl-C at the experimenter's terminal goes to the whole foreground process group; the
    # parent decides what it means and closes this window, so the screen never dies of it
    # (nor prints a traceback over the experimenter's prompt).
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if os.getppid() != parent_pid:  # the parent died before prctl took effect
        return
    if spec.nice > 0 and hasattr(os, "nice"):
        os.nice(spec.nice)
    if spec.video_driver:
        os.environ["SDL_VIDEODRIVER"] = spec.video_driver
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    try:
        _ScreenChild(spec, commands, events, shared, parent_pid).run()
    except Exception as error:  # report, then exit: the parent turns it into a device fault
        with contextlib.suppress(Exception):
            events.put(("error", (time.monotonic_ns(), 0, f"{type(error).__name__}: {error}")))
        raise
    finally:
        events.close()
        events.join_thread()


class _ScreenChild:
    def __init__(
        self,
        spec: ScreenSpec,
        commands: Any,
        events: Any,
        shared: tuple[Any, Any, Any],
        parent_pid: int,
    ) -> None:
        self.spec, self.commands, self.events = spec, commands, events
        (self.gui, self.keys, self.robot), self.parent_pid = shared, parent_pid
        self.robot_scene: RobotScene | None = None
        self.layout: tuple[int, tuple[str, ...], str] | None = None
        self.running = True
        self.trial = 0  # the parent's number of the trial being played (0: none yet)
        self.last_frame_ns: int | None = None  # when the trial's previous frame was played
        #: What the window shows instead of the game (None: the game is playing).
        self.card: PhaseCard | None = PhaseCard.of("waiting")
        self.question: tuple[int, ScreenQuestion] | None = None
        self.entry: tuple[int, TextEntry, str] | None = None
        self.reporter = _StateReporter.from_env()
        self.drawn_card: PhaseCard | None = None

    def run(self) -> None:
        import pygame

        # Until the first start_trial the screen shows a placeholder game it never plays.
        game = DistractorGame.from_seed(self.spec.seed, "idle", config=self.spec.config)
        game.stop()
        screen = DistractorScreen(
            game,
            gui_channel=self.spec.gui_channel,
            window_px=self.spec.window_px,
            fullscreen=self.spec.fullscreen,
        )
        keyboard = KeyboardJoystick() if self.spec.keyboard else None
        screen.connect()
        if keyboard is not None:
            keyboard.connect()
            screen.attach(keyboard)
        screen.attach(self)  # answers to questions (handle_event)
        self.screen, self.pygame = screen, pygame
        self.events.put(("ready", (time.monotonic_ns(), 0, None)))
        rate_hz = self.spec.config.frame_rate_hz
        cap = os.environ.get(FPS_CAP_ENV, "").strip()
        if cap:
            rate_hz = min(rate_hz, float(cap))
        period_ns = 1e9 / rate_hz
        self._draw_still()  # "please wait" from the first frame, whatever comes next
        start_ns = time.monotonic_ns()
        k = 0
        try:
            while self.running:
                self._handle_commands()
                if not self.running:
                    break
                self._apply_gui()
                self._apply_robot()
                if self.card is not None or screen.game.stopped:
                    self._draw_still()
                else:
                    # The game plays the time since the previous frame (the first of a trial:
                    # one nominal frame), so a slow screen shows fewer frames, not slower time.
                    now_ns = time.monotonic_ns()
                    last_ns, self.last_frame_ns = self.last_frame_ns, now_ns
                    frame = screen.frame(None if last_ns is None else now_ns - last_ns)
                    now_ns = time.monotonic_ns()
                    self.events.put(("frame", (now_ns, self.trial, frame)))
                    score = screen.game.take_score()
                    if score is not None:
                        self.events.put(("score", (now_ns, self.trial, score)))
                    self._report(
                        "running", {"phase": "running", "robot_view": self.robot_scene is not None}
                    )
                if keyboard is not None:
                    self._share_keyboard(keyboard.read())
                if os.getppid() != self.parent_pid:
                    break
                # Sleep (never spin: the controller needs the other core) to the next frame;
                # after a stall, skip ahead rather than render a burst of frames.
                k += 1
                next_ns = start_ns + round(k * period_ns)
                now_ns = time.monotonic_ns()
                if now_ns > next_ns + period_ns:
                    k = int((now_ns - start_ns) / period_ns) + 1
                    next_ns = start_ns + round(k * period_ns)
                time.sleep(max(0.0, (next_ns - now_ns) / 1e9))
        finally:
            self.keys[0] += 1
            self.keys[1] = 0.0
            self.keys[0] += 1
            if self.card is not None and self.card is not self.drawn_card:
                # A card sent just before "close" (the session's "thank you") is drawn once.
                with contextlib.suppress(Exception):
                    self._draw_still()
            screen.close()

    def _handle_commands(self) -> None:
        screen = self.screen
        try:
            while self.commands.poll(0):
                command, payload = self.commands.recv()
                if command == "close":
                    self.running = False
                    return
                if command == "start":
                    self.trial, names = payload
                    self.last_frame_ns = None
                    self.card = self.question = self.entry = None
                    screen.new_game(
                        DistractorGame.from_seed(self.spec.seed, *names, config=self.spec.config)
                    )
                elif command == "robot_scene":
                    self.robot_scene = payload
                    self.screen.show_robot(payload)
                elif command == "card":
                    self.card, self.question, self.entry = payload, None, None
                elif command == "ask":
                    seq, question = payload
                    self.question, self.entry = (seq, question), None
                    self.card = _ONE_MOMENT
                elif command == "comment":
                    seq, (prompt, condition_name) = payload
                    self.entry, self.question = (seq, TextEntry(prompt), condition_name), None
                    self.card = _ONE_MOMENT
                    self.pygame.key.start_text_input()
                elif command == "pause" and not screen.game.stopped:
                    screen.pause()
                elif command == "resume" and not screen.game.stopped:
                    screen.resume()
                elif command == "stop":
                    final = screen.stop()
                    self.events.put(("score", (time.monotonic_ns(), self.trial, final)))
                    # Never the trial's last frame (nor its alert): "trial done" until the
                    # session says what comes next.
                    self.card = PhaseCard.of("between")
                elif command == "layout":
                    self.layout = payload
                elif command == "screenshot":
                    partial = payload + ".partial.png"
                    screen.screenshot(partial)
                    os.replace(partial, payload)
                elif command == "event":
                    kind, attributes = payload
                    event_type = getattr(self.pygame, kind)
                    self.pygame.event.post(self.pygame.event.Event(event_type, **attributes))
        except (EOFError, OSError):  # the parent closed its end: it is gone
            self.running = False

    # --- cards and questions ----------------------------------------------------------
    def _draw_still(self) -> None:
        """One frame of the card, the question or the comment box (no game is playing)."""
        screen = self.screen
        screen.pump()  # the answers arrive through handle_event
        view = screen.cards
        if self.entry is not None:
            seq, entry, condition_name = self.entry
            view.draw_entry(entry, condition_name)
            self._report("questionnaire", {"comment": entry.prompt, "asked": seq})
        elif self.question is not None:
            seq, question = self.question
            view.draw_question(question)
            k, n = question.position
            self._report(
                "questionnaire",
                {
                    "item": k,
                    "of": n,
                    "text": question.text,
                    "anchors": list(question.anchors),
                    "asked": seq,
                    "boxes": [[value, list(rect)] for value, rect in view.boxes],
                },
            )
        else:
            card = self.card or PhaseCard.of("between")
            view.draw_card(card)
            self._report(card.phase, card.as_record())
            self.drawn_card = card
        self.pygame.display.flip()

    def handle_event(self, event: Any) -> None:
        """A window event: an answer to the question or the comment being asked, if any."""
        if self.question is not None:
            seq, question = self.question
            value = self.screen.cards.answer_of(event, question)
            if value is not None:
                self.question = None
                self.card = _ONE_MOMENT
                self.events.put(("answer", (time.monotonic_ns(), seq, value)))
        elif self.entry is not None:
            seq, entry, _ = self.entry
            if entry.handle(event, self.pygame):
                self.entry = None
                self.card = _ONE_MOMENT
                self.pygame.key.stop_text_input()
                self.events.put(("answer", (time.monotonic_ns(), seq, entry.text)))

    pump_events = False  # the screen's pump feeds handle_event (an EventListener)

    def _report(self, phase: str, record: dict[str, object] | None) -> None:
        if self.reporter is None:
            return
        game = self.screen.game
        self.reporter.state(
            self.screen,
            phase,
            {
                **(record or {"phase": phase}),
                "trial": self.trial,
                "play_ns": game.score().elapsed_ns,
                "frames": game.score().frames,
            },
        )

    def _apply_robot(self) -> None:
        if self.robot_scene is None:
            return
        robot = self.robot
        for _ in range(8):
            seq = robot[0]
            if int(seq) % 2:
                continue
            values = robot[:]
            if robot[0] == seq:
                break
        else:
            return
        if values[1] > 0.5:
            self.screen.show_robot(self.robot_scene, (values[2], values[3], values[4]))

    def _apply_gui(self) -> None:
        if not self.spec.gui_channel:
            return
        gui = self.gui
        for _ in range(8):
            seq = gui[0]
            if int(seq) % 2:
                continue
            version, alert, n = int(gui[1]), gui[2] > 0.5, int(gui[3])
            belief = gui[_GUI_HEADER : _GUI_HEADER + n]
            if gui[0] == seq:
                break
        else:
            return  # a torn read eight times over: keep last frame's view
        if n == 0 or self.layout is None or self.layout[0] != version:
            self.screen.show_gui(None)
            return
        import numpy as np

        _, names, alert_text = self.layout
        self.screen.show_gui(GuiView(names, np.asarray(belief), alert, alert_text))

    def _share_keyboard(self, reading: JoystickReading) -> None:
        keys = self.keys
        keys[0] += 1
        keys[1] = 1.0
        keys[_KEY_HEADER : _KEY_HEADER + _N_AXES] = list(reading.axes)
        keys[_KEY_HEADER + _N_AXES :] = [1.0 if b else 0.0 for b in reading.buttons]
        keys[0] += 1


#: Between two questions on the participant's screen (the next one follows at once).
_ONE_MOMENT = PhaseCard.of("questionnaire", title="Thank you", lines=("One moment...",))


class _StateReporter:
    """The child's reports of what it shows (``LABKIT_SCREEN_REPORT``; module docstring).

    A state is new when its phase or its words change (a running game is one state per trial);
    each new state is one JSON line, written as it is first drawn, and a screenshot of it (of
    the game, a second into play). The running game is reported again every second (its play
    time and frames go on).
    """

    def __init__(self, folder: Path) -> None:
        folder.mkdir(parents=True, exist_ok=True)
        self.folder = folder
        self._last_key: str | None = None
        self._last_ns = 0
        # A session reopens the window when the GUI channel comes or goes: go on numbering.
        self._count = len(list(folder.glob("*.png")))
        self._shot_due = False

    @classmethod
    def from_env(cls) -> _StateReporter | None:
        folder = os.environ.get(REPORT_ENV, "").strip()
        return cls(Path(folder)) if folder else None

    def state(self, screen: DistractorScreen, phase: str, record: dict[str, object]) -> None:
        words = {k: v for k, v in record.items() if k not in ("play_ns", "frames", "robot_view")}
        key = json.dumps(words, sort_keys=True, default=str)
        now_ns = time.monotonic_ns()
        new = key != self._last_key
        if not new and not (phase == "running" and now_ns - self._last_ns >= 1_000_000_000):
            return
        self._last_key, self._last_ns = key, now_ns
        line = {"phase": phase, "mono_ns": now_ns, **record, "new": new}
        # A card is shot as it is first drawn; the game a second into play, when the target,
        # the panel and the robot view have moved (the first frame shows none of that yet).
        if new:
            self._shot_due = True
        if self._shot_due and (phase != "running" or not new):
            self._shot_due = False
            self._count += 1
            shot = self.folder / f"{self._count:02d}_{phase}.png"
            # What the window shows (or is about to flip to: the frame is drawn).
            screen.screenshot(shot)
            line["screenshot"] = shot.name
        with open(self.folder / "states.jsonl", "a", encoding="utf-8") as out:
            out.write(json.dumps(line, default=str) + "\n")
