format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40237160214270656
  theta_minus: 0.34844387506795149
bezier:
  degree: 5
  coefficients:
    q31: [-1.1928581594118581, -1.8405735223567481, -0.86956108243510344, 0.75749340520935216, 0.27832491896892875, -0.0019356873755396187]
    q32: [-0.0019356873755396187, -0.54899234229330363, 0.78698243054472816, -1.3401552848944285, -1.5, -1.1928581594118581]
    q41: [0.97032094203824093, 1.3237116632626393, 0, 0, 6.9244943438039053e-20, 0.090106952386919958]
    q42: [0.090106952386919958, 0.25400628871784814, 1.8, 0.81026905774761171, 1.8, 0.97032094203824093]
properties:
  dtheta_plus: 0.64838245298444197
  step_length: 0.54999999999999993
  step_height: 0.10000000000000001
  step_duration: 1.4078787810085462
  speed: 0.39065863298685605
  max_abs_torque: 107.09436801215308
  min_normal_force_mg: 0.91427147862346581
  max_friction_ratio: 0.40748932434231999
  swing_clearance_mid: 0.1436138302322823
  cost_of_transport: 0.55186393095955566
  torque_cost: 5837.4423537692273
  zero_dynamics_eigenvalue: 0.44703999002551142
  impact_friction_ratio: 0.03846136582052017
  liftoff_velocity: 0.11365341742199067
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5837.44
  max_constraint_violation: 3.41668e-06
  feasible: true
  evaluations: 5102
  seconds: 1.58565
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -3.41668e-06
  constraint.eigenvalue: -0.45296
  constraint.phase_velocity: -1.68599
  constraint.torque_q31: -0.817331
  constraint.torque_q32: -0.811277
  constraint.torque_q41: -0.490255
  constraint.torque_q42: -0.973292
  constraint.normal_force: -0.714271
  constraint.friction+: -0.152033
  constraint.friction-: -0.160861
  constraint.torso: 1.35254e-08
  constraint.clearance: -2.11301e-09
  constraint.corner_current_back: -2.44285
  constraint.corner_target_near: -2.95937
  constraint.clearance_mid: -1.87228
  constraint.swing_descent: -16.4384
  constraint.impact_friction+: -0.461198
  constraint.impact_friction-: -0.538064
  constraint.liftoff: -0.126368
