# The user study of Mullen et al., RA-L 2021, AS IT WAS RUN, for importing the authors' raw logs
# (../shared/datasets/mullen2021/users, read by `labkit import mullen2021`). Not for running new
# sessions: protocols/mullen2021.yaml is labkit's protocol of the study.
#
# What differs from protocols/mullen2021.yaml, and why:
# - 10 Hz: the original loop logged one row every 0.1 s (the real spacing is 0.100-0.120 s).
# - Five trials per condition, as in the logs: task1 (Placing), task2 (Avoiding) and task3 run
#   three times, once per scripted prior (A: confusion about the shelf = Sorting; B: like A but
#   the belief is set to certainty after 1.5 s of effort = sorting_certain; C: like A but the
#   depth is then confused = Forgetting). The authors' own analysis treats them as tasks 3-5.
# - Condition order is the authors' method letters A-D: gui, haptic, ar, ar_haptic.
# - Goals, priors and start poses are the values in the logs (identical for every participant,
#   except Avoiding's moving look-ahead points; its paths below are user1's method-A look-ahead
#   points, sub-sampled: an approximation, the real trajectories were not published).
# - Units are physical, like every labkit protocol's: poses in metres and roll/pitch/yaw
#   radians, speeds in m/s. The logged a_h is in the authors' joystick units (|a_h| <= about
#   1.1); the importer records it times the original code's action_scale, 0.05 m/s per unit
#   (labkit.record.importers.mullen2021.LOGGED_ACTION_UNIT_MPS). Their test for "the joystick
#   was used", |a_h| > 0.01, is input_deadband below (0.01 x 0.05 m/s).
# - The physics (the robot's speed law, full deflection, the tolerance, beta, the scripted
#   certainty) is measured from the logs: protocols/CALIBRATION.md, "The original protocol's
#   physics" (python -m labkit.design.calibrate_original). The original code varied alpha,
#   beta and the speeds by task (task 2: alpha 0.6, action_scale 0.04); one protocol holds one
#   value each, that of tasks 1 and 3 (three of the five trials) or a least-squares fit over the
#   tasks. None affect an import, which records the logged belief, assistance and criticality.
# - Facts the logs do not hold (joystick axes, feedback rates, distractor geometry, the order of
#   conditions per participant, the questionnaire items) are given the schema's required values
#   and marked "not recorded".
id: mullen2021-original
name: Mullen et al. 2021 user study as run (imported raw logs)
version: 1
description: >-
  The original study's design as recorded in the authors' logs: ten participants, four feedback
  conditions (method letters A-D), five trials per condition at 10 Hz. Used only to import and
  re-analyse those logs.
control_rate_hz: 10

conditions:
  - id: gui
    name: GUI
    description: "method A: monitor feedback (belief bars and a text alert)"
    channels: [gui]
  - id: haptic
    name: Haptic
    description: "method B: haptic wristband prompts only"
    channels: [haptic]
  - id: ar
    name: AR
    description: "method C: HoloLens feedback only"
    channels: [ar]
  - id: ar_haptic
    name: AR+Haptic
    description: "method D: HoloLens and haptic wristband"
    channels: [ar, haptic]

prompts:
  up_down:
    pattern: alternate_top_bottom
    description: the logs' z_triggered flag
  left_right:
    pattern: alternate_left_right
    description: the logs' y_triggered flag (task 1's x_triggered, see placing)
  circular:
    pattern: sweep_all
    description: the logs' rot_triggered flag (task 1)

