format: labkit-sim-params/1
protocol: mullen2021-original
simulated_participant:
  decision_interval_s:
    mean: 0.1
    sd: 0.012710711555566405
    min: 0.05
    max: 0.15
  reaction_time_s:
    mean: 0.45
    sd: 0.06355355777783203
    min: 0.2
    max: 0.9
  rationality:
    mean: 12.0
    sd: 1.9066067333349608
    min: 4.0
    max: 25.0
  glance_rate_hz:
    mean: 0.13180427810204143
    sd: 0.031776778888916016
    min: 0.0
    max: 0.5
  glance_rate_with_alerts_hz:
    mean: 0.04
    sd: 0.012710711555566405
    min: 0.0
    max: 0.15
  glance_duration_s:
    mean: 1.2
    sd: 0.19066067333349607
    min: 0.5
    max: 2.5
  gui_reading_delay_s:
    mean: 0.6
    sd: 0.09533033666674803
    min: 0.3
    max: 1.2
  confidence_threshold:
    mean: 0.8
    sd: 0.04448749044448242
    min: 0.6
    max: 0.95
  teach_guess_s:
    mean: 4.0
    sd: 0.9533033666674804
    min: 1.5
    max: 10.0
  prompt_answer_s:
    mean: 1.5
    sd: 0.2542142311113281
    min: 0.5
    max: 3.0
  distractor_skill:
    mean: 0.8738472255335469
    sd: 0.06355355777783203
    min: 0.4
    max: 1.0
  answer_noise_sd:
    mean: 0.6
    sd: 0.09533033666674803
    min: 0.2
    max: 1.2
  answer_bias:
    mean: 0.0
    sd: 0.31776778888916013
    min: -1.5
    max: 1.5
  teach_effort_s:
    mean: 6.0
    sd: 1.2710711555566405
    min: 1.0
    max: 30.0
  gui_alert_latency_s:
    mean: 3.689748977547314
    sd: 0.6202827239116405
    min: 1.21
    max: 4.791
  first_input_s:
    mean: 16.205786400876196
    sd: 2.040069204668408
    min: 11.43
    max: 20.12
  bout_s:
    mean: 1.7544861945899728
    sd: 0.36289081491142083
    min: 0.51
    max: 1.948
  bout_log_sd:
    mean: 0.8578
    sd: 0.0
    min: 0.0
    max: 2.0
  gap_s:
    mean: 3.653051850617552
    sd: 1.6206157233347165
    min: 0.6875
    max: 8.931
  wrong_way_deg:
    mean: 33.01
    sd: 1.1820961746676757
    min: 29.89
    max: 35.07
  wrong_way_reaction_s:
    mean: 0.7
    sd: 0.09533033666674803
    min: 0.3
    max: 1.5
  low_belief_threshold:
    mean: 0.37490423764902936
    sd: 0.038132134666699215
    min: 0.3522
    max: 0.5035
  prompt_latency_s:
    mean: 4.217465779106703
    sd: 0.44106169097815423
    min: 2.609
    max: 4.625
  direction_noise_rad:
    mean: 1.053
    sd: 0.48173596795596674
    min: 0.2563
    max: 3.0
  single_axis_fraction:
    mean: 0.857
    sd: 0.06018521921560693
    min: 0.7246
    max: 0.9783
  wristband_reliance:
    mean: 0.6914934143992444
    sd: 0.07054444913339356
    min: 0.5745
    max: 0.931
  stall_hazard_hz:
    mean: 0.08105
    sd: 0.031713225331138184
    min: 0.03535
    max: 0.2023
  stall_hazard_wristband_hz:
    mean: 0.05453
    sd: 0.03946675938003369
    min: 0.0
    max: 0.2221
  wrong_way_hazard_hz:
    mean: 0.23443658875664464
    sd: 0.04931756083559766
    min: 0.1173
    max: 0.3764
  low_bar_hazard_hz:
    mean: 0.1318
    sd: 0.08198408953340332
    min: 0.0
    max: 0.3808
  stall_patience_s:
    mean: 19.15
    sd: 5.052507843337646
    min: 11.73
    max: 33.19
  answer_bout_s:
    mean: 1.415054494986376
    sd: 0.15189300308901854
    min: 0.889
    max: 1.592
  answer_repeat:
    mean: 0.14681420633344613
    sd: 0.07753534048895507
    min: 0.1176
    max: 0.5
  answer_gap_s:
    mean: 0.7613
    sd: 0.2008292425779492
    min: 0.3
    max: 1.26
  ar_belief_threshold:
    mean: 0.5075
    sd: 0.09787247897786132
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
  protocol_sha256: 691f0a848e8b64839fdd72128bd7803432a74f16a8dfe3c126f576a349474408
  protocol_path: protocols/mullen2021-original.yaml
  budget: 650
  seed: 0
  simulated_participants_per_study: 10
  objective: 49.97783740291651
  moments: 40
  floored_moments: 4
  evaluations: 668
  estimate:
    first_input_s: 16.205786400876196
    bout_s: 1.7544861945899728
    gap_s: 3.653051850617552
    prompt_latency_s: 4.217465779106703
    answer_bout_s: 1.415054494986376
    answer_repeat: 0.14681420633344613
    gui_alert_latency_s: 3.689748977547314
    wristband_reliance: 0.6914934143992444
    low_belief_threshold: 0.37490423764902936
    wrong_way_hazard_hz: 0.23443658875664464
    distractor_skill: 0.8738472255335469
    glance_rate_hz: 0.13180427810204143
    spread_factor: 0.6355355777783203
  stderr:
    first_input_s: 0.173564643134462
    bout_s: 0.060914407802402176
    gap_s: 0.0835244604558978
    prompt_latency_s: 0.05347199762522448
    answer_bout_s: 0.02023546017330319
    answer_repeat: .nan
    gui_alert_latency_s: 0.21858763796163058
    wristband_reliance: 0.00617223583973797
    low_belief_threshold: .nan
    wrong_way_hazard_hz: 0.006367742510842709
    distractor_skill: 0.024688474348895057
    glance_rate_hz: 0.003940679591579153
    spread_factor: 0.030826256698645214
  identification:
    first_input_s: 'identified: '
    bout_s: 'identified: '
    gap_s: 'identified: '
    prompt_latency_s: 'identified: '
    answer_bout_s: 'identified: '
    answer_repeat: 'not identified: no local slope: the Jacobian''s step moved the
      moments by 0 SE (scaled to its range), but its whole range, simulated at both
      ends, moves them by 7 SE: its effect comes in jumps'
    gui_alert_latency_s: 'identified: '
    wristband_reliance: 'identified: '
    low_belief_threshold: 'not identified: no local slope: the Jacobian''s step moved
      the moments by 0 SE (scaled to its range), but its whole range, simulated at
      both ends, moves them by 1.5 SE: its effect comes in jumps'
    wrong_way_hazard_hz: 'identified: '
    distractor_skill: 'identified: '
    glance_rate_hz: 'identified: '
    spread_factor: 'identified: '
  validation:
    moments: 40
    j: 49.97783740291651
    j_p: 0.9
    j_percentile: 10.256410256410255
    bootstrap: 39
    heldout_j: 132.92361292950213
    heldout_p: 0.275
    heldout_percentile: 74.35897435897436
    folds: 5
    directions:
    - text: ar_haptic < gui
      measure: interaction_time_s
      rate: 1.0
      observed: true
    - text: ar_haptic < haptic
      measure: interaction_time_s
      rate: 0.8974358974358975
      observed: true
    - text: ar_haptic < ar
      measure: interaction_time_s
      rate: 0.9487179487179487
      observed: true
    - text: ar_haptic > gui
      measure: teaching_efficiency
      rate: 1.0
      observed: true
    - text: ar_haptic > haptic
      measure: teaching_efficiency
      rate: 0.8974358974358975
      observed: true
    - text: ar_haptic > ar
      measure: teaching_efficiency
      rate: 0.8974358974358975
      observed: true
    - text: haptic > gui
      measure: distractor_points_per_s
      rate: 1.0
      observed: true
    - text: haptic > ar
      measure: distractor_points_per_s
      rate: 1.0
      observed: true
    - text: ar_haptic > gui
      measure: distractor_points_per_s
      rate: 1.0
      observed: true
    - text: ar_haptic > ar
      measure: distractor_points_per_s
      rate: 1.0
      observed: true
    passed: true
