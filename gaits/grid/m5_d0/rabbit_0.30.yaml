format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17207270200348346
  theta_minus: 0.20763292025964558
bezier:
  degree: 5
  coefficients:
    q31: [-0.31836685603103687, -0.087629862912804696, -0.015471021496145335, 0.072825066415105943, 0.093861358804354603, 0.1227946271151954]
    q32: [0.1227946271151954, 0.10275960722650285, -0.38556681107296686, -0.7739644954724727, -0.67465861758639678, -0.31836685603103687]
    q41: [0.28288757355419358, 0.0091339785114804561, 1.6421976446015763e-20, 1.5908335883453824e-19, 3.0507698616205899e-16, 0.15997585178798707]
    q42: [0.15997585178798707, 0.36100931545454101, 1.7999999999999965, 1.7999999999999996, 1.1814285319842737, 0.28288757355419358]
properties:
  dtheta_plus: 0.81410483232072128
  step_length: 0.30000000000000004
  step_duration: 0.72491327151658047
  speed: 0.41384260957503843
  max_abs_torque: 15.686537921959204
  min_normal_force_mg: 0.67488348903424289
  max_friction_ratio: 0.31091493329162512
  swing_clearance_mid: 0.19898697224754353
  cost_of_transport: 0.15229350148255033
  torque_cost: 97.412263675814771
  zero_dynamics_eigenvalue: 0.69566702765061084
  impact_friction_ratio: 0.31286214110383037
  liftoff_velocity: 0.45109626266500591
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 97.412
  max_constraint_violation: 1.5089e-06
  feasible: true
  evaluations: 556
  seconds: 0.258398
  nlopt_status: 3
  settings.step_length: 0.3
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -1.5089e-06
  constraint.eigenvalue: -0.204333
  constraint.phase_velocity: -2.57667
  constraint.torque_q31: -0.994215
  constraint.torque_q32: -0.998048
  constraint.torque_q41: -0.998535
  constraint.torque_q42: -0.989064
  constraint.normal_force: -0.474882
  constraint.friction+: -0.243638
  constraint.friction-: -0.363876
  constraint.clearance: -7.38185e-09
  constraint.clearance_mid: -2.97974
  constraint.swing_descent: -5.62686
  constraint.impact_friction+: -0.871219
  constraint.impact_friction-: -0.274039
  constraint.liftoff: -0.443416