autonomy:
  alpha: 0.4                 # the paper's and the code's (tasks 1 and 3; the logs: 0.401)
  beta: 4.2                  # per row, least squares on the logged belief changes (4.19);
                             # every task but sorting_certain states its own below
  evidence_rate_per_s: 42.0  # beta x 10 Hz
  # The original code measured the input against standing still, exp(-BETA cost(s, a_h)) /
  # exp(-BETA cost(s, 0)), not against the optimal action as eqs. 3-4 do: the logged belief
  # changes correlate 0.88 with that evidence (Avoiding, Sorting, Forgetting; 0.63 with eqs.
  # 3-4's, whose regret term pulls the belief toward nearer goals; protocols/CALIBRATION.md).
  belief_normaliser: no_action
  horizon_s: 1.0             # the code's a* = clip(g - s, cap) is eq. 2's with horizon 1 s
  max_speed: 0.05            # m/s: the robot's per-goal cap (max |a*| logged: 0.0500) and
                             # full joystick deflection (action_scale), before the blend
  input_deadband: 0.0005     # m/s: the authors' interaction threshold, |a_h| > 0.01 units
  # When to prompt: the original code's own trigger (teleop_task1-3.py; the logged cost is
  # its C on every row): C = sum_g b(g) (|g - s - a_r| - |g - s - a*_g|), metres of distance
  # to go lost by following the assistance for one step, over a threshold per task (task 3's
  # 0.011 here, tasks 1 and 2 below); the prompt is the most informative with the same
  # distance-to-go response model; each prompt at most once a trial (its trigger flag).
  # Replayed through labkit (protocols/CALIBRATION.md, "When the robot prompts"): task 3's
  # 60 first prompts and 20 second prompts at the logged row, Avoiding's 0.5-0.6 s early,
  # Placing's 56 of 57 within 0.1 s (with the split clip below).
  criticality: distance
  sigma: 0.011               # m, teleop_task3.py (Sorting, sorting_certain, Forgetting)
  prompt_once: true
  refractory_s: 0.0          # none in the code (teleop_task1-3.py): each prompt once (above);
                             # logged onsets 1.3 s apart, no gap in the rows after a prompt
  # The original code's assistance: each goal's own action clip(g - s, 0.05 m/s) averaged by
  # the belief, sum_g b(g) a*_g (the logged a_r is exactly that on every row of 200 trials),
  # not eq. 2's clip of the mean offset, which comes to rest at the belief's mean goal, 4-15 cm
  # short of the true goal at the beliefs the trials reach (protocols/CALIBRATION.md).
  assistance: per_goal
  # Placing's action clipped its translation and its rotation apart (teleop_task1.py:
  # 0.05 m/s and, in roll/pitch/yaw, 0.25 rad/s), not the 6-D action as one vector; labkit's
  # state holds the rotation vector, where the logged cost is met to a median 1.5e-8 m
  # (protocols/CALIBRATION.md, "Placing's split clip"). Tasks without rotation: no effect.
  # (The belief's model of the human keeps the one clip: this is the robot's law.)
  rotation_max_speed: 0.25   # rad/s

