format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11221407639972772
  theta_minus: 0.35926536858339336
bezier:
  degree: 5
  coefficients:
    q31: [-0.086640930822548992, 0.093798979669291974, -0.026526215241625604, 0.21163541235038366, 0.1043533741102247, 0.053705334261223522]
    q32: [0.053705334261223522, -0.10097224137368634, -0.7152385631424103, -0.63473933234428737, -0.33471382680930767, -0.086640930822548992]
    q41: [0.1101367069359432, -0.077460474466132315, 0, 3.7356967869539163e-17, 0.44962034449773919, 0.77240306673464032]
    q42: [0.77240306673464032, 1.210359772586133, 1.8, 1.8, 0.872342028398993, 0.1101367069359432]
properties:
  dtheta_plus: 0.73629741513873581
  step_length: 0.34999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.60813091635389871
  speed: 0.57553396906451515
  max_abs_torque: 21.205367494961774
  min_normal_force_mg: 0.20000091877379281
  max_friction_ratio: 0.2527137692842184
  swing_clearance_mid: 0.21893786693221895
  cost_of_transport: 0.21546018187582267
  torque_cost: 126.00160211644477
  zero_dynamics_eigenvalue: 0.35699152049483468
  impact_friction_ratio: 0.17579921274856336
  liftoff_velocity: 0.72665086781130184
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 126
  max_constraint_violation: 9.27793e-06
  feasible: true
  evaluations: 833
  seconds: 0.134618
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
