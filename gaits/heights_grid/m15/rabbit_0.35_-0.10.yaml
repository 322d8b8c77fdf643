format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11221407650258097
  theta_minus: 0.35926536848370882
bezier:
  degree: 5
  coefficients:
    q31: [-0.086640930735025101, 0.093798980317355285, -0.026526217439365295, 0.21163541177405501, 0.10435337392775511, 0.053705334198518306]
    q32: [0.053705334198518306, -0.10097224114303399, -0.71523856946264797, -0.63473933399220694, -0.33471382701021252, -0.086640930735025101]
    q41: [0.11013670686797007, -0.07746047453991052, 0, 1.8990883995941565e-18, 0.44962034451034921, 0.77240306697346284]
    q42: [0.77240306697346284, 1.2103597733265625, 1.8, 1.8, 0.87234202709475839, 0.11013670686797007]
properties:
  dtheta_plus: 0.73629741448357022
  step_length: 0.34999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.60813091816561371
  speed: 0.57553396734991147
  max_abs_torque: 21.205367417848439
  min_normal_force_mg: 0.20000091877412754
  max_friction_ratio: 0.25271376910331095
  swing_clearance_mid: 0.21893786666218382
  cost_of_transport: 0.21546018156443258
  torque_cost: 126.00160211708076
  zero_dynamics_eigenvalue: 0.3569915196141637
  impact_friction_ratio: 0.17579921244663529
  liftoff_velocity: 0.72665086784144672
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 126
  max_constraint_violation: 9.27793e-06
  feasible: true
  evaluations: 833
  seconds: 0.130286
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.1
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
  constraint.periodicity: -9.27793e-06
  constraint.eigenvalue: -0.543008
  constraint.phase_velocity: -5.87883
  constraint.torque_q31: -0.999038
  constraint.torque_q32: -0.994018
  constraint.torque_q41: -0.980015
  constraint.torque_q42: -0.994813
  constraint.normal_force: 4.08139e-06
  constraint.friction+: -0.0630636
  constraint.friction-: -0.136932
  constraint.torso: -0.865598
  constraint.reach: -0.4
  constraint.clearance: -4.12227e-07
  constraint.corner_previous_front: -0.229054
  constraint.corner_current_front: -3.10953
  constraint.clearance_mid: -3.37876
  constraint.swing_descent: -6.78427
  constraint.impact_friction+: -0.665592
  constraint.impact_friction-: -0.319304
  constraint.liftoff: -0.442097
  constraint.speed_min: -0.918462