tasks:
  - id: placing
    name: Placing (task 1)
    description: >-
      place a cup on the shelf: front or back, top or bottom, two orientations. Which logged
      orientation is "upright" is not stated in the data; the names follow
      protocols/mullen2021.yaml. Prompt flags z_triggered, rot_triggered, x_triggered are
      recorded as up_down, circular, left_right (the goals differ in y, z and orientation; the
      flag the authors called x is taken as the depth prompt).
    state: [x, y, z, rx, ry, rz]
    orientation_weight: 1.0
    start: {position: [0.307, 0.001, 0.478], rpy: [1.588, 0.775, 0.034]}
    goals:
      - {id: front_top_upright, name: Front top (upright), position: [0.45, -0.485, 0.65], rpy: [1.59, 0.766, 0.058]}
      - {id: front_bottom_upright, name: Front bottom (upright), position: [0.45, -0.485, 0.222], rpy: [1.59, 0.766, 0.058]}
      - {id: front_top_side, name: Front top (side), position: [0.45, -0.485, 0.65], rpy: [1.59, -0.795, 0.027]}
      - {id: front_bottom_side, name: Front bottom (side), position: [0.45, -0.485, 0.222], rpy: [1.59, -0.795, 0.027]}
      - {id: back_top_upright, name: Back top (upright), position: [0.45, -0.65, 0.62], rpy: [1.59, 0.766, 0.058]}
      - {id: back_bottom_upright, name: Back bottom (upright), position: [0.45, -0.65, 0.19], rpy: [1.59, 0.766, 0.058]}
      - {id: back_top_side, name: Back top (side), position: [0.45, -0.65, 0.62], rpy: [1.59, -0.795, 0.027]}
      - {id: back_bottom_side, name: Back bottom (side), position: [0.45, -0.65, 0.19], rpy: [1.59, -0.795, 0.027]}
    true_goal: back_bottom_upright   # index 5 (the authors' analysis script)
    prior: uniform
    end: {tolerance: 0.03, time_limit_s: 120}
    # The scripts slept a random 1-5 s before the robot moved (teleop_task1-3.py); the logs:
    # the robot first moved 1.4-5.4 s after the first row (median 3.4 s) in every task
    # (python -m labkit.design.calibrate_original, start delay).
    start_delay_s: &start_delay {min: 1.0, max: 5.0}
    sigma: 0.04   # m, teleop_task1.py
    # beta per row: where labkit's update of the logged input gains the logged belief in the
    # true goal (python -m labkit.design.calibrate_original; CALIBRATION.md, "Teaching's
    # belief gain"); the code learned at another rate in each task.
    beta: 2.38    # teleop_task1.py: BETA 0.7 on 0.01 a_h, plus a rotation term
    prompts:
      up_down:
        responses: [[0, 0, 0.05, 0, 0, 0], [0, 0, -0.05, 0, 0, 0]]
      left_right:
        responses: [[0, 0.05, 0, 0, 0, 0], [0, -0.05, 0, 0, 0, 0]]
      circular:
        responses: [[0, 0, 0, 0, 0, 0.05], [0, 0, 0, 0, 0, -0.05]]
        # The code's rotation prompt needed C > 0.15 (teleop_task1.py), on the split clip
        # (autonomy.rotation_max_speed above).
        sigma: 0.1588

  - id: avoiding
    name: Avoiding (task 2)
    description: >-
      adjust the robot's motion around an obstacle; four moving goals (through, left, right,
      above), each the look-ahead point of a trajectory, logged every row. Paths: user1's
      method-A look-ahead points (an approximation). Prompt flag y_triggered = left_right.
    state: [x, y, z]
    start: {position: [0.307, 0.0, 0.486]}
    # The original's look-ahead is 150 samples (1.5 s of its 20 s playback) past the path's
    # nearest point (teleop_task2.py next_loc). 0.08 m makes the four goals' directions from the
    # robot as aligned as the logged ones (|mean of their unit vectors|, median 0.93 in the logs
    # and here); at 0.05 m (0.865) the robot, its belief split, settled where their pulls
    # cancelled and crept at 1-5 mm/s for half a minute, which no logged trial did
    # (hands-off speed, 10th percentile: 10.7-20.3 mm/s; protocols/CALIBRATION.md).
    lookahead_m: 0.08
    goals:
      - id: through
        name: Through
        path: [[0.364, 0.039, 0.422], [0.404, 0.065, 0.377], [0.504, 0.123, 0.284], [0.529, 0.134, 0.264], [0.618, 0.172, 0.162], [0.771, 0.224, 0.061], [0.774, 0.223, 0.058]]
      - id: left
        name: Left
        path: [[0.373, 0.033, 0.404], [0.403, 0.054, 0.364], [0.503, 0.129, 0.31], [0.714, 0.214, 0.193], [0.771, 0.223, 0.069], [0.774, 0.223, 0.058]]
      - id: right
        name: Right
        path: [[0.39, 0.082, 0.429], [0.416, 0.109, 0.396], [0.487, 0.048, 0.291], [0.592, -0.054, 0.257], [0.748, 0.079, 0.149], [0.772, 0.206, 0.065], [0.772, 0.223, 0.056]]
      - id: above
        name: Above
        path: [[0.387, 0.004, 0.418], [0.423, 0.021, 0.377], [0.474, 0.162, 0.302], [0.468, 0.118, 0.313], [0.774, 0.223, 0.058]]
    true_goal: right   # index 2 (the authors' analysis script)
    prior: [0.4, 0.2, 0.2, 0.2]   # as logged: the robot starts biased toward moving through
    sigma: 0.0161   # m, teleop_task2.py
    # beta per row: where labkit's update of the logged input gains the logged belief in the
    # true goal (python -m labkit.design.calibrate_original; CALIBRATION.md, "Teaching's
    # belief gain"); the code learned at another rate in each task.
    beta: 10.4      # teleop_task2.py: BETA 0.1 on the raw a_h (about 1 m a row)
    end: {tolerance: 0.03, time_limit_s: 120}
    start_delay_s: *start_delay
    prompts:
      left_right:
        responses: [[0, 0.05, 0], [0, -0.05, 0]]

  - id: sorting
    name: Sorting (task 3, prior A)
    description: "put a glue bottle on one of four shelf places; scripted prior A: confusion about the shelf"
    # beta per row: where labkit's update of the logged input gains the logged belief in the
    # true goal (python -m labkit.design.calibrate_original; CALIBRATION.md, "Teaching's
    # belief gain"); the code learned at another rate in each task.
    beta: 3.65      # teleop_task3.py: BETA 0.05 on 0.4 a_h, several loop iterations a row
    state: [x, y, z]
    start: {position: [0.307, 0.001, 0.478]}
    goals: &shelf
      - {id: front_top, name: Front top, position: [0.45, -0.485, 0.65]}
      - {id: front_bottom, name: Front bottom, position: [0.45, -0.485, 0.222]}
      - {id: back_top, name: Back top, position: [0.45, -0.65, 0.65]}
      - {id: back_bottom, name: Back bottom, position: [0.45, -0.65, 0.222]}
    true_goal: back_bottom   # index 3 (the authors' analysis script)
    prior: uniform
    # The script set the belief to the two back places without input, once, partway
    # (teleop_task3.py: 4-8 s after the robot's random 1-5 s start delay). The logs: in all 113
    # of the 120 task 3 trials taught after it, to [0, 0, 0.5, 0.5], at a median 7.4 s from the
    # first row (4.1-12.8 s; python -m labkit.design.calibrate_original).
    scripted_belief: {at_s: 7.4, belief: [0, 0, 0.5, 0.5]}
    end: {tolerance: 0.03, time_limit_s: 120}
    start_delay_s: *start_delay
    prompts: &shelf_prompts
      up_down:
        responses: [[0, 0, 0.05], [0, 0, -0.05]]
      left_right:
        responses: [[0, 0.05, 0], [0, -0.05, 0]]

  - id: sorting_certain
    name: Sorting, certain after effort (task 3, prior B)
    description: >-
      as Sorting, but the script set the belief to certainty after 3 s (the first ten trials:
      1.5 s) of the participant's effort, and its belief did not learn from input (beta 0 in
      teleop_task3.py); not one of the paper's four named tasks (the authors' task 4)
    state: [x, y, z]
    start: {position: [0.307, 0.001, 0.478]}
    goals: *shelf
    true_goal: back_bottom
    prior: uniform
    # The script set the belief to the two back places without input, once, partway
    # (teleop_task3.py: 4-8 s after the robot's random 1-5 s start delay). The logs: in all 113
    # of the 120 task 3 trials taught after it, to [0, 0, 0.5, 0.5], at a median 7.4 s from the
    # first row (4.1-12.8 s; python -m labkit.design.calibrate_original).
    scripted_belief: {at_s: 7.4, belief: [0, 0, 0.5, 0.5]}
    # After 3 s of input (30 of the 40 logged trials: 3.03-3.27 s of rows with input before
    # b = 1; teleop_task3.py: time_controlled > 3). The first ten (user1, user2, user3's GUI and
    # Haptic) were run with 1.5 s (0.44-1.62 s logged), the value users/README.md states.
    scripted_certainty: {after_effort_s: 3.0}
    # The script's belief learned nothing from input (teleop_task3.py prior B: BETA 0 in its
    # update), so only the 3 s of effort make it certain; its prompts' information gain used
    # Sorting's BETA 0.05, which is Sorting's beta here.
    beta: 0
    prompt_beta: 3.65
    end: {tolerance: 0.03, time_limit_s: 120}
    start_delay_s: *start_delay
    prompts: *shelf_prompts

  - id: forgetting
    name: Forgetting (task 3, prior C)
    description: >-
      as Sorting, but the script then confused the depth (front/back), so the robot needed
      teaching again
    beta: 3.83      # as Sorting's script; measured on Forgetting's rows (see Sorting)
    state: [x, y, z]
    start: {position: [0.307, 0.001, 0.478]}
    goals: *shelf
    true_goal: back_bottom
    prior: uniform
    # The script set the belief to the two back places without input, once, partway
    # (teleop_task3.py: 4-8 s after the robot's random 1-5 s start delay). The logs: in all 113
    # of the 120 task 3 trials taught after it, to [0, 0, 0.5, 0.5], at a median 7.4 s from the
    # first row (4.1-12.8 s; python -m labkit.design.calibrate_original).
    scripted_belief: {at_s: 7.4, belief: [0, 0, 0.5, 0.5]}
    # The script confused the depth at a fixed time, not back to the prior: it moved 3/7 of
    # the belief onto the front-bottom place, b' = (1 - w) b + w e_front_bottom (w 0.425-0.434
    # in 39 of the 40 logged trials, median 0.429), at 24.00-24.11 s from the first row in 30
    # of them (the other ten, users 1-3's first sessions, at 25.3-29.0 s); by then the robot
    # had covered 0.47-0.66 of the way (python -m labkit.design.calibrate_original,
    # forgetting). The people's belief in the true goal fell to about 0.55, where a reset to
    # the uniform prior gives 0.25.
    forgetting: {at_s: 24.0, toward: front_bottom, weight: 0.429}
    end: {tolerance: 0.03, time_limit_s: 120}
    start_delay_s: *start_delay
    prompts: *shelf_prompts

