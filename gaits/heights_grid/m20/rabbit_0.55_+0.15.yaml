format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4287283208346554
  theta_minus: 0.35120347516411776
bezier:
  degree: 5
  coefficients:
    q31: [-1.3351080292966435, -2.0538647919099042, -0.56649028695017278, 0.11700000354507806, -0.1613948179213579, 0.038927309570328139]
    q32: [0.038927309570328139, 0.19569252744069959, 1.4172049303802257, -1.4999999999999984, -1.4999999999999984, -1.3351080292966435]
    q41: [1.1968343727632813, 1.5487295010022661, 0, 1.1248999880187054e-16, 1.1831302816888949, 0.0086272870268841832]
    q42: [0.0086272870268841832, -1.3767305452303347, 1.8, 0.51580987388166599, 1.7999999999999998, 1.1968343727632813]
properties:
  dtheta_plus: 0.62776729769570327
  step_length: 0.55000000000000004
  step_height: 0.14999999999999999
  step_duration: 1.3186178224680301
  speed: 0.41710341740306245
  max_abs_torque: 150.00000287799855
  min_normal_force_mg: 0.32233550122538168
  max_friction_ratio: 0.50000012530132332
  swing_clearance_mid: 0.10316117287098847
  cost_of_transport: 1.0054655862035835
  torque_cost: 14957.98644986569
  zero_dynamics_eigenvalue: 0.46297411129561739
  impact_friction_ratio: 0.17602212191911853
  liftoff_velocity: 0.053639817480518617
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 14958
  max_constraint_violation: 5.51629e-06
  feasible: true
  evaluations: 494
  seconds: 0.0810867
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.40107e-06
  constraint.eigenvalue: -0.437026
  constraint.phase_velocity: -2.10277
  constraint.torque_q31: -0.6399
  constraint.torque_q32: -0.854165
  constraint.torque_q41: 5.51629e-06
  constraint.torque_q42: -0.968964
  constraint.normal_force: -0.122332
  constraint.friction+: -0.322336
  constraint.friction-: 3.28919e-06
  constraint.torso: -9.75548e-09
  constraint.reach: -0.0206831
  constraint.clearance: 3.13401e-09
  constraint.corner_current_back: -1.27596
  constraint.corner_target_near: -1.51531
  constraint.clearance_mid: -1.06322
  constraint.swing_descent: -16.7107
  constraint.impact_friction+: -0.319073
  constraint.impact_friction-: -0.665787
  constraint.liftoff: -0.0712942
  constraint.speed_min: -0.390398
