format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38562162231384223
  theta_minus: 0.33610823240682275
bezier:
  degree: 5
  coefficients:
    q31: [-1.1120297383122657, -1.4363995498491542, -0.68776327068704401, 0.60865297401731833, -0.09714456294178142, -0.098658563755315509]
    q32: [-0.098658563755315509, -0.3801820297451709, -0.53404679237766528, -0.60366596059108368, -1.5, -1.1120297383122657]
    q41: [0.62763529391079831, 0.88222002280028966, 4.7565398160192815e-17, 1.2498798671279842e-16, 1.5782212724764032e-16, 0.044352654238227845]
    q42: [0.044352654238227845, 0.19344248482975426, 1.8, 1.8, 1.7414902985023404, 0.62763529391079831]
properties:
  dtheta_plus: 0.78932954367674513
  step_length: 0.54999999999999993
  step_height: 0.050000000000000003
  step_duration: 1.2662910819398729
  speed: 0.43433931411523236
  max_abs_torque: 52.765716589414247
  min_normal_force_mg: 0.66073182471976777
  max_friction_ratio: 0.49999995350444404
  swing_clearance_mid: 0.21446428019647862
  cost_of_transport: 0.28023463306043245
  torque_cost: 1659.9907232347543
  zero_dynamics_eigenvalue: 0.45944777503753548
  impact_friction_ratio: 0.30846042767158333
  liftoff_velocity: 0.26740093747710175
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1659.99
  max_constraint_violation: 2.86171e-06
  feasible: true
  evaluations: 853
  seconds: 0.197044
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -2.86171e-06
  constraint.eigenvalue: -0.440552
  constraint.phase_velocity: -2.28608
  constraint.torque_q31: -0.876486
  constraint.torque_q32: -0.980582
  constraint.torque_q41: -0.937963
  constraint.torque_q42: -0.988367
  constraint.normal_force: -0.460731
  constraint.friction+: 3.39842e-07
  constraint.friction-: -0.314115
  constraint.torso: -0.0881029
  constraint.clearance: -8.70347e-09
  constraint.corner_current_back: -4.13128
  constraint.corner_target_near: -1.45097e-09
  constraint.clearance_mid: -3.28929
  constraint.swing_descent: -9.59438
  constraint.impact_friction+: -0.772543
  constraint.impact_friction-: -0.18303
  constraint.liftoff: -0.214493
  constraint.speed_min: -0.447832
