format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53700631794485498
  theta_minus: 0.26983511978519759
bezier:
  degree: 5
  coefficients:
    q31: [-1.7370063177797763, -4.1546671070788648, 0.50310752009884108, -1.2425754322289833, 1.4999999998723859, -0.42843655147281368]
    q32: [-0.42843655147281368, -2.9067475692317939, 1.4999999999905194, -1.4999999999907645, -1.499999999993106, -1.7370063177797763]
    q41: [1.2, 1.386338905207823, 0, 0, 0, 0.19654334284617964]
    q42: [0.19654334284617964, 0.44329159767978116, 1.8, 1.8, 1.7999994317744026, 1.2]
properties:
  dtheta_plus: 0.28287461171964734
  step_length: 0.54999999999999993
  step_height: 0.20000000000000001
  step_duration: 688505.22830229742
  speed: 7.9883198760331718e-07
  max_abs_torque: 101.81526027424979
  min_normal_force_mg: 0.31606837688240114
  max_friction_ratio: 1.2184811600795478
  swing_clearance_mid: 0.26462475072154107
  cost_of_transport: 1.4911097197155441
  torque_cost: 4979229039.8171949
  zero_dynamics_eigenvalue: 0.34149457705563985
  impact_friction_ratio: 0.3417028023114223
  liftoff_velocity: 0.097224151822740676
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.31723e+09
  max_constraint_violation: 103.399
  feasible: false
  evaluations: 570
  seconds: 0.102395
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -0.332412
  constraint.eigenvalue: -0.558505
  constraint.phase_velocity: 103.399
  constraint.torque_q31: -0.475823
  constraint.torque_q32: -0.880293
  constraint.torque_q41: -0.828027
  constraint.torque_q42: -0.988328
  constraint.normal_force: -0.119519
  constraint.friction+: -0.413448
  constraint.friction-: 0.20927
  constraint.clearance: 0.0968285
  constraint.corner_current_back: -4.69437
  constraint.corner_target_near: -3.90073
  constraint.clearance_mid: -4.2925
  constraint.swing_descent: -39.2445
  constraint.impact_friction+: -0.244422
  constraint.impact_friction-: -0.891115
  constraint.liftoff: -0.286179
