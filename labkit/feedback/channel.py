"""The feedback-channel interface and the context a trial gives the channels.

A condition is a stack of channels (:class:`~labkit.feedback.stack.FeedbackStack`), built from
the protocol's channel list: there is no ``if condition == …`` anywhere. Each channel has the
same small life cycle over a trial:

* :meth:`FeedbackChannel.start` with the trial's :class:`FeedbackContext` (what it needs to know
  about the task, where to record, which devices to drive);
* :meth:`FeedbackChannel.on_tick` once per control tick with the inference of that tick; a
  channel keeps its own rate (AR at its frame rate, the GUI at the screen's rate) and returns at
  once on the ticks in between, so a tick costs one call per enabled channel;
* :meth:`FeedbackChannel.stop` at the trial's end.

A channel is a plugin like any other (:mod:`labkit.plugins`): an entry point of the group
``labkit.channels`` whose name is the channel's :attr:`~FeedbackChannel.id`, labkit's own
``gui``, ``ar`` and ``haptic`` included. :class:`FeedbackChannel` is the whole interface a plugin
implements; docs/plugins.md walks through the template plugin ``examples/labkit-plugin-audio``.
"""

from __future__ import annotations

import abc
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from labkit.errors import LabkitError

if TYPE_CHECKING:
    from labkit.autonomy import Tick
    from labkit.channels import Channel
    from labkit.clock import Clock
    from labkit.devices.ar_sink import ARSink
    from labkit.devices.views import GuiView, HapticCue
    from labkit.devices.wristband import Wristband

__all__ = [
    "FeedbackChannel",
    "FeedbackContext",
    "FeedbackError",
    "Pacer",
]

#: ``write(topic, log_time_ns, payload)``: how channels record (a TrialRecorder's ``write``).
WriteFn = Callable[[str, int, Any], None]


class FeedbackError(LabkitError, ValueError):
    """An unknown channel id, or a channel started without what it needs."""


