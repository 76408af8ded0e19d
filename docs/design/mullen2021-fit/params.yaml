format: labkit-sim-params/1
protocol: mullen2021-original
simulated_participant:
  decision_interval_s:
    mean: 0.1
    sd: 0.021521378476884213
    min: 0.05
    max: 0.15
  reaction_time_s:
    mean: 0.45
    sd: 0.10760689238442107
    min: 0.2
    max: 0.9
  rationality:
    mean: 8.859939010516495
    sd: 3.228206771532632
    min: 4.0
    max: 25.0
  deflection:
    mean: 0.97
    sd: 0.032282067715326324
    min: 0.85
    max: 1.0
  glance_rate_hz:
    mean: 0.43772618926683204
    sd: 0.05380344619221054
    min: 0.05
    max: 0.5
  glance_rate_with_alerts_hz:
    mean: 0.09596071870936161
    sd: 0.021521378476884213
    min: 0.0
    max: 0.15
  glance_duration_s:
    mean: 1.2
    sd: 0.3228206771532632
    min: 0.5
    max: 2.5
  gui_reading_delay_s:
    mean: 0.6
    sd: 0.1614103385766316
    min: 0.3
    max: 1.2
  confidence_threshold:
    mean: 0.8070321146785816
    sd: 0.07532482466909475
    min: 0.6
    max: 0.95
  teach_guess_s:
    mean: 8.731296081361734
    sd: 1.614103385766316
    min: 1.5
    max: 10.0
  prompt_answer_s:
    mean: 2.5764321087785027
    sd: 0.4304275695376843
    min: 0.5
    max: 3.0
  distractor_skill:
    mean: 0.7445236898084786
    sd: 0.10760689238442107
    min: 0.4
    max: 1.0
  answer_noise_sd:
    mean: 0.6
    sd: 0.1614103385766316
    min: 0.2
    max: 1.2
  answer_bias:
    mean: 0.0
    sd: 0.5380344619221054
    min: -1.5
    max: 1.5
  teach_effort_s:
    mean: 1.0
    sd: 2.1521378476884214
    min: 1.0
    max: 30.0
fit:
  method: simulated method of moments (see labkit.design.fit)
  study: m21
  protocol_sha256: 710b9b2c63c2e13fa594809aef1fbf7b58a2166bd9b19cd5eb4d996f1986c08e
  protocol_path: m21:protocol
  budget: 24
  seed: 1
  simulated_participants_per_study: 10
  objective: 11783.74869521946
  evaluations: 34
  estimate:
    rationality: 8.859939010516495
    teach_guess_s: 8.731296081361734
    teach_effort_s: 1.0
    confidence_threshold: 0.8070321146785816
    glance_rate_hz: 0.43772618926683204
    glance_rate_with_alerts_hz: 0.09596071870936161
    prompt_answer_s: 2.5764321087785027
    distractor_skill: 0.7445236898084786
    spread_factor: 1.0760689238442107
  stderr:
    rationality: 0.31740084651326544
    teach_guess_s: .nan
    teach_effort_s: 0.17971515897713086
    confidence_threshold: .nan
    glance_rate_hz: 0.12612649386929242
    glance_rate_with_alerts_hz: 0.004765603299265178
    prompt_answer_s: 0.04752143002135692
    distractor_skill: 0.05171193269126937
    spread_factor: 0.040096378365070365
