format: labkit-sim-params/1
protocol: mullen2021-original
simulated_participant:
  decision_interval_s:
    mean: 0.1
    sd: 0.005260381136344528
    min: 0.05
    max: 0.15
  reaction_time_s:
    mean: 0.45
    sd: 0.026301905681722644
    min: 0.2
    max: 0.9
  rationality:
    mean: 12.0
    sd: 0.7890571704516793
    min: 4.0
    max: 25.0
  glance_rate_hz:
    mean: 0.2
    sd: 0.013150952840861322
    min: 0.05
    max: 0.5
  glance_rate_with_alerts_hz:
    mean: 0.04
    sd: 0.005260381136344528
    min: 0.0
    max: 0.15
  glance_duration_s:
    mean: 1.2
    sd: 0.07890571704516793
    min: 0.5
    max: 2.5
  gui_reading_delay_s:
    mean: 0.6
    sd: 0.03945285852258396
    min: 0.3
    max: 1.2
  confidence_threshold:
    mean: 0.8
    sd: 0.018411333977205853
    min: 0.6
    max: 0.95
  teach_guess_s:
    mean: 4.0
    sd: 0.39452858522583967
    min: 1.5
    max: 10.0
  prompt_answer_s:
    mean: 1.5
    sd: 0.10520762272689058
    min: 0.5
    max: 3.0
  distractor_skill:
    mean: 0.7032324091227404
    sd: 0.026301905681722644
    min: 0.4
    max: 1.0
  answer_noise_sd:
    mean: 0.6
    sd: 0.03945285852258396
    min: 0.2
    max: 1.2
  answer_bias:
    mean: 0.0
    sd: 0.1315095284086132
    min: -1.5
    max: 1.5
  teach_effort_s:
    mean: 6.0
    sd: 0.5260381136344529
    min: 1.0
    max: 30.0
  gui_alert_latency_s:
    mean: 4.239922012350245
    sd: 0.25670659945361296
    min: 1.21
    max: 4.791
  first_input_s:
    mean: 14.060095873374332
    sd: 0.8442911723832969
    min: 11.43
    max: 20.12
  bout_s:
    mean: 1.1981463394727356
    sd: 0.15018388144263628
    min: 0.51
    max: 1.948
  bout_log_sd:
    mean: 0.8578
    sd: 0.0
    min: 0.0
    max: 2.0
  gap_s:
    mean: 7.8904490188060015
    sd: 0.6706985948839274
    min: 0.6875
    max: 8.931
  wrong_way_deg:
    mean: 33.01
    sd: 0.48921544568004116
    min: 29.89
    max: 35.07
  wrong_way_reaction_s:
    mean: 0.7
    sd: 0.03945285852258396
    min: 0.3
    max: 1.5
  low_belief_threshold:
    mean: 0.4196460576148034
    sd: 0.015781143409033586
    min: 0.3522
    max: 0.5035
  prompt_latency_s:
    mean: 4.079052657345556
    sd: 0.18253522543115513
    min: 2.609
    max: 4.625
  direction_noise_rad:
    mean: 1.053
    sd: 0.19936844506745763
    min: 0.2563
    max: 3.0
  single_axis_fraction:
    mean: 0.857
    sd: 0.024907904680591345
    min: 0.7246
    max: 0.9783
  wristband_reliance:
    mean: 0.7851659013188069
    sd: 0.029195115306712132
    min: 0.5745
    max: 0.931
  stall_hazard_hz:
    mean: 0.08105
    sd: 0.013124650935179599
    min: 0.03535
    max: 0.2023
  stall_hazard_wristband_hz:
    mean: 0.05453
    sd: 0.01633348342834976
    min: 0.0
    max: 0.2221
  wrong_way_hazard_hz:
    mean: 0.21381053594162092
    sd: 0.02041027880901677
    min: 0.1173
    max: 0.3764
  low_bar_hazard_hz:
    mean: 0.1318
    sd: 0.03392945832942221
    min: 0.0
    max: 0.3808
  stall_patience_s:
    mean: 19.15
    sd: 2.09100150169695
    min: 11.73
    max: 33.19
  answer_bout_s:
    mean: 1.3036749741472464
    sd: 0.06286155457931711
    min: 0.889
    max: 1.592
  answer_repeat:
    mean: 0.4777547645872853
    sd: 0.03208832493170162
    min: 0.1176
    max: 0.5
  answer_gap_s:
    mean: 0.7613
    sd: 0.08311402195424356
    min: 0.3
    max: 1.26
  ar_belief_threshold:
    mean: 0.5075
    sd: 0.04050493474985287
    min: 0.25
    max: 0.8
  deflection:
    mean: 1.0
    sd: 0.0
    min: 1.0
    max: 1.0