joystick:                    # not recorded beyond the deadband (the original's gamepad: 0.1)
  axis_deadband: 0.1
  translation:
    - {axis: 1, component: x, sign: -1}
    - {axis: 0, component: y, sign: -1}
    - {axis: 3, component: z, sign: -1}
  rotation:
    - {axis: 1, component: rx, sign: -1}
    - {axis: 0, component: ry, sign: -1}
    - {axis: 3, component: rz, sign: -1}
  mode_button: 0
  stop_button: 1

feedback:                    # the HoloLens polled files every frame
  ar_frame_rate_hz: 60
  gui_update_hz: 10
  # The GUI's alert (teleop_task1-3.py): a Tk label set to "Critical State Z!" (the most
  # informative axis) on every loop whose cost was over the task's threshold, cleared below
  # it, with no trigger flag: up for as long as the state stayed critical, given before or not.
  gui_alert: prompt
  haptic: {squeeze_s: 1.0, pattern_s: 3.5, power: 5}

distractor:
  # The original pygame game counted events while the cursor was on the target; its logged
  # score is that count per second of play, not a fraction of time. Geometry not recorded.
  frame_rate_hz: 60
  target_radius: 0.05
  target_speed: 0.15
  points_per_s: 60

familiarisation: {max_s_per_condition: 300}

