format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.094181569170626117
  theta_minus: 0.49999308555164107
bezier:
  degree: 5
  coefficients:
    q31: [-0.024436143702250751, 0.1806401661727966, 0.00032051307231882955, 0.32492025861072277, 0.12717859004982107, 0.074463492818262728]
    q32: [0.074463492818262728, -0.078058270506125321, -0.75166120989597718, -0.30655774661881657, -0.27639676198564039, -0.024436143702250751]
    q41: [0.12972663591718889, -0.18420374812921711, 0, 0.31807379018941001, 0.81710278830053418, 1.1202766723206961]
    q42: [1.1202766723206961, 1.4855996137588865, 1.8, 1.8, 1.0986138801162439, 0.12972663591718889]
properties:
  dtheta_plus: 0.62549872057573408
  step_length: 0.40000000000000002
  step_height: -0.20000000000000001
  step_duration: 0.70476901184788632
  speed: 0.5675618440589637
  max_abs_torque: 30.939695748349795
  min_normal_force_mg: 0.19999528618515225
  max_friction_ratio: 0.24655976384848236
  swing_clearance_mid: 0.24255672380427587
  cost_of_transport: 0.36053268491518503
  torque_cost: 310.38542852474052
  zero_dynamics_eigenvalue: 0.21656645062660293
  impact_friction_ratio: 0.15853717148675794
  liftoff_velocity: 0.62074972260810357
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 310.385
  max_constraint_violation: 5.12296e-06
  feasible: true
  evaluations: 911
  seconds: 0.219861
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: -1.86433e-06
  constraint.eigenvalue: -0.683434
  constraint.phase_velocity: -4.80678
  constraint.torque_q31: -0.99331
  constraint.torque_q32: -0.991732
  constraint.torque_q41: -0.988342
  constraint.torque_q42: -0.957455
  constraint.normal_force: 5.12296e-06
  constraint.friction+: -0.102179
  constraint.friction-: -0.0648467
  constraint.torso: -0.754097
  constraint.clearance: -1.12891e-06
  constraint.corner_previous_front: -0.112409
  constraint.corner_current_front: -3.63305
  constraint.clearance_mid: -3.85113
  constraint.swing_descent: -7.76931
  constraint.impact_friction+: -0.650414
  constraint.impact_friction-: -0.337251
  constraint.liftoff: -0.278688
  constraint.speed_min: -0.891875
