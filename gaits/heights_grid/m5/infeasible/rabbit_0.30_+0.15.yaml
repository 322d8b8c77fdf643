format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37392640089594609
  theta_minus: 0.076775468250340706
bezier:
  degree: 5
  coefficients:
    q31: [-0.93236110066374578, -1.6711953837852835, 0.16048586535431114, 0.12088415899679686, 0.39324184070413398, -0.17030900148150202]
    q32: [-0.17030900148150202, -1.0973325632312807, 0.64087381886927475, -1.4873883545276221, -1.4999999999994234, -0.93236110066374578]
    q41: [1.2, 1.6303856911056966, 0, 0, 0, 0.57729953992808569]
    q42: [0.57729953992808569, 1.44283018624134, 1.8, 1.7999999999999969, 1.7999999999997358, 1.2]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999988
  step_height: 0.14999999999999999
  step_duration: 450701.86914628471
  speed: 6.656284797936541e-07
  max_abs_torque: 70.587549606997541
  min_normal_force_mg: 0.22096720635882344
  max_friction_ratio: 0.75293631556347007
  swing_clearance_mid: 0.24996438914759195
  cost_of_transport: 1.167506285771891
  torque_cost: 3025485843.5241685
  zero_dynamics_eigenvalue: 0.41802877483005102
  impact_friction_ratio: 0.37852388430838452
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.23543e+09
  max_constraint_violation: 45.6581
  feasible: false
  evaluations: 1322
  seconds: 0.36257
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.15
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
  constraint.periodicity: -1.08235
  constraint.eigenvalue: -0.481971
  constraint.phase_velocity: 45.6581
  constraint.torque_q31: -0.853644
  constraint.torque_q32: -0.937966
  constraint.torque_q41: -0.624418
  constraint.torque_q42: -0.994517
  constraint.normal_force: -0.0257766
  constraint.friction+: -0.233241
  constraint.friction-: 0.0629133
  constraint.torso: -0.57601
  constraint.clearance: 0.102288
  constraint.corner_current_back: -4.95167
  constraint.corner_target_near: -3.53302
  constraint.clearance_mid: -3.99929
  constraint.swing_descent: -37.7818
  constraint.impact_friction+: -0.113609
  constraint.impact_friction-: -0.821632
  constraint.liftoff: -0.249085
  constraint.speed_min: 0.999997
