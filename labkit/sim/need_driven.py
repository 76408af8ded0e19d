"""The need-driven simulated participant: it teaches in bouts, when it sees or feels a need.

The people of the original study (Mullen et al. 2021) did not teach from the start: they first
touched the stick 16-20 s into a trial, in two or three short bouts (about 0.6-1.2 s each), and
answered a haptic prompt about 3.3 s after it began (``python -m
labkit.design.calibrate_original``; its parameters: ``python -m
labkit.design.calibrate_participant``). This participant does the same by rule. Between bouts it
plays the distractor (eyes on the screen, where a GUI condition's bars and alert are); the
robot and the AR overlay stay in view beside it.

**Glances from the game.** While it plays it also looks at the robot now and then, hands off,
the game unattended (a glance costs play, as a bout does; the needs below are seen all the
same): glances of ``glance_duration_s`` start as a Poisson process of rate
:math:`\\lambda_w` = ``glance_rate_hz`` without the wristband and
:math:`(1 - r)\\,\\lambda_w` with it (:math:`r` = ``wristband_reliance``, below: the
wristband watches for it, as it waits for the wristband to ask), from the end of its last bout
or glance; during a glance a GUI's bars and alert are not seen. The original study's people
scored 0.131 higher on the distractor (relative to their grand mean) with the wristband than
without, in all ten of them; their time on the stick, which cost 0.14 of the score per tenth
of the trial, explained 0.015 of it (8.4 % of the trial with the wristband, 9.5 % without),
and the AR overlay changed nothing (-0.02): watching the robot when no wristband would ask
cost them about a tenth of their play (``docs/guide/designer.md``, the model's
validation). ``glance_rate_hz`` is fitted to the distractor's moments
(:mod:`labkit.design.fit`); the draws come from a generator of their own, so at rate 0 every
other draw is as it was.

Trigger rules (checked at every decision, ``decision_interval_s`` apart). A bout *on its own
initiative* starts at time :math:`t` when

* :math:`t \\ge T_0` (``first_input_s``: no input of its own before the first-input latency),
* :math:`t \\ge t_{end} + T_{gap}` (``gap_s`` after its last bout ended: the refractory gap),
* and one need has held continuously for its latency:

  - **the robot heads the wrong way, or has stopped short of the goal** (every condition;
    the needs ``wrong_way`` and ``stalled``): for its drawn wait (below); with
    :math:`v` the robot's velocity over the last :data:`HEADING_WINDOW_S` of what it saw and
    :math:`w = g^* - s` the way to the true goal (both in position: where the robot goes),
    the robot is off the goal
    (:math:`\\lVert w \\rVert >` the task's tolerance) and either creeps
    (:math:`\\lVert v \\rVert < ` :data:`STALL_FRACTION` × ``max_speed``) or, farther than
    :data:`NEAR_M` from it, heads away:
    :math:`\\angle(v, w) = \\arccos\\frac{v \\cdot w}{\\lVert v \\rVert \\lVert w \\rVert} >`
    ``wrong_way_deg``;
  - **the AR overlay shows a low belief** (conditions with ``ar``) for ``wrong_way_reaction_s``
    (the same visual reaction): :math:`b_{AR}(g^*) <` ``ar_belief_threshold`` (without it
    ``low_belief_threshold``). Of what the overlay shows, the people reacted to the true goal's
    belief (not the top goal's, nor its margin to the next), and below the change point of
    their bout-start rate, measured per participant (0.25-0.80, mean 0.51; the median belief at
    a bout's start, ``low_belief_threshold``, lies below it): Sorting's split belief, 0.5 on
    each of the two back places, is such a need;
  - **the GUI shows its alert** (conditions with ``gui``: labkit's GUI shows one belief bar
    per goal and a text alert at critical states, :mod:`labkit.feedback.gui`; the need
    ``gui``) for ``gui_reading_delay_s``;
  - **the GUI shows a low bar, and no alert** (the need ``low_bar``):
    :math:`b_{GUI}(g^*) <` ``low_belief_threshold``, acted on at a hazard (below);
  - **the GUI's alert names a prompt** (``feedback.gui_alert: prompt``, the original study's
    GUI: "Critical State Z!", up for as long as the state stays critical; the need
    ``gui_alert``) for ``gui_alert_latency_s`` from the alert's onset (the logs: people's
    first input after a GUI trial's first alert, a participant median of 2.3 s; without the
    parameter, ``gui_reading_delay_s``). It is a request, as a prompt is: the first-input
    latency does not hold it back, only the gap after a bout, and the bout answers it as a
    prompt is answered (below), pushing the named prompt's response that leads toward the goal,
    with probability :data:`GUI_ALERT_FOLLOW` (0.67, the people's share); otherwise it is a
    bout of its own, as for the ``gui`` need (people under Placing's named alerts pushed
    the other axis about half the time, and pitched under ``circular``).
    While the alert stays up it is answered again, each time the gap has passed: the alert
    does not go away because it was answered once, and neither does the person's reading of it.

**A stopped robot** (``stalled``) is acted on after a wait :math:`W` drawn at the stop's onset:
a constant hazard :math:`\\lambda` of acting per second of stop,
:math:`W = \\min(E, T_{patience})`, :math:`E \\sim \\mathrm{Exp}(\\lambda)` (mean
:math:`1/\\lambda`), with :math:`\\lambda` = ``stall_hazard_hz`` without the wristband and
``stall_hazard_wristband_hz`` with it (:math:`T_{patience}` = ``stall_patience_s``). **A robot
heading the wrong way** (``wrong_way``) likewise, with the hazard ``wrong_way_hazard_hz``:
most such episodes are short (0.6 s on average in the logs) and end by themselves, so people
acted on about a fifth of them without the wristband, where a fixed reaction time acts on
every one that lasts it. With the wristband an episode is first let pass with the reliance
below; one that is not waits at the same hazard (an effective
:math:`(1 - r)\\,\\lambda`, 0.05/s at the means, against the 0.09/s measured directly on the
people's episodes with the wristband: their episodes were short, and a direct wristband hazard
acted on the model's long ones, doubling its own bouts with the wristband). Most
stops end by themselves first (the robot moves off; in a wristband condition a prompt often
comes first and is answered); people acted on one's own on 18 of 139 logged GUI stops, 30 of
195 AR, 14 of 173 Haptic and 7 of 117 AR+Haptic (:mod:`labkit.sim.stops` defines a stop and
measures the hazard the same way on the logs and on simulated trials). The patience keeps
every trial from deadlocking: a stop that no prompt ends is acted on within
:math:`T_{patience}` (at most 33 s, the longest stop anyone was seen to wait; and no later
than the gates below allow), so the robot always gets going again before the time limit.

**A low bar** (``low_bar``) is acted on at the hazard :math:`\\lambda_{bar}`
(``low_bar_hazard_hz``): at each decision :math:`k` of the state, hands off (its eyes on the
screen), it decides to act with probability

.. math:: p_k = 1 - e^{-\\lambda_{bar} (t_k - t_{k-1})} \\approx \\lambda_{bar}\\, \\Delta t,

drawn from its own generator, :math:`t_{k-1}` the state's previous decision (its onset at
the first). The decision, once made, holds while the state lasts: a gate that holds the bout
back (the first-input latency, the gap after the last bout) delays it to the gate's opening,
so the hazard runs over all the hands-off time in the state, as it is measured on the people
(episodes from the end of the last bout, :func:`labkit.sim.stops.low_bar_episodes`). In
Placing's eight goals the bar stays low for most of a trial; a latency would start a bout
after every gap there, where the people, hands off under a low bar with no alert up, started
one at 0.13 a second (participant mean; 0-0.38 over the ten; ``protocols/CALIBRATION.md``).

**Reliance on the wristband** (``wristband_reliance``, :math:`r`): in a condition with the
haptic channel a due need other than a stopped robot is let pass with probability :math:`r`,
drawn once per need episode, and then ignored until it clears: the participant waits for the
wristband to ask. A stopped robot has its own, lower, hazard with the wristband instead.
The original study's people taught on their own initiative about a fifth as often with the
wristband as without it (0.6-1.0 bouts a trial against 3.9-4.5; :math:`r` is measured per
participant by ``python -m labkit.design.calibrate_participant``).

A **prompt** (a haptic cue, felt wherever it looks) is answered ``prompt_latency_s`` after it
was felt, whatever the gates, with a bout pushing the one of the cue's responses that leads
toward the goal (the largest :math:`\\cos(r, w)`). The answer is a bout of its own length,
:math:`L = A_{50}\\, e^{\\sigma_L z}` (``answer_bout_s`` :math:`A_{50}`; without it
``bout_s``): people answered with longer bouts than they taught on their own (participant
medians 1.1-2.7 s against 0.5-2.1 s). When an answer ends it answers the same prompt again
with probability ``answer_repeat`` :math:`q`, ``gap_s`` later (reason ``prompt_again``; an
ordinary ``bout_s`` bout, not held by the first-input latency), and so on while the
follow-up would start within the prompt's answer window, :data:`ANSWER_WINDOW_S` from the
prompt's onset (the window :math:`q` is measured in: bouts in a prompt's answer window): at
most :math:`1/(1-q)` bouts a prompt on average; the people pushed 1.56 bouts a prompt in
Haptic and 1.42 in AR+Haptic, the later ones as long as their own
(``protocols/CALIBRATION.md``, "Answering a prompt"). A new prompt replaces a follow-up still
to come.

**An answer is held until the robot takes over.** When its drawn length has run out it goes
on while the robot carries the push but does not join it: while the robot's speed toward the
goal, :math:`p = v \\cdot \\hat w` over the last :data:`HEADING_WINDOW_S`, stays within
:data:`TAKEOVER_GAIN` (10 %) of :math:`p_0`, what it was :data:`HEADING_WINDOW_S` into the
answer. Once :math:`p` has risen past it (the robot joins in) or fallen below it (the push is
not carried; holding it does no good) the answer ends ``wrong_way_reaction_s`` later; never
past :data:`LONGEST_BOUT_S` from its start, and a turn of the gripper is not held. In
``sorting_certain`` (no learning from input, certainty after 3 s of effort) the people held
their answer until the robot was certain, in all 30 trials run that way (the bout ended a
median 0.63 s after), and the robot's speed toward the goal on their rows with input, steady
before it, rose from 0.58 to 0.70 of their push's speed (medians); the model's answers there had
stopped after their drawn 1-3 s, and its Haptic trials had lasted 64-69 s against the people's
41 s. In the tasks that learn, the robot joins in during the answer, so it ends at its length.

**With the AR overlay in view it lets go once the overlay shows the robot has the goal**: an
answer (not a turn) ends ``wrong_way_reaction_s`` after the overlay first shows the true goal's
belief above every other's and at or above ``ar_belief_threshold``, if that comes before its
drawn length. The people with the overlay and the wristband taught least of all (AR+Haptic
3.78 s a trial against 4.62 with the wristband alone); their answers ended a median 1.25 s
after the logged belief put the true goal on top at 0.5 or more (interquartile 0.95-1.65 s, 51
of 77 answers), where without the overlay they ended 1.59 s after it (0.74-2.86 s, 48 of 78).
A tie at the top (``sorting_certain``'s 0.5 / 0.5) is not on top, so there the answer is held
as above.

A bout lasts

.. math:: L = \\min(L_{50}\\, e^{\\sigma_L z},\\; L_{max}), \\qquad z \\sim N(0, 1)

(``bout_s`` is the participant's median :math:`L_{50}`, ``bout_log_sd`` :math:`\\sigma_L`;
an answer's :math:`A_{50}` in place of :math:`L_{50}`), and :math:`L_{max}` =
:data:`LONGEST_BOUT_S`, the longest bout anyone pushed in the logs: no one held the stick
longer, where the lognormal's tail alone gave the model bouts of 20 s and more (a 21 s
answer to the GUI's alert drove the belief in the true goal from 0.52 to 0.002 and its trial
to the time limit with 43 s of input; ``protocols/CALIBRATION.md``, "Placing with the
wristband, and the longest bout"). Throughout it pushes at ``deflection`` × ``max_speed``
(full deflection: the participant's full-deflection speed).
With probability ``single_axis_fraction`` a bout pushes one stick axis only; people mostly did
(85 % of the logged rows with input). A bout of its own (not an answer) where a display shows
the belief :math:`b` (the AR overlay; the GUI's bars while its eyes are on the screen) takes
the axis that separates its goal from the goal the robot believes in: with
:math:`\\bar g = \\sum_g b(g)\\, g` and :math:`e = g^* - \\bar g`, the largest component,
:math:`\\arg\\max_i |e_i|`, with :math:`e_i`'s sign, held for the bout (a rotation too: the
stick goes to rotation mode for it; the robot is unsure *between* shelves, or between
Placing's orientations; the person pushes along what tells them apart:
``protocols/CALIBRATION.md``, "Teaching's belief gain"). Without a shown belief, and in an
answer, it is the axis along which most of the wanted direction lies
(:math:`\\arg\\max_i |\\hat w_i|` in the current mode, its sign). Otherwise it pushes
along the wanted direction :math:`\\hat w` (toward the goal, or the prompt's response) turned
by a per-bout angle :math:`\\theta = |N(0, \\sigma_\\theta)|`, :math:`\\theta < 90°`
(``direction_noise_rad``; :func:`truncated_angle`), toward
a per-bout random perpendicular :math:`\\hat p`:
:math:`u = \\cos\\theta\\, \\hat w + \\sin\\theta\\, \\hat p`, in the joystick's current mode
(translation or rotation, switched with the mode button as :mod:`labkit.sim.participant`
does), easing off within 5 cm of the goal.

Each parameter's unit, range and source: ``protocols/CALIBRATION.md`` ("The need-driven
participant's parameters, measured from the logs"). The base model's attention parameters
(glances, ``teach_guess_s``, ``confidence_threshold``, ``teach_effort_s``, ``prompt_answer_s``,
``rationality``) take no part here; its questionnaire, distractor tracking, decision rate and
joystick hands do.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from labkit.autonomy import kernel
from labkit.devices.inputs import JoystickReading
from labkit.seeding import component_rng
from labkit.sim.action import SimAction
from labkit.sim.participant import _JITTER, _SLOW_RADIUS_M, SimulatedParticipant

if TYPE_CHECKING:
    from labkit.protocol.model import Condition
    from labkit.protocol.tasks import Task
    from labkit.study.participant import ParticipantView

__all__ = [
    "ANSWER_WINDOW_S",
    "GUI_ALERT_FOLLOW",
    "HAZARDS",
    "HEADING_WINDOW_S",
    "LONGEST_BOUT_S",
    "NEAR_M",
    "NEEDS",
    "REQUESTS",
    "STALL_FRACTION",
    "TAKEOVER_GAIN",
    "WAITED_FOR",
    "Bout",
    "NeedDrivenParticipant",
    "truncated_angle",
]

#: A bout starting this soon after a prompt answers it (s); the logged answers took 2.7-4.2 s.
#: Follow-ups of an answer start within it (``answer_repeat`` is measured in it).
ANSWER_WINDOW_S = 8.0
#: No bout lasts longer (s): the longest of the 735 bouts in the original study's logs (user5,
#: GUI, sorting_certain; the next 7.44 s; p99 4.64 s; each participant's longest 3.79-8.25 s,
#: ``python -m labkit.design.calibrate_participant``'s ``longest_bout_s``).
LONGEST_BOUT_S = 8.25
#: The share of bouts started under the GUI's alert naming a prompt that push along that
#: prompt's axis; the others teach on their own initiative (the separating axis). The people's,
#: pooled: 122 of the 182 bouts their GUI trials began under a named alert
#: (:func:`labkit.design.prompt_onsets.alert_follow_share`; in Placing 31 of 73).
GUI_ALERT_FOLLOW = 0.67
#: An answer is held until the robot's speed toward the goal has moved by this share from
#: what it was early in the answer (module docstring; half the 20 % rise in
#: ``sorting_certain``'s logged rows at certainty).
TAKEOVER_GAIN = 0.1
#: The robot's heading is judged from where it was this long ago (s).
HEADING_WINDOW_S = 0.5
#: Nearer the true goal than this (m) it does not judge the heading (the robot slows there and
#: its heading swings; the calibration does not measure it there either).
NEAR_M = 0.05
#: Slower than this fraction of ``max_speed`` the robot counts as not making way.
STALL_FRACTION = 0.05
#: The needs it perceives (module docstring), in the order it acts on them.
NEEDS = ("gui_alert", "stalled", "wrong_way", "ar_belief", "gui", "low_bar")
#: The needs reliance on the wristband lets pass: not a stopped robot, which no prompt moves.
WAITED_FOR = ("gui_alert", "wrong_way", "ar_belief", "gui", "low_bar")
#: The needs that are requests, answered without waiting for the first-input latency.
REQUESTS = ("gui_alert",)
#: The needs acted on after a wait drawn from a hazard (module docstring), not a latency.
HAZARDS = ("stalled", "wrong_way")


@dataclass(frozen=True, slots=True)
class Bout:
    """One bout of input: when it started, why (``stalled``, ``wrong_way``, ``ar_belief``,
    ``gui``, ``low_bar``, ``gui_alert``, ``prompt``, ``prompt_again``), how long it was drawn
    to last (s) and its direction's angle off (rad)."""

    start_s: float
    reason: str
    length_s: float
    angle_rad: float