@dataclass
class FeedbackContext:
    """What a trial tells its feedback channels.

    Attributes
    ----------
    write : callable
        ``write(topic, log_time_ns, payload)``, the recorder's write.
    clock : Clock
        The session clock (log times of anything a channel records outside ``on_tick``).
    goal_ids, goal_names : tuple of str
        The task's goals, in goal order (belief order).
    state_components : tuple of str
        The task's state components out of ``x, y, z, rx, ry, rz``.
    orientation_weight : float
        Metres per radian of the rotation components of the state.
    base_pose : numpy.ndarray
        Shape (6,): position (m) and rotation vector × ``orientation_weight`` of the start pose;
        fills the pose components the state lacks when drawing.
    targets : callable
        ``targets() -> (G, D)`` the goals' current targets (they move in the Avoiding task).
    prompt_ids : tuple of str
        Candidate prompts, in the inference's prompt order.
    prompt_patterns : tuple of str
        The wristband pattern of each prompt.
    prompt_responses : numpy.ndarray
        Shape (U, 2, D): each prompt's two response actions.
    ar_frame_rate_hz, gui_update_hz : float
        Channel rates, Hz.
    haptic_squeeze_s, haptic_pattern_s : float
        Durations of the squeeze and of the pattern that follows it, seconds.
    start_ns : int
        The trial's first tick, session clock (ns); a channel's trial time is relative to it.
    ar_sink : ARSink or None
        Where AR frames go.
    wristband : Wristband or None
        Where haptic cues go.
    screen : callable or None
        ``screen(view)`` draws a :class:`~labkit.devices.views.GuiView` on the distractor
        screen (GUI condition only).
    keeps_frames : bool
        Whether ``write`` keeps what a channel draws each frame (the AR scene and ``/tf``).
        False under a null recorder (a power analysis counts, it records nothing): a channel
        then still paces and counts its frames and gives them to a connected headset (the
        simulated participant looks at its twin), but writes none.
    gui_alert : str
        The protocol's ``feedback.gui_alert``: ``"critical"`` or ``"prompt"``.
    alert_prompt : callable or None
        ``alert_prompt(s, C)``: the prompt the original GUI's alert named at state ``s`` with
        criticality ``C``, or None (:meth:`labkit.autonomy.SharedAutonomy.alert_prompt`).
    """

    write: WriteFn
    clock: Clock
    goal_ids: tuple[str, ...]
    goal_names: tuple[str, ...]
    state_components: tuple[str, ...]
    targets: Callable[[], np.ndarray]
    prompt_ids: tuple[str, ...] = ()
    prompt_patterns: tuple[str, ...] = ()
    prompt_responses: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 3)))
    orientation_weight: float = 1.0
    base_pose: np.ndarray = field(default_factory=lambda: np.zeros(6))
    ar_frame_rate_hz: float = 30.0
    gui_update_hz: float = 30.0
    haptic_squeeze_s: float = 1.0
    haptic_pattern_s: float = 1.0
    start_ns: int = 0
    ar_sink: ARSink | None = None
    wristband: Wristband | None = None
    screen: Callable[[GuiView], None] | None = None
    keeps_frames: bool = True
    gui_alert: str = "critical"
    alert_prompt: Callable[[np.ndarray, float], int | None] | None = None

    @classmethod
    def for_task(cls, task: Any, feedback: Any, **kwargs: Any) -> FeedbackContext:
        """A context from a protocol ``Task`` and its ``FeedbackSettings`` (plus ``kwargs``)."""
        w = float(task.orientation_weight)
        base = np.concatenate((task.start_position, np.asarray(task.start_rotvec) * w))
        values: dict[str, Any] = dict(
            goal_ids=task.goal_ids,
            goal_names=task.goal_names,
            state_components=tuple(task.state),
            orientation_weight=w,
            base_pose=base,
            prompt_ids=task.prompt_ids,
            prompt_patterns=tuple(p.pattern for p in task.prompts),
            prompt_responses=task.prompt_array,
            ar_frame_rate_hz=feedback.ar_frame_rate_hz,
            gui_update_hz=feedback.gui_update_hz,
            haptic_squeeze_s=feedback.haptic_squeeze_s,
            haptic_pattern_s=feedback.haptic_pattern_s,
            gui_alert=feedback.gui_alert,
        )
        values.update(kwargs)
        return cls(**values)


