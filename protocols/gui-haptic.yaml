# yaml-language-server: $schema=../data_schema/protocol.schema.json
# The paper's future work as a labkit study: "a GUI+Haptic system ... could potentially achieve
# similar performance as AR+Haptic" (Mullen et al. 2021, Sec. V, Limitations), crossed with the
# level of the robot's assistance.
# A 2x2 within-subjects design: feedback {GUI+Haptic, AR+Haptic} x assistance {low alpha,
# high alpha}; the four crossed conditions (gui_haptic-low, gui_haptic-high, ar_haptic-low,
# ar_haptic-high) are counterbalanced with a 4-row Williams square. Everything else is the
# mullen2021 protocol's (its geometry, calibration and simulated participant); see
# mullen2021.yaml for the comments on each section. Two of the paper's four tasks, Sorting
# (position only) and Placing (position and orientation), so that a dry run of a whole study is
# quick (Avoiding's moving goals took twice as long to simulate as any other task). Add Avoiding
# and Forgetting back from mullen2021.yaml for a study of all four. Dry-run it with
#   labkit demo --protocol protocols/gui-haptic.yaml --participants 8
id: gui-haptic
name: GUI+Haptic against AR+Haptic at two levels of assistance (2x2 within)
version: 1
description: >-
  Within-subjects 2x2 design: two feedback systems (GUI+Haptic, AR+Haptic) crossed with two
  levels of the robot's assistance (alpha 0.25 and 0.6), the four conditions in counterbalanced
  order, the mullen2021 Sorting and Placing tasks in each. The paper's Likert scales after
  each condition (NASA-TLX and SUS by name once labkit bundles them: see questionnaire).

control_rate_hz: 1000

design:
  within:
    - id: feedback
      name: Feedback
      levels:
        - id: gui_haptic
          name: GUI+Haptic
          description: belief bars and a text alert on the distractor's screen, with wristband prompts
          channels: [gui, haptic]
        - id: ar_haptic
          name: AR+Haptic
          description: the AR overlay of the inferred goals, with wristband prompts
          channels: [ar, haptic]
    - id: assistance
      name: Assistance
      levels:
        # alpha: the blending weight of the robot's assistance (eq. 1); the protocol's 0.4 lies
        # between the two.
        - {id: low, name: Low α, autonomy: {alpha: 0.25}}
        - {id: high, name: High α, autonomy: {alpha: 0.6}}

# Wristband patterns of the prompts; each task gives the two response actions.
prompts:
  up_down:
    pattern: alternate_top_bottom
    description: top and bottom vibrotactors alternate; answer by moving up or down
  left_right:
    pattern: alternate_left_right
    description: left and right vibrotactors alternate; answer by moving left or right
  circular:
    pattern: sweep_all
    description: a sweep of all six vibrotactors; answer by rotating about the tool axis

autonomy:
  alpha: 0.4                 # paper eq. (1)
  beta: 0.1                  # paper eq. (3), per belief update = per control tick
  evidence_rate_per_s: 100   # beta x control_rate_hz (0.1 x 1000 Hz)
  horizon_s: 1.0             # calibrated (CALIBRATION.md)
  max_speed: 0.1             # m/s; full joystick deflection
  input_deadband: 0.01       # m/s; as the original analysis' interaction-time threshold
  sigma: 0.002               # m^2; calibrated (CALIBRATION.md)
  refractory_s: 6.0          # s between prompts: a prompt plus the participant's answer