robot:
  # The logged Avoiding paths end at x = 0.774 m, past the backends' default box (x <= 0.75):
  # the original robot reached there, so this protocol's workspace is widened to x <= 0.80 m
  # (the robot's safety stage then uses this box).
  workspace: {min: [0.20, -0.80, 0.05], max: [0.80, 0.30, 0.85]}

counterbalancing:            # counterbalanced (paper); the orders are not in the logs
  scheme: williams
  conditions: [gui, haptic, ar, ar_haptic]

questionnaire:
  # The five scales of the paper; the items were not published, so each scale has one
  # placeholder item carrying the paper's description. No answers are imported.
  points: 7
  anchors: [Strongly disagree, Strongly agree]
  after: each_condition
  scales:
    - id: intent
      name: Intent
      items: [{id: intent_1, text: "Did I understand the robot's intent? (item text not published)"}]
    - id: prompt
      name: Prompt
      items: [{id: prompt_1, text: "Did I know when the robot needed more teaching? (item text not published)"}]
    - id: teaching
      name: Teaching
      items: [{id: teaching_1, text: "Did the robot make clear what type of teaching to provide? (item text not published)"}]
    - id: reveal
      name: Reveal
      items: [{id: reveal_1, text: "Did the robot reveal what it knew and did not know? (item text not published)"}]
    - id: prefer
      name: Prefer
      items: [{id: prefer_1, text: "Did I prefer this feedback method to the alternatives? (item text not published)"}]