fit:
  method: simulated method of moments (see labkit.design.fit)
  study: m21
  protocol_sha256: f9f1e395f00eceb5ba6bd53bfd4f33a75dd7862af860be6cfeb09244b29a5186
  protocol_path: protocols/mullen2021-original.yaml
  budget: 600
  seed: 0
  simulated_participants_per_study: 10
  objective: 51.87013105060541
  moments: 40
  floored_moments: 4
  evaluations: 613
  estimate:
    first_input_s: 14.060095873374332
    bout_s: 1.1981463394727356
    gap_s: 7.8904490188060015
    prompt_latency_s: 4.079052657345556
    answer_bout_s: 1.3036749741472464
    answer_repeat: 0.4777547645872853
    gui_alert_latency_s: 4.239922012350245
    wristband_reliance: 0.7851659013188069
    low_belief_threshold: 0.4196460576148034
    wrong_way_hazard_hz: 0.21381053594162092
    distractor_skill: 0.7032324091227404
    spread_factor: 0.2630190568172264
  stderr:
    first_input_s: 0.11608921812250353
    bout_s: 0.029114884524847853
    gap_s: 0.12275257530250461
    prompt_latency_s: 0.015050745488970034
    answer_bout_s: 0.01860383684890122
    answer_repeat: 0.05676778848508864
    gui_alert_latency_s: 0.07341803428331818
    wristband_reliance: .nan
    low_belief_threshold: .nan
    wrong_way_hazard_hz: 0.00812611049682716
    distractor_skill: 0.12370149825053152
    spread_factor: .nan
  identification:
    first_input_s: 'identified: '
    bout_s: 'identified: '
    gap_s: 'identified: '
    prompt_latency_s: 'identified: '
    answer_bout_s: 'identified: '
    answer_repeat: 'identified: '
    gui_alert_latency_s: 'identified: '
    wristband_reliance: 'not identified: moves no moment: its whole range moves the
      moments by 0 SE in all (< 0.1)'
    low_belief_threshold: 'not identified: moves no moment: its whole range moves
      the moments by 0 SE in all (< 0.1)'
    wrong_way_hazard_hz: 'identified: '
    distractor_skill: 'identified: '
    spread_factor: 'at bound: at its lower bound (spread_factor = 0.263, bound 0.25):
      the optimum may lie outside the range, so no normal SE'
  validation:
    moments: 40
    j: 51.87013105060541
    j_p: 0.65
    j_percentile: 35.8974358974359
    bootstrap: 39
    heldout_j: 140.2706786963627
    heldout_p: 0.225
    heldout_percentile: 79.48717948717949
    folds: 5
    directions:
    - text: ar_haptic < gui
      measure: interaction_time_s
      rate: 0.9230769230769231
      observed: true
    - text: ar_haptic < haptic
      measure: interaction_time_s
      rate: 0.9743589743589743
      observed: true
    - text: ar_haptic < ar
      measure: interaction_time_s
      rate: 0.20512820512820512
      observed: true
    - text: ar_haptic > gui
      measure: teaching_efficiency
      rate: 0.9487179487179487
      observed: true
    - text: ar_haptic > haptic
      measure: teaching_efficiency
      rate: 0.8461538461538461
      observed: true
    - text: ar_haptic > ar
      measure: teaching_efficiency
      rate: 0.2564102564102564
      observed: true
    - text: haptic > gui
      measure: distractor_points_per_s
      rate: 0.41025641025641024
      observed: true
    - text: haptic > ar
      measure: distractor_points_per_s
      rate: 0.0
      observed: true
    - text: ar_haptic > gui
      measure: distractor_points_per_s
      rate: 0.7948717948717948
      observed: true
    - text: ar_haptic > ar
      measure: distractor_points_per_s
      rate: 0.28205128205128205
      observed: true
    passed: false