tasks:
  - id: sorting
    name: Sorting
    description: put a glue bottle on one of four shelf places
    state: [x, y, z]
    start: {position: [0.307, 0.0, 0.48]}
    goals:
      - {id: front_top, name: Front top, position: [0.45, -0.485, 0.65]}
      - {id: front_bottom, name: Front bottom, position: [0.45, -0.485, 0.222]}
      - {id: back_top, name: Back top, position: [0.45, -0.65, 0.65]}
      - {id: back_bottom, name: Back bottom, position: [0.45, -0.65, 0.222]}
    true_goal: back_bottom   # index 3, as in the original analysis
    prior: uniform
    end: {tolerance: 0.02, time_limit_s: 90}
    prompts:
      up_down:
        responses: [[0, 0, 0.1], [0, 0, -0.1]]
      left_right:
        responses: [[0, 0.1, 0], [0, -0.1, 0]]

  - id: placing
    name: Placing
    description: place a cup on one of two shelves, front or back, upright or on its side
    state: [x, y, z, rx, ry, rz]
    orientation_weight: 0.1
    start: {position: [0.307, 0.0, 0.48], rpy: [1.588, 0.775, 0.034]}
    goals:
      - {id: front_top_upright, name: Front top (upright), position: [0.45, -0.485, 0.65], rpy: [1.59, 0.766, 0.058]}
      - {id: front_bottom_upright, name: Front bottom (upright), position: [0.45, -0.485, 0.222], rpy: [1.59, 0.766, 0.058]}
      - {id: front_top_side, name: Front top (side), position: [0.45, -0.485, 0.65], rpy: [1.59, -0.795, 0.027]}
      - {id: front_bottom_side, name: Front bottom (side), position: [0.45, -0.485, 0.222], rpy: [1.59, -0.795, 0.027]}
      - {id: back_top_upright, name: Back top (upright), position: [0.45, -0.65, 0.62], rpy: [1.59, 0.766, 0.058]}
      - {id: back_bottom_upright, name: Back bottom (upright), position: [0.45, -0.65, 0.19], rpy: [1.59, 0.766, 0.058]}
      - {id: back_top_side, name: Back top (side), position: [0.45, -0.65, 0.62], rpy: [1.59, -0.795, 0.027]}
      - {id: back_bottom_side, name: Back bottom (side), position: [0.45, -0.65, 0.19], rpy: [1.59, -0.795, 0.027]}
    true_goal: back_bottom_upright   # index 5, as in the original analysis
    prior: uniform
    end: {tolerance: 0.02, time_limit_s: 120}
    prompts:
      up_down:
        responses: [[0, 0, 0.1, 0, 0, 0], [0, 0, -0.1, 0, 0, 0]]
      left_right:
        responses: [[0, 0.1, 0, 0, 0, 0], [0, -0.1, 0, 0, 0, 0]]
      circular:
        # +/- the unit direction from the upright to the side orientation in the weighted
        # rotation-vector space, at the prompt speed (calibration.py prints it).
        responses: [[0, 0, 0, 0.0015, -0.0714, 0.07], [0, 0, 0, -0.0015, 0.0714, -0.07]]

# A gamepad in SDL's standard gamepad axis order, which the keyboard fallback also produces
# (0: left stick x, 1: left stick y (down +), 2: right stick x, 3: right stick y (down +),
# 4/5: triggers, resting at -1 - never map a trigger to a motion axis). Full deflection =
# autonomy.max_speed.
joystick:
  axis_deadband: 0.1         # the original's gamepad deadband
  translation:
    - {axis: 1, component: x, sign: -1}   # left stick forward: away from the robot's base
    - {axis: 0, component: y, sign: -1}   # left stick right: toward -y
    - {axis: 3, component: z, sign: -1}   # right stick forward: up
  rotation:
    - {axis: 1, component: rx, sign: -1}
    - {axis: 0, component: ry, sign: -1}
    - {axis: 3, component: rz, sign: -1}
  mode_button: 0             # toggles translation / rotation
  stop_button: 1             # stops the robot and aborts the trial

feedback:
  ar_frame_rate_hz: 30
  gui_update_hz: 30
  haptic: {squeeze_s: 1.0, pattern_s: 2.0, power: 7}

distractor:
  frame_rate_hz: 60
  target_radius: 0.05
  target_speed: 0.15
  points_per_s: 10

familiarisation: {max_s_per_condition: 300, task: sorting}

robot:
  # Every start pose and goal must lie in this box (metres, the Panda's base frame): the robot
  # backends' default safety limits. Goals closer than min_goal_separation_m (state units) to
  # each other or to the start cannot be told apart by the inference.
  workspace: {min: [0.20, -0.80, 0.05], max: [0.75, 0.30, 0.85]}
  min_goal_separation_m: 0.05

enrolment:
  # Participant ids are pseudonymous codes (never names); they name files, so the pattern is
  # matched in full and ids are unique ignoring case.
  id_pattern: '^[A-Za-z][A-Za-z0-9_-]{0,15}$'
  # The next enrolment after a withdrawal or exclusion takes over that participant's order.
  replace_withdrawn: true
  demographics:
    age: {integer: {min: 18, max: 99}}
    gender: {text: true}
    handedness: {choices: [left, right, both]}
    robot_experience: {choices: [none, some, regular]}
    ar_experience: {choices: [none, some, regular]}

# The control loop's deadline rule (robot stopped, trial aborted as deadline_missed) and the
# timing check a wall-clock session runs on the PC before its first trial.
timing:
  deadline: {margin_ms: 2, max_late: 10, window_ms: 1000, hard_limit_ms: 50}
  check_s: 3

counterbalancing:
  scheme: williams