analysis:
  # Fig. 4 of the paper: the three objective measures, each participant's mean over the five
  # trials of a condition, then a one-way repeated-measures ANOVA over the four conditions.
  # The paper does not say which post-hoc test or correction it used; Holm is labkit's default
  # (the reproduction report also shows uncorrected and Bonferroni p-values).
  measures: [interaction_time_s, teaching_efficiency, distractor_points_per_s]
  aggregation: {over: tasks, statistic: mean}
  test: rm_anova
  posthoc: {test: paired_t, correction: holm}
  reliability: {statistic: cronbach_alpha, min: 0.7}
  significance: 0.05
  # The paper's directions (Mullen et al. 2021, Sec. V): what a power analysis of this design
  # counts, in the stated direction only, corrected as one family (labkit simulate).
  hypotheses:
    - {measure: interaction_time_s, expect: ar_haptic < gui}
    - {measure: interaction_time_s, expect: ar_haptic < haptic}
    - {measure: interaction_time_s, expect: ar_haptic < ar}
    - {measure: teaching_efficiency, expect: ar_haptic > gui}
    - {measure: teaching_efficiency, expect: ar_haptic > haptic}
    - {measure: teaching_efficiency, expect: ar_haptic > ar}
    - {measure: distractor_points_per_s, expect: haptic > gui}
    - {measure: distractor_points_per_s, expect: haptic > ar}
    - {measure: distractor_points_per_s, expect: ar_haptic > gui}
    - {measure: distractor_points_per_s, expect: ar_haptic > ar}
  family_correction: holm
  # What the source publication reports, shown beside labkit's figures as published values and
  # never analysed as if recomputed. The questionnaire summary the authors typed into their
  # plotting script (mean, SD of the 7-point answers of the 10 participants, per scale and
  # condition): the item-level answers were not published.
  published:
    likert:
      intent: {gui: [5.95, 0.985], haptic: [4.20, 2.111], ar: [6.40, 0.699], ar_haptic: [6.70, 0.422]}
      prompt: {gui: [4.25, 1.830], haptic: [6.55, 0.599], ar: [2.35, 1.180], ar_haptic: [6.90, 0.211]}
      teaching: {gui: [5.45, 1.480], haptic: [5.35, 1.001], ar: [5.70, 0.823], ar_haptic: [6.55, 0.550]}
      reveal: {gui: [5.65, 1.355], haptic: [5.30, 0.888], ar: [5.50, 1.312], ar_haptic: [6.20, 1.206]}
      prefer: {gui: [4.90, 1.595], haptic: [5.60, 1.350], ar: [4.70, 1.494], ar_haptic: [6.70, 0.483]}
  # The imported distractor score keeps the original game's unit (points per second), a
  # measure of its own (labkit's game scores a fraction of play time,
  # distractor_play_fraction).