class Pacer:
    """Says when the next update of a fixed-rate activity is due, on the session clock.

    Updates lie on the grid ``start + round(k / rate)`` (the period is not rounded, so 60 Hz
    stays 60 Hz over a long trial); after a stall the next update is the first grid point after
    the late one: no burst of catch-up frames. The feedback channels and the distractor's
    drivers all pace themselves with it.

    Examples
    --------
    >>> pacer = Pacer(30.0, start_ns=0)
    >>> [t for t in range(0, 100_000_000, 1_000_000) if pacer.due(t)]
    [0, 34000000, 67000000]
    >>> late = Pacer(60.0, start_ns=0)
    >>> late.due(0), late.due(100_000_000), late.next_ns  # a stall of 100 ms: one update
    (True, True, 116666667)
    """

    __slots__ = ("_count", "_period_ns", "_start_ns", "next_ns")

    def __init__(self, rate_hz: float, start_ns: int) -> None:
        if not rate_hz > 0:
            raise FeedbackError(f"a channel's rate must be > 0 Hz; got {rate_hz}")
        self._period_ns = 1e9 / rate_hz
        self._start_ns = start_ns
        self._count = 0
        #: Session time of the next update, nanoseconds.
        self.next_ns = start_ns

    def due(self, t_ns: int) -> bool:
        """Whether an update is due at ``t_ns``; if so, the next one is scheduled."""
        if t_ns < self.next_ns:
            return False
        self._count += 1
        self.next_ns = self._start_ns + round(self._count * self._period_ns)
        if self.next_ns <= t_ns:
            self._count = int((t_ns - self._start_ns) // self._period_ns) + 1
            self.next_ns = self._start_ns + round(self._count * self._period_ns)
        return True


class FeedbackChannel(abc.ABC):
    """One feedback modality over one trial (see the module docstring for the life cycle).

    The interface a channel plugin implements:

    * **What it is given.** The class is built with no arguments, once per trial
      (:meth:`~labkit.feedback.stack.FeedbackStack.from_ids`). :meth:`start` gets the trial's
      :class:`FeedbackContext` (the task's goals and prompts, the recorder's ``write``, the
      session clock, the channel rates); :meth:`on_tick` gets every control tick's inference
      (:class:`~labkit.autonomy.Tick`: the belief, the criticality, ``prompt`` — the index of
      the prompt chosen on this tick, or None) with the state and the session time in ns.
    * **What it must record.** Everything it shows or plays, through ``ctx.write(topic,
      log_time_ns, payload)``, on its own topics, declared in :attr:`topics`; every payload
      validates against its topic's JSON Schema. A condition's trials must hold at least one
      message on each of its channels' topics that are not ``event_driven`` (the audit checks).
    * **Its schema.** Each entry of :attr:`topics` is a :class:`labkit.channels.Channel` naming
      the schema (``schema_name``) and the package whose folder holds ``SCHEMA_NAME.json``
      (``schema_package``); the recorder embeds it in every trial file.
    * **How the simulated participant perceives it** (:mod:`labkit.sim.participant`): through
      :attr:`delivers_prompts` with :attr:`last_cue` (a prompt cue, perceived wherever the
      participant looks, answered after its reaction time) and :attr:`alerts` (the participant
      then glances at the robot at ``glance_rate_with_alerts_hz`` instead of
      ``glance_rate_hz``: the attention an alerting channel costs). Of the built-ins, the AR
      overlay and the GUI also show the belief (read through their own views); a plugin
      channel's display of the belief is not perceived by the simulated participant.
    """

    #: The protocol's id of the channel (``"gui"``, ``"ar"``, ``"haptic"``, a plugin's id): the
    #: name of its ``labkit.channels`` entry point.
    id: ClassVar[str]
    #: Whether the channel delivers prompts to the participant (the prompt log records it).
    delivers_prompts: ClassVar[bool] = False
    #: Whether the channel alerts the participant at critical states (GUI text, a haptic or
    #: audio cue); the simulated participant then glances at the robot more often.
    alerts: ClassVar[bool] = False
    #: The topics the channel records beyond labkit's own (a plugin's; built-ins leave it
    #: empty, their topics are in :data:`labkit.channels.CONDITION_TOPICS`).
    topics: ClassVar[tuple[Channel, ...]] = ()
    #: The latest prompt cue the channel played this trial (it stays after it ended), or None;
    #: what the simulated participant answers. Only a channel that delivers prompts sets it.
    last_cue: HapticCue | None = None

    @abc.abstractmethod
    def start(self, ctx: FeedbackContext) -> None:
        """Prepare for a trial (called before its first tick)."""

    @abc.abstractmethod
    def on_tick(self, index: int, tick: Tick, state: np.ndarray, t_ns: int) -> None:
        """Show the inference of control tick ``index`` (at session time ``t_ns``, state ``s``)."""

    def idle_until_ns(self) -> int:
        """Before this session time, :meth:`on_tick` of a tick without a prompt does nothing.

        The quiet-tick fast path (:mod:`labkit.design.quiet_ticks`) skips the calls it would
        make before then. The default, -1, says the channel acts on every tick.
        """
        return -1

    def idle_ticks_skipped(self, last_ns: int) -> None:
        """The fast path skipped this channel's calls up to the tick at ``last_ns``.

        Only a channel whose idle calls keep time (the haptic channel's poll schedule) does
        anything here; every skipped call was before :meth:`idle_until_ns`.
        """
        return None  # the default: its idle calls keep nothing

    @abc.abstractmethod
    def stop(self) -> None:
        """End the trial: clear the display, turn the motors off; safe to call twice."""