questionnaire:
  points: 7
  anchors: [Strongly disagree, Strongly agree]
  after: each_condition
  # The standard instruments by name (labkit.protocol.instruments), asked after the protocol's
  # own scales: raw NASA-TLX (workload, 0-100) and SUS (usability, 0-100).
  instruments: [nasa_tlx, sus]
  scales:
    - id: intent
      name: Intent
      description: the feedback showed what the robot intended
      items:
        - {id: intent_1, text: I could tell which goal the robot was heading for.}
        - {id: intent_2, text: The feedback showed me what the robot had inferred.}
        - {id: intent_3, text: I often had no idea where the robot was going., reverse: true}
        - {id: intent_4, text: I could see when the robot changed its mind.}
    - id: prompt
      name: Prompt
      description: the robot asked for help when it needed it
      items:
        - {id: prompt_1, text: The robot let me know when it needed my help.}
        - {id: prompt_2, text: I knew what kind of input the robot wanted from me.}
        - {id: prompt_3, text: I had to keep checking on the robot to know whether it needed me., reverse: true}
    - id: teaching
      name: Teaching
      description: teaching the robot was easy and effective
      items:
        - {id: teaching_1, text: It was easy to teach the robot my goal.}
        - {id: teaching_2, text: The robot learned my goal quickly.}
        - {id: teaching_3, text: I had to correct the robot more than I wanted to., reverse: true}
    - id: reveal
      name: Reveal
      description: the feedback revealed what the robot had learned
      items:
        - {id: reveal_1, text: I knew when the robot had learned enough to continue on its own.}
        - {id: reveal_2, text: The feedback helped me decide when to stop teaching.}
        - {id: reveal_3, text: I was unsure whether my teaching had any effect., reverse: true}
    - id: prefer
      name: Prefer
      description: overall preference for the condition
      items:
        - {id: prefer_1, text: I would like to work with the robot this way again.}
        - {id: prefer_2, text: This way of working let me focus on my own task.}
        - {id: prefer_3, text: I found this way of working frustrating., reverse: true}
  comment: {enabled: true, prompt: "Anything else you would like to tell us about this condition?"}

analysis:
  measures: [interaction_time_s, distractor_play_fraction, teaching_efficiency, final_belief_true_goal]
  aggregation: {over: tasks, statistic: mean}   # one value per participant x condition
  test: rm_anova
  posthoc: {test: paired_t, correction: holm}
  reliability: {statistic: cronbach_alpha, min: 0.7}
  significance: 0.05
  # The directions the paper's future work suggests: AR+Haptic no better than GUI+Haptic
  # being the open question, these are the assistance effects within each feedback system.
  hypotheses:
    - {measure: interaction_time_s, expect: gui_haptic-high < gui_haptic-low}
    - {measure: interaction_time_s, expect: ar_haptic-high < ar_haptic-low}
    - {measure: teaching_efficiency, expect: ar_haptic-low > gui_haptic-low}
  family_correction: holm

# The simulated participant (labkit.sim). Each value is drawn per participant from
# normal(mean, sd) clipped to [min, max]; see labkit/sim/participant.py for the mechanisms.
simulated_participant:
  decision_interval_s: {mean: 0.1, sd: 0.02, min: 0.05, max: 0.15}
  reaction_time_s: {mean: 0.45, sd: 0.1, min: 0.2, max: 0.9}
  rationality: {mean: 12.0, sd: 3.0, min: 4.0, max: 25.0}
  deflection: {mean: 0.97, sd: 0.03, min: 0.85, max: 1.0}
  glance_rate_hz: {mean: 0.2, sd: 0.05, min: 0.05, max: 0.5}
  glance_rate_with_alerts_hz: {mean: 0.04, sd: 0.02, min: 0.0, max: 0.15}
  glance_duration_s: {mean: 1.2, sd: 0.3, min: 0.5, max: 2.5}
  gui_reading_delay_s: {mean: 0.6, sd: 0.15, min: 0.3, max: 1.2}
  confidence_threshold: {mean: 0.9, sd: 0.04, min: 0.8, max: 0.98}
  teach_guess_s: {mean: 4.0, sd: 1.5, min: 1.5, max: 10.0}
  prompt_answer_s: {mean: 1.5, sd: 0.4, min: 0.5, max: 3.0}
  distractor_skill: {mean: 0.8, sd: 0.1, min: 0.4, max: 1.0}
  answer_noise_sd: {mean: 0.6, sd: 0.15, min: 0.2, max: 1.2}
  answer_bias: {mean: 0.0, sd: 0.5, min: -1.5, max: 1.5}