def truncated_angle(rng: np.random.Generator, sigma: float) -> float:
    r"""An angle :math:`\theta = |N(0, \sigma)|` conditioned on :math:`\theta < \pi/2` (rad).

    Drawn by rejection; a participant never pushes away from where it wants to go on purpose.
    For :math:`\sigma` large against :math:`\pi/2` after :data:`_MAX_TRIES` draws it takes
    a uniform angle below :math:`\pi/2` (the limit of the distribution).
    """
    for _ in range(_MAX_TRIES):
        theta = abs(float(rng.normal(0.0, sigma)))
        if theta < 0.5 * math.pi:
            return theta
    return float(rng.uniform(0.0, 0.5 * math.pi))


_MAX_TRIES = 64


class NeedDrivenParticipant(SimulatedParticipant):
    """A participant who teaches in bouts triggered by a need (see the module docstring).

    :meth:`SimulatedParticipant.from_protocol` returns one when the protocol's
    ``simulated_participant`` gives the need-driven parameters
    (:data:`labkit.sim.params.NEED_DRIVEN`).

    Attributes
    ----------
    bouts : list of Bout
        The current (last) trial's bouts, in order.
    """

    bouts: list[Bout]

    def begin_trial(self, task: Task, condition: Condition) -> None:
        """Start a trial: it plays the distractor until a need (or a prompt) moves it."""
        super().begin_trial(task, condition)
        self._activity = "distractor"
        self._action = SimAction(self._idle, self._pointer, False, "distractor")
        # Glances at the robot from the game (module docstring), from their own generator so
        # that every other draw is as it would be without them.
        self._watch_rng = component_rng(self.seed, "sim", self.index, "watch", self._trial_count)
        self._watch_end = -math.inf
        self.bouts = []
        self._bout_end = -math.inf
        self._last_bout_end = -math.inf
        self._angle = 0.0
        self._single_axis = False
        self._axis: tuple[int, float] | None = None  # a bout's held axis and sign
        self._answering: Any = None  # the haptic cue the current answer answers
        self._held = False  # the current answer is held past its drawn length
        self._answer_turns = False  # the current answer turns the gripper
        self._progress0: float | None = None  # its progress early in the answer (progress)
        self._again = False  # the pending cue is a follow-up of an answer (answer_repeat)
        self._side = np.zeros(task.dim)
        self._seen: deque[tuple[float, np.ndarray]] = deque()
        self._since: dict[str, float | None] = dict.fromkeys(NEEDS)
        # With the wristband it may let a need pass (wristband_reliance): the needs it let
        # pass, ignored until they clear.
        self._relies = condition.has("haptic")
        self._let_pass: set[str] = set()
        # It glances less with the wristband, by its reliance: it lets the wristband watch.
        share = (1.0 - self.params.wristband_reliance) if self._relies else 1.0
        self._watch_rate = share * self.params.glance_rate_hz
        self._next_glance = self._glance_after(0.0)
        # A stop or a wrong heading is acted on after a wait drawn at its onset (module
        # docstring), with the condition's hazard.
        p = self.params
        self._hazard = {
            "stalled": p.stall_hazard_wristband_hz if self._relies else p.stall_hazard_hz,
            # With the wristband reliance lets an episode pass first (below); one it does not
            # is acted on at the same hazard as without it.
            "wrong_way": p.wrong_way_hazard_hz,
        }
        self._wait = dict.fromkeys(HAZARDS, math.inf)
        # A low bar's decision to act (module docstring): the last decision's time in the
        # state, and whether it has decided.
        self._low_bar_t = -math.inf
        self._low_bar_acts = False

    # ------------------------------------------------------------------ per decision
    def _decide(self, t: float, view: ParticipantView) -> SimAction:
        p = self.params
        self._account(t, view)
        self._last_s = view.s
        self._see_motion(t, view.s)
        cue = view.haptic
        if cue is not None and cue.onset_s > self._last_cue_onset:
            self._last_cue_onset = cue.onset_s
            self._exp.prompts += 1
            self._pending_cue, self._pending_cue_t = cue, t + p.prompt_latency_s
            self._again = False
        if self._activity == "answer":
            if self._progress0 is None and t >= self.bouts[-1].start_s + HEADING_WINDOW_S:
                self._progress0 = self.progress(view)  # its push's own effect, seen
            if not self._answer_turns and self._overlay_has_it(view):
                self._bout_end = min(self._bout_end, t + p.wrong_way_reaction_s)
            if t >= self._bout_end:
                self._bout_end = self._held_until(t, view)
        if self._activity in ("teach", "answer") and t >= self._bout_end:
            self._follow_up(t)
            self._activity = "distractor"
            self._last_bout_end = t
            self._watch_end = -math.inf  # back to the game
            self._next_glance = self._glance_after(t)
        if self._activity == "distractor" and t >= self._next_glance:
            self._watch_end = t + p.glance_duration_s
            self._next_glance = self._glance_after(self._watch_end)
        if self._pending_cue is not None and t >= self._pending_cue_t:
            self._start_prompted_bout(t, view, self._pending_cue, again=self._again)
            self._pending_cue, self._pending_cue_t, self._again = None, math.inf, False
        needs = self._needs(t, view)
        if self._activity == "distractor":
            due = [
                n
                for n in needs
                if self._since[n] is not None
                and t >= self._due(n)
                and n not in self._let_pass
                and self._may_start(t, n)
            ]
            if due and self._waits_for_prompt(due[0]):
                due = []
            if due:
                self._start_bout(t, due[0], view)

        axes, buttons = self._hands(t, view)
        looking = self._activity in ("teach", "answer") or self._watching(t)
        if not looking:
            self._track_target(view)
        self._action = SimAction(
            JoystickReading(axes, buttons), self._pointer, looking, self._activity
        )
        interval = p.decision_interval_s * (1.0 + _JITTER * (2.0 * self._rng.random() - 1.0))
        ends = self._bout_end if self._activity in ("teach", "answer") else math.inf
        self._next_s = min(t + interval, self._pending_cue_t, ends)
        return self._action

    # ------------------------------------------------------------------ glances
    def _glance_after(self, t: float) -> float:
        """The next glance's start after ``t``: a Poisson process of the condition's rate
        (module docstring), :math:`t + E`, :math:`E \\sim \\mathrm{Exp}(\\lambda_w)`;
        never at :math:`\\lambda_w = 0`."""
        if self._watch_rate <= 0.0:
            return math.inf
        return t + float(self._watch_rng.exponential(1.0 / self._watch_rate))

    def _watching(self, t: float) -> bool:
        """Its eyes are on the robot in a glance from the game (hands off)."""
        return self._activity == "distractor" and t < self._watch_end

    def _on_screen(self, t: float) -> bool:
        """Its eyes are on the screen: playing, not teaching and not in a glance."""
        return self._activity == "distractor" and t >= self._watch_end

    # ------------------------------------------------------------------ needs
    def _see_motion(self, t: float, s: np.ndarray) -> None:
        """Remember where the robot was, :data:`HEADING_WINDOW_S` back."""
        self._seen.append((t, np.asarray(s, dtype=float)))
        while len(self._seen) > 2 and t - self._seen[1][0] >= HEADING_WINDOW_S:
            self._seen.popleft()

    def heading_wrong(self, view: ParticipantView) -> bool:
        """The wrong-way rule (module docstring): off the goal, and creeping or heading away."""
        return self.motion_need(view) is not None

    def motion_need(self, view: ParticipantView) -> str | None:
        """What the robot's motion asks of it: ``"stalled"`` (off the goal and creeping),
        ``"wrong_way"`` (heading away, farther than :data:`NEAR_M`) or None."""
        distance = kernel.norm(view.goals[self._true] - view.s)
        if distance <= self._task.tolerance:
            return None
        watched, way, v = self._seen_motion(view)
        if watched < 0.5 * HEADING_WINDOW_S:
            return None  # not watched long enough to judge
        speed = kernel.norm(v)
        if speed < STALL_FRACTION * self._max_speed:
            return "stalled"  # stopped short of the goal, however near
        if distance <= NEAR_M:
            return None  # near the goal the heading swings; it is not judged
        cos = kernel.dot(v, way) / (speed * kernel.norm(way))
        return "wrong_way" if cos < math.cos(math.radians(self.params.wrong_way_deg)) else None

    def _needs(self, t: float, view: ParticipantView) -> list[str]:
        """The needs it perceives now (their onset times kept in ``_since``)."""
        threshold = self.params.low_belief_threshold
        ar_threshold = self._ar_threshold()
        gui = view.gui if self._on_screen(t) else None  # eyes on the screen
        ar = self._shown(view.ar_belief)
        bar = self._shown(gui.belief) if gui is not None else None
        motion = self.motion_need(view)
        named = gui is not None and gui.alert and gui.alert_prompt is not None
        now = {
            "gui_alert": named,
            "stalled": motion == "stalled",
            "wrong_way": motion == "wrong_way",
            "ar_belief": ar is not None and ar < ar_threshold,
            "gui": gui is not None and not named and gui.alert,
            "low_bar": gui is not None and not gui.alert and bar is not None and bar < threshold,
        }
        for need, on in now.items():
            if not on:
                self._since[need] = None
                self._let_pass.discard(need)
            elif self._since[need] is None:
                self._since[need] = t
                if need in HAZARDS:
                    self._wait[need] = self.episode_wait(need)
        if now["low_bar"]:
            self._decide_on_low_bar(t)
        return [n for n, on in now.items() if on]

    def _decide_on_low_bar(self, t: float) -> None:
        """One decision of a low bar's hazard (module docstring): with probability
        :math:`1 - e^{-\\lambda_{bar}\\, \\Delta t}` since the state's previous decision
        (none at its onset), it decides to act; the decision holds while the state lasts."""
        since = self._since["low_bar"]
        if since == t:  # the onset: nothing at risk yet
            self._low_bar_t, self._low_bar_acts = t, False
            return
        dt, self._low_bar_t = t - self._low_bar_t, t
        if not self._low_bar_acts:
            chance = -math.expm1(-self.params.low_bar_hazard_hz * dt)
            self._low_bar_acts = bool(self._rng.random() < chance)

    def _shown(self, belief: np.ndarray | None) -> float | None:
        """The shown belief in the true goal (None before a display shows one)."""
        if belief is None or len(belief) <= self._true:
            return None
        return float(belief[self._true])

    def episode_wait(self, need: str = "stalled") -> float:
        """The wait before acting on a stop or a wrong heading (``need``, s):
        :math:`\\min(E, T_{patience})`, :math:`E \\sim \\mathrm{Exp}(\\lambda)` with the
        condition's hazard :math:`\\lambda` for that need (module docstring; :math:`E = \\infty`
        at :math:`\\lambda = 0`)."""
        patience = self.params.stall_patience_s
        hazard = self._hazard[need]
        if hazard <= 0.0:
            return patience
        return min(float(self._rng.exponential(1.0 / hazard)), patience)

    def _due(self, need: str) -> float:
        """When a need that began at ``_since[need]`` moves it: its reaction latency later, for
        a stop or a wrong heading its drawn wait, for a low bar its onset once it has decided
        to act (never before)."""
        since = self._since[need]
        assert since is not None
        if need in HAZARDS:
            return since + self._wait[need]
        if need == "low_bar":
            return since if self._low_bar_acts else math.inf
        p = self.params
        if need == "gui_alert":
            latency = (
                p.gui_reading_delay_s
                if math.isnan(p.gui_alert_latency_s)
                else (p.gui_alert_latency_s)
            )
        else:
            latency = p.gui_reading_delay_s if need == "gui" else p.wrong_way_reaction_s
        return since + latency

    def _waits_for_prompt(self, need: str) -> bool:
        """Reliance on the wristband: with a haptic channel, a due need is let pass with
        probability ``wristband_reliance`` (drawn once per need episode), and then ignored
        until it clears; the participant waits for the wristband to ask instead."""
        if not self._relies or need not in WAITED_FOR:
            return False
        if self._rng.random() < self.params.wristband_reliance:
            self._let_pass.add(need)
            return True
        return False

    def _may_start(self, t: float, need: str) -> bool:
        """The gates of a bout for ``need``: the first-input latency (not for a request,
        :data:`REQUESTS`) and the gap after the last bout."""
        if t < self._last_bout_end + self.params.gap_s:
            return False
        return need in REQUESTS or t >= self.params.first_input_s

    # ------------------------------------------------------------------ bouts
    def _draw_bout(self, t: float, reason: str, median_s: float | None = None) -> None:
        """Draw a bout: :math:`L = \\min(L_{50}\\, e^{\\sigma_L z}, L_{max})` with
        :math:`L_{50}` = ``median_s`` (``bout_s`` without it) and :math:`L_{max}` =
        :data:`LONGEST_BOUT_S`, its axes and its angle."""
        p = self.params
        median = p.bout_s if median_s is None else median_s
        drawn = median * math.exp(p.bout_log_sd * float(self._rng.normal()))
        length = min(drawn, LONGEST_BOUT_S)  # the same draws: a shorter bout is unchanged
        self._single_axis = bool(self._rng.random() < p.single_axis_fraction)
        self._angle = (
            0.0 if self._single_axis else truncated_angle(self._rng, p.direction_noise_rad)
        )
        self._side = self._rng.normal(size=self._task.dim)
        self._bout_end = t + length
        self.bouts.append(Bout(t, reason, length, self._angle))

    def _start_bout(self, t: float, reason: str, view: ParticipantView) -> None:
        if reason == "gui_alert" and view.gui is not None and view.gui.alert_prompt is not None:
            if self._rng.random() < GUI_ALERT_FOLLOW:
                self._exp.alerts_read += 1
                responses = self._task.prompt(view.gui.alert_prompt).responses
                self._answer(t, reason, view, responses)
                return
            reason = "gui"  # read, and taught as it sees fit
        self._draw_bout(t, reason)
        self._axis = self.separating_axis(view) if self._single_axis else None
        self._start_teach(t, intervention=True)
        if reason == "gui" and view.gui is not None and view.gui.alert:
            self._exp.alerts_read += 1

    def _start_prompted_bout(
        self, t: float, view: ParticipantView, cue: Any, *, again: bool = False
    ) -> None:
        """Answer a haptic cue: its first answer ``answer_bout_s`` long, a follow-up
        (``again``) ``bout_s`` long (module docstring)."""
        p = self.params
        median = p.bout_s if again or math.isnan(p.answer_bout_s) else p.answer_bout_s
        self._answer(t, "prompt_again" if again else "prompt", view, cue.responses, median)
        self._answering = cue

    def _held_until(self, t: float, view: ParticipantView) -> float:
        """When an answer whose drawn length has run out at ``t`` ends (module docstring,
        "held until the robot takes over"): now if the robot has taken over
        (:meth:`_taken_over`) or the answer turns the gripper; while it has not, one decision
        on; the first time it has after that, ``wrong_way_reaction_s`` later; never past
        :data:`LONGEST_BOUT_S` from its start."""
        p = self.params
        cap = self.bouts[-1].start_s + LONGEST_BOUT_S
        if self._answer_turns or self._taken_over(view):
            if not self._held:
                return t
            self._held = False
            return min(t + p.wrong_way_reaction_s, cap)
        self._held = True
        return min(t + p.decision_interval_s, cap) if t < cap else t

    def _ar_threshold(self) -> float:
        """The shown belief in the true goal it reads the AR overlay at: ``ar_belief_threshold``,
        without it ``low_belief_threshold``."""
        given = self.params.ar_belief_threshold
        return self.params.low_belief_threshold if math.isnan(given) else given

    def _overlay_has_it(self, view: ParticipantView) -> bool:
        """Whether the AR overlay shows that the robot has the goal (module docstring): the
        true goal's belief above every other's and at least ``ar_belief_threshold`` (without
        it ``low_belief_threshold``, as for the ``ar_belief`` need). False without an
        overlay."""
        shown = self._shown(view.ar_belief)
        if shown is None:
            return False
        threshold = self._ar_threshold()
        others = np.delete(np.asarray(view.ar_belief, dtype=float), self._true)
        return bool(shown >= threshold and shown > others.max(initial=0.0))

    def _taken_over(self, view: ParticipantView) -> bool:
        """Whether the robot has taken over the answer: it is near the goal, or its progress
        toward it (:meth:`progress`) has moved by more than :data:`TAKEOVER_GAIN` from what it
        was early in the answer (up: the robot joins the push; down: the push is not carried,
        and holding it does no good)."""
        p0 = self._progress0
        if p0 is None or p0 <= 0.0 or kernel.norm(view.goals[self._true] - view.s) <= NEAR_M:
            return True
        return abs(self.progress(view) - p0) > TAKEOVER_GAIN * p0

    def progress(self, view: ParticipantView) -> float:
        """The robot's speed toward the true goal, seen over the last :data:`HEADING_WINDOW_S`
        (m/s): :math:`v \\cdot \\hat w` in position, :math:`\\hat w` the way to the goal."""
        watched, way, v = self._seen_motion(view)
        if watched <= 0.0:
            return 0.0
        return kernel.dot(v, way) / max(kernel.norm(way), 1e-12)

    def _seen_motion(self, view: ParticipantView) -> tuple[float, np.ndarray, np.ndarray]:
        """``(watched, way, v)``: how long it has watched the robot (s, up to
        :data:`HEADING_WINDOW_S`), the way to the true goal and the robot's velocity over that
        time, both in position (where the robot goes, not how it turns); ``v`` is zero before
        any time has passed."""
        t0, s0 = self._seen[0]
        t1, s1 = self._seen[-1]
        idx = self._mode_index["translation"]
        way = np.ascontiguousarray((view.goals[self._true] - view.s)[idx])
        watched = t1 - t0
        if watched <= 0.0:
            return watched, way, np.zeros(len(idx))
        return watched, way, np.ascontiguousarray((s1 - s0)[idx] / watched)

    def _follow_up(self, t: float) -> None:
        """At the end of an answer to a haptic cue: with probability ``answer_repeat`` answer
        it again ``answer_gap_s`` later (``gap_s`` without it), unless a newer prompt is
        already waiting or that is past the cue's answer window (:data:`ANSWER_WINDOW_S` from
        its onset)."""
        cue, self._answering = self._answering, None
        p = self.params
        q = p.answer_repeat
        if cue is None or self._pending_cue is not None or math.isnan(q):
            return
        gap = p.gap_s if math.isnan(p.answer_gap_s) else p.answer_gap_s
        if t + gap >= cue.onset_s + ANSWER_WINDOW_S:
            return
        if self._rng.random() < q:
            self._pending_cue, self._pending_cue_t = cue, t + gap
            self._again = True

    def _answer(
        self,
        t: float,
        reason: str,
        view: ParticipantView,
        given: Any,
        median_s: float | None = None,
    ) -> None:
        """A bout answering a prompt's responses ``given`` (2, D): the one toward the goal,
        ``median_s`` its median length (``bout_s`` without it)."""
        self._answering = None
        self._held = False  # held past its drawn length (_held_until)
        self._progress0 = None  # the robot's progress early in the answer
        self._draw_bout(t, reason, median_s)
        self._axis = None  # the response's own axis
        responses = np.asarray(given, dtype=float)
        way = view.goals[self._true] - view.s
        norms = np.sqrt(kernel.row_sq_norms(responses)) * max(kernel.norm(way), 1e-12)
        cos = kernel.row_dots(responses, way) / np.maximum(norms, 1e-12)
        wanted = responses[int(np.argmax(cos))]
        speed = self.params.deflection * kernel.norm(wanted)
        support = np.flatnonzero(np.abs(wanted) > 0)
        mode = next(
            (m for m, idx in self._mode_index.items() if set(support) <= set(idx.tolist())),
            None,
        )
        idx = self._mode_index[mode] if mode is not None else np.arange(len(wanted))
        self._answer_turns = mode == "rotation"  # a turn: where the robot goes is not asked
        if self._answer_turns:
            wanted = self._turn_toward_goal(wanted, way, idx)
        self._answer_velocity = self._turned(wanted, idx) * speed
        self._activity = "answer"

    @staticmethod
    def _turn_toward_goal(wanted: np.ndarray, way: np.ndarray, idx: np.ndarray) -> np.ndarray:
        """A rotation prompt's answer: the turn toward the goal's orientation (the way's
        rotation components ``idx``), at the response's speed; the response itself where the
        orientation is already there. A rotation prompt asks to turn, and people turned the
        way the gripper was off: of Placing's logged rows with input while the gripper's pitch
        was far from the goal's (the pitch tells the upright places from the side ones), 15 %
        turned it in pitch and none about the tool axis, which the ``circular`` prompt's
        responses turn about (``protocols/CALIBRATION.md``)."""
        turn = np.zeros_like(wanted)
        turn[idx] = way[idx]
        size = kernel.norm(turn)
        if size < 1e-9:
            return wanted
        return turn * (kernel.norm(wanted) / size)

    def _turned(self, wanted: np.ndarray, idx: np.ndarray) -> np.ndarray:
        """The unit direction of ``wanted`` (within components ``idx``): in a single-axis bout
        the stick axis of its largest component; else turned by the bout's angle toward its
        random perpendicular: :math:`\\cos\\theta\\,\\hat w + \\sin\\theta\\,\\hat p`."""
        part = np.zeros_like(wanted)
        if self._single_axis:
            if self._axis is not None and self._axis[0] in idx:  # what tells the goals apart
                part[self._axis[0]] = self._axis[1]
                return part
            # the one stick axis along which most of the way lies
            axis = int(idx[np.argmax(np.abs(wanted[idx]))])
            part[axis] = math.copysign(1.0, wanted[axis])
            return part
        part[idx] = wanted[idx]
        w = part / kernel.norm(part)
        side = np.zeros_like(wanted)
        side[idx] = self._side[idx]
        side -= kernel.dot(side, w) * w
        n = kernel.norm(side)
        if n < 1e-9 or self._angle == 0.0:
            return w
        return math.cos(self._angle) * w + math.sin(self._angle) * side / n

    def separating_axis(self, view: ParticipantView) -> tuple[int, float] | None:
        """The stick axis and sign that separate the true goal from the belief's mean goal
        (module docstring), from the belief a display shows it: :math:`\\arg\\max_i |e_i|`
        of :math:`e = g^* - \\sum_g b(g)\\, g` over every component of the state (a rotation
        too, in the state's units, and the stick then goes to rotation mode for the bout), with
        :math:`e_i`'s sign; None without a shown belief or with the robot already there.
        In every GUI and AR Placing trial the people pitched the gripper once, for 0.4-2.3 s
        (4-23 rows), while the belief still held 0.5 on the side orientations; after it they
        held at most 0.08 (none in 18 of the 20 trials; ``protocols/CALIBRATION.md``)."""
        shown = view.ar_belief
        if shown is None and self._on_screen(self._last_t) and view.gui is not None:
            shown = view.gui.belief  # eyes on the screen
        if shown is None or len(shown) != len(view.goals):
            return None
        idx = np.arange(view.goals.shape[1])
        believed = np.zeros(view.goals.shape[1])
        for b, goal in zip(np.asarray(shown, dtype=float).tolist(), view.goals, strict=True):
            believed = believed + b * goal  # elementwise, in goal order: no BLAS
        apart = view.goals[self._true] - believed
        part = np.ascontiguousarray(apart[idx])
        k = int(np.argmax(np.abs(part)))
        if abs(part[k]) < 1e-6:
            return None
        return int(idx[k]), math.copysign(1.0, part[k])

    def _wanted_mode(self, velocity: np.ndarray) -> str:
        """The mode of a bout's held separating axis while it teaches; else as the base
        participant chooses (:meth:`SimulatedParticipant._wanted_mode`)."""
        if self._activity == "teach" and self._axis is not None:
            return next(m for m, idx in self._mode_index.items() if self._axis[0] in idx)
        return super()._wanted_mode(velocity)

    def _steer(self, way: np.ndarray) -> np.ndarray:
        """Full deflection toward the goal in the current mode, turned by the bout's angle."""
        idx = self._mode_index[self._mode]
        distance = kernel.norm(np.ascontiguousarray(way[idx]))
        if distance < 1e-9:
            return np.zeros_like(way)
        speed = self.params.deflection * min(1.0, distance / _SLOW_RADIUS_M) * self._max_speed
        return self._turned(way, idx) * speed


SimulatedParticipant.need_driven_model = NeedDrivenParticipant
