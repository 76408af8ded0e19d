# The template plugin's demo: labkit's demo-quick protocol (two short tasks, the robot close to
# the shelves) with two conditions that prompt the participant, one on the haptic wristband and
# one with the plugin's audio channel. Needs `pip install -e examples/labkit-plugin-audio`.
# A simulated study of it: see the README of examples/labkit-plugin-audio.
id: audio-demo
name: Audio prompts against haptic prompts (the template plugin's demo)
version: 1
control_rate_hz: 1000

conditions:
  - {id: haptic, name: Haptic, channels: [haptic]}
  # The plugin's channel: entry point labkit.channels:audio of labkit-plugin-audio.
  - {id: audio, name: Audio, channels: [audio]}

prompts:
  up_down: {pattern: alternate_top_bottom}
  left_right: {pattern: alternate_left_right}
  circular: {pattern: sweep_all}

autonomy:
  alpha: 0.4
  beta: 0.1
  evidence_rate_per_s: 100
  horizon_s: 1.0
  max_speed: 0.1
  input_deadband: 0.01
  sigma: 0.002
  refractory_s: 3.0

tasks:
  - id: sorting
    name: Sorting (short)
    state: [x, y, z]
    start: {position: [0.45, -0.5, 0.436]}
    goals:
      - {id: front_top, name: Front top, position: [0.45, -0.485, 0.65]}
      - {id: front_bottom, name: Front bottom, position: [0.45, -0.485, 0.222]}
      - {id: back_top, name: Back top, position: [0.45, -0.65, 0.65]}
      - {id: back_bottom, name: Back bottom, position: [0.45, -0.65, 0.222]}
    true_goal: back_bottom
    prior: uniform
    end: {tolerance: 0.02, time_limit_s: 9.5}
    prompts:
      up_down:
        responses: [[0, 0, 0.1], [0, 0, -0.1]]
      left_right:
        responses: [[0, 0.1, 0], [0, -0.1, 0]]

  - id: placing
    name: Placing (short)
    state: [x, y, z, rx, ry, rz]
    orientation_weight: 0.1
    start: {position: [0.45, -0.567, 0.45], rpy: [1.59, -0.015, 0.043]}
    goals:
      - {id: front_upright, name: Front (upright), position: [0.45, -0.485, 0.65], rpy: [1.59, 0.766, 0.058]}
      - {id: front_side, name: Front (side), position: [0.45, -0.485, 0.65], rpy: [1.59, -0.795, 0.027]}
      - {id: back_upright, name: Back (upright), position: [0.45, -0.65, 0.62], rpy: [1.59, 0.766, 0.058]}
      - {id: back_side, name: Back (side), position: [0.45, -0.65, 0.62], rpy: [1.59, -0.795, 0.027]}
    true_goal: back_upright
    prior: [0.25, 0.25, 0.25, 0.25]
    end: {tolerance: 0.02, time_limit_s: 9.5}
    prompts:
      left_right:
        responses: [[0, 0.1, 0, 0, 0, 0], [0, -0.1, 0, 0, 0, 0]]
      circular:
        responses: [[0, 0, 0, 0.0015, -0.0714, 0.07], [0, 0, 0, -0.0015, 0.0714, -0.07]]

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
  # Named by `labkit protocol validate` when the audio channel is not installed.
  plugin_packages: {audio: labkit-plugin-audio}

distractor:
  frame_rate_hz: 60
  target_radius: 0.05
  target_speed: 0.15
  points_per_s: 10

familiarisation: {max_s_per_condition: 10, task: sorting}

counterbalancing:
  scheme: williams
  conditions: [haptic, audio]

questionnaire:
  points: 7
  anchors: [Strongly disagree, Strongly agree]
  after: each_condition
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
  # cues_per_minute is this plugin's own measure (labkit.measures), analysed beside labkit's
  measures: [interaction_time_s, distractor_score, teaching_efficiency, final_belief_true_goal,
             cues_per_minute]
  plugin_packages: {cues_per_minute: labkit-plugin-audio}
  aggregation: {over: tasks, statistic: mean}   # one value per participant x condition
  test: rm_anova
  posthoc: {test: paired_t, correction: holm}
  reliability: {statistic: cronbach_alpha, min: 0.7}
  significance: 0.05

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