simulated_participant:       # unused by an import; the start of `labkit fit-model`
  # The need-driven participant (labkit.sim.need_driven; it uses decision_interval_s,
  # gui_reading_delay_s, distractor_skill, the answers' and the need-driven entries at the end,
  # written by `python -m labkit.design.calibrate_participant USERS --write-protocol THIS_FILE`;
  # protocols/CALIBRATION.md, "How the original participants taught").
  decision_interval_s: {mean: 0.1, sd: 0.02, min: 0.05, max: 0.15}
  reaction_time_s: {mean: 0.45, sd: 0.1, min: 0.2, max: 0.9}
  rationality: {mean: 12.0, sd: 3.0, min: 4.0, max: 25.0}
  # The need-driven participant glances at the robot from the game at glance_rate_hz without
  # the wristband (times 1 - wristband_reliance with it). Not in the logs directly: the people
  # scored 0.116 of their mean higher with the wristband at a fixed input share. Simulated at
  # the committed fit, 0.25/s (30 % of the game at 1.2 s a glance) gives that; 0.11/s gives
  # half of it. The range, 0-0.5/s (up to 60 % of the game), is fitted (labkit.design.fit).
  glance_rate_hz: {mean: 0.2, sd: 0.05, min: 0.0, max: 0.5}
  glance_rate_with_alerts_hz: {mean: 0.04, sd: 0.02, min: 0.0, max: 0.15}
  glance_duration_s: {mean: 1.2, sd: 0.3, min: 0.5, max: 2.5}
  gui_reading_delay_s: {mean: 0.6, sd: 0.15, min: 0.3, max: 1.2}
  confidence_threshold: {mean: 0.8, sd: 0.07, min: 0.6, max: 0.95}
  teach_guess_s: {mean: 4.0, sd: 1.5, min: 1.5, max: 10.0}
  prompt_answer_s: {mean: 1.5, sd: 0.4, min: 0.5, max: 3.0}
  distractor_skill: {mean: 0.8, sd: 0.1, min: 0.4, max: 1.0}
  answer_noise_sd: {mean: 0.6, sd: 0.15, min: 0.2, max: 1.2}
  answer_bias: {mean: 0.0, sd: 0.5, min: -1.5, max: 1.5}
  # Bounded teaching effort (optional; labkit.sim): the logs show 2.6-8.9 s of input per trial.
  teach_effort_s: {mean: 6.0, sd: 2.0, min: 1.0, max: 30.0}
  # from the logs: gui_alert_latency_s (s), GUI trials: the first row with input at or after the
  # trial's first row where the original GUI's alert was up (its text set: C over the task's
  # threshold, the most informative axis a prompt's; teleop_task1-3.py recomputed on the logged
  # rows); participant median (protocols/CALIBRATION.md, "The GUI's alert")
  gui_alert_latency_s: {mean: 2.275, sd: 0.976, min: 1.21, max: 4.791}
  # from the logs: first_input_s (s), start of a trial's first bout, when on its own initiative; participant median
  first_input_s: {mean: 16.92, sd: 3.21, min: 11.43, max: 20.12}
  # from the logs: bout_s (s), length of a bout that does not open a prompt's answer (its own, a follow-up); participant median
  bout_s: {mean: 0.966, sd: 0.571, min: 0.51, max: 1.948}
  # from the logs: bout_log_sd (log s), SD of log bout length about each participant's mean (within-participant)
  bout_log_sd: {mean: 0.8578, sd: 0, min: 0, max: 2}
  # from the logs: gap_s (s), end of a bout to the next; participant median
  gap_s: {mean: 2.338, sd: 2.55, min: 0.6875, max: 8.931}
  # from the logs: wrong_way_deg (deg), 90th percentile of the robot's heading error (velocity over 0.5 s against the way to the true goal) on rows left alone, the error people let pass 90 % of the time; per participant
  wrong_way_deg: {mean: 33.01, sd: 1.86, min: 29.89, max: 35.07}
  # from the literature: wrong_way_reaction_s (s), the latency of acting on a low belief on the AR overlay (a wrong heading has its hazard); not in the logs; visual choice reaction to an unexpected change, 0.4-1.0 s (Green 2000, 'How long does it take to stop?', Transp. Hum. Factors 2(3))
  wrong_way_reaction_s: {mean: 0.7, sd: 0.15, min: 0.3, max: 1.5}
  # from the logs: low_belief_threshold (belief), logged belief in the true goal at the start of a bout on its own initiative, GUI/AR; participant median
  low_belief_threshold: {mean: 0.4388, sd: 0.06, min: 0.3522, max: 0.5035}
  # from the logs: prompt_latency_s (s), prompt's row to the next row with input; participant median
  prompt_latency_s: {mean: 3.442, sd: 0.694, min: 2.609, max: 4.625}
  # from the logs: direction_noise_rad (rad), sigma of |N(0, sigma)| below 90 deg with the RMS of the logged angles of the input to the way to the true goal below 90 deg, rows moving more than one axis (3-D tasks, > 5 cm); per participant
  direction_noise_rad: {mean: 1.053, sd: 0.758, min: 0.2563, max: 3}
  # from the logs: single_axis_fraction (of bouts), share of the rows with input moving one stick axis only (3-D tasks, > 5 cm); per participant
  single_axis_fraction: {mean: 0.857, sd: 0.0947, min: 0.7246, max: 0.9783}
  # from the logs: wristband_reliance (probability), 1 - (bouts on its own initiative a trial with the wristband, Haptic and AR+Haptic) / (without it, GUI and AR), clipped to [0, 1]; per participant
  wristband_reliance: {mean: 0.7982, sd: 0.111, min: 0.5745, max: 0.931}
  # from the logs: stall_hazard_hz (1/s), hazard of acting on one's own on a stop (robot under 2.5 mm/s over 0.5 s short of the goal, hands off, after the trial's first input; labkit.sim.stops): stops acted on / time at risk, GUI and AR; per participant
  stall_hazard_hz: {mean: 0.08105, sd: 0.0499, min: 0.03535, max: 0.2023}
  # from the logs: stall_hazard_wristband_hz (1/s), the same with the wristband (Haptic and AR+Haptic; a prompt ends a stop, censored); per participant
  stall_hazard_wristband_hz: {mean: 0.05453, sd: 0.0621, min: 0, max: 0.2221}
  # from the logs: wrong_way_hazard_hz (1/s), hazard of acting on one's own on a wrong-way episode (hands off, the robot > 5 cm from the goal and moving, heading more than the participant's wrong_way_deg off the way over 0.5 s, after the trial's first input; labkit.sim.stops): episodes acted on / time at risk, GUI and AR; per participant
  wrong_way_hazard_hz: {mean: 0.2464, sd: 0.0776, min: 0.1173, max: 0.3764}
  # from the logs: low_bar_hazard_hz (1/s), hazard of starting a bout on one's own on a low bar (GUI trials, hands off, the GUI showing the true goal's belief below the participant's low_belief_threshold and no alert, after the trial's first input; labkit.sim.stops): episodes acted on / time at risk; per participant
  low_bar_hazard_hz: {mean: 0.1318, sd: 0.129, min: 0, max: 0.3808}
  # from the logs: stall_patience_s (s), the participant's longest stop after the first input (acted on or not): the model acts on a stop by then at the latest; per participant
  stall_patience_s: {mean: 19.15, sd: 7.95, min: 11.73, max: 33.19}
  # from the logs: answer_bout_s (s), median of the lognormal (log SD bout_log_sd) whose mean is the participant's mean length of a prompt's first answer (the first bout within 8 s after it, before the next prompt); per participant
  answer_bout_s: {mean: 1.19, sd: 0.239, min: 0.889, max: 1.592}
  # from the logs: answer_repeat (probability), 1 - (prompts answered) / (bouts in their answer windows): the probability that an answer is followed by another; per participant
  answer_repeat: {mean: 0.3168, sd: 0.122, min: 0.1176, max: 0.5}
  # from the logs: answer_gap_s (s), from the end of a bout to the next one's start within the same prompt's answer window (an answer's follow-ups); participant median
  answer_gap_s: {mean: 0.7613, sd: 0.316, min: 0.3, max: 1.26}
  # from the logs: ar_belief_threshold (belief), the shown belief in the true goal below which bouts start on the AR overlay: the change point of the bout-start rate (two-rate Poisson likelihood) over the AR rows left alone from the participant's first_input_s on; per participant
  ar_belief_threshold: {mean: 0.5075, sd: 0.154, min: 0.25, max: 0.8}
  # from the logs: deflection (of full deflection), min(|a_h|, 1) of rows with input; participant median
  deflection: {mean: 1, sd: 0, min: 1, max: 1}
